//! Where the shared corpus and our fixtures are.
#![allow(dead_code)]

use std::path::PathBuf;

/// `../shared/atb/corpus` beside the checkout, or `$ATB_CORPUS`. `None` (with
/// a printed notice) when it is absent: those tests are skipped, CI has it.
pub fn corpus() -> Option<PathBuf> {
    let dir = match std::env::var_os("ATB_CORPUS") {
        Some(d) => PathBuf::from(d),
        None => PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/atb/corpus"),
    };
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!(
            "NOTICE: ATB corpus not found at {} (set ATB_CORPUS); corpus tests skipped",
            dir.display()
        );
        None
    }
}

pub fn corpus_file(rel: &str) -> Option<Vec<u8>> {
    let p = corpus()?.join(rel);
    Some(std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display())))
}

pub const AOU_FILES: [&str; 4] = [
    "sled/sledout.aou",
    "2657/2657_4.aou",
    "2589/2589_10.aou",
    "2496/2496_2.aou",
];

pub fn fixture(name: &str) -> Vec<u8> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name);
    std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}
