//! The contact tables already built, on disk, by the content of what built them: a run,
//! a sweep case or a HIL start that asks for a table built before reads it instead of
//! building it again (the build is far more work than a short run's steps).
//!
//! # Key and validity
//!
//! A table is keyed by everything that decides it: the profiles' points (their f64 bits),
//! the options, and the source text of the builder and of core's table, compiled in. A
//! change to any of them is a different key, so a cache never serves a table that the
//! current code would not build. The file holds its full key ahead of the table, and a
//! read compares it byte for byte, so two keys with the same 64-bit file name cannot be
//! confused. The table is postcard bytes of core's `ContactTable`: f64 bit for bit, and
//! validated by `ContactTable::new` on the way in.
//!
//! # Sharing
//!
//! Writers write a file of their own (process id and a counter in its name) in the cache
//! directory and rename it into place: a rename within a directory is atomic on POSIX file
//! systems, so concurrent processes and Slurm tasks on a shared directory see either no
//! file or a whole one. A file that cannot be read, has another key or does not decode is
//! treated as absent and replaced. A cache directory that cannot be created or written
//! costs the rebuild, never the run.
//!
//! Directory: `$RAILSLIP_CACHE_DIR`, else `$XDG_CACHE_HOME/railslip/contact-tables`, else
//! `~/.cache/railslip/contact-tables`. `RAILSLIP_CACHE_DIR=off` disables it.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use railslip_core::contact::table::ContactTable;

use super::TableOptions;
use super::profile::Profile;

/// The environment variable naming the cache directory (`off` disables the cache).
pub const CACHE_DIR_ENV: &str = "RAILSLIP_CACHE_DIR";

/// Marks the file format; a different one is a different key.
const FORMAT: &[u8] = b"railslip contact table cache 1\n";

/// The code that decides a table, compiled in: any edit to it changes every key.
const CODE: [&str; 7] = [
    include_str!("build.rs"),
    include_str!("rigid.rs"),
    include_str!("placement.rs"),
    include_str!("profile.rs"),
    include_str!("conicity.rs"),
    include_str!("../../../core/src/contact/table.rs"),
    include_str!("../../../core/src/contact/table_serde.rs"),
];

/// The cache directory in force, or `None` when disabled or no home is known.
pub fn directory() -> Option<PathBuf> {
    match std::env::var_os(CACHE_DIR_ENV) {
        Some(d) if d == "off" => None,
        Some(d) if !d.is_empty() => Some(PathBuf::from(d)),
        _ => std::env::var_os("XDG_CACHE_HOME")
            .filter(|d| !d.is_empty())
            .map(PathBuf::from)
            .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))
            .map(|d| d.join("railslip").join("contact-tables")),
    }
}

/// The key of the table of `wheel` on `rails` with `options`: every byte that decides it.
pub fn key(wheel: &Profile, rails: &[&Profile], options: &TableOptions) -> Vec<u8> {
    let mut k = FORMAT.to_vec();
    let push_profile = |k: &mut Vec<u8>, p: &Profile| {
        k.extend_from_slice(&(p.y_m.len() as u64).to_le_bytes());
        for (y, z) in p.y_m.iter().zip(&p.z_m) {
            k.extend_from_slice(&y.to_bits().to_le_bytes());
            k.extend_from_slice(&z.to_bits().to_le_bytes());
        }
    };
    push_profile(&mut k, wheel);
    for r in rails {
        push_profile(&mut k, r);
    }
    // NOTE: Debug prints every f64 in its shortest round-trip form, so distinct options
    // give distinct text.
    k.extend_from_slice(format!("{options:?}").as_bytes());
    for code in CODE {
        k.extend_from_slice(&(code.len() as u64).to_le_bytes());
        k.extend_from_slice(code.as_bytes());
    }
    k
}

/// FNV-1a, 64 bits: the file name of a key (the file holds the full key).
fn file_name(key: &[u8]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in key {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}.table")
}

/// The table of `key` in `dir`, when a whole file with exactly that key is there.
pub fn load(dir: &Path, key: &[u8]) -> Option<ContactTable> {
    let bytes = std::fs::read(dir.join(file_name(key))).ok()?;
    let len = usize::try_from(u64::from_le_bytes(bytes.get(..8)?.try_into().ok()?)).ok()?;
    let stored = bytes.get(8..8usize.checked_add(len)?)?;
    if stored != key {
        return None;
    }
    postcard::from_bytes(bytes.get(8 + len..)?).ok()
}

/// Stores `table` under `key` in `dir` (atomically; errors are the caller's to ignore).
pub fn store(dir: &Path, key: &[u8], table: &ContactTable) -> std::io::Result<()> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    std::fs::create_dir_all(dir)?;
    let body = postcard::to_allocvec(table).map_err(std::io::Error::other)?;
    let mut bytes = Vec::with_capacity(8 + key.len() + body.len());
    bytes.extend_from_slice(&(key.len() as u64).to_le_bytes());
    bytes.extend_from_slice(key);
    bytes.extend_from_slice(&body);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let tmp = dir.join(format!(
        ".{}.{}.{n}.part",
        file_name(key),
        std::process::id()
    ));
    let result =
        std::fs::write(&tmp, &bytes).and_then(|()| std::fs::rename(&tmp, dir.join(file_name(key))));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// The table of `key` from the cache directory in force, or `build()`'s, stored for the
/// next time.
///
/// # Errors
///
/// `build`'s error; the cache's own failures only cost the rebuild.
pub fn cached<E>(
    key: &[u8],
    build: impl FnOnce() -> Result<ContactTable, E>,
) -> Result<ContactTable, E> {
    let Some(dir) = directory() else {
        return build();
    };
    if let Some(t) = load(&dir, key) {
        return Ok(t);
    }
    let table = build()?;
    let _ = store(&dir, key, &table);
    Ok(table)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact_table::build;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("railslip-cache-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        d
    }

    fn built(wheel: &Profile, rail: &Profile) -> ContactTable {
        build(wheel, rail, &TableOptions::default())
            .unwrap()
            .to_core()
            .unwrap()
    }

    /// A table read back is the table built, bit for bit (the simulation's results and
    /// hashes must not depend on whether the cache was warm).
    #[test]
    fn a_stored_table_reads_back_bit_for_bit() {
        let (w, r) = (
            Profile::wheel("new").unwrap(),
            Profile::rail("default").unwrap(),
        );
        let table = built(&w, &r);
        let dir = scratch("roundtrip");
        let k = key(&w, &[&r], &TableOptions::default());
        assert!(load(&dir, &k).is_none());
        store(&dir, &k, &table).unwrap();
        let back = load(&dir, &k).expect("stored");
        assert_eq!(
            postcard::to_allocvec(&back).unwrap(),
            postcard::to_allocvec(&table).unwrap()
        );
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// Another profile or other options are another key; a damaged file is absent.
    #[test]
    fn keys_separate_inputs_and_damage_reads_as_absent() {
        let (new, worn) = (
            Profile::wheel("new").unwrap(),
            Profile::wheel("worn").unwrap(),
        );
        let r = Profile::rail("default").unwrap();
        let o = TableOptions::default();
        let mut wider = TableOptions::default();
        wider.conicity_amplitude_m *= 2.0;
        let k = key(&new, &[&r], &o);
        assert_ne!(k, key(&worn, &[&r], &o));
        assert_ne!(k, key(&new, &[&r], &wider));
        let dir = scratch("damage");
        store(&dir, &k, &built(&new, &r)).unwrap();
        let path = dir.join(file_name(&k));
        let mut bytes = std::fs::read(&path).unwrap();
        let last = bytes.len() - 1;
        bytes.truncate(last);
        std::fs::write(&path, &bytes).unwrap();
        assert!(load(&dir, &k).is_none());
        // A file under the name with another key inside is not this key's table.
        store(&dir, &key(&worn, &[&r], &o), &built(&worn, &r)).unwrap();
        std::fs::rename(dir.join(file_name(&key(&worn, &[&r], &o))), &path).unwrap();
        assert!(load(&dir, &k).is_none());
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// Writers racing on one key leave one whole file and no temporary ones.
    #[test]
    fn concurrent_writers_leave_one_whole_file() {
        let (w, r) = (
            Profile::wheel("new").unwrap(),
            Profile::rail("default").unwrap(),
        );
        let table = built(&w, &r);
        let k = key(&w, &[&r], &TableOptions::default());
        let dir = scratch("race");
        std::thread::scope(|s| {
            for _ in 0..4 {
                s.spawn(|| store(&dir, &k, &table).unwrap());
            }
        });
        let names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1, "{names:?}");
        assert!(load(&dir, &k).is_some());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
