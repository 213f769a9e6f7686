//! The example-function library is our own reading of the ATB sled example;
//! rebuild it from the shared corpus and compare with the embedded data.
//! `UPDATE_ATB_LIBRARY=1 cargo test -p atb-checks --test library` rewrites it.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use std::path::PathBuf;

use atb_checks::fingerprint::{library, library_from, SLED_EXAMPLE, SLED_FUNCTIONS};

#[test]
fn library_rebuilds_from_the_sled_example() {
    let dir = std::env::var_os("ATB_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/atb/corpus")
        });
    let Ok(bytes) = std::fs::read(dir.join("sled/sledout.aou")) else {
        eprintln!("NOTICE: corpus not found; library rebuild test skipped");
        return;
    };
    let file = atb_aou::read(&bytes).unwrap();
    let rebuilt = library_from(&file, &SLED_FUNCTIONS, SLED_EXAMPLE);
    if std::env::var_os("UPDATE_ATB_LIBRARY").is_some() {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/atb_examples.json");
        std::fs::write(&p, serde_json::to_string_pretty(&rebuilt).unwrap() + "\n").unwrap();
    }
    assert_eq!(rebuilt.len(), 9);
    assert_eq!(
        library(),
        rebuilt,
        "embedded library differs from the sled example; rerun with UPDATE_ATB_LIBRARY=1"
    );
    let f21 = library().into_iter().find(|f| f.number == 21).unwrap();
    assert_eq!(f21.d[0], -40.0);
    assert_eq!(f21.title, "RATE OF DEFLEC.");
}
