//! # atb-testkit: the corpus and the fixtures, for every crate's tests
//!
//! The corpus is real ATB files we did not write: tests read it from
//! `../shared/atb/corpus` beside the repository (or `$ATB_CORPUS`) and, when
//! it is absent, skip with a printed notice. [`corpus_files`] walks the
//! folder, so a test that must hold for every real file sees every file.
//!
//! ```
//! let demo = atb_testkit::fixture("rear-impact-demo.aou");
//! assert!(demo.exists());
//! // Every deck of the corpus, by extension (none when it is absent).
//! let decks = atb_testkit::corpus_files(&["lin", "ain"]);
//! assert!(decks.iter().all(|p| p.is_file()));
//! ```

use std::path::PathBuf;

/// The repository's root.
pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// `fixtures/NAME`: files we wrote.
pub fn fixture(name: &str) -> PathBuf {
    repo().join("fixtures").join(name)
}

/// The corpus folder, or `None` with a notice on stderr.
pub fn corpus() -> Option<PathBuf> {
    let dir = std::env::var_os("ATB_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| repo().join("../shared/atb/corpus"));
    if dir.is_dir() {
        Some(dir)
    } else {
        eprintln!(
            "NOTICE: ATB corpus not found at {}; corpus tests skipped",
            dir.display()
        );
        None
    }
}

/// Every corpus file whose extension is one of `extensions` (any case),
/// found by walking the folder, sorted.
pub fn corpus_files(extensions: &[&str]) -> Vec<PathBuf> {
    let Some(root) = corpus() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let mut dirs = vec![root];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(&d).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                dirs.push(p);
            } else if p
                .extension()
                .is_some_and(|x| extensions.iter().any(|w| x.eq_ignore_ascii_case(w)))
            {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// Our `.aou` fixtures of every case kind (a seated rear impact, a minimal
/// listing, a pedestrian struck by a car of segments, a moving car into a
/// pedestrian), then every corpus `.aou`.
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
    out.extend(corpus_files(&["aou"]));
    out
}

/// A fresh temporary directory for one test.
pub fn tmp(prefix: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("{prefix}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    let _ = std::fs::create_dir_all(&d);
    d
}
