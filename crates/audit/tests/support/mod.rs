//! Where the corpus and our fixtures are, for the checks' tests.
#![allow(dead_code)]

use std::path::PathBuf;

/// `../shared/atb/corpus` (or `$ATB_CORPUS`); `None`, with a notice, when absent.
pub fn corpus() -> Option<PathBuf> {
    let dir = std::env::var_os("ATB_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/atb/corpus"));
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!("NOTICE: ATB corpus not found at {}; corpus check tests skipped", dir.display());
        None
    }
}

pub fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures").join(name)
}

/// Every `.aou` of the corpus, found by walking its folder.
pub fn corpus_aou() -> Vec<PathBuf> {
    let Some(root) = corpus() else { return Vec::new() };
    let mut out = Vec::new();
    let mut dirs = vec![root];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x.eq_ignore_ascii_case("aou")) {
                out.push(p);
            }
        }
    }
    out.sort();
    out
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
