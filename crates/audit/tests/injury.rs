//! `injury.hic` on real files: the sled against ATB's own postprocessor,
//! 2657_4 where the deck did not ask for it.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

mod support;

use atb_checks::{Evidence, Item, Options, Status, Value};

fn item(file: &atb_aou::AouFile) -> Item {
    atb_checks::audit(file, &Options::default())
        .item("injury.hic")
        .unwrap()
        .clone()
}

fn ev<'a>(i: &'a Item, label: &str) -> &'a Evidence {
    i.evidence
        .iter()
        .find(|e| e.label == label)
        .unwrap_or_else(|| panic!("{label}: {:#?}", i.evidence))
}

fn num(i: &Item, label: &str) -> f64 {
    match ev(i, label).value {
        Value::Number(x) => x,
        ref v => panic!("{label}: {v:?}"),
    }
}

#[test]
fn the_sled_agrees_with_atbs_postprocessor() {
    let Some(c) = support::corpus() else { return };
    let f = atb_aou::read_path(c.join("sled/sledout.aou")).unwrap();
    let i = item(&f);
    assert_eq!(i.status, Status::Pass, "{}", i.summary);
    // The H.12 point 2 is unit 21's second item.
    assert!(ev(&i, "head acceleration")
        .value
        .to_string()
        .starts_with("unit 21 point on -5 H (Accelerometer (1G)): the H.12 point 2"));
    // HSI from the printed 2 ms series equals ATB's 0.0887 to print precision.
    let hsi = num(
        &i,
        "HSI: HSI ∫a^2.5 dt (trapezoid over the printed samples)",
    );
    assert!((hsi - 0.0887).abs() < 5e-5, "{hsi}");
    assert_eq!(num(&i, "HSI: HSI printed by ATB's postprocessor"), 0.0887);
    assert_eq!(
        ev(&i, "HSI: HSI printed by ATB's postprocessor").span.line,
        1554
    );
    // HIC36 0.0427 over 12–48 ms against ATB's 0.0431 over 1.5–38.0 ms: within 1 %.
    let ours = num(
        &i,
        "HIC against ATB's postprocessor: HIC from the printed samples",
    );
    assert!((ours - 0.0427).abs() < 5e-5, "{ours}");
    assert!((ours / 0.0431 - 1.0).abs() < 0.01);
    assert_eq!(num(&i, "HIC36: HIC36 window start"), 12.0);
    assert_eq!(num(&i, "HIC36: HIC36 window end"), 48.0);
    assert_eq!(
        ev(&i, "HIC36: HIC36 window start").span.line,
        978,
        "the series row at 12 ms"
    );
    assert_eq!(
        num(&i, "HIC against ATB's postprocessor: its window start"),
        1.5
    );
    assert_eq!(
        num(&i, "HIC against ATB's postprocessor: its window end"),
        38.0
    );
    assert_eq!(
        ev(
            &i,
            "HIC against ATB's postprocessor: HIC printed by ATB's postprocessor"
        )
        .span
        .line,
        1548
    );
    let hic = i
        .findings
        .iter()
        .find(|x| x.subject == "HIC against ATB's postprocessor")
        .unwrap();
    assert!(
        hic.summary.contains("(-0.99 %): within 5 %"),
        "{}",
        hic.summary
    );
    // Peak head resultant 1.076 G, as ATB prints.
    assert_eq!(
        num(&i, "peak resultant and 3 ms clip: peak resultant"),
        1.076
    );
    assert_eq!(
        num(
            &i,
            "peak resultant and 3 ms clip: maximum head resultant printed by ATB"
        ),
        1.076
    );
    let sampling = i.findings.iter().find(|x| x.subject == "sampling").unwrap();
    assert!(
        sampling.summary.contains("2 ms apart")
            && sampling.summary.contains("lower bound")
            && sampling.summary.contains("CFC 1000")
    );
}

#[test]
fn a_changed_printed_hic_fails_citing_both() {
    let Some(c) = support::corpus() else { return };
    let bytes = std::fs::read(c.join("sled/sledout.aou")).unwrap();
    let text =
        String::from_utf8_lossy(&bytes).replacen("HIC =       0.0431", "HIC =       0.0600", 1);
    let f = atb_aou::read(text.as_bytes()).unwrap();
    let i = item(&f);
    assert_eq!(i.status, Status::Fail, "{}", i.summary);
    let hic = i
        .findings
        .iter()
        .find(|x| x.subject == "HIC against ATB's postprocessor")
        .unwrap();
    assert_eq!(hic.status, Status::Fail);
    let printed = hic
        .evidence
        .iter()
        .find(|e| e.label == "HIC printed by ATB's postprocessor")
        .unwrap();
    let ours = hic
        .evidence
        .iter()
        .find(|e| e.label == "HIC from the printed samples")
        .unwrap();
    assert_eq!(printed.value, Value::Number(0.06));
    assert_eq!((printed.span.page, printed.span.line), (39, 1548));
    assert_eq!((ours.span.page, ours.span.line), (28, 978));
    assert!(hic.summary.contains("beyond 25 %"), "{}", hic.summary);
}

#[test]
fn hic_where_the_deck_did_not_ask_for_it() {
    let Some(c) = support::corpus() else { return };
    let f = atb_aou::read_path(c.join("2657/2657_4.aou")).unwrap();
    let i = item(&f);
    assert_eq!(i.status, Status::Info, "{}", i.summary);
    assert!(ev(&i, "head acceleration")
        .value
        .to_string()
        .contains("point on 5 H (In GRND Reference): the first H.1 point on the head"));
    assert_eq!(
        num(&i, "peak resultant and 3 ms clip: peak resultant"),
        16.29
    );
    assert_eq!(
        num(&i, "peak resultant and 3 ms clip: time of the peak"),
        324.0
    );
    for n in ["HIC15", "HIC36"] {
        let v = num(
            &i,
            &format!("{n}: {n} (trapezoid over the printed samples)"),
        );
        assert!((v - 6.68).abs() < 0.005, "{n} {v}");
        assert_eq!(num(&i, &format!("{n}: {n} window start")), 318.0);
        assert_eq!(num(&i, &format!("{n}: {n} window end")), 328.0);
        assert!(
            ev(&i, &format!("{n}: {n} window start"))
                .span
                .file
                .is_some(),
            "cited in 2657_4.t21"
        );
    }
    assert!(
        i.summary.contains("computed by atb-audit") && i.summary.contains("2 ms samples"),
        "{}",
        i.summary
    );
    assert!(!i
        .findings
        .iter()
        .any(|x| x.subject == "HIC against ATB's postprocessor"));
}
