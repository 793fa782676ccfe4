//! The Cortex-M side: reset entry, semihosting output and exit, panic handler. qemu's
//! `-semihosting` turns the exit call into the process's exit status (0 on success).

use core::panic::PanicInfo;

use cortex_m_semihosting::debug::{self, EXIT_FAILURE, EXIT_SUCCESS};
use cortex_m_semihosting::hprintln;

#[cortex_m_rt::entry]
fn main() -> ! {
    let mut print = |line: core::fmt::Arguments<'_>| hprintln!("{}", line);
    let status = match super::check::run(&mut print) {
        Ok(()) => EXIT_SUCCESS,
        Err(()) => EXIT_FAILURE,
    };
    debug::exit(status);
    halt()
}

/// A panic prints its message and ends the qemu run with a failure, instead of hanging.
#[panic_handler]
fn panic(info: &PanicInfo<'_>) -> ! {
    hprintln!("panic: {}", info);
    debug::exit(EXIT_FAILURE);
    halt()
}

/// Reached only if a debugger lets the program go on after the exit call.
fn halt() -> ! {
    loop {
        cortex_m::asm::wfi();
    }
}
