//! Issue 4 acceptance on the real corpus files and the demo case.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

mod support;
use support::{corpus, fixture};

use atb_checks::{audit, Checklist, Evidence, Options, Status, Value};

fn run(path: &std::path::Path, claimed: Option<&str>) -> Checklist {
    let file = atb_aou::read_path(path).unwrap();
    let opts = Options {
        claimed_dv_m_s: claimed.map(|c| atb_checks::units::parse_speed_m_s(c).unwrap()),
        file_name: path.display().to_string(),
        ..Options::default()
    };
    audit(&file, &opts)
}

fn num(ev: &[Evidence], label: &str) -> f64 {
    let e = ev.iter().find(|e| e.label == label).unwrap_or_else(|| {
        panic!(
            "no evidence {label:?} in {:#?}",
            ev.iter().map(|e| &e.label).collect::<Vec<_>>()
        )
    });
    match e.value {
        Value::Number(x) => x,
        _ => panic!("{label} is not a number"),
    }
}

#[test]
fn sled() {
    let Some(c) = corpus() else { return };
    let list = run(&c.join("sled/sledout.aou"), None);
    let dv = list.item("pulse.delta_v").unwrap();
    assert_eq!(dv.status, Status::Pass, "{}", dv.summary);
    let f = dv
        .findings
        .iter()
        .find(|f| f.subject.starts_with("vehicle 1 "))
        .unwrap();
    let atb = num(
        &f.evidence,
        "|Δv| over [0, NSTEPS·DT] by ATB's rule (quadratics over pairs of intervals = Simpson)",
    );
    assert!((atb - 308.8704).abs() < 1e-9, "{atb}");
    let trap = num(
        &f.evidence,
        "|Δv| over the same interval by the trapezoid rule (cross-check)",
    );
    assert!((trap - 308.8704).abs() < 1e-9, "{trap}");
    assert!((num(&f.evidence, "|Δv| by ATB's rule") - 17.55).abs() < 0.005);
    assert_eq!(
        num(&f.evidence, "printed velocity, last row within the run"),
        -308.8704
    );
    assert!(
        dv.summary
            .starts_with("vehicle deceleration table: Δv 308.87 IN./SEC. = 17.55 mph"),
        "{}",
        dv.summary
    );
    let claimed = run(&c.join("sled/sledout.aou"), Some("8.5mph"));
    assert_eq!(claimed.item("pulse.delta_v").unwrap().status, Status::Fail);

    let rs = list.item("function.rate_factor_shape").unwrap();
    assert_eq!(rs.status, Status::Warn);
    assert_eq!(rs.findings.len(), 1);
    assert!(rs.findings[0].subject.starts_with("function 21 "));
    assert!(
        rs.summary
            .contains("0 at 0 IN./SEC., 1 at 5–10 IN./SEC., 0 at 150 IN./SEC."),
        "{}",
        rs.summary
    );

    let fp = list.item("function.example_fingerprint").unwrap();
    for n in [13, 20, 21] {
        let f = fp
            .findings
            .iter()
            .find(|f| f.subject.starts_with(&format!("function {n} ")))
            .unwrap();
        assert!(
            f.summary
                .contains(&format!("is identical to function {n} ")),
            "{}",
            f.summary
        );
    }

    let cl = list.item("contact.combined_law").unwrap();
    let back_ut = cl
        .findings
        .iter()
        .find(|f| f.subject == "plane 2 BACK PANEL.  13 DEGR vs segment 3 UT")
        .unwrap();
    assert_eq!(back_ut.status, Status::Fail);
    let v0 = num(&back_ut.evidence, "F(0.9 IN., 0 IN./SEC.)");
    let v5 = num(&back_ut.evidence, "F(0.9 IN., 5 IN./SEC.)");
    let v100 = num(&back_ut.evidence, "F(0.9 IN., 100 IN./SEC.)");
    assert!((v0 - 726.7).abs() < 0.1, "{v0}");
    assert!((v5 - 1536.7).abs() < 0.1, "{v5}");
    assert!((v100 - 888.7).abs() < 0.1, "{v100}");
    let k = num(
        &back_ut.evidence,
        "effective secant stiffness at 0.9 (peak over rates, at 5 IN./SEC.)",
    );
    assert!((k - 1707.4).abs() < 0.5, "{k}");
    assert_eq!(cl.status, Status::Fail);

    // Planes 2 and 6 repeat each other: one identical group, reported once
    // (info), and no segment contacts both, so no fail.
    let gp = list.item("geometry.planes").unwrap();
    let groups: Vec<_> = gp
        .findings
        .iter()
        .filter(|f| f.subject.starts_with("identical planes"))
        .collect();
    assert_eq!(groups.len(), 1, "{groups:#?}");
    assert_eq!(groups[0].subject, "identical planes 2, 6");
    assert_eq!(groups[0].status, Status::Info);
    assert_eq!(gp.status, Status::Pass, "{}", gp.summary);
    let tv = list.item("function.title_value").unwrap();
    assert!(tv.summary.contains("CREST=0.25 but D3"), "{}", tv.summary);
    assert_eq!(list.item("run.completed").unwrap().status, Status::Pass);
    assert_eq!(
        list.item("joint.lumbar_shear").unwrap().status,
        Status::NotApplicable
    );
    assert!(list
        .item("joint.lumbar_shear")
        .unwrap()
        .summary
        .contains("H.9 card"));
    assert!(list.count(Status::Fail) > 0, "exit code 1");
}

#[test]
fn case_2657() {
    let Some(c) = corpus() else { return };
    let list = run(&c.join("2657/2657_4.aou"), None);
    // F_UNITY = 1 is constant 0, but no card of this run uses function 2.
    let tv = list.item("function.title_value").unwrap();
    let f2 = tv
        .findings
        .iter()
        .find(|f| f.subject.starts_with("function 2 "))
        .unwrap();
    assert_eq!(f2.status, Status::Info);
    assert!(
        f2.summary.contains("F_UNITY=1 but the constant is 0")
            && f2.summary.contains("not used by this run")
            && f2.summary.contains("names function 2"),
        "{}",
        f2.summary
    );
    let ic = list.item("integration.convergence").unwrap();
    assert_eq!(ic.status, Status::Warn);
    assert!(
        ic.summary.starts_with("57 convergence failures from 0.032"),
        "{}",
        ic.summary
    );
    assert!(ic.summary.contains("first on LF"), "{}", ic.summary);
    let st = list.item("contact.stiffness").unwrap();
    assert!(
        st.findings
            .iter()
            .filter(|f| f.subject.contains("Floor"))
            .all(|f| f.status == Status::Info),
        "floors are exempt"
    );
    assert_eq!(
        list.item("contact.combined_law").unwrap().status,
        Status::NotApplicable
    );
    assert_eq!(list.item("run.completed").unwrap().status, Status::Pass);
    // A fall: the vehicle only gives the subject its walking speed.
    let dv = list.item("pulse.delta_v").unwrap();
    assert!(
        dv.summary
            .starts_with("a fall: the subject starts with 24 IN./SEC. (2 ft/s"),
        "{}",
        dv.summary
    );
    assert!(!dv.summary.contains("Δv 0"), "{}", dv.summary);
}

/// Every evidence item of every checklist of every corpus file has a span.
#[test]
fn every_evidence_has_a_span() {
    let paths = support::all_aou();
    for p in paths {
        let list = run(&p, Some("8.5mph"));
        assert_eq!(list.items.len(), atb_checks::checks::ALL.len());
        for item in &list.items {
            for e in &item.evidence {
                assert!(
                    e.span.line > 0,
                    "{}: {} evidence {:?} has no span",
                    p.display(),
                    item.id,
                    e.label
                );
            }
            for f in &item.findings {
                assert!(
                    f.evidence.iter().all(|e| e.span.line > 0),
                    "{}: {} / {}",
                    p.display(),
                    item.id,
                    f.subject
                );
            }
            assert!(
                !item.summary.is_empty(),
                "{}: {} has no summary",
                p.display(),
                item.id
            );
            assert!(!item.rationale.is_empty());
        }
    }
}

/// The paper's subject case in miniature: the demo's backrest.
#[test]
fn demo_backrest_fires_every_backrest_check() {
    let list = run(&fixture("rear-impact-demo.aou"), Some("8.5mph"));
    let dv = list.item("pulse.delta_v").unwrap();
    assert_eq!(dv.status, Status::Pass, "{}", dv.summary);
    // The run simulates 150.88 in/s = 8.57 mph (ATB's rule); the trapezoid
    // gives 8.50 mph; the summary leads with the former.
    let v = dv
        .findings
        .iter()
        .find(|f| f.subject.starts_with("vehicle 1 "))
        .unwrap();
    assert!((num(&v.evidence, "|Δv| by the trapezoid rule") - 8.50).abs() < 0.005);
    assert!((num(&v.evidence, "|Δv| by ATB's rule") - 8.57).abs() < 0.005);
    assert!(
        dv.summary.contains("Δv 150.88 IN./SEC. = 8.57 mph"),
        "{}",
        dv.summary
    );
    let st = list.item("contact.stiffness").unwrap();
    let ct = st
        .findings
        .iter()
        .find(|f| f.subject == "plane 2 SEAT BACK vs segment 2 CT")
        .unwrap();
    assert_eq!(ct.status, Status::Fail);
    assert!(
        ct.summary
            .contains("at 1.2 IN. the slope goes from 50 to 2500"),
        "{}",
        ct.summary
    );
    let head = st
        .findings
        .iter()
        .find(|f| f.subject.contains("HEADREST"))
        .unwrap();
    assert_eq!(head.status, Status::Pass, "{}", head.summary);
    let cl = list.item("contact.combined_law").unwrap();
    assert_eq!(cl.status, Status::Fail);
    assert_eq!(cl.findings.len(), 3);
    assert_eq!(
        list.item("function.rate_factor_shape").unwrap().status,
        Status::Warn
    );
    let fp = list.item("function.example_fingerprint").unwrap();
    assert_eq!(fp.status, Status::Warn);
    assert!(fp
        .findings
        .iter()
        .any(|f| f.subject.starts_with("function 20 ") && f.summary.contains("identical")));
    assert!(fp
        .findings
        .iter()
        .any(|f| f.subject.starts_with("function 21 ") && f.summary.contains("identical")));
    let ls = list.item("joint.lumbar_shear").unwrap();
    assert_eq!(ls.status, Status::Info);
    assert!(ls.summary.contains("in the VEH frame"), "{}", ls.summary);
}

#[test]
fn thresholds_from_toml() {
    let t = atb_checks::Thresholds::from_toml("stiffness_fail_lb_in = 5000.0\nconvergence_warn = 100\n[surfaces]\n\"SEAT BACK\" = \"rigid\"\n", "t.toml").unwrap();
    assert_eq!(t.stiffness_fail_lb_in, 5000.0);
    assert_eq!(t.stiffness_warn_lb_in, 300.0, "defaults kept");
    let file = atb_aou::read_path(fixture("rear-impact-demo.aou")).unwrap();
    let list = audit(
        &file,
        &Options {
            thresholds: t,
            ..Options::default()
        },
    );
    let st = list.item("contact.stiffness").unwrap();
    assert!(st
        .findings
        .iter()
        .filter(|f| f.subject.contains("SEAT BACK"))
        .all(|f| f.status == Status::Info));
    assert!(atb_checks::Thresholds::from_toml("no_such_key = 1", "t.toml").is_err());
}
