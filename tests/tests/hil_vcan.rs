//! The HIL plant on a real SocketCAN bus, with can-utils as the independent peer. These
//! need a kernel with vcan: set `RAILSLIP_VCAN=vcan0` (an interface that is up). Without
//! it they print why and pass, so plain `cargo test` runs anywhere; CI runs them inside a
//! VM through `scripts/vcan-vm` (`scripts/test vcan`):
//!
//! 1. `hil --lockstep` with `rig` for 300 syncs: every frame arrives, a friction command
//!    at sync 150 changes the saturation value from period 151 on, and two runs (started in
//!    opposite orders) give byte-identical streams;
//! 2. `candump -L` captures a real-time run; `railslip decode` of the capture equals the
//!    `--record` file frame for frame;
//! 3. `cansend` of malformed and unknown frames during a lockstep run: counted in
//!    `bad_frames`, and the contact frames equal a clean run's;
//! 4. a down interface, SIGINT, and CAN FD frames.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use railslip_tests::railslip_bin;
use serde_json::Value;

/// The vcan tests share one interface: one at a time.
static BUS: Mutex<()> = Mutex::new(());

const STEP_HZ: u64 = 10_000;
const PUBLISH_HZ: u64 = 400;
const D: u64 = STEP_HZ / PUBLISH_HZ;
/// Generous: the CI VM emulates its CPU (TCG), ~10–30× slower than the host.
const PROCESS_TIMEOUT: Duration = Duration::from_secs(600);

fn iface() -> Option<String> {
    match std::env::var("RAILSLIP_VCAN") {
        Ok(i) if !i.is_empty() => Some(i),
        _ => {
            eprintln!(
                "skipped: RAILSLIP_VCAN is not set (run `scripts/vcan-vm -- env RAILSLIP_VCAN=vcan0 …`)"
            );
            None
        }
    }
}

fn dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("railslip-hil-vcan-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("tmp dir");
    d
}

/// A child process that is killed if the test fails before waiting for it, so that a
/// failed test leaves no plant running on the bus for the next one.
struct Proc(Option<Child>);

impl Drop for Proc {
    fn drop(&mut self) {
        if let Some(mut c) = self.0.take() {
            let _ = c.kill();
            let _ = c.wait();
        }
    }
}

impl Proc {
    fn id(&self) -> u32 {
        self.0.as_ref().map_or(0, Child::id)
    }
}

fn spawn(args: &[&str]) -> Proc {
    Proc(Some(
        Command::new(railslip_bin())
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("spawn railslip"),
    ))
}

fn finish(mut proc: Proc, what: &str) -> Output {
    let start = Instant::now();
    let mut child = proc.0.take().expect("running");
    loop {
        match child.try_wait().expect("wait") {
            Some(_) => return child.wait_with_output().expect("output"),
            None if start.elapsed() > PROCESS_TIMEOUT => {
                let _ = child.kill();
                let out = child.wait_with_output().expect("output");
                panic!("{what} timed out: {}", String::from_utf8_lossy(&out.stderr));
            }
            None => std::thread::sleep(Duration::from_millis(20)),
        }
    }
}

fn ok_json(out: &Output, what: &str) -> Value {
    assert!(
        out.status.success(),
        "{what} failed ({:?}): {}\n{}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr),
        String::from_utf8_lossy(&out.stdout)
    );
    serde_json::from_slice(&out.stdout).unwrap_or_else(|e| panic!("{what}: {e}"))
}

fn lines(path: &Path) -> Vec<Value> {
    std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .lines()
        .map(|l| serde_json::from_str(l).expect("json line"))
        .collect()
}

fn stream(v: &[Value]) -> Vec<(u64, String)> {
    v.iter()
        .map(|l| {
            (
                l["id"].as_u64().unwrap(),
                l["data"].as_str().unwrap().to_owned(),
            )
        })
        .collect()
}

fn contacts(v: &[Value]) -> Vec<(u64, String)> {
    let c: Vec<Value> = v
        .iter()
        .filter(|l| {
            l["name"]
                .as_str()
                .is_some_and(|n| n.starts_with("CONTACT_"))
        })
        .cloned()
        .collect();
    stream(&c)
}

fn hil_lockstep(iface: &str, syncs: u64, record: &Path, extra: &[&str]) -> Proc {
    let steps = (syncs * D).to_string();
    let mut args = vec![
        "hil",
        "--iface",
        iface,
        "--lockstep",
        "--step-hz",
        "10000",
        "--publish-hz",
        "400",
        "--bitrate",
        "1000000",
        "--steps",
        &steps,
        "--record",
        record.to_str().unwrap(),
        "--json",
    ];
    args.extend_from_slice(extra);
    spawn(&args)
}

fn rig(iface: &str, syncs: u64, record: &Path, extra: &[&str]) -> Proc {
    let s = syncs.to_string();
    let mut args = vec![
        "rig",
        "--iface",
        iface,
        "--syncs",
        &s,
        "--record",
        record.to_str().unwrap(),
        "--json",
    ];
    args.extend_from_slice(extra);
    spawn(&args)
}

/// One lockstep rehearsal; `rig_first` starts the rig before the plant.
fn rehearsal(iface: &str, tag: &str, rig_first: bool) -> (Value, Value, Vec<Value>, Vec<Value>) {
    let d = dir();
    let (hrec, rrec) = (
        d.join(format!("hil-{tag}.jsonl")),
        d.join(format!("rig-{tag}.jsonl")),
    );
    let friction = ["--set-friction", "0.2,0.15@150"];
    let (h, r) = if rig_first {
        let r = rig(iface, 300, &rrec, &friction);
        std::thread::sleep(Duration::from_millis(500));
        (hil_lockstep(iface, 300, &hrec, &[]), r)
    } else {
        let h = hil_lockstep(iface, 300, &hrec, &[]);
        (h, rig(iface, 300, &rrec, &friction))
    };
    let rj = ok_json(&finish(r, "rig"), "rig");
    let hj = ok_json(&finish(h, "hil"), "hil");
    (hj, rj, lines(&hrec), lines(&rrec))
}

#[test]
fn lockstep_rehearsal_with_rig_is_complete_reproducible_and_takes_friction() {
    let Some(iface) = iface() else { return };
    let _bus = BUS
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let (hil, rig, hrec, rrec) = rehearsal(&iface, "a", false);
    assert_eq!(rig["syncs"], 300);
    assert_eq!(
        (
            rig["missing_frames"].as_u64(),
            rig["counter_errors"].as_u64()
        ),
        (Some(0), Some(0)),
        "{rig}"
    );
    assert_eq!(rig["contact_frames"], 2400);
    assert_eq!(rrec.len(), 2700, "8 contact frames and a STATUS per period");
    assert_eq!(hil["steps"], 300 * D);
    assert_eq!(hil["commands_applied"], 1);
    // The friction command, taken in before SYNC 151, is in its answer: H/P steps later.
    let l = &hil["command_latency"];
    assert_eq!(
        (
            l["commands"].as_u64(),
            l["steps_min"].as_u64(),
            l["steps_max"].as_u64()
        ),
        (Some(1), Some(D), Some(D)),
        "{hil}"
    );
    // What the rig received is what the plant recorded sending (less its heartbeats).
    let answers: Vec<Value> = hrec
        .iter()
        .filter(|l| l["name"] != "STATUS" || l["signals"]["heartbeat"] == 0)
        .cloned()
        .collect();
    assert_eq!(stream(&answers), stream(&rrec));
    let ratio = |p: usize, w: usize| {
        let s = &rrec[9 * p + w]["signals"];
        s["saturation_value"].as_f64().unwrap() / s["normal_force_n"].as_f64().unwrap()
    };
    for w in 0..8 {
        let base = ratio(0, w);
        for p in 0..300 {
            let expect = if p < 150 { 1.0 } else { 0.2 / 0.3 };
            let r = ratio(p, w) / base;
            assert!(
                (r - expect).abs() < 0.006,
                "period {} wheel {}: {r}",
                p + 1,
                w + 1
            );
        }
    }
    // Again, the rig started first this time: the same bytes.
    let (hil2, _, hrec2, rrec2) = rehearsal(&iface, "b", true);
    assert_eq!(stream(&rrec), stream(&rrec2));
    assert_eq!(hil["state_hash"], hil2["state_hash"]);
    let no_hb = |v: &[Value]| {
        stream(
            &v.iter()
                .filter(|l| l["signals"]["heartbeat"] != 1)
                .cloned()
                .collect::<Vec<_>>(),
        )
    };
    assert_eq!(no_hb(&hrec), no_hb(&hrec2));
}

/// `candump -L` (can-utils) on the bus, line-buffered into a file.
struct Candump {
    proc: Proc,
    iface: String,
    path: PathBuf,
}

impl Candump {
    /// Starts it and returns once it has seen a marker frame, so nothing sent afterwards
    /// can be missed.
    fn start(iface: &str, path: &Path) -> Self {
        let out = std::fs::File::create(path).expect("capture file");
        let child = Command::new("stdbuf")
            .args(["-oL", "candump", "-L", iface])
            .stdout(out)
            .spawn()
            .expect("candump (can-utils) must be installed");
        let c = Self {
            proc: Proc(Some(child)),
            iface: iface.to_owned(),
            path: path.to_owned(),
        };
        c.mark("7FF#01");
        c
    }

    fn text(&self) -> String {
        std::fs::read_to_string(&self.path).unwrap_or_default()
    }

    /// Sends `frame` with cansend until it shows up in the capture.
    fn mark(&self, frame: &str) {
        let start = Instant::now();
        loop {
            let _ = Command::new("cansend").args([&self.iface, frame]).status();
            std::thread::sleep(Duration::from_millis(200));
            if self.text().contains(frame) {
                return;
            }
            assert!(
                start.elapsed() < Duration::from_secs(60),
                "candump shows no {frame}"
            );
        }
    }

    /// Waits for `needle` in the capture.
    fn wait_for(&self, needle: &str, seconds: u64) {
        let start = Instant::now();
        while !self.text().contains(needle) {
            assert!(
                start.elapsed() < Duration::from_secs(seconds),
                "no {needle} in the capture"
            );
            std::thread::sleep(Duration::from_millis(100));
        }
    }

    /// Stops once everything sent so far is in the file (a final marker, FIFO), and
    /// returns the capture.
    fn stop(self) -> PathBuf {
        self.mark("7FF#02");
        drop(self.proc);
        self.path
    }
}

#[test]
fn candump_capture_of_a_real_time_run_decodes_to_the_record() {
    let Some(iface) = iface() else { return };
    let _bus = BUS
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let d = dir();
    let (cap, rec, dec) = (
        d.join("rt.log"),
        d.join("rt-record.jsonl"),
        d.join("rt-decoded.jsonl"),
    );
    let dump = Candump::start(&iface, &cap);
    let h = spawn(&[
        "hil",
        "--iface",
        &iface,
        "--step-hz",
        "10000",
        "--publish-hz",
        "100",
        "--steps",
        "3000",
        "--record",
        rec.to_str().unwrap(),
        "--json",
    ]);
    let hil = ok_json(&finish(h, "hil"), "hil");
    let cap = dump.stop();
    let report = ok_json(
        &Command::new(railslip_bin())
            .args([
                "decode",
                cap.to_str().unwrap(),
                "--jsonl",
                dec.to_str().unwrap(),
                "--json",
            ])
            .output()
            .unwrap(),
        "decode",
    );
    let (recorded, decoded) = (lines(&rec), lines(&dec));
    assert_eq!(hil["publish_ticks"], 30);
    assert_eq!(recorded.len() as u64, hil["frames_sent"].as_u64().unwrap());
    assert_eq!(report["decoded"].as_u64().unwrap() as usize, recorded.len());
    assert_eq!(decoded.len(), recorded.len());
    for (k, (a, b)) in recorded.iter().zip(&decoded).enumerate() {
        for key in ["id", "name", "signals", "data"] {
            assert_eq!(a[key], b[key], "frame {k}: {key}");
        }
        // Send time (after write returns) against the kernel's capture time, both from the
        // first frame: scheduling of an emulated 2-CPU guest stays far inside 50 ms.
        let dt = (a["t_s"].as_f64().unwrap() - b["t_s"].as_f64().unwrap()).abs();
        assert!(dt < 0.05, "frame {k}: t_s {} vs {}", a["t_s"], b["t_s"]);
    }
}

#[test]
fn cansend_garbage_is_counted_and_changes_no_contact_frame() {
    let Some(iface) = iface() else { return };
    let _bus = BUS
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let d = dir();
    // Clean: one rig, 200 syncs.
    let h = hil_lockstep(&iface, 200, &d.join("clean-hil.jsonl"), &[]);
    let r = rig(&iface, 200, &d.join("clean.jsonl"), &[]);
    ok_json(&finish(r, "rig"), "rig");
    ok_json(&finish(h, "hil"), "hil");
    // Dirty: 100 syncs, then garbage while the plant runs, then 100 more.
    let h = hil_lockstep(&iface, 200, &d.join("dirty-hil.jsonl"), &[]);
    let r1 = ok_json(
        &finish(rig(&iface, 100, &d.join("dirty-1.jsonl"), &[]), "rig 1"),
        "rig 1",
    );
    let garbage = [
        "123#0102",             // unknown id
        "101#B80B",             // CMD_FRICTION, 2 bytes instead of 4
        "101#00009808",         // μs = 0, out of range
        "101#D0079808",         // μs 0.2 < μk 0.22: rejected by the model
        "100#09",               // no CMD_CONTROL action 9
        "181#0000000000000000", // the plant's own CONTACT_W1
        "00000101#B80B9808",    // extended id
        "101#R",                // remote frame
    ];
    for g in garbage {
        let s = Command::new("cansend")
            .args([&iface, g])
            .status()
            .expect("cansend");
        assert!(s.success(), "cansend {g}");
    }
    let r2 = ok_json(
        &finish(rig(&iface, 100, &d.join("dirty-2.jsonl"), &[]), "rig 2"),
        "rig 2",
    );
    let hil = ok_json(&finish(h, "hil"), "hil");
    assert_eq!(r1["plant_bad_frames"], 0);
    assert_eq!(hil["bad_frames"], garbage.len());
    assert_eq!(r2["plant_bad_frames"], garbage.len(), "STATUS reports them");
    assert_eq!(hil["commands_applied"], 0);
    let clean = contacts(&lines(&d.join("clean.jsonl")));
    let mut dirty = contacts(&lines(&d.join("dirty-1.jsonl")));
    dirty.extend(contacts(&lines(&d.join("dirty-2.jsonl"))));
    assert_eq!(clean.len(), 1600);
    assert_eq!(clean, dirty);
}

#[test]
fn down_interface_sigint_and_fd_frames() {
    let Some(iface) = iface() else { return };
    let _bus = BUS
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    // Down: a clear error, exit 2.
    assert!(
        Command::new("ip")
            .args(["link", "set", &iface, "down"])
            .status()
            .unwrap()
            .success()
    );
    let out = Command::new(railslip_bin())
        .args(["hil", "--iface", &iface, "--steps", "100"])
        .output()
        .unwrap();
    assert!(
        Command::new("ip")
            .args(["link", "set", &iface, "up"])
            .status()
            .unwrap()
            .success()
    );
    assert_eq!(out.status.code(), Some(2));
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(e.contains(&format!("CAN interface {iface} is down")), "{e}");
    // SIGINT ends an unbounded real-time run cleanly, with the statistics.
    let d = dir();
    let dump = Candump::start(&iface, &d.join("sigint.log"));
    let h = spawn(&["hil", "--iface", &iface, "--publish-hz", "100", "--json"]);
    dump.wait_for(" 700#", 300);
    std::thread::sleep(Duration::from_millis(500));
    let pid = h.id().to_string();
    assert!(
        Command::new("kill")
            .args(["-INT", &pid])
            .status()
            .unwrap()
            .success()
    );
    let j = ok_json(&finish(h, "hil"), "hil after SIGINT");
    dump.stop();
    assert_eq!(j["interrupted"], true);
    assert!(j["steps"].as_u64().unwrap() > 0);
    assert!(j["jitter_max_ns"].as_u64().is_some());
    // CAN FD: plant and rig exchange FD frames (vcan MTU 72).
    let h = hil_lockstep(&iface, 20, &d.join("fd-hil.jsonl"), &["--fd"]);
    let r = rig(&iface, 20, &d.join("fd-rig.jsonl"), &["--fd"]);
    let rj = ok_json(&finish(r, "rig --fd"), "rig --fd");
    ok_json(&finish(h, "hil --fd"), "hil --fd");
    assert_eq!(rj["contact_frames"], 160);
    assert_eq!(rj["missing_frames"], 0);
}
