//! How input and numbers appear in messages: every error line is one short line, whatever
//! the input held.
//!
//! - Numbers go through [`num`] ([`railslip_core::Short`]): `1e300`, `16.68`, `0.5`, never
//!   hundreds of digits.
//! - Text echoed from the input goes through [`excerpt`]: at most [`EXCERPT_CHARS`]
//!   characters, cut at a character boundary, control characters escaped, so a 50 MB line
//!   or a NUL byte cannot flood or break the terminal.

pub use railslip_core::Short;

/// The most characters of input text a message quotes.
pub const EXCERPT_CHARS: usize = 40;

/// `x` in short form.
pub fn num(x: f64) -> String {
    Short(x).to_string()
}

/// `text` as a message quotes it: control characters escaped, cut to [`EXCERPT_CHARS`]
/// characters of output (escapes count as the characters they print) with `…` when
/// longer.
pub fn excerpt(text: &str) -> String {
    excerpt_to(text, EXCERPT_CHARS)
}

/// [`excerpt`] with room for `max_chars` characters.
pub fn excerpt_to(text: &str, max_chars: usize) -> String {
    let mut out = String::new();
    let mut printed = 0;
    for c in text.chars() {
        // NOTE: by what is printed, not by input characters: a control character prints
        // as an escape of up to 10 characters (`\u{10ffff}`).
        let escaped: Vec<char> = if c.is_control() {
            c.escape_default().collect()
        } else {
            vec![c]
        };
        if printed + escaped.len() > max_chars {
            out.push('…');
            break;
        }
        printed += escaped.len();
        out.extend(escaped);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn excerpts_are_short_single_lines() {
        assert_eq!(excerpt("181#00"), "181#00");
        let long = "€".repeat(100);
        let e = excerpt(&long);
        assert_eq!(e.chars().count(), EXCERPT_CHARS + 1);
        assert!(e.ends_with('…'));
        assert_eq!(excerpt("a\nb\0"), "a\\nb\\u{0}");
        // Regression (fuzz_corpus, sweep_params): 40 escape characters printed 320.
        let escapes = excerpt(&"\u{1b}".repeat(100));
        assert!(escapes.chars().count() <= EXCERPT_CHARS + 1, "{escapes}");
        assert_eq!(num(1e300), "1e300");
    }
}
