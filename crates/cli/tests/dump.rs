//! `atb-audit dump`: exit codes and messages.

mod support;
use support::*;

fn run_os(args: &[&std::ffi::OsStr]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_atb-audit"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

#[test]
fn dump_json_of_a_fixture() {
    let p = repo().join("fixtures/minimal.aou");
    let (code, out, err) = run_os(&[
        "dump".as_ref(),
        p.as_os_str(),
        "--format".as_ref(),
        "json".as_ref(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["segments"][0]["weight"], 30.5);
    assert_eq!(v["plane_contacts"][1]["ellipsoid"], -3);
}

#[test]
fn dump_text_of_sled() {
    let Some(c) = corpus() else { return };
    let (code, out, _) = run_os(&["dump".as_ref(), c.join("sled/sledout.aou").as_os_str()]);
    assert_eq!(code, 0);
    assert!(
        out.contains("units        length IN.  mass LB.  time SEC."),
        "{out}"
    );
    assert!(out.contains("2 BACK PANEL.  13 DEGR"), "{out}");
    assert!(out.contains("unparsed blocks 0"), "{out}");
}

#[test]
fn not_an_aou_exits_2_with_one_line() {
    let dir = std::env::temp_dir().join(format!("atb-audit-dump-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let empty = dir.join("empty.aou");
    std::fs::write(&empty, b"").unwrap();
    let binary = dir.join("binary.aou");
    std::fs::write(&binary, (0u8..=255).cycle().take(4096).collect::<Vec<u8>>()).unwrap();
    let mut cases = vec![
        (empty.clone(), "the file is empty".to_string()),
        (binary.clone(), "binary".to_string()),
        (dir.join("missing.aou"), "No such file".to_string()),
        (dir.clone(), "is a directory".to_string()),
    ];
    // A deck named .aou is not taken for one: the listing reader says why.
    if let Some(c) = corpus() {
        let ain = dir.join("sled-deck.aou");
        std::fs::copy(c.join("sled/sled.ain"), &ain).unwrap();
        cases.push((ain, "no ATB banner on page 1".into()));
    }
    for (path, want) in cases {
        let (code, out, err) = run_os(&["dump".as_ref(), path.as_os_str()]);
        assert_eq!(code, 2, "{}: {err}", path.display());
        assert!(out.is_empty());
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(want.as_str()), "{}: {err}", path.display());
        assert!(
            err.contains(&path.display().to_string()),
            "message names the file: {err}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn series_csv_has_one_header_row_with_units() {
    let Some(c) = corpus() else { return };
    let (code, out, err) = run_os(&[
        "series".as_ref(),
        c.join("2657/2657_4.aou").as_os_str(),
        "--unit".as_ref(),
        "31".as_ref(),
        "--csv".as_ref(),
    ]);
    assert_eq!(code, 0, "{err}");
    let mut lines = out.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("time (ms),panel 2 Floor_2 vs RF: Deflection (IN.),panel 2 Floor_2 vs RF: Normal Force (LB.)"), "{header}");
    assert_eq!(header.split(',').count(), 15);
    assert_eq!(
        lines.next().unwrap(),
        "0,0.101,101.15,5.06,101.27,-0.815,-0.643,-3.42,-0.157,0,0,0,0,0,0"
    );
    assert_eq!(out.lines().count(), 502);
    // The .t31 read on its own gives the same rows.
    let (code2, out2, _) = run_os(&[
        "series".as_ref(),
        c.join("2657/2657_4.t31").as_os_str(),
        "--csv".as_ref(),
    ]);
    assert_eq!(code2, 0);
    assert_eq!(out2.lines().nth(1), out.lines().nth(1));
}

#[test]
fn series_of_a_missing_unit_exits_2() {
    let Some(c) = corpus() else { return };
    let (code, _, err) = run_os(&[
        "series".as_ref(),
        c.join("sled/sledout.aou").as_os_str(),
        "--unit".as_ref(),
        "99".as_ref(),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("units present: 21, 22"), "{err}");
}

/// `dump` and `check` agree on every count: segments, bodies, the subject.
#[test]
fn dump_and_check_agree_on_counts() {
    for p in all_aou() {
        let (code, out, err) = run_os(&[
            "dump".as_ref(),
            p.as_os_str(),
            "--format".as_ref(),
            "json".as_ref(),
        ]);
        assert_eq!(code, 0, "{}: {err}", p.display());
        let d: serde_json::Value = serde_json::from_str(&out).unwrap();
        let (_, out, _) = run_os(&[
            "check".as_ref(),
            p.as_os_str(),
            "--format".as_ref(),
            "json".as_ref(),
        ]);
        let c: serde_json::Value = serde_json::from_str(&out).unwrap();
        let subject = c["items"]
            .as_array()
            .unwrap()
            .iter()
            .find(|i| i["id"] == "subject.summary")
            .unwrap();
        let findings = subject["findings"].as_array().unwrap();
        let body_findings: Vec<&serde_json::Value> = findings
            .iter()
            .filter(|f| f["subject"].as_str().unwrap().starts_with("body "))
            .collect();
        let bodies = d["bodies"]["list"].as_array().unwrap();
        assert_eq!(body_findings.len(), bodies.len(), "{}", p.display());
        // Every segment's weight is evidence of exactly one body.
        let weights = subject["evidence"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|e| {
                e["label"].as_str().unwrap().contains(" weight")
                    && e["label"].as_str().unwrap().contains("segment ")
            })
            .count();
        assert_eq!(
            weights,
            d["segments"].as_array().unwrap().len(),
            "{}",
            p.display()
        );
        // The dump text names the same bodies and the same subject.
        let (_, text, _) = run_os(&["dump".as_ref(), p.as_os_str()]);
        assert!(
            text.contains(&format!("  bodies       {} ", bodies.len())),
            "{}: {text}",
            p.display()
        );
        if let Some(k) = d["bodies"]["subject"].as_u64() {
            let name = bodies[k as usize]["name"].as_str().unwrap();
            assert!(
                text.contains(&format!("{name}: ")) && text.contains("the subject"),
                "{}",
                p.display()
            );
            assert!(
                subject["summary"]
                    .as_str()
                    .unwrap()
                    .contains(&format!("subject {name}")),
                "{}",
                p.display()
            );
        }
    }
}
