//! Encoding one step's contact frames and decoding them back, as a rig sees them.
//!
//! `cargo run -p railslip-can --example encode_contact`

use railslip_can::heapless::Vec;
use railslip_can::{FRAMES_PER_TICK, Format, decode_signals, encode};
use railslip_core::sim::StepOutput;

fn main() {
    // A step output with the leading left wheel loaded (the other wheels at zero).
    let mut out = StepOutput::default();
    out.wheels[0].normal_n = 62_500.0;
    out.wheels[0].fx_n = -4_200.0;
    out.wheels[0].fy_n = 9_800.0;
    out.wheels[0].creep_force_factor = 0.17;
    out.wheels[0].saturation_value = 0.3;

    let mut frames = Vec::<_, FRAMES_PER_TICK>::new();
    let done = encode(&out, 7, Format::Classic, &mut frames).expect("room for eight frames");
    println!(
        "{} frames, {} with a clipped signal",
        done.frames, done.clipped
    );
    let first = &frames[0];
    println!("id {:#05x}, data {:02x?}", first.id().raw(), first.data());
    match decode_signals(first) {
        Ok(decoded) => {
            println!("{}:", decoded.message.name);
            for (signal, value) in decoded.values() {
                println!("  {:28} {value}", signal.name);
            }
        }
        Err(e) => println!("not decoded: {e}"),
    }
}
