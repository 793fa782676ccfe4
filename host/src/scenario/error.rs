//! Scenario errors: each names the file, the line and the key (or the value) that was wrong.

use std::fmt;

/// What was wrong with a scenario, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct ScenarioError {
    /// The file (or `builtin:NAME`) the scenario came from.
    pub origin: String,
    /// 1-based line of the offending key, when known.
    pub line: Option<usize>,
    /// The key, dotted for `[model]` overrides (`model.wagon.wedge.mu`), when known.
    pub key: Option<String>,
    /// What was wrong, with the valid alternative where there is one.
    pub message: String,
}

impl ScenarioError {
    /// An error about the whole scenario (no line, no key).
    pub fn whole(origin: &str, message: impl Into<String>) -> Self {
        Self {
            origin: origin.into(),
            line: None,
            key: None,
            message: message.into(),
        }
    }

    /// An error at `key`, on `line` when known.
    pub fn at(origin: &str, line: Option<usize>, key: &str, message: impl Into<String>) -> Self {
        Self {
            origin: origin.into(),
            line,
            key: Some(key.into()),
            message: message.into(),
        }
    }
}

/// Characters of a key an error quotes: every real key (the longest `model.<path>` is
/// under 60) whole, a key of any length a user wrote cut.
const KEY_CHARS: usize = 80;

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.origin)?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
        }
        if let Some(key) = &self.key {
            // NOTE: the key as the user wrote it, which may be any text: cut, as every
            // quoted input is, but longer than any key the model has.
            write!(f, ": key `{}`", crate::show::excerpt_to(key, KEY_CHARS))?;
        }
        write!(f, ": {}", self.message)
    }
}

impl std::error::Error for ScenarioError {}

/// The 1-based line of byte `offset` in `text`.
pub fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// The candidate closest to `key` by edit distance, if any is reasonably close: within half
/// the longer of the two lengths (at least 2).
pub fn nearest<'a>(key: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let within = |c: &str| (c.len().max(key.len()) / 2).max(2);
    let candidates: Vec<&str> = candidates.into_iter().collect();
    // NOTE: the distance is at least the difference in length, and no candidate is taken
    // beyond the largest `within`: a candidate whose length alone puts it beyond is never
    // the answer, and its distance (length times length) is not worked out. A key of
    // hundreds of characters (any text a user or a fuzzer writes) costs nothing then.
    let largest = candidates.iter().map(|c| within(c)).max().unwrap_or(0);
    let chars = key.chars().count();
    candidates
        .into_iter()
        .filter(|c| c.chars().count().abs_diff(chars) <= largest)
        .map(|c| (strsim::levenshtein(key, c), c))
        .min()
        .filter(|(d, c)| *d <= within(c))
        .map(|(_, c)| c)
}

/// " (did you mean `x`?)" or "".
pub fn did_you_mean<'a>(key: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    nearest(key, candidates).map_or_else(String::new, |n| format!(" (did you mean `{n}`?)"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_count_from_one() {
        let t = "a = 1\nb = 2\n\nc = 3";
        assert_eq!(line_of(t, 0), 1);
        assert_eq!(line_of(t, t.find('b').unwrap()), 2);
        assert_eq!(line_of(t, t.find('c').unwrap()), 4);
    }

    #[test]
    fn nearest_finds_typos_and_rejects_strangers() {
        let keys = ["radius_m", "cant_mm", "speed_kmh"];
        assert_eq!(nearest("raduis_m", keys), Some("radius_m"));
        assert_eq!(nearest("speed_kph", keys), Some("speed_kmh"));
        assert_eq!(nearest("zzzzzzzzzzzz", keys), None);
        assert_eq!(nearest(&"radius_m".repeat(40), keys), None);
        assert_eq!(nearest("radius_mmmmm", keys), Some("radius_m"));
    }
}
