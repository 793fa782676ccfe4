//! AFL++ driver of `railslip_fuzz::candump_log`.

fn main() {
    // NOTE: before `fuzz!`, which starts the fork server: every child inherits the
    // tables, plant or base scenario instead of building them (seconds) itself.
    railslip_fuzz::warm_up("candump_log");
    afl::fuzz!(|data: &[u8]| railslip_fuzz::candump_log(data));
}
