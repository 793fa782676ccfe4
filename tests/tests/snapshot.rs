//! Snapshots and the state hash: a restored run continues bit for bit; every
//! kind of bad snapshot is refused with its typed error and leaves the simulation as it
//! was; the state hash covers every variable a snapshot stores, with NaN payloads
//! canonicalised.

use railslip_core::contact::table::ContactTable;
use railslip_core::sim::snapshot::{CRC_OFFSET, HEADER_LEN, Header, checksum};
use railslip_core::sim::{PaperSim, SimParams, SnapshotError, StepError};
use railslip_core::wagon::dof::{self, WheelsetId};

fn table() -> ContactTable {
    railslip_tests::contact_table("new")
}

fn sim(p: SimParams, t: &ContactTable) -> Box<PaperSim> {
    Box::new(PaperSim::new(p, t).expect("sim"))
}

fn run(sim: &mut PaperSim, steps: usize) {
    for _ in 0..steps {
        sim.step().expect("step");
    }
}

fn snapshot(sim: &PaperSim) -> Vec<u8> {
    let mut buf = vec![0; sim.snapshot_len()];
    let n = sim.snapshot(&mut buf).expect("snapshot");
    assert_eq!(n, buf.len(), "snapshot_len is exact");
    buf
}

/// Rewrites the CRC after a test edited the bytes, so the edit reaches the decoder.
fn reseal(bytes: &mut [u8]) {
    let head: [u8; HEADER_LEN] = bytes[..HEADER_LEN].try_into().expect("header");
    let crc = checksum(&head, &bytes[HEADER_LEN..]);
    bytes[CRC_OFFSET..HEADER_LEN].copy_from_slice(&crc.to_le_bytes());
}

/// Snapshot after K steps, restore into a new simulation, run M more: the state hash and
/// the output equal the uninterrupted run's after K + M, at each of several K (the first
/// inside the first window bay, the others after several window jumps, one of them
/// resumed twice in a chain).
#[test]
fn restore_then_m_steps_equals_k_plus_m_uninterrupted() {
    let (p, t) = (SimParams::paper_240m(), table());
    let mut straight = sim(p, &t);
    let mut resumed = sim(p, &t);
    let mut at = 0;
    for (k, m) in [(37, 250), (1500, 700), (0, 3203)] {
        run(&mut straight, k);
        let bytes = snapshot(&straight);
        run(&mut straight, m);
        // NOTE: `resumed` is never stepped to K itself: the restore alone brings it there.
        resumed.restore(&bytes).expect("restore");
        assert_eq!(resumed.state().step, (at + k) as u64);
        run(&mut resumed, m);
        at += k + m;
        assert_eq!(resumed.state_hash(), straight.state_hash(), "K {k} M {m}");
        assert_eq!(resumed.output(), straight.output(), "K {k} M {m}");
    }
    // 5 690 steps run 7.9 m: the 2.74 m jumps happened in the middle of resumed runs.
    assert!(
        straight.track().state().jumps >= 2,
        "{}",
        straight.track().state().jumps
    );
}

/// A faulted simulation snapshots its fault: the restored one refuses to step with the
/// same error, and `reset()` clears it as on the original.
#[test]
fn a_fault_survives_snapshot_and_restore() {
    let (p, t) = (SimParams::paper_240m(), table());
    let mut a = sim(p, &t);
    run(&mut a, 3);
    a.displace(
        dof::wheelset(WheelsetId::ALL[0], dof::Translation::Z),
        -10e-3,
    );
    let fault: StepError = a.step().map(|_| ()).expect_err("diverges");
    let bytes = snapshot(&a);
    let mut b = sim(p, &t);
    b.restore(&bytes).expect("restore");
    assert_eq!(b.fault(), Some(fault));
    assert_eq!(b.step().map(|_| ()).expect_err("still faulted"), fault);
    assert_eq!(b.state_hash(), a.state_hash());
    b.reset();
    a.reset();
    assert_eq!(b.state_hash(), a.state_hash());
    run(&mut b, 10);
}

/// Every single-bit change anywhere in a snapshot, a cut at any length, trailing bytes,
/// another format version and a snapshot of another configuration are refused with the
/// matching typed error, and the simulation keeps its state and output bit for bit.
#[test]
fn bad_snapshots_are_refused_and_change_nothing() {
    let (p, t) = (SimParams::paper_240m(), table());
    let mut source = sim(p, &t);
    run(&mut source, 400);
    let good = snapshot(&source);
    let mut target = sim(p, &t);
    run(&mut target, 25);
    let (hash, output) = (target.state_hash(), *target.output());
    let mut refuse = |bytes: &[u8]| {
        let e = target.restore(bytes).expect_err("must refuse");
        assert_eq!(target.state_hash(), hash, "{e}");
        assert_eq!(*target.output(), output, "{e}");
        e
    };
    for i in 0..good.len() {
        let mut v = good.clone();
        v[i] ^= 1 << (i % 8);
        let e = refuse(&v);
        let expected = match i {
            0..4 => matches!(e, SnapshotError::NotASnapshot),
            4..6 => matches!(e, SnapshotError::Version { .. }),
            14..18 => matches!(e, SnapshotError::Length { .. }),
            _ => matches!(e, SnapshotError::Crc { .. }),
        };
        assert!(expected, "byte {i}: {e:?}");
    }
    for cut in [
        0,
        3,
        HEADER_LEN - 1,
        HEADER_LEN,
        good.len() / 2,
        good.len() - 1,
    ] {
        let e = refuse(&good[..cut]);
        assert!(
            matches!(e, SnapshotError::Length { len, .. } if len == cut),
            "{e:?}"
        );
    }
    let mut long = good.clone();
    long.push(0);
    assert!(matches!(refuse(&long), SnapshotError::Length { .. }));
    let mut other_version = good.clone();
    other_version[4..6].copy_from_slice(&2u16.to_le_bytes());
    reseal(&mut other_version);
    let e = refuse(&other_version);
    assert_eq!(
        e,
        SnapshotError::Version {
            found: 2,
            supported: 1
        }
    );
    assert_eq!(
        e.to_string(),
        "snapshot format version 2, this build reads version 1"
    );
    let mut other_config = p;
    other_config.speed_mps *= 1.1;
    let e = sim(other_config, &t)
        .restore(&good)
        .expect_err("other config");
    assert!(matches!(e, SnapshotError::Config { .. }), "{e:?}");
    assert!(matches!(
        refuse(&snapshot(&sim(other_config, &t))),
        SnapshotError::Config { .. }
    ));
    target.restore(&good).expect("the good one still restores");
    assert_eq!(target.state_hash(), source.state_hash());
}

/// `snapshot()` into a short buffer says how much it needs and writes nothing.
#[test]
fn a_short_buffer_is_a_typed_error() {
    let s = sim(SimParams::paper_240m(), &table());
    let needed = s.snapshot_len();
    let mut buf = vec![0xAA; needed - 1];
    let e = s.snapshot(&mut buf).expect_err("too small");
    assert_eq!(
        e,
        SnapshotError::BufferTooSmall {
            needed,
            available: needed - 1
        }
    );
    let mut exact = vec![0; needed];
    assert_eq!(s.snapshot(&mut exact), Ok(needed));
    let h = Header::read(&exact).expect("header");
    assert_eq!(h.config_hash, s.config_hash());
    assert_eq!(h.payload_len, needed - HEADER_LEN);
}

/// The state hash sees every variable the snapshot stores: flipping any one bit of the
/// payload's state part (wagon state, track state, fault) and restoring changes the hash,
/// except where the flip makes the payload undecodable (enum tags, varint lengths). The
/// output part, which no step reads, is not hashed: flipping it leaves the hash alone.
#[test]
fn state_hash_covers_every_snapshotted_variable() {
    let (p, t) = (SimParams::paper_240m(), table());
    let mut s = sim(p, &t);
    run(&mut s, 300);
    let bytes = snapshot(&s);
    let state_part = postcard::serialize_with_flavor(
        &(s.state(), s.track().state(), &s.fault()),
        postcard::ser_flavors::Size::default(),
    )
    .expect("size");
    let (hash, mut target) = (s.state_hash(), s.clone());
    let (mut changed, mut undecodable) = (0, 0);
    for i in HEADER_LEN..bytes.len() {
        let mut v = bytes.clone();
        v[i] ^= 1;
        reseal(&mut v);
        match target.restore(&v) {
            Ok(()) if i < HEADER_LEN + state_part => {
                assert_ne!(target.state_hash(), hash, "payload byte {}", i - HEADER_LEN);
                changed += 1;
            }
            Ok(()) => assert_eq!(target.state_hash(), hash, "output byte {i}"),
            Err(SnapshotError::Malformed | SnapshotError::Invalid { .. }) => undecodable += 1,
            Err(e) => panic!("payload byte {}: {e}", i - HEADER_LEN),
        }
    }
    // 3 × 78 wagon DOFs and 3 × 320 modal coordinates alone are 9 552 bytes of f64.
    assert!(changed > 9_552, "{changed} bytes changed the hash");
    assert!(undecodable < 16, "{undecodable} flips did not decode");
}

/// NaN payloads are canonicalised in the state hash: two states that differ only in a
/// NaN's payload or sign hash alike; a number in its place does not.
#[test]
fn nan_payloads_hash_alike() {
    let (p, t) = (SimParams::paper_240m(), table());
    let s = sim(p, &t);
    let bytes = snapshot(&s);
    let hash_with_q0 = |bits: u64| {
        let mut v = bytes.clone();
        // The payload starts with q[0], an f64 (postcard: its IEEE bits, little-endian).
        v[HEADER_LEN..HEADER_LEN + 8].copy_from_slice(&bits.to_le_bytes());
        reseal(&mut v);
        let mut target = s.clone();
        target.restore(&v).expect("restore");
        assert_eq!(target.state().q[0].to_bits(), bits);
        target.state_hash()
    };
    let quiet = hash_with_q0(f64::NAN.to_bits());
    assert_eq!(hash_with_q0(0x7ff8_0000_dead_beef), quiet);
    assert_eq!(hash_with_q0(0xfff8_0000_0000_0001), quiet);
    assert_eq!(hash_with_q0(0x7ff0_0000_0000_0001), quiet, "signalling NaN");
    assert_ne!(hash_with_q0(1.0f64.to_bits()), quiet);
    assert_ne!(hash_with_q0(f64::INFINITY.to_bits()), quiet);
}
