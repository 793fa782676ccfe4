//! Calls into third-party code that can panic on hostile input, turned into a refusal.
//!
//! toml_edit's document parser has an `expect` that a fuzzed scenario reaches ("setting a
//! key should set a suffix"): a bug of the parser, but the input is ours to refuse. Such a
//! call runs under [`catch`], which returns `None` for a panic and keeps the process's panic
//! hook quiet while it runs, so the caller refuses the input with its own one-line error and
//! exit code 2 instead of an internal error.

use std::cell::Cell;
use std::panic::{AssertUnwindSafe, catch_unwind};

thread_local! {
    static QUIET: Cell<bool> = const { Cell::new(false) };
}

/// `f()`, or `None` if it panicked. The panic hook stays silent for a panic inside `f`
/// ([`is_quiet`]); `f` must leave nothing of the caller's half-changed, as a parser does.
pub fn catch<T>(f: impl FnOnce() -> T) -> Option<T> {
    let outer = QUIET.replace(true);
    let result = catch_unwind(AssertUnwindSafe(f));
    QUIET.set(outer);
    result.ok()
}

/// Whether the current thread is inside [`catch`]: the panic hook prints nothing then.
pub fn is_quiet() -> bool {
    QUIET.get()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_is_none_and_the_flag_is_restored() {
        assert_eq!(catch(|| 7), Some(7));
        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let none: Option<()> = catch(|| panic!("inside"));
        std::panic::set_hook(hook);
        assert!(none.is_none());
        assert!(!is_quiet());
    }
}
