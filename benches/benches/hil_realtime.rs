//! `railslip hil` in real-time mode on this machine: the paper's 240 m case at H = 10 kHz
//! (h = 1e-4 s), contact frames at 100 Hz, for 60 s of wall clock, against a local transport
//! (a sink that accepts every frame at once, so the figures are the plant's own: the step,
//! the codec and the pacing, not a bus). Prints the wake-up jitter percentiles (how long
//! after its absolute deadline each step started) and the overrun count (steps that ended
//! after the next deadline).
//!
//! `cargo bench -p railslip-benches --bench hil_realtime` (`RAILSLIP_HIL_BENCH_S` sets the
//! duration, default 60).

use std::convert::Infallible;
use std::sync::atomic::AtomicBool;

use railslip::hil::{self, HilConfig};
use railslip::scenario::Scenario;
use railslip_can::{Frame, SendError, Transport};

/// Accepts every frame, receives none.
struct Sink {
    frames: u64,
}

impl Transport for Sink {
    type Error = Infallible;
    fn send(&mut self, _frame: &Frame) -> Result<(), SendError<Infallible>> {
        self.frames += 1;
        Ok(())
    }
    fn receive(&mut self) -> Result<Option<Frame>, Infallible> {
        Ok(None)
    }
}

fn main() {
    // `cargo bench` passes `--bench`; a filter argument that is not ours means "not me".
    if std::env::args()
        .skip(1)
        .any(|a| !a.starts_with('-') && a != "hil_realtime")
    {
        return;
    }
    let seconds: f64 = std::env::var("RAILSLIP_HIL_BENCH_S")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(60.0);
    let step_hz = 10_000;
    let mut scenario = Scenario::resolve("paper-240m").expect("scenario");
    scenario.params.step_s = 1.0 / step_hz as f64;
    let plant = scenario.build().expect("plant");
    let config = HilConfig {
        iface: "sink".into(),
        scenario: "paper-240m".into(),
        step_hz,
        publish_hz: 100,
        steps: None,
        duration_s: Some(seconds),
        lockstep: false,
        bitrate: 500_000.0,
        fd_data_bitrate: None,
        force_bus_load: false,
        points: false,
        record: None,
    };
    let r = hil::run(&config, plant, Sink { frames: 0 }, &AtomicBool::new(false)).expect("hil");
    let us = |v: Option<u64>| v.map_or(f64::NAN, |x| x as f64 / 1e3);
    println!(
        "hil real time, paper-240m, H = {step_hz} Hz, P = 100 Hz, {seconds} s, local sink transport:"
    );
    println!("  steps          {}", r.steps);
    println!("  frames sent    {}", r.frames_sent);
    println!(
        "  overruns       {} ({:.4} % of steps)",
        r.overruns,
        100.0 * r.overruns as f64 / r.steps.max(1) as f64
    );
    println!("  jitter p50     {:8.1} µs", us(r.jitter_p50_ns));
    println!("  jitter p99     {:8.1} µs", us(r.jitter_p99_ns));
    println!("  jitter max     {:8.1} µs", us(r.jitter_max_ns));
    println!("  wall {:.3} s for {:.3} s simulated", r.wall_s, r.sim_s);
}
