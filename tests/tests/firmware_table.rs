//! The firmware's embedded contact table (`tests/firmware/contact_table.postcard`) is the
//! table the host builds now from the shipped `new` wheel and `default` rail, so the
//! firmware's hashes are of the same configuration as the host's.
//!
//! When the profiles or the table builder change on purpose, regenerate it:
//! `RAILSLIP_BLESS=1 cargo test -p railslip-tests --test firmware_table`.

use std::path::PathBuf;

use railslip_core::contact::table::ContactTable;

fn path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("firmware/contact_table.postcard")
}

fn host_table() -> ContactTable {
    railslip_tests::contact_table("new")
}

fn encode(table: &ContactTable) -> Vec<u8> {
    let len = postcard::serialize_with_flavor(table, postcard::ser_flavors::Size::default())
        .expect("size");
    let mut buf = vec![0; len];
    let n = postcard::to_slice(table, &mut buf).expect("encode").len();
    assert_eq!(n, len);
    buf
}

#[test]
fn the_embedded_table_is_the_host_table() {
    let table = host_table();
    let bytes = encode(&table);
    if std::env::var_os("RAILSLIP_BLESS").is_some() {
        std::fs::write(path(), &bytes).expect("write the firmware table");
        return;
    }
    let stored = std::fs::read(path()).expect("read the firmware table");
    let decoded: ContactTable = postcard::from_bytes(&stored).unwrap_or_else(|e| {
        panic!(
            "{} does not decode ({e}); regenerate it with RAILSLIP_BLESS=1",
            path().display()
        )
    });
    assert!(
        decoded == table && stored == bytes,
        "{} is not the table the host builds now; if the profiles or the builder changed on \
         purpose, regenerate it: RAILSLIP_BLESS=1 cargo test -p railslip-tests --test firmware_table",
        path().display()
    );
}

/// The table's hand-written serde round-trips exactly, and a damaged table is refused by
/// the validation `ContactTable::new` applies to any table.
#[test]
fn the_table_round_trips_and_damage_is_refused() {
    let table = host_table();
    let bytes = encode(&table);
    let back: ContactTable = postcard::from_bytes(&bytes).expect("decode");
    assert_eq!(back, table);
    assert!(postcard::from_bytes::<ContactTable>(&bytes[..bytes.len() - 1]).is_err());
    // The grid step comes first, as an f64: 2 mm is above the 1 mm `MAX_STEP_M`.
    let mut bad = bytes.clone();
    bad[..8].copy_from_slice(&2e-3f64.to_le_bytes());
    assert!(postcard::from_bytes::<ContactTable>(&bad).is_err());
}
