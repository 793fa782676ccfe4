//! Command latency: from a `CMD_FRICTION` frame taken in to the first contact frame sent
//! that reflects it, in steps and in µs.
//!
//! A command is taken in between two steps and acts from the next one; the first contact
//! frame that reflects it is the first one published after at least one step advanced
//! since. In real time the loop takes frames in when it wakes for a step, so the frame
//! reached the socket at most one step period before the clock starts; in lockstep the
//! command waits for the next `SYNC`, so the µs are the rig's and the steps are exactly
//! H/P. A second command taken in before the first is reflected is covered by the first
//! one's measurement (it is reflected by the same frame, sooner).
//!
//! Nothing allocates: a pending command is two numbers, the statistics are running sums.

use serde::Serialize;

/// A `CMD_FRICTION` taken in and not yet reflected in a contact frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pending {
    /// When it was taken in, ns (CLOCK_MONOTONIC).
    pub at_ns: u64,
    /// The session's step count then.
    pub steps: u64,
}

/// The latencies of every `CMD_FRICTION` reflected so far.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct CommandLatency {
    /// Commands measured (taken in and then reflected in a contact frame).
    pub commands: u64,
    /// Fewest steps from taking a command in to the frame reflecting it.
    pub steps_min: Option<u64>,
    /// Most steps.
    pub steps_max: Option<u64>,
    /// Shortest latency, µs.
    pub us_min: Option<f64>,
    /// Mean latency, µs.
    pub us_mean: Option<f64>,
    /// Longest latency, µs.
    pub us_max: Option<f64>,
    #[serde(skip)]
    sum_us: f64,
    #[serde(skip)]
    pending: Option<Pending>,
}

impl CommandLatency {
    /// A friction command was taken in at `now_ns` after `steps` steps.
    pub fn taken(&mut self, now_ns: u64, steps: u64) {
        if self.pending.is_none() {
            self.pending = Some(Pending {
                at_ns: now_ns,
                steps,
            });
        }
    }

    /// The command waiting to be reflected, if any.
    pub fn pending(&self) -> Option<Pending> {
        self.pending
    }

    /// A contact frame went out at `now_ns` after `steps` steps: if it reflects the
    /// pending command (a step advanced since), its latency is recorded.
    pub fn contact_sent(&mut self, now_ns: u64, steps: u64) {
        let Some(p) = self.pending else {
            return;
        };
        if steps <= p.steps {
            return;
        }
        self.pending = None;
        let n = steps - p.steps;
        let us = now_ns.saturating_sub(p.at_ns) as f64 * 1e-3;
        self.commands += 1;
        self.sum_us += us;
        self.steps_min = Some(self.steps_min.map_or(n, |m| m.min(n)));
        self.steps_max = Some(self.steps_max.map_or(n, |m| m.max(n)));
        self.us_min = Some(self.us_min.map_or(us, |m| m.min(us)));
        self.us_max = Some(self.us_max.map_or(us, |m| m.max(us)));
        self.us_mean = Some(self.sum_us / self.commands as f64);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_command_is_reflected_by_the_first_frame_after_a_step() {
        let mut c = CommandLatency::default();
        c.contact_sent(5_000, 10);
        assert_eq!(c.commands, 0, "nothing pending");
        c.taken(1_000_000, 10);
        c.taken(1_050_000, 10); // a second one before the first is reflected
        c.contact_sent(1_060_000, 10); // no step since: the frame shows the old state
        assert_eq!(c.commands, 0);
        c.contact_sent(1_300_000, 13);
        assert_eq!(c.commands, 1);
        assert_eq!((c.steps_min, c.steps_max), (Some(3), Some(3)));
        assert_eq!(c.us_max, Some(300.0), "from the first command taken in");
        assert_eq!(c.pending(), None);
        c.taken(2_000_000, 20);
        c.contact_sent(2_100_000, 21);
        assert_eq!(c.commands, 2);
        assert_eq!((c.steps_min, c.steps_max), (Some(1), Some(3)));
        assert_eq!((c.us_min, c.us_max), (Some(100.0), Some(300.0)));
        assert_eq!(c.us_mean, Some(200.0));
    }
}
