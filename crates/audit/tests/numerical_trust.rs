//! `integration.step_adequacy` and the peaks of `integration.convergence`
//! on real files.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

mod support;

use atb_checks::{Item, Options, Status, Value};

fn item(file: &atb_aou::AouFile, id: &str) -> Item {
    atb_checks::audit(file, &Options::default())
        .item(id)
        .unwrap()
        .clone()
}

fn num(f: &atb_checks::Finding, label: &str) -> f64 {
    match f
        .evidence
        .iter()
        .find(|e| e.label == label)
        .map(|e| &e.value)
    {
        Some(Value::Number(x)) => *x,
        other => panic!("{}: {label}: {other:?}", f.subject),
    }
}

#[test]
fn step_adequacy_on_2496_lists_every_contact_worst_first() {
    let Some(c) = support::corpus() else { return };
    let mut f = atb_aou::read_path(c.join("2496/2496_2.aou")).unwrap();
    let it = item(&f, "integration.step_adequacy");
    // Every one of its 39 plane and 44 segment contacts has a force-deflection
    // function and a body segment, and none has a printed history: all 83.
    let with_f1 = f
        .plane_contacts
        .iter()
        .filter(|p| p.functions[0] > 0)
        .count()
        + f.segment_contacts
            .iter()
            .filter(|p| p.functions[0] > 0)
            .count();
    assert_eq!(
        (f.plane_contacts.len(), f.segment_contacts.len(), with_f1),
        (39, 44, 83)
    );
    assert_eq!(it.findings.len(), 83);
    assert!(
        it.summary
            .starts_with("83 contact(s), 0 printed closing and 83 assumed to close"),
        "{}",
        it.summary
    );
    let ratios: Vec<f64> = it
        .findings
        .iter()
        .map(|x| num(x, "HMAX / shortest period"))
        .collect();
    assert!(ratios.windows(2).all(|w| w[0] >= w[1]), "worst first");
    // The worst: a foot on the ground, unloading (G = 0.9) at T ≈ 3.09 ms,
    // HMAX 1 ms = T/3.09: over T/4, but its closing is not printed, so warn.
    let w = &it.findings[0];
    assert!(w.subject.contains("RF"), "{}", w.subject);
    let t_load = num(w, "period of the loading branch 2π√(m/k)");
    let t_un = num(w, "period of the unloading branch");
    assert!(t_un < t_load / 2.5, "{t_un} vs {t_load}");
    assert!((t_un - 3.085e-3).abs() < 1e-5, "{t_un}");
    assert_eq!(w.status, Status::Warn);
    assert!(w.summary.contains("if it closes"), "{}", w.summary);
    assert_eq!(it.status, Status::Warn);
    // The same case with an HMAX ten times smaller passes.
    f.header.hmax /= 10.0;
    let it = item(&f, "integration.step_adequacy");
    assert_eq!(it.status, Status::Pass, "{}", it.summary);
}

#[test]
fn step_adequacy_on_the_sled_lists_the_backrest() {
    let Some(c) = support::corpus() else { return };
    let f = atb_aou::read_path(c.join("sled/sledout.aou")).unwrap();
    let it = item(&f, "integration.step_adequacy");
    assert_eq!(it.status, Status::Pass);
    let back: Vec<_> = it
        .findings
        .iter()
        .filter(|x| x.subject.starts_with("plane 2 BACK PANEL"))
        .collect();
    assert_eq!(back.len(), 3);
    let ut = back.iter().find(|x| x.subject.ends_with("3 UT")).unwrap();
    // UT (53.673 lb) on the combined law's stiffest tangent in 2 in: T ≈ 49.6 ms, HMAX = T/49.6.
    assert!((num(ut, "period of the loading branch 2π√(m/k)") - 0.04957).abs() < 1e-4);
    assert!((num(ut, "HMAX / shortest period") - 0.02017).abs() < 1e-4);
    assert_eq!(ut.evidence[0].span.line, 78, "UT's B.2 line");
}

#[test]
fn printed_pulses_and_peaks_next_to_failures_on_2657() {
    let Some(c) = support::corpus() else { return };
    let f = atb_aou::read_path(c.join("2657/2657_4.aou")).unwrap();
    let it = item(&f, "integration.step_adequacy");
    // Both printed contacts (the feet on Floor_2 and Floor_3) count their pulses.
    for who in [
        "plane 2 Floor_2 vs segment 8 RF",
        "plane 3 Floor_3 vs segment 11 LF",
    ] {
        let fd = it.findings.iter().find(|x| x.subject == who).unwrap();
        let pulses: Vec<_> = fd
            .evidence
            .iter()
            .filter(|e| e.label.starts_with("printed samples of the pulse"))
            .collect();
        assert!(!pulses.is_empty(), "{who}");
        assert!(
            pulses.iter().all(|e| e.span.file.is_some()),
            "cited in 2657_4.t31"
        );
        assert_eq!(fd.status, Status::Fail, "{who}: {}", fd.summary);
    }
    let lf = it
        .findings
        .iter()
        .find(|x| x.subject == "plane 3 Floor_3 vs segment 11 LF")
        .unwrap();
    assert!(
        lf.summary
            .contains("7 of 12 printed pulse(s) have fewer than 5 samples"),
        "{}",
        lf.summary
    );
    let conv = item(&f, "integration.convergence");
    let p = conv
        .findings
        .iter()
        .find(|x| x.subject == "joint 1 P: force x")
        .unwrap();
    assert_eq!(num(p, "peak of joint 1 P: force x"), 106.7);
    assert_eq!(num(p, "time of the peak"), 506.0);
    let near = p
        .evidence
        .iter()
        .find(|e| e.label == "nearest failure in time")
        .unwrap();
    assert_eq!(
        near.value.to_string(),
        "LF ANG VEL at 0.456 SEC. (50 ms from the peak)"
    );
    assert_eq!(p.status, Status::Info);
    // A contact peak 5 ms from a failure on its own segment warns.
    let lf_peak = conv
        .findings
        .iter()
        .find(|x| x.subject == "plane 3 Floor_3 vs LF: normal force")
        .unwrap();
    assert_eq!(lf_peak.status, Status::Warn, "{}", lf_peak.summary);
}
