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

/// Every file of the corpus with extension `ext` (case-insensitive), as
/// paths relative to the corpus, sorted: found by walking the folder, so a
/// file added to the corpus is tested without naming it here.
pub fn corpus_files(ext: &str) -> Vec<String> {
    let Some(root) = corpus() else {
        return Vec::new();
    };
    let mut out = Vec::new();
    let mut dirs = vec![root.clone()];
    while let Some(d) = dirs.pop() {
        let Ok(rd) = std::fs::read_dir(&d) else { continue };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                dirs.push(p);
            } else if p
                .extension()
                .is_some_and(|x| x.to_string_lossy().eq_ignore_ascii_case(ext))
            {
                if let Ok(rel) = p.strip_prefix(&root) {
                    out.push(rel.to_string_lossy().replace('\\', "/"));
                }
            }
        }
    }
    out.sort();
    out
}

/// The corpus `.aou` files (walked).
pub fn aou_files() -> Vec<String> {
    corpus_files("aou")
}

pub fn fixture(name: &str) -> Vec<u8> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures")
        .join(name);
    std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}
