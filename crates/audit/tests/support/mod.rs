//! Where the corpus and our fixtures are, for the checks' tests.
#![allow(dead_code)]

use std::path::PathBuf;

#[allow(unused_imports)]
pub use atb_testkit::{corpus, fixture};

/// Every `.aou` of the corpus, found by walking its folder.
pub fn corpus_aou() -> Vec<PathBuf> {
    atb_testkit::corpus_files(&["aou"])
}

#[allow(unused_imports)]
pub use atb_testkit::all_aou;
