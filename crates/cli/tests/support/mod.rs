//! Shared by the CLI tests: where the repository and the corpus are, and how
//! to run the binary.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::Command;

pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The demo case, as a string argument.
pub fn demo() -> String {
    repo()
        .join("fixtures/rear-impact-demo.aou")
        .display()
        .to_string()
}

#[allow(unused_imports)]
pub use atb_testkit::corpus;

/// Run the binary: exit code, stdout, stderr.
pub fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_atb-audit"))
        .args(args)
        .output()
        .expect("run atb-audit");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

/// A fresh temporary directory for one test.
pub fn tmp(prefix: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("{prefix}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// Every `.aou` of the corpus (walked) and of our synthetic case fixtures.
pub fn all_aou() -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = [
        "rear-impact-demo.aou",
        "minimal.aou",
        "struck-by-segment-car.aou",
        "pedestrian-moving-vehicle.aou",
    ]
    .iter()
    .map(|f| repo().join("fixtures").join(f))
    .collect();
    out.extend(atb_testkit::corpus_files(&["aou"]));
    out
}
