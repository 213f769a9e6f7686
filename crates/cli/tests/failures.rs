//! CLI behaviour under failure (issue 7): each a one-line message, exit
//! code 2, and never a partial report.

mod support;
use support::*;

use std::process::Command;

fn run(args: &[&str], env: &[(&str, &str)]) -> (i32, String, String) {
    let mut c = Command::new(env!("CARGO_BIN_EXE_atb-audit"));
    c.args(args);
    for (k, v) in env {
        c.env(k, v);
    }
    let out = c.output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

fn one_line_exit_2(args: &[&str], env: &[(&str, &str)], want: &str) {
    let (code, _, err) = run(args, env);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(want), "{args:?}: {err}");
}

#[test]
fn unreadable_inputs() {
    let d = support::tmp("atb-fail-test", "inputs");
    let missing = d.join("missing.aou");
    for cmd in ["dump", "check", "report", "series", "reconstruct"] {
        one_line_exit_2(&[cmd, missing.to_str().unwrap()], &[], "No such file");
        one_line_exit_2(&[cmd, d.to_str().unwrap()], &[], "");
    }
    // A file that exists but cannot be read (the kernel refuses reads at offset 0).
    if std::path::Path::new("/proc/self/mem").exists() {
        one_line_exit_2(&["dump", "/proc/self/mem"], &[], "/proc/self/mem");
        one_line_exit_2(&["check", "/proc/self/mem"], &[], "/proc/self/mem");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn output_directory_not_writable() {
    let d = support::tmp("atb-fail-test", "outdir");
    let file = d.join("plain-file");
    std::fs::write(&file, b"x").unwrap();
    let demo = repo().join("fixtures/minimal.aou");
    // Under a regular file: no directory can be made there, not even by root.
    let target = file.join("report");
    one_line_exit_2(
        &[
            "report",
            demo.to_str().unwrap(),
            "-o",
            target.to_str().unwrap(),
        ],
        &[],
        "plain-file",
    );
    assert!(!target.exists());
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn disk_full_leaves_no_partial_report() {
    let d = support::tmp("atb-fail-test", "full");
    let out = d.join("r");
    let demo = repo().join("fixtures/rear-impact-demo.aou");
    one_line_exit_2(
        &[
            "report",
            demo.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ],
        &[("ATB_AUDIT_FAIL_WRITE_AFTER", "3")],
        "No space left on device",
    );
    assert!(!out.exists(), "no partial report");
    let left: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .filter_map(|e| e.ok())
        .collect();
    assert!(left.is_empty(), "temporary directory removed: {left:?}");
    // An existing report survives a failed replacement.
    let (code, _, _) = run(
        &[
            "report",
            demo.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ],
        &[],
    );
    assert_eq!(code, 0);
    let before = std::fs::read(out.join("index.html")).unwrap();
    one_line_exit_2(
        &[
            "report",
            demo.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--force",
        ],
        &[("ATB_AUDIT_FAIL_WRITE_AFTER", "5")],
        "No space left on device",
    );
    assert_eq!(
        std::fs::read(out.join("index.html")).unwrap(),
        before,
        "old report intact"
    );
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn check_takes_several_files() {
    let (code, out, err) = run(
        &[
            "check",
            repo().join("fixtures/minimal.aou").to_str().unwrap(),
            repo()
                .join("fixtures/rear-impact-demo.aou")
                .to_str()
                .unwrap(),
        ],
        &[],
    );
    assert_eq!(code, 1, "{err}");
    assert!(out.contains("minimal.aou") && out.contains("rear-impact-demo.aou"));
}

#[test]
fn input_size_limit() {
    let demo = repo().join("fixtures/rear-impact-demo.aou");
    one_line_exit_2(
        &["dump", demo.to_str().unwrap()],
        &[("ATB_AUDIT_MAX_INPUT_MIB", "0")],
        "more than the limit of 0 bytes",
    );
}

/// A real full disk: a 64 KiB tmpfs (needs root; otherwise the injected
/// failure above covers the same path).
#[test]
fn real_full_disk_on_a_tiny_tmpfs() {
    let d = support::tmp("atb-fail-test", "tmpfs");
    let mnt = d.join("mnt");
    std::fs::create_dir_all(&mnt).unwrap();
    let ok = std::process::Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=64k", "tmpfs"])
        .arg(&mnt)
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        eprintln!(
            "NOTICE: cannot mount a tmpfs here; real disk-full test skipped (injected test ran)"
        );
        let _ = std::fs::remove_dir_all(&d);
        return;
    }
    let out = mnt.join("r");
    let demo = repo().join("fixtures/rear-impact-demo.aou");
    let (code, _, err) = run(
        &[
            "report",
            demo.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ],
        &[],
    );
    let left: Vec<_> = std::fs::read_dir(&mnt)
        .map(|r| r.filter_map(|e| e.ok()).map(|e| e.file_name()).collect())
        .unwrap_or_default();
    let _ = std::process::Command::new("umount").arg(&mnt).status();
    let _ = std::fs::remove_dir_all(&d);
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("No space left on device"), "{err}");
    assert!(left.is_empty(), "nothing left on the full disk: {left:?}");
}
