//! `atb-audit check`: exit codes, JSON schema, claimed Δv, config.

mod support;
use support::*;

#[test]
fn sled_fails_with_exit_1_and_json_schema() {
    let Some(c) = corpus() else { return };
    let sled = c.join("sled/sledout.aou");
    let (code, out, err) = run(&[
        "check",
        sled.to_str().unwrap(),
        "--format",
        "json",
        "--claimed-dv",
        "8.5mph",
    ]);
    assert_eq!(code, 1, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["file"].as_str().unwrap().ends_with("sledout.aou"));
    assert!(v["thresholds"]["stiffness_fail_lb_in"].is_number());
    let items = v["items"].as_array().unwrap();
    let ids: Vec<&str> = items.iter().map(|i| i["id"].as_str().unwrap()).collect();
    assert_eq!(
        ids,
        [
            "deck.echo_matches",
            "subject.summary",
            "pulse.delta_v",
            "contact.stiffness",
            "contact.combined_law",
            "function.rate_factor_shape",
            "function.example_fingerprint",
            "function.title_value",
            "integration.convergence",
            "integration.step_adequacy",
            "run.completed",
            "geometry.planes",
            "geometry.initial_contact",
            "joint.lumbar_shear",
            "injury.hic",
            "reconstruct.contact_force"
        ]
    );
    for i in items {
        for k in ["id", "title", "status", "summary", "evidence", "rationale"] {
            assert!(i.get(k).is_some(), "{k}");
        }
        for e in i["evidence"].as_array().unwrap() {
            for k in ["label", "value", "unit", "span"] {
                assert!(e.get(k).is_some(), "evidence.{k}");
            }
            assert!(e["span"]["line"].as_u64().unwrap() > 0);
        }
    }
    let dv = items.iter().find(|i| i["id"] == "pulse.delta_v").unwrap();
    assert_eq!(dv["status"], "fail");
    // sled.ain lies beside sledout.aou: the echo matches it.
    let deck = items
        .iter()
        .find(|i| i["id"] == "deck.echo_matches")
        .unwrap();
    assert_eq!(deck["status"], "pass", "{}", deck["summary"]);
    assert!(
        deck["summary"]
            .as_str()
            .unwrap()
            .starts_with("sled.ain: all 2204 values agree"),
        "{}",
        deck["summary"]
    );
    assert_eq!(
        v["companion_files"].as_array().unwrap().last().unwrap(),
        "sled.ain"
    );
}

#[test]
fn case_without_fail_exits_0_and_text_has_no_colour_when_piped() {
    let car = repo().join("fixtures/struck-by-segment-car.aou");
    let (code, out, err) = run(&["check", car.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(!out.contains('\x1b'));
    assert!(out.contains("PASS  integration.step_adequacy"), "{out}");
    // 2657_4's feet unload on a branch too stiff for its HMAX: exit 1.
    let Some(c) = corpus() else { return };
    let (code, out, err) = run(&["check", c.join("2657/2657_4.aou").to_str().unwrap()]);
    assert_eq!(code, 1, "{out}{err}");
    assert!(out.contains("FAIL  integration.step_adequacy"), "{out}");
    assert!(out.contains("WARN  integration.convergence"), "{out}");
}

#[test]
fn markdown_links_evidence_to_page_and_line() {
    let demo = repo().join("fixtures/rear-impact-demo.aou");
    let (code, out, _) = run(&["check", demo.to_str().unwrap(), "--format", "md"]);
    assert_eq!(code, 1);
    assert!(out.contains("| fail | `contact.combined_law` |"), "{out}");
    assert!(out.contains("| page "), "{out}");
}

#[test]
fn bad_claimed_dv_and_bad_config_exit_2() {
    let demo = repo().join("fixtures/rear-impact-demo.aou");
    let (code, _, err) = run(&[
        "check",
        demo.to_str().unwrap(),
        "--claimed-dv",
        "8.5 furlongs",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("unknown speed unit"), "{err}");
    let dir = std::env::temp_dir().join(format!("atb-audit-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cfg = dir.join("audit.toml");
    std::fs::write(&cfg, "stiffness_fail_lb_in = \"high\"\n").unwrap();
    let (code, _, err) = run(&[
        "check",
        demo.to_str().unwrap(),
        "--config",
        cfg.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("audit.toml"), "{err}");
    std::fs::write(
        &cfg,
        "stiffness_fail_lb_in = 10000.0\nstiffness_warn_lb_in = 5000.0\n",
    )
    .unwrap();
    let (_, out, _) = run(&[
        "check",
        demo.to_str().unwrap(),
        "--config",
        cfg.to_str().unwrap(),
        "--format",
        "json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["thresholds"]["stiffness_fail_lb_in"], 10000.0);
    let _ = std::fs::remove_dir_all(&dir);
}
