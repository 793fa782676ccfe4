//! AFL++ driver of `railslip_fuzz::profile`.

fn main() {
    // NOTE: before `fuzz!`, which starts the fork server: every child inherits the
    // tables, plant or base scenario instead of building them (seconds) itself.
    railslip_fuzz::warm_up("profile");
    afl::fuzz!(|data: &[u8]| railslip_fuzz::profile(data));
}
