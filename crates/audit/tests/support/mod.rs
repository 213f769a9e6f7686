//! Where the corpus and our fixtures are, for the checks' tests.
#![allow(dead_code)]

use std::path::PathBuf;

#[allow(unused_imports)]
pub use atb_testkit::{corpus, fixture};

/// Every `.aou` of the corpus, found by walking its folder.
pub fn corpus_aou() -> Vec<PathBuf> {
    atb_testkit::corpus_files(&["aou"])
}

/// The corpus `.aou` files and our `.aou` fixtures of every case kind.
pub fn all_aou() -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = [
        "rear-impact-demo.aou",
        "minimal.aou",
        "struck-by-segment-car.aou",
        "pedestrian-moving-vehicle.aou",
    ]
    .iter()
    .map(|f| fixture(f))
    .collect();
    out.extend(corpus_aou());
    out
}
