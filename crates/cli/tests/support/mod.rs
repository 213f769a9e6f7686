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
#[allow(unused_imports)]
pub use atb_testkit::tmp;

#[allow(unused_imports)]
pub use atb_testkit::all_aou;
