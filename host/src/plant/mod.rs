//! The seam between the CLI and core: a [`Plant`] is any [`Simulation`] size behind one
//! object-safe trait, so `run`, `sweep`, `hil` and `budget` need not be generic over the
//! mode count. One virtual call per step costs nothing next to the step (~6 µs).

use railslip_core::contact::table::ContactTable;
use railslip_core::sim::{
    Command, ConfigError, SimParams, Simulation, SnapshotError, StaticStart, StepError, StepOutput,
};

/// Mode counts per rail field the host builds (each is one monomorphised [`Simulation`]).
/// The window has 30 bays (29 sleepers) in every size, and needs at least as many modes
/// as bays, so 32 is the smallest. More modes reach higher frequencies and need a smaller
/// step: the Hertz contact on the rail's modal mass (at the worn-shape wheel's stiffest
/// flange point) allows 1e-4 s up to 64 modes, 6.46e-5 s at 128, 4.57e-5 s at 256 and
/// 3.23e-5 s at 512; a larger step is refused with the largest stable `step_s`. 512 modes
/// are the convergence study's refinement of the default, 256.
pub const MODE_COUNTS: [usize; 5] = [32, 64, 128, 256, 512];

/// Sleeper bays in the track window by default (29 sleepers): the window of every mode
/// count in [`MODE_COUNTS`].
pub const WINDOW_BAYS: usize = 30;

/// Window lengths the host builds, in sleeper bays. The longer window is built for the
/// mode counts that keep at least one mode per bay (64 to 512): with twice the
/// modes, it has the default window's modes per bay, so the two differ only in how much
/// track is modelled around the wagon (the convergence study's window refinement).
pub const WINDOW_BAY_COUNTS: [usize; 2] = [WINDOW_BAYS, LONG_WINDOW_BAYS];

/// The longer window, in sleeper bays (59 sleepers).
pub const LONG_WINDOW_BAYS: usize = 2 * WINDOW_BAYS;

/// Whether `modes` × `window_bays` is a built size.
pub fn is_built(modes: usize, window_bays: usize) -> bool {
    MODE_COUNTS.contains(&modes) && WINDOW_BAY_COUNTS.contains(&window_bays) && modes >= window_bays
}

/// A running simulation, whatever its size.
pub trait Plant: Send {
    /// Advances one step. See [`Simulation::step`].
    ///
    /// # Errors
    ///
    /// The [`StepError`] that ended the run.
    fn step(&mut self) -> Result<&StepOutput, StepError>;
    /// The last step's output.
    fn output(&self) -> &StepOutput;
    /// Applies a command before the next step.
    fn apply(&mut self, command: Command);
    /// Back to the start state.
    fn reset(&mut self);
    /// The FNV-1a hash of the full state.
    fn state_hash(&self) -> u64;
    /// Static wheel loads, N (the divisor of the creep force factor).
    /// How the run starts: from the full static equilibrium or with the wheelsets'
    /// guidance released.
    fn static_start(&self) -> StaticStart;
    fn static_wheel_loads_n(&self) -> &[f64; 8];
    /// The parameters at construction.
    fn params(&self) -> &SimParams;
    /// Modes per rail field.
    fn modes(&self) -> usize;
    /// Bytes [`Plant::snapshot`] writes now. See [`Simulation::snapshot_len`].
    fn snapshot_len(&self) -> usize;
    /// Writes the state into `buf`, returning the bytes written. See
    /// [`Simulation::snapshot`].
    ///
    /// # Errors
    ///
    /// [`SnapshotError::BufferTooSmall`].
    fn snapshot(&self, buf: &mut [u8]) -> Result<usize, SnapshotError>;
    /// Restores a snapshot of a plant of the same configuration, all or nothing. See
    /// [`Simulation::restore`].
    ///
    /// # Errors
    ///
    /// The [`SnapshotError`] that rejected the bytes; the plant is then unchanged.
    fn restore(&mut self, bytes: &[u8]) -> Result<(), SnapshotError>;
    /// The hash of the configuration a snapshot must match.
    fn config_hash(&self) -> u64;
}

impl<const M: usize, const S: usize> Plant for Simulation<M, S> {
    fn step(&mut self) -> Result<&StepOutput, StepError> {
        Simulation::step(self)
    }
    fn output(&self) -> &StepOutput {
        Simulation::output(self)
    }
    fn apply(&mut self, command: Command) {
        Simulation::apply(self, command);
    }
    fn reset(&mut self) {
        Simulation::reset(self);
    }
    fn state_hash(&self) -> u64 {
        Simulation::state_hash(self)
    }
    fn static_start(&self) -> StaticStart {
        Simulation::static_start(self)
    }
    fn static_wheel_loads_n(&self) -> &[f64; 8] {
        Simulation::static_wheel_loads_n(self)
    }
    fn params(&self) -> &SimParams {
        Simulation::params(self)
    }
    fn modes(&self) -> usize {
        M
    }
    fn snapshot_len(&self) -> usize {
        Simulation::snapshot_len(self)
    }
    fn snapshot(&self, buf: &mut [u8]) -> Result<usize, SnapshotError> {
        Simulation::snapshot(self, buf)
    }
    fn restore(&mut self, bytes: &[u8]) -> Result<(), SnapshotError> {
        Simulation::restore(self, bytes)
    }
    fn config_hash(&self) -> u64 {
        Simulation::config_hash(self)
    }
}

/// The stack a plant is built on, bytes ([`build`]).
const BUILD_STACK_BYTES: usize = 64 << 20;

/// Builds a boxed plant with `modes` modes per field over a window of `window_bays`
/// sleeper bays ([`is_built`]).
///
/// # Errors
///
/// [`ConfigError`] from [`Simulation::new`]; `None` if the size is not built.
pub fn build(
    modes: usize,
    window_bays: usize,
    params: SimParams,
    table: &ContactTable,
) -> Option<Result<Box<dyn Plant>, ConfigError>> {
    fn boxed<const M: usize, const S: usize>(
        p: SimParams,
        t: &ContactTable,
    ) -> Result<Box<dyn Plant>, ConfigError> {
        // NOTE: `new()` returns the simulation by value (core has no allocator), so the
        // struct (342 KiB at 256 modes, twice that at 512) and the static equilibrium's
        // work sit on the stack before the box takes them: more than a test thread's or a
        // library caller's stack. They get a thread of their own; construction runs once,
        // before any loop.
        // NOTE: captures a copy and a reference only, so it is `Copy`: the same builder
        // runs on the caller's stack when no thread is to be had (enough for the smaller
        // sizes).
        let make = || -> Result<Box<dyn Plant>, ConfigError> {
            Ok(Box::new(Simulation::<M, S>::new(p, t)?))
        };
        std::thread::scope(|scope| {
            std::thread::Builder::new()
                .name("railslip-plant-build".into())
                .stack_size(BUILD_STACK_BYTES)
                .spawn_scoped(scope, make)
                .map_or_else(
                    |_| make(),
                    |h| {
                        h.join()
                            .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
                    },
                )
        })
    }
    const SHORT: usize = WINDOW_BAYS - 1;
    const LONG: usize = LONG_WINDOW_BAYS - 1;
    Some(match (modes, window_bays) {
        (32, WINDOW_BAYS) => boxed::<32, SHORT>(params, table),
        (64, WINDOW_BAYS) => boxed::<64, SHORT>(params, table),
        (128, WINDOW_BAYS) => boxed::<128, SHORT>(params, table),
        (256, WINDOW_BAYS) => boxed::<256, SHORT>(params, table),
        (512, WINDOW_BAYS) => boxed::<512, SHORT>(params, table),
        (64, LONG_WINDOW_BAYS) => boxed::<64, LONG>(params, table),
        (128, LONG_WINDOW_BAYS) => boxed::<128, LONG>(params, table),
        (256, LONG_WINDOW_BAYS) => boxed::<256, LONG>(params, table),
        (512, LONG_WINDOW_BAYS) => boxed::<512, LONG>(params, table),
        _ => return None,
    })
}
