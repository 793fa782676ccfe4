//! Real-time settings of the thread that runs the plant (`railslip hil`) or times it
//! (`railslip budget`): `--rt-priority N` (SCHED_FIFO at N), `--cpu K` (the thread pinned
//! to CPU K) and `--mlock` (`mlockall(MCL_CURRENT | MCL_FUTURE)`, then the stack and the
//! heap prefaulted, so the first steps take no page faults).
//!
//! [`apply`] asks the kernel for each setting, reads back what is in force and refuses,
//! with the reason, what it did not get: a priority outside SCHED_FIFO's range, a CPU that
//! is not online or not allowed, or a setting the process is not permitted (SCHED_FIFO
//! needs CAP_SYS_NICE or an RLIMIT_RTPRIO at least N; locking all memory needs
//! CAP_IPC_LOCK or an unlimited RLIMIT_MEMLOCK). The commands call it before anything is
//! written, so a refusal is one line on stderr and exit code 2, like any other bad input.
//!
//! The settings belong to the calling thread (SCHED_FIFO, affinity) or the process
//! (`mlockall`). A thread created afterwards inherits the first two; a helper thread that
//! must not compete with the plant on its CPU calls [`leave_plant_cpu`] first (the
//! recorder of `hil --record` does).

use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};

use nix::sched::{CpuSet, sched_getaffinity, sched_setaffinity};
use nix::sys::mman::{MlockAllFlags, mlockall};
use nix::unistd::Pid;
use serde::Serialize;

/// Stack prefaulted under `--mlock`, bytes: far more than a step uses.
pub const PREFAULT_STACK_BYTES: usize = 256 * 1024;
/// Heap prefaulted (allocated, written, freed and kept by the allocator) under `--mlock`,
/// bytes.
pub const PREFAULT_HEAP_BYTES: usize = 16 * 1024 * 1024;

/// `--rt-priority`, `--cpu`, `--mlock`: the flags `hil` and `budget` share.
#[derive(Debug, Clone, Copy, Default, clap::Args)]
pub struct RealtimeArgs {
    /// Run the loop under SCHED_FIFO at priority N (1–99; needs CAP_SYS_NICE or an
    /// RLIMIT_RTPRIO of at least N).
    #[arg(long, value_name = "N")]
    pub rt_priority: Option<u32>,
    /// Pin the loop's thread to CPU K.
    #[arg(long, value_name = "K")]
    pub cpu: Option<usize>,
    /// Lock all memory (mlockall, current and future) and prefault stack and heap before
    /// the first step (needs CAP_IPC_LOCK or an unlimited RLIMIT_MEMLOCK).
    #[arg(long)]
    pub mlock: bool,
}

impl RealtimeArgs {
    /// The request these flags make.
    pub fn request(&self) -> Request {
        Request {
            rt_priority: self.rt_priority,
            cpu: self.cpu,
            mlock: self.mlock,
        }
    }
}

/// What was asked for on the command line.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Request {
    /// `--rt-priority N`: SCHED_FIFO at priority N.
    pub rt_priority: Option<u32>,
    /// `--cpu K`: pin the thread to CPU K.
    pub cpu: Option<usize>,
    /// `--mlock`: lock all current and future memory, prefault stack and heap.
    pub mlock: bool,
}

/// The settings in force for the calling thread; `None` where a setting is not in force.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Granted {
    /// SCHED_FIFO priority, if the thread runs under SCHED_FIFO.
    pub rt_priority: Option<u32>,
    /// The CPU, if the thread may run on exactly one.
    pub cpu: Option<usize>,
    /// `Some(true)` once all memory is locked (`--mlock`).
    pub mlock: Option<bool>,
}

impl Granted {
    /// One line for the text reports: `SCHED_FIFO 80, CPU 1, memory locked`, or
    /// `none (normal scheduling)`.
    pub fn describe(&self) -> String {
        let mut parts = Vec::new();
        if let Some(p) = self.rt_priority {
            parts.push(format!("SCHED_FIFO {p}"));
        }
        if let Some(c) = self.cpu {
            parts.push(format!("CPU {c}"));
        }
        if self.mlock == Some(true) {
            parts.push("memory locked".to_owned());
        }
        if parts.is_empty() {
            "none (normal scheduling, any CPU, memory not locked)".to_owned()
        } else {
            parts.join(", ")
        }
    }
}

/// Why a setting was refused. Each names the flag and the value.
#[derive(Debug, thiserror::Error, PartialEq, Eq)]
pub enum RealtimeError {
    /// A priority outside SCHED_FIFO's range.
    #[error("--rt-priority {priority} is outside SCHED_FIFO's range {min}..={max}")]
    PriorityOutOfRange {
        /// The priority asked for.
        priority: u32,
        /// SCHED_FIFO's lowest priority.
        min: u32,
        /// SCHED_FIFO's highest priority.
        max: u32,
    },
    /// SCHED_FIFO refused.
    #[error(
        "--rt-priority {priority}: SCHED_FIFO not permitted ({reason}; it needs CAP_SYS_NICE or an RLIMIT_RTPRIO of at least {priority})"
    )]
    PriorityNotPermitted {
        /// The priority asked for.
        priority: u32,
        /// The kernel's answer.
        reason: String,
    },
    /// A CPU that does not exist or is not online.
    #[error("--cpu {cpu}: no such CPU (online: {online})")]
    NoSuchCpu {
        /// The CPU asked for.
        cpu: usize,
        /// The online CPUs, as the kernel lists them (`0-1`).
        online: String,
    },
    /// A CPU outside the process's allowed set (a cgroup cpuset, `taskset`).
    #[error("--cpu {cpu}: not permitted ({reason}; this process may run on CPUs {allowed})")]
    CpuNotPermitted {
        /// The CPU asked for.
        cpu: usize,
        /// The kernel's answer.
        reason: String,
        /// The CPUs the process may use.
        allowed: String,
    },
    /// `mlockall` refused.
    #[error(
        "--mlock: mlockall(MCL_CURRENT | MCL_FUTURE) not permitted ({reason}; it needs CAP_IPC_LOCK or an unlimited RLIMIT_MEMLOCK, ulimit -l unlimited)"
    )]
    MlockNotPermitted {
        /// The kernel's answer.
        reason: String,
    },
    /// A setting was accepted but reads back otherwise (another thread or process changed
    /// it, or the kernel adjusted it).
    #[error("{what}: asked for {asked}, but {got} is in force")]
    NotInForce {
        /// The flag.
        what: &'static str,
        /// What was asked for.
        asked: String,
        /// What reads back.
        got: String,
    },
}

/// The process's CPUs before `--cpu` narrowed the plant thread's, for helper threads.
static ALLOWED_BEFORE: OnceLock<CpuSet> = OnceLock::new();
/// Whether `mlockall` succeeded (it is process-wide and cannot be read back).
static LOCKED: AtomicBool = AtomicBool::new(false);

/// Applies `request` to the calling thread (and `mlockall` to the process), in the order
/// affinity, priority, memory, and returns what is in force.
///
/// # Errors
///
/// The first setting refused; the ones before it stay in force (the commands exit).
pub fn apply(request: &Request) -> Result<Granted, RealtimeError> {
    if let Some(p) = request.rt_priority {
        check_priority(p)?;
    }
    if let Some(cpu) = request.cpu {
        pin_to(cpu)?;
    }
    if let Some(p) = request.rt_priority {
        set_fifo(p)?;
    }
    if request.mlock {
        lock_memory()?;
    }
    let granted = in_force();
    let mismatch =
        |what, asked: String, got: String| RealtimeError::NotInForce { what, asked, got };
    if request.rt_priority.is_some() && granted.rt_priority != request.rt_priority {
        return Err(mismatch(
            "--rt-priority",
            format!("SCHED_FIFO {}", request.rt_priority.unwrap_or_default()),
            describe_policy(),
        ));
    }
    if request.cpu.is_some() && granted.cpu != request.cpu {
        return Err(mismatch(
            "--cpu",
            format!("CPU {}", request.cpu.unwrap_or_default()),
            format!("CPUs {}", allowed_cpus()),
        ));
    }
    Ok(granted)
}

/// The settings in force for the calling thread now.
pub fn in_force() -> Granted {
    let (policy, priority) = policy_and_priority();
    let cpu = sched_getaffinity(Pid::from_raw(0)).ok().and_then(|set| {
        let cpus: Vec<usize> = (0..CpuSet::count())
            .filter(|&c| set.is_set(c).unwrap_or(false))
            .collect();
        (cpus.len() == 1).then(|| cpus[0])
    });
    Granted {
        rt_priority: (policy == libc::SCHED_FIFO).then_some(priority),
        cpu,
        mlock: LOCKED.load(Ordering::Relaxed).then_some(true),
    }
}

/// For a helper thread (the recorder): back to normal scheduling, and off the plant's CPU
/// onto the others the process had, so it never delays the plant. Does nothing when
/// `--cpu` was not given; a failure leaves the thread as it was.
pub fn leave_plant_cpu() {
    set_other();
    let Some(before) = ALLOWED_BEFORE.get() else {
        return;
    };
    let mut others = *before;
    if let Some(cpu) = in_force().cpu {
        let _ = others.unset(cpu);
    }
    let any = (0..CpuSet::count()).any(|c| others.is_set(c).unwrap_or(false));
    let _ = sched_setaffinity(Pid::from_raw(0), if any { &others } else { before });
}

fn check_priority(priority: u32) -> Result<(), RealtimeError> {
    let (min, max) = fifo_range();
    if (min..=max).contains(&priority) {
        Ok(())
    } else {
        Err(RealtimeError::PriorityOutOfRange { priority, min, max })
    }
}

fn pin_to(cpu: usize) -> Result<(), RealtimeError> {
    let online = online_cpus();
    let no_such = || RealtimeError::NoSuchCpu {
        cpu,
        online: online.clone().unwrap_or_else(|| "unknown".into()),
    };
    if let Some(list) = &online
        && !in_cpu_list(list, cpu)
    {
        return Err(no_such());
    }
    let mut set = CpuSet::new();
    set.set(cpu).map_err(|_| no_such())?;
    let before = sched_getaffinity(Pid::from_raw(0)).ok();
    match sched_setaffinity(Pid::from_raw(0), &set) {
        Ok(()) => {
            if let Some(b) = before {
                let _ = ALLOWED_BEFORE.set(b);
            }
            Ok(())
        }
        Err(nix::errno::Errno::EINVAL) if online.is_none() => Err(no_such()),
        Err(e) => Err(RealtimeError::CpuNotPermitted {
            cpu,
            reason: e.desc().to_owned(),
            allowed: allowed_cpus(),
        }),
    }
}

fn lock_memory() -> Result<(), RealtimeError> {
    // NOTE: under a finite RLIMIT_MEMLOCK, mlockall can succeed while the process is still
    // small, and a later allocation (the plant, the prefault) then fails and aborts. Refuse
    // up front instead.
    if let Some(limit) = finite_memlock_limit()
        && !has_capability(CAP_IPC_LOCK)
    {
        return Err(RealtimeError::MlockNotPermitted {
            reason: format!("RLIMIT_MEMLOCK is {} KiB", limit / 1024),
        });
    }
    keep_freed_heap();
    mlockall(MlockAllFlags::MCL_CURRENT | MlockAllFlags::MCL_FUTURE).map_err(|e| {
        RealtimeError::MlockNotPermitted {
            reason: e.desc().to_owned(),
        }
    })?;
    LOCKED.store(true, Ordering::Relaxed);
    prefault_stack();
    prefault_heap();
    Ok(())
}

/// Touches [`PREFAULT_STACK_BYTES`] of stack below the caller's frame, so that deeper calls
/// later find their pages mapped (and, after `mlockall`, locked).
#[inline(never)]
fn prefault_stack() {
    let mut block = [0u8; PREFAULT_STACK_BYTES];
    for i in (0..PREFAULT_STACK_BYTES).step_by(4096) {
        block[i] = 1;
    }
    std::hint::black_box(&mut block);
}

/// Allocates [`PREFAULT_HEAP_BYTES`], writes every page and frees it: the allocator keeps
/// the pages ([`keep_freed_heap`]), locked, for later allocations.
fn prefault_heap() {
    let mut heap = vec![0u8; PREFAULT_HEAP_BYTES];
    for i in (0..PREFAULT_HEAP_BYTES).step_by(4096) {
        heap[i] = 1;
    }
    std::hint::black_box(&mut heap);
}

/// SCHED_FIFO's priority range (1..=99 on Linux).
#[allow(unsafe_code)]
fn fifo_range() -> (u32, u32) {
    // SAFETY: plain syscalls with an integer argument, no memory passed.
    let (min, max) = unsafe {
        (
            libc::sched_get_priority_min(libc::SCHED_FIFO),
            libc::sched_get_priority_max(libc::SCHED_FIFO),
        )
    };
    if min < 0 || max < min {
        (1, 99)
    } else {
        (min as u32, max as u32)
    }
}

#[allow(unsafe_code)]
fn set_fifo(priority: u32) -> Result<(), RealtimeError> {
    let param = libc::sched_param {
        sched_priority: priority as libc::c_int,
    };
    // SAFETY: `param` is a valid sched_param that outlives the call; pid 0 is the calling
    // thread.
    let rc = unsafe { libc::sched_setscheduler(0, libc::SCHED_FIFO, &raw const param) };
    if rc == 0 {
        Ok(())
    } else {
        Err(RealtimeError::PriorityNotPermitted {
            priority,
            reason: std::io::Error::last_os_error().to_string(),
        })
    }
}

#[allow(unsafe_code)]
fn set_other() {
    let param = libc::sched_param { sched_priority: 0 };
    // SAFETY: as in `set_fifo`. Lowering to SCHED_OTHER is always permitted.
    let _ = unsafe { libc::sched_setscheduler(0, libc::SCHED_OTHER, &raw const param) };
}

#[allow(unsafe_code)]
fn policy_and_priority() -> (libc::c_int, u32) {
    let mut param = libc::sched_param { sched_priority: 0 };
    // SAFETY: pid 0 is the calling thread; `param` is a valid, writable sched_param.
    let (policy, rc) = unsafe {
        (
            libc::sched_getscheduler(0),
            libc::sched_getparam(0, &raw mut param),
        )
    };
    (
        policy,
        if rc == 0 {
            param.sched_priority.max(0) as u32
        } else {
            0
        },
    )
}

fn describe_policy() -> String {
    match policy_and_priority() {
        (libc::SCHED_FIFO, p) => format!("SCHED_FIFO {p}"),
        (libc::SCHED_RR, p) => format!("SCHED_RR {p}"),
        _ => "normal scheduling".to_owned(),
    }
}

/// glibc: freed memory is never returned to the kernel and large blocks come from the
/// heap, not from fresh mappings, so prefaulted pages stay mapped and locked. Other C
/// libraries: nothing (MCL_FUTURE still locks new mappings as they are made).
#[allow(unsafe_code)]
fn keep_freed_heap() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt takes two integers and only changes allocator parameters; it is
    // called before the plant allocates.
    unsafe {
        libc::mallopt(libc::M_TRIM_THRESHOLD, -1);
        libc::mallopt(libc::M_MMAP_MAX, 0);
    }
}

/// CAP_IPC_LOCK's bit in the capability sets (capability.h).
const CAP_IPC_LOCK: u32 = 14;

/// Whether the process's effective capabilities (`/proc/self/status`) hold `bit`.
fn has_capability(bit: u32) -> bool {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("CapEff:"))
                .and_then(|h| u64::from_str_radix(h.trim(), 16).ok())
        })
        .is_some_and(|caps| caps & (1 << bit) != 0)
}

/// The soft RLIMIT_MEMLOCK in bytes when it is finite (`/proc/self/limits`).
fn finite_memlock_limit() -> Option<u64> {
    let limits = std::fs::read_to_string("/proc/self/limits").ok()?;
    let rest = limits
        .lines()
        .find_map(|l| l.strip_prefix("Max locked memory"))?;
    rest.split_whitespace().next()?.parse().ok()
}

/// The kernel's list of online CPUs (`0-1`), if it can be read.
fn online_cpus() -> Option<String> {
    std::fs::read_to_string("/sys/devices/system/cpu/online")
        .ok()
        .map(|s| s.trim().to_owned())
}

/// The CPUs the calling thread may run on, as a list (`0,1`).
fn allowed_cpus() -> String {
    sched_getaffinity(Pid::from_raw(0)).map_or_else(
        |_| "unknown".to_owned(),
        |set| {
            (0..CpuSet::count())
                .filter(|&c| set.is_set(c).unwrap_or(false))
                .map(|c| c.to_string())
                .collect::<Vec<_>>()
                .join(",")
        },
    )
}

/// Whether `cpu` is in a kernel CPU list such as `0-3,8,10-11`.
fn in_cpu_list(list: &str, cpu: usize) -> bool {
    list.split(',').any(|part| {
        let part = part.trim();
        match part.split_once('-') {
            Some((a, b)) => match (a.parse::<usize>(), b.parse::<usize>()) {
                (Ok(a), Ok(b)) => (a..=b).contains(&cpu),
                _ => false,
            },
            None => part.parse() == Ok(cpu),
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cpu_lists_are_read_as_the_kernel_writes_them() {
        assert!(in_cpu_list("0-1", 0));
        assert!(in_cpu_list("0-1", 1));
        assert!(!in_cpu_list("0-1", 2));
        assert!(in_cpu_list("0-3,8,10-11", 8));
        assert!(in_cpu_list("0-3,8,10-11", 11));
        assert!(!in_cpu_list("0-3,8,10-11", 9));
        assert!(!in_cpu_list("", 0));
    }

    #[test]
    fn priorities_outside_fifo_range_are_refused_before_asking() {
        for p in [0, 100, 1000] {
            assert_eq!(
                check_priority(p),
                Err(RealtimeError::PriorityOutOfRange {
                    priority: p,
                    min: 1,
                    max: 99
                })
            );
        }
        assert_eq!(check_priority(1), Ok(()));
        assert_eq!(check_priority(99), Ok(()));
    }

    #[test]
    fn a_cpu_that_is_not_online_is_no_such_cpu() {
        let e = pin_to(100_000).expect_err("CPU 100000 does not exist");
        assert!(
            matches!(e, RealtimeError::NoSuchCpu { cpu: 100_000, .. }),
            "{e}"
        );
        assert!(
            e.to_string().starts_with("--cpu 100000: no such CPU"),
            "{e}"
        );
    }

    #[test]
    fn nothing_asked_is_nothing_changed() {
        let before = in_force();
        assert_eq!(apply(&Request::default()), Ok(before));
        assert_eq!(in_force(), before);
    }

    #[test]
    fn the_description_names_what_is_in_force() {
        let g = Granted {
            rt_priority: Some(80),
            cpu: Some(1),
            mlock: Some(true),
        };
        assert_eq!(g.describe(), "SCHED_FIFO 80, CPU 1, memory locked");
        assert!(Granted::default().describe().starts_with("none"));
    }
}
