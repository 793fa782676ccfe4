//! The HIL plant and the rig peer together in one process, over an in-process bus
//! (`LocalBus`, the same broadcast semantics as vcan): lockstep completeness, friction
//! commands, determinism, bad frames, a full transmit queue, snapshot/restore, a
//! simulation fault, and the real-time loop's pacing and statistics. The same checks over
//! a real SocketCAN bus, with can-utils as the peer, are in `hil_vcan.rs`.

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::thread;

use railslip::hil::{self, HilConfig, HilError, HilReport};
use railslip::io::frame_log::Recorder;
use railslip::plant::Plant;
use railslip::rig::{self, FrictionAt, RigConfig, RigError, RigReport};
use railslip::scenario::Scenario;
use railslip_can::frame::{Control, encode_control, encode_friction};
use railslip_can::transport::{FaultInjector, LocalBus, LocalEnd};
use railslip_can::{Format, Frame, FrameId, StandardId, Transport};
use railslip_core::sim::{Command, Divergence, SimParams, SnapshotError, StepError, StepOutput};
use serde_json::Value;

const STEP_HZ: u64 = 10_000;
const PUBLISH_HZ: u64 = 400;
const D: u64 = STEP_HZ / PUBLISH_HZ;

fn plant() -> Box<dyn Plant> {
    // NOTE: the 32-mode plant, the real-time size (the loop is under test, not the physics).
    let mut s = Scenario::resolve("paper-240m").expect("scenario");
    s.spec.modes = 32;
    s.params.step_s = 1.0 / STEP_HZ as f64;
    s.build().expect("plant")
}

fn config(lockstep: bool, steps: u64, record: Option<PathBuf>) -> HilConfig {
    HilConfig {
        iface: "local".into(),
        scenario: "paper-240m".into(),
        step_hz: STEP_HZ,
        publish_hz: PUBLISH_HZ,
        steps: Some(steps),
        duration_s: None,
        lockstep,
        bitrate: 1_000_000.0,
        fd_data_bitrate: None,
        force_bus_load: false,
        points: false,
        record,
    }
}

fn rig_config(syncs: u64, set_friction: Option<FrictionAt>) -> RigConfig {
    RigConfig {
        iface: "local".into(),
        syncs,
        set_friction,
        wait_s: 60.0,
        answer_timeout_s: 60.0,
        format: Format::Classic,
        points: false,
    }
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("railslip-hil-local-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp dir");
    dir.join(name)
}

fn read_jsonl(path: &PathBuf) -> Vec<Value> {
    std::fs::read_to_string(path)
        .expect("record")
        .lines()
        .map(|l| serde_json::from_str(l).expect("json line"))
        .collect()
}

/// The (id, data) stream of a record: what must be bit-identical run after run.
fn stream(lines: &[Value]) -> Vec<(u64, String)> {
    lines
        .iter()
        .map(|l| {
            (
                l["id"].as_u64().expect("id"),
                l["data"].as_str().expect("data").to_owned(),
            )
        })
        .collect()
}

/// Runs a lockstep plant and a rig on one bus; `before_rig` gets a third end first.
fn lockstep_run<T, F>(
    plant_bus: impl FnOnce(LocalEnd) -> T + Send + 'static,
    steps: u64,
    rig: RigConfig,
    before_rig: F,
) -> (HilReport, RigReport, Vec<Value>)
where
    T: Transport + Send + 'static,
    F: FnOnce(&mut LocalEnd),
{
    let bus = LocalBus::new();
    let (p_end, mut r_end, mut extra) = (bus.end(), bus.end(), bus.end());
    let stop = Arc::new(AtomicBool::new(false));
    let s2 = Arc::clone(&stop);
    let cfg = config(true, steps, None);
    let plant_thread = thread::spawn(move || hil::run(&cfg, plant(), plant_bus(p_end), &s2));
    before_rig(&mut extra);
    let path = tmp(&format!("rig-{}.jsonl", rand_name()));
    let rec = Recorder::create(&path).expect("recorder");
    let report = rig::run(&rig, &mut r_end, Some(rec), &AtomicBool::new(false)).expect("rig");
    let hil_report = plant_thread.join().expect("plant thread").expect("hil");
    drop(stop);
    (hil_report, report, read_jsonl(&path))
}

fn rand_name() -> String {
    use std::sync::atomic::AtomicU64;
    static N: AtomicU64 = AtomicU64::new(0);
    format!(
        "{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::Relaxed)
    )
}

fn contact_lines(lines: &[Value]) -> Vec<&Value> {
    lines
        .iter()
        .filter(|l| {
            l["name"]
                .as_str()
                .is_some_and(|n| n.starts_with("CONTACT_W"))
        })
        .collect()
}

/// 300 syncs: every period answers with W1…W8 and a STATUS, in order, with consecutive
/// counters and the step count of whole periods; a friction command after sync 150 changes
/// the saturation value (μs·N/static load) from period 151 on, by μs_new/μs_old, and not
/// before.
#[test]
fn lockstep_rig_gets_every_frame_and_friction_acts_from_the_next_period() {
    let syncs = 300;
    let k = 150;
    let f = FrictionAt {
        mu_s: 0.2,
        mu_k: 0.15,
        after_sync: k,
    };
    let (hil, rig, lines) = lockstep_run(|e| e, syncs * D, rig_config(syncs, Some(f)), |_| {});
    assert!(rig.complete(), "{rig:?}");
    assert_eq!(rig.syncs, syncs);
    assert_eq!(rig.contact_frames, 8 * syncs);
    assert_eq!(lines.len() as u64, 9 * syncs);
    assert_eq!(rig.last_step, syncs * D);
    assert_eq!(
        (hil.steps, hil.syncs, hil.commands_applied, hil.bad_frames),
        (syncs * D, syncs, 1, 0)
    );
    // Taken in before SYNC k+1, reflected in its answer: one publish period, H/P steps.
    let l = hil.command_latency;
    eprintln!("lockstep command latency: {l:?}");
    assert_eq!(l.commands, 1, "{l:?}");
    assert_eq!((l.steps_min, l.steps_max), (Some(D), Some(D)), "{l:?}");
    assert!(l.us_min.unwrap() > 0.0 && l.us_min == l.us_max, "{l:?}");
    for (p, period) in lines.chunks(9).enumerate() {
        for (w, l) in period[..8].iter().enumerate() {
            assert_eq!(l["name"], format!("CONTACT_W{}", w + 1));
            assert_eq!(l["signals"]["counter"], (p % 16) as u64);
        }
        assert_eq!(period[8]["name"], "STATUS");
        assert_eq!(period[8]["signals"]["step"], (p as u64 + 1) * D);
        assert_eq!(period[8]["signals"]["heartbeat"], 0);
    }
    // sat/N = μs/W_static per wheel: constant within the signals' quantisation, until the
    // command, then scaled by 0.2/0.3.
    let ratio = |p: usize, w: usize| {
        let s = &lines[9 * p + w]["signals"];
        s["saturation_value"].as_f64().unwrap() / s["normal_force_n"].as_f64().unwrap()
    };
    for w in 0..8 {
        let base = ratio(0, w);
        for p in 0..syncs as usize {
            let expect = if p < k as usize { 1.0 } else { 0.2 / 0.3 };
            let r = ratio(p, w) / base;
            // 0.001 on a ~0.3 saturation value and 100 N on ~130 kN: < 0.6 % together.
            assert!(
                (r - expect).abs() < 0.006,
                "period {} wheel {}: {r} vs {expect}",
                p + 1,
                w + 1
            );
        }
    }
}

/// With `points`, every period answers with W1…W8, then the sixteen point frames in id
/// order, then STATUS, all with the period's counter; the rig checks them all, and each
/// point frame holds the point of the same step the wheel frame came from (the two
/// points' normal forces add up to the wheel's within the 100 N resolution of each).
#[test]
fn lockstep_with_points_answers_every_point_of_every_wheel() {
    let syncs = 40;
    let bus = LocalBus::new();
    let (p_end, mut r_end) = (bus.end(), bus.end());
    let mut cfg = config(true, syncs * D, None);
    cfg.points = true;
    // NOTE: 25 frames per period at 400 Hz exceed 70 % of 1 Mbit/s; the in-process bus has
    // no bit rate, and the refusal itself is checked in
    // `configurations_are_checked_before_anything_runs`.
    cfg.force_bus_load = true;
    let plant_thread =
        thread::spawn(move || hil::run(&cfg, plant(), p_end, &AtomicBool::new(false)));
    let path = tmp(&format!("points-{}.jsonl", rand_name()));
    let rec = Recorder::create(&path).expect("recorder");
    let mut rc = rig_config(syncs, None);
    rc.points = true;
    let rig = rig::run(&rc, &mut r_end, Some(rec), &AtomicBool::new(false)).expect("rig");
    let hil = plant_thread.join().expect("plant").expect("hil");
    assert!(rig.complete(), "{rig:?}");
    assert_eq!(
        (rig.contact_frames, rig.point_frames),
        (8 * syncs, 16 * syncs)
    );
    assert!(
        hil.frames_sent >= 25 * syncs + 2,
        "answers, ready and final STATUS"
    );
    let lines = read_jsonl(&path);
    assert_eq!(lines.len() as u64, 25 * syncs);
    for (p, period) in lines.chunks(25).enumerate() {
        for (k, l) in period[8..24].iter().enumerate() {
            let kind = if k % 2 == 0 { "TREAD" } else { "FLANGE" };
            assert_eq!(l["name"], format!("POINT_W{}_{kind}", k / 2 + 1));
            assert_eq!(l["signals"]["counter"], (p % 16) as u64);
        }
        for w in 0..8 {
            let n = |l: &Value| l["signals"]["normal_force_n"].as_f64().unwrap();
            let sum = n(&period[8 + 2 * w]) + n(&period[9 + 2 * w]);
            assert!((sum - n(&period[w])).abs() <= 150.0, "period {p} wheel {w}");
        }
        assert_eq!(period[24]["name"], "STATUS");
    }
}

/// Two runs with the same scenario and the same command give the same frames, byte for
/// byte, and the same final state.
#[test]
fn lockstep_streams_are_bit_identical_run_after_run() {
    let f = Some(FrictionAt {
        mu_s: 0.25,
        mu_k: 0.2,
        after_sync: 40,
    });
    let (h1, _, a) = lockstep_run(|e| e, 100 * D, rig_config(100, f), |_| {});
    let (h2, _, b) = lockstep_run(|e| e, 100 * D, rig_config(100, f), |_| {});
    assert_eq!(stream(&a).len(), 900);
    assert_eq!(stream(&a), stream(&b));
    assert_eq!(h1.state_hash, h2.state_hash);
}

fn std_frame(id: u16, data: &[u8]) -> Frame {
    Frame::new(
        FrameId::Standard(StandardId::new(id).unwrap()),
        Format::Classic,
        data,
    )
    .unwrap()
}

/// Unknown ids, extended ids, remote frames, wrong lengths and out-of-range commands are
/// counted, reported in STATUS, and change nothing: the contact frames equal a clean run's.
#[test]
fn bad_frames_are_counted_and_change_no_state() {
    let bad = [
        std_frame(0x123, &[1, 2, 3]),               // unknown id
        std_frame(0x101, &[0xB8, 0x0B]),            // CMD_FRICTION, 2 bytes
        std_frame(0x101, &[0, 0, 0x98, 0x08]),      // μs = 0
        encode_friction(0.2, 0.3, Format::Classic), // μk > μs
        std_frame(0x100, &[9]),                     // no action 9
        std_frame(0x181, &[0; 8]),                  // the plant's own id
        std_frame(0x19F, &[0; 8]),                  // a point frame, also the plant's
        Frame::new(FrameId::Extended(0x101), Format::Classic, &[0; 4]).unwrap(),
        Frame::remote(FrameId::Standard(StandardId::new(0x101).unwrap()), 4).unwrap(),
        std_frame(0x080, &[]), // SYNC without its byte
    ];
    let n = bad.len() as u64;
    let (clean_hil, _, clean) = lockstep_run(|e| e, 60 * D, rig_config(60, None), |_| {});
    let (hil, rig, dirty) = lockstep_run(
        |e| e,
        60 * D,
        rig_config(60, None),
        |end| {
            for f in &bad {
                end.send(f).unwrap();
            }
        },
    );
    assert_eq!(hil.bad_frames, n);
    assert_eq!(rig.plant_bad_frames, n, "STATUS reports them");
    assert_eq!(hil.commands_applied, 0);
    let c: Vec<_> = stream(
        &contact_lines(&clean)
            .into_iter()
            .cloned()
            .collect::<Vec<_>>(),
    );
    let d: Vec<_> = stream(
        &contact_lines(&dirty)
            .into_iter()
            .cloned()
            .collect::<Vec<_>>(),
    );
    assert_eq!(c.len(), 480);
    assert_eq!(c, d);
    assert_eq!(clean_hil.state_hash, hil.state_hash);
    let last = dirty.last().unwrap();
    assert_eq!(last["signals"]["bad_frames"], n);
    assert_eq!(
        last["signals"]["last_error"], 2,
        "the last bad frame was a SYNC of length 0"
    );
}

/// A transmit queue that is full for every fifth frame, three times in a row (as a
/// controller answers ENOBUFS): retried with back-off and counted, never fatal, nothing
/// lost, the stream unchanged.
#[test]
fn a_full_transmit_queue_is_retried_and_counted() {
    let (_, _, clean) = lockstep_run(|e| e, 40 * D, rig_config(40, None), |_| {});
    let (hil, rig, lines) = lockstep_run(
        |e| FaultInjector::new(e, 5, 3),
        40 * D,
        rig_config(40, None),
        |_| {},
    );
    assert!(rig.complete());
    assert_eq!(hil.frames_dropped, 0);
    assert_eq!(hil.tx_retries, 3 * (hil.frames_sent / 5));
    assert!(hil.tx_retries > 0);
    assert_eq!(stream(&lines), stream(&clean));
}

/// A plant that diverges at a given step (the fault path), or spends `busy_ns` more on
/// every step (overruns).
struct FaultAt {
    inner: Box<dyn Plant>,
    at: u64,
    busy_ns: u64,
}

impl Plant for FaultAt {
    fn step(&mut self) -> Result<&StepOutput, StepError> {
        let t = std::time::Instant::now();
        while (t.elapsed().as_nanos() as u64) < self.busy_ns {
            std::hint::spin_loop();
        }
        if self.inner.output().step + 1 == self.at {
            return Err(StepError {
                step: self.at,
                divergence: Divergence::TrackState,
            });
        }
        self.inner.step()
    }
    fn output(&self) -> &StepOutput {
        self.inner.output()
    }
    fn apply(&mut self, command: Command) {
        self.inner.apply(command);
    }
    fn reset(&mut self) {
        self.inner.reset();
    }
    fn state_hash(&self) -> u64 {
        self.inner.state_hash()
    }
    fn static_start(&self) -> railslip_core::sim::StaticStart {
        self.inner.static_start()
    }
    fn static_wheel_loads_n(&self) -> &[f64; 8] {
        self.inner.static_wheel_loads_n()
    }
    fn params(&self) -> &SimParams {
        self.inner.params()
    }
    fn modes(&self) -> usize {
        self.inner.modes()
    }
    fn snapshot_len(&self) -> usize {
        self.inner.snapshot_len()
    }
    fn snapshot(&self, buf: &mut [u8]) -> Result<usize, SnapshotError> {
        self.inner.snapshot(buf)
    }
    fn restore(&mut self, bytes: &[u8]) -> Result<(), SnapshotError> {
        self.inner.restore(bytes)
    }
    fn config_hash(&self) -> u64 {
        self.inner.config_hash()
    }
}

/// A divergence ends the run: the plant sends STATUS with `fault` set (closing the
/// period), reports the fault, and the rig stops with the plant's fault.
#[test]
fn a_simulation_fault_sends_status_with_fault_set() {
    let bus = LocalBus::new();
    let (p_end, mut r_end) = (bus.end(), bus.end());
    let cfg = config(true, 10 * D, None);
    let faulty = Box::new(FaultAt {
        inner: plant(),
        at: 3 * D + 5,
        busy_ns: 0,
    });
    let t = thread::spawn(move || hil::run(&cfg, faulty, p_end, &AtomicBool::new(false)));
    let path = tmp(&format!("fault-{}.jsonl", rand_name()));
    let rec = Recorder::create(&path).expect("recorder");
    let r = rig::run(
        &rig_config(10, None),
        &mut r_end,
        Some(rec),
        &AtomicBool::new(false),
    );
    assert!(matches!(r, Err(RigError::Fault(_))), "{r:?}");
    let report = t.join().unwrap().expect("hil");
    let fault = report.fault.expect("fault reported");
    assert!(fault.contains("step 80"), "{fault}");
    assert_eq!(report.steps, 3 * D + 4);
    let lines = read_jsonl(&path);
    let last = lines.last().expect("frames");
    assert_eq!(last["name"], "STATUS");
    assert_eq!(last["signals"]["fault"], 1);
    assert_eq!(last["signals"]["sim_state"], 3);
    assert_eq!(lines.len(), 3 * 9 + 1, "three full answers, then the fault");
}

/// Collects every frame a node sends, in a thread, until `stop`.
fn listen(mut end: LocalEnd, stop: Arc<AtomicBool>) -> thread::JoinHandle<Vec<Frame>> {
    thread::spawn(move || {
        let mut got = Vec::new();
        while !stop.load(Ordering::Relaxed) {
            if let Ok(Some(f)) = end.receive_within(10_000) {
                got.push(f);
            }
        }
        while let Ok(Some(f)) = end.receive() {
            got.push(f);
        }
        got
    })
}

/// Real time: 2000 steps at 10 kHz take at least their 0.2 s of deadlines; frames go out
/// at P (80 ticks × 8) with a STATUS when ready, every 40 ticks (~10 Hz) and at the end;
/// jitter percentiles are reported; a command between steps is applied.
#[test]
fn real_time_paces_steps_and_publishes_at_the_publish_rate() {
    let bus = LocalBus::new();
    let (p_end, mut l_end) = (bus.end(), bus.end());
    l_end
        .send(&encode_friction(0.25, 0.2, Format::Classic))
        .unwrap();
    let done = Arc::new(AtomicBool::new(false));
    let listener = listen(l_end, Arc::clone(&done));
    let path = tmp(&format!("rt-{}.jsonl", rand_name()));
    let cfg = config(false, 2000, Some(path.clone()));
    let r = hil::run(&cfg, plant(), p_end, &AtomicBool::new(false)).expect("hil");
    done.store(true, Ordering::Relaxed);
    let frames = listener.join().unwrap();
    assert_eq!(
        (r.steps, r.publish_ticks, r.commands_applied),
        (2000, 80, 1)
    );
    // The friction command was waiting before the first step: taken in then, reflected in
    // the first tick's frames, after H/P steps; those take (H/P − 1) periods of deadlines
    // after the first, less the first wake-up's lateness, and without overruns end before
    // the deadline after the tick.
    let l = r.command_latency;
    eprintln!("real-time command latency: {l:?}");
    assert_eq!(
        (l.commands, l.steps_min, l.steps_max),
        (1, Some(D), Some(D)),
        "{l:?}"
    );
    let period_us = 1e6 / STEP_HZ as f64;
    let us = l.us_max.unwrap();
    let first_late_us = r.jitter_max_ns.unwrap() as f64 * 1e-3;
    assert!(us >= (D - 1) as f64 * period_us - first_late_us, "{l:?}");
    if r.overruns == 0 {
        assert!(us <= D as f64 * period_us, "{l:?}");
        assert_eq!(r.late_frames, 0);
    }
    assert_eq!(r.frames_sent, 80 * 8 + 4);
    assert_eq!(frames.len() as u64, r.frames_sent);
    assert!(r.wall_s >= 0.2, "absolute deadlines: {} s", r.wall_s);
    if r.overruns == 0 {
        assert!(r.wall_s < 0.5, "{} s", r.wall_s);
    }
    let (p50, p99, p9999, max) = (
        r.jitter_p50_ns.unwrap(),
        r.jitter_p99_ns.unwrap(),
        r.jitter_p9999_ns.unwrap(),
        r.jitter_max_ns.unwrap(),
    );
    assert!(p50 <= p99 && p99 <= p9999 && p9999 <= max);
    assert!((r.sim_s - 0.2).abs() < 1e-9);
    // The record holds the frames sent, in order, t_s from the first frame.
    let lines = read_jsonl(&path);
    assert_eq!(lines.len() as u64, r.frames_sent);
    let sent: Vec<String> = frames
        .iter()
        .map(|f| railslip::io::frame_log::hex(f.data()))
        .collect();
    let recorded: Vec<String> = lines
        .iter()
        .map(|l| l["data"].as_str().unwrap().to_owned())
        .collect();
    assert_eq!(sent, recorded);
    assert_eq!(lines[0]["t_s"], 0.0);
    assert_eq!(lines[0]["name"], "STATUS");
    assert_eq!(lines[0]["signals"]["sim_state"], 0, "ready");
    assert_eq!(lines.last().unwrap()["signals"]["sim_state"], 4, "stopped");
    let t: Vec<f64> = lines.iter().map(|l| l["t_s"].as_f64().unwrap()).collect();
    assert!(t.windows(2).all(|w| w[0] <= w[1]));
    // Tick k's frames leave at ≥ k/P after the first deadline.
    assert!(t[8 * 79 + 1] >= 79.0 / PUBLISH_HZ as f64);
}

/// Friction commands arriving at any point of a publish period, in real time: each is
/// reflected by the next tick's frames, so after 1 … H/P steps, and in no more µs than
/// those steps' deadlines span plus the loop's worst lateness.
#[test]
fn real_time_commands_are_reflected_within_one_publish_period() {
    let bus = LocalBus::new();
    let (p_end, mut c_end) = (bus.end(), bus.end());
    let done = Arc::new(AtomicBool::new(false));
    let d2 = Arc::clone(&done);
    // 37 ms apart: not a multiple of the 2.5 ms publish period, so the commands land at
    // different points of it.
    let sender = thread::spawn(move || {
        let mut sent = 0u64;
        while !d2.load(Ordering::Relaxed) {
            thread::sleep(std::time::Duration::from_micros(37_000));
            let mu = if sent.is_multiple_of(2) { 0.25 } else { 0.3 };
            c_end
                .send(&encode_friction(mu, 0.2, Format::Classic))
                .unwrap();
            sent += 1;
        }
        sent
    });
    let r = hil::run(
        &config(false, 10_000, None),
        plant(),
        p_end,
        &AtomicBool::new(false),
    )
    .expect("hil");
    done.store(true, Ordering::Relaxed);
    let sent = sender.join().unwrap();
    let l = r.command_latency;
    eprintln!("real-time command latency, commands mid-run: {l:?}");
    assert!(r.commands_applied >= 10, "{r:?}");
    // One may be in flight at the end, and two taken in within one publish period (after a
    // stall of the machine longer than 37 ms) are measured once.
    assert!(
        2 * l.commands >= r.commands_applied && l.commands <= r.commands_applied,
        "{l:?} of {}",
        r.commands_applied
    );
    assert!(sent >= r.commands_applied);
    let (s0, s1) = (l.steps_min.unwrap(), l.steps_max.unwrap());
    assert!(1 <= s0 && s0 <= s1 && s1 <= D, "{l:?}");
    let period_us = 1e6 / STEP_HZ as f64;
    let late_us = r.jitter_max_ns.unwrap() as f64 * 1e-3;
    assert!(
        l.us_max.unwrap() <= s1 as f64 * period_us + late_us + 1_000.0,
        "{l:?}"
    );
    assert!(l.us_min.unwrap() <= l.us_mean.unwrap() && l.us_mean <= l.us_max);
}

/// A step longer than the period (150 µs at 10 kHz) overruns every deadline, and every
/// contact frame goes out after its step's period: all counted late; STATUS frames are not
/// contact frames and are not.
#[test]
fn steps_longer_than_the_period_make_every_contact_frame_late() {
    let bus = LocalBus::new();
    let (p_end, l_end) = (bus.end(), bus.end());
    let done = Arc::new(AtomicBool::new(false));
    let listener = listen(l_end, Arc::clone(&done));
    let slow = Box::new(FaultAt {
        inner: plant(),
        at: u64::MAX,
        busy_ns: 150_000,
    });
    let r = hil::run(
        &config(false, 4 * D, None),
        slow,
        p_end,
        &AtomicBool::new(false),
    )
    .expect("hil");
    done.store(true, Ordering::Relaxed);
    listener.join().unwrap();
    assert_eq!((r.steps, r.publish_ticks), (4 * D, 4));
    assert_eq!(r.overruns, 4 * D);
    assert_eq!(r.late_frames, 4 * 8);
    assert_eq!(r.frames_sent, 4 * 8 + 2, "the ready and the final STATUS");
    assert_eq!(r.command_latency.commands, 0);
}

/// SIGINT (the stop flag) ends an unbounded run cleanly, with the statistics and a final
/// STATUS.
#[test]
fn stop_ends_the_run_cleanly() {
    let bus = LocalBus::new();
    let (p_end, l_end) = (bus.end(), bus.end());
    let done = Arc::new(AtomicBool::new(false));
    let listener = listen(l_end, Arc::clone(&done));
    let stop = Arc::new(AtomicBool::new(false));
    let s2 = Arc::clone(&stop);
    let plant = plant();
    let stopper = thread::spawn(move || {
        thread::sleep(std::time::Duration::from_millis(300));
        s2.store(true, Ordering::Relaxed);
    });
    let mut cfg = config(false, 0, None);
    cfg.steps = None;
    let r = hil::run(&cfg, plant, p_end, &stop).expect("hil");
    stopper.join().unwrap();
    done.store(true, Ordering::Relaxed);
    let frames = listener.join().unwrap();
    assert!(r.interrupted);
    assert!(r.steps > 0 && r.jitter_max_ns.is_some());
    let last = railslip_can::frame::Status::decode(frames.last().unwrap()).expect("STATUS last");
    assert_eq!(last.state, railslip_can::frame::SimState::Stopped);
    assert_eq!(last.step, r.steps);
}

#[test]
fn configurations_are_checked_before_anything_runs() {
    let mut c = config(false, 100, None);
    c.publish_hz = 1000;
    c.bitrate = 500_000.0;
    assert!(matches!(c.check(), Err(HilError::BusLoad { .. })));
    c.force_bus_load = true;
    assert!(c.check().is_ok());
    c.bitrate = 1e6;
    c.force_bus_load = false;
    assert!(
        matches!(c.check(), Err(HilError::BusLoad { .. })),
        "classic 1 Mbit/s at 1 kHz"
    );
    c.fd_data_bitrate = Some(5e6);
    assert!(
        c.check().is_ok(),
        "CAN FD, 1 Mbit/s nominal and 5 Mbit/s data, fits"
    );
    // The point frames count: 500 kbit/s at 100 Hz fits with them (65 %), and the
    // lockstep rehearsal at 400 Hz on 1 Mbit/s does not (138 %).
    let mut c = config(false, 100, None);
    c.points = true;
    c.bitrate = 500_000.0;
    c.publish_hz = 100;
    assert!(c.check().is_ok());
    let mut c = config(true, 100, None);
    c.points = true;
    assert!(matches!(c.check(), Err(HilError::BusLoad { .. })));
    let mut c = config(false, 100, None);
    c.publish_hz = 300;
    assert!(
        matches!(c.check(), Err(HilError::Config(_))),
        "300 does not divide 10 000"
    );
    let c = config(true, 30, None);
    assert!(
        matches!(c.check(), Err(HilError::Config(_))),
        "not whole periods"
    );
    let mut c = config(false, 100, None);
    c.duration_s = Some(1.0);
    assert!(matches!(c.check(), Err(HilError::Config(_))), "both limits");
    // --duration: wall-clock steps in real time, simulated steps in lockstep.
    c.steps = None;
    c.duration_s = Some(0.05);
    assert_eq!(c.limit().unwrap(), hil::Limit::Ticks(500));
    c.lockstep = true;
    assert_eq!(c.limit().unwrap(), hil::Limit::Steps(500));
    c.duration_s = Some(-1.0);
    assert!(c.limit().is_err());
}

/// Pause, run, reset, snapshot and restore act between steps, on the session directly.
#[test]
fn control_commands_pause_reset_snapshot_and_restore() {
    use railslip::hil::session::Session;
    use railslip_can::decode_signals;
    use railslip_can::transport::Loopback;

    let mut s = Session::new(plant(), Loopback::<64>::new(), "test", Format::Classic);
    let period = |s: &mut Session<Loopback<64>>| -> Vec<Vec<(String, f64)>> {
        for _ in 0..D {
            s.step(true).unwrap();
        }
        s.publish().unwrap();
        let bus = s.bus_mut();
        let mut out = Vec::new();
        while let Some(f) = bus.pop_sent() {
            let d = decode_signals(&f).unwrap();
            out.push(
                d.values()
                    .filter(|(x, _)| x.name != "counter")
                    .map(|(x, v)| (x.name.to_owned(), v))
                    .collect(),
            );
        }
        out
    };
    let first = period(&mut s);
    for _ in 0..4 {
        period(&mut s);
    }
    s.take(&encode_control(Control::Snapshot, Format::Classic));
    let after_snapshot = period(&mut s);
    period(&mut s);
    s.take(&encode_control(Control::Restore, Format::Classic));
    assert_eq!(s.plant().output().step, 5 * D);
    assert_eq!(
        period(&mut s),
        after_snapshot,
        "restore returns to the snapshot's state"
    );
    s.take(&encode_control(Control::Pause, Format::Classic));
    let steps = s.counters().steps;
    let held = period(&mut s);
    assert_eq!(s.counters().steps, steps, "paused: no step advances");
    assert_eq!(period(&mut s), held);
    s.take(&encode_control(Control::Run, Format::Classic));
    period(&mut s);
    assert_eq!(s.counters().steps, steps + D);
    s.take(&encode_control(Control::Reset, Format::Classic));
    assert_eq!(s.plant().output().step, 0);
    assert_eq!(period(&mut s), first, "reset returns to the start");
    assert_eq!(s.counters().commands_applied, 5);
}
