//! Where the shared corpus and our fixtures are.
#![allow(dead_code)]

#[allow(unused_imports)]
pub use atb_testkit::corpus;

pub fn corpus_file(rel: &str) -> Option<Vec<u8>> {
    let p = corpus()?.join(rel);
    Some(std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display())))
}

/// Every file of the corpus with extension `ext` (case-insensitive), as
/// paths relative to the corpus, sorted: found by walking the folder, so a
/// file added to the corpus is tested without naming it here.
pub fn corpus_files(ext: &str) -> Vec<String> {
    let Some(root) = corpus() else {
        return Vec::new();
    };
    atb_testkit::corpus_files(&[ext])
        .iter()
        .filter_map(|p| p.strip_prefix(&root).ok())
        .map(|rel| rel.to_string_lossy().replace('\\', "/"))
        .collect()
}

/// The corpus `.aou` files (walked).
pub fn aou_files() -> Vec<String> {
    corpus_files("aou")
}

pub fn fixture(name: &str) -> Vec<u8> {
    let p = atb_testkit::fixture(name);
    std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}
