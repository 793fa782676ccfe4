//! The CAN codec's cost per publish tick: encoding a step's output into the eight
//! `CONTACT_Wn` frames plus the `STATUS` frame (what the HIL loop does every H/P steps), and
//! decoding one command frame (what it does per received frame).
//!
//! `cargo bench -p railslip-benches --bench codec`

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use railslip_can::frame::{LastError, SimState, Status, encode_friction};
use railslip_can::{FRAMES_PER_TICK, Format, Frame, decode, encode};
use railslip_core::contact::stick_slip::Adhesion;
use railslip_core::sim::StepOutput;

fn output() -> StepOutput {
    let mut out = StepOutput::default();
    for (i, w) in out.wheels.iter_mut().enumerate() {
        w.normal_n = 125_000.0 + 1_234.5 * i as f64;
        w.fx_n = -3_456.7 + 100.0 * i as f64;
        w.fy_n = 12_345.6 - 300.0 * i as f64;
        w.creep_force_factor = 0.21 + 0.01 * i as f64;
        w.saturation_value = 0.29 + 0.002 * i as f64;
        w.adhesion = if i % 3 == 0 {
            Adhesion::Slip
        } else {
            Adhesion::Stick
        };
    }
    out
}

fn codec(c: &mut Criterion) {
    let out = output();
    let status = Status {
        step: 123_456,
        overruns: 3,
        bad_frames: 1,
        last_error: LastError::WrongLength,
        fault: false,
        state: SimState::Running,
        heartbeat: true,
    };
    let mut tick = 0u8;
    c.bench_function("encode publish tick (8 contact + STATUS)", |b| {
        let mut frames = railslip_can::heapless::Vec::<Frame, FRAMES_PER_TICK>::new();
        b.iter(|| {
            frames.clear();
            tick = tick.wrapping_add(1);
            let done = encode(black_box(&out), tick, Format::Classic, &mut frames);
            let _ = frames.push(black_box(&status).encode(Format::Classic));
            let _ = black_box(done);
            black_box(frames.len())
        });
    });
    let cmd = encode_friction(0.25, 0.2, Format::Classic);
    c.bench_function("decode CMD_FRICTION", |b| {
        b.iter(|| black_box(decode(black_box(&cmd))))
    });
}

criterion_group!(benches, codec);
criterion_main!(benches);
