//! The report's peak-values table and head-resultant figure.

mod support;
use support::*;

#[test]
fn peak_values_list_every_printed_unit() {
    let Some(c) = corpus() else { return };
    let d = tmp("atb-injury", "2657");
    let out = d.join("r");
    let (code, _, err) = run(&[
        "report",
        c.join("2657/2657_4.aou").to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(code <= 1, "{err}");
    let csv = std::fs::read_to_string(out.join("data/peak-values.csv")).unwrap();
    let units: std::collections::BTreeSet<&str> = csv
        .lines()
        .skip(1)
        .filter_map(|l| l.split(',').next())
        .collect();
    let want: std::collections::BTreeSet<String> = (21..=32).map(|u| u.to_string()).collect();
    assert_eq!(
        units
            .iter()
            .map(|s| s.to_string())
            .collect::<std::collections::BTreeSet<_>>(),
        want,
        "{csv}"
    );
    // The head resultant: 16.29 G at 324 ms, from 2657_4.t21.
    let head = csv
        .lines()
        .find(|l| l.starts_with("21,") && l.contains("point on 5 H (In GRND Reference): Res"))
        .unwrap();
    assert!(
        head.contains(",16.29,16.29,324,\"2657_4.t21, line "),
        "{head}"
    );
    // The lumbar shear: joint P, 106.7 lb at 506 ms.
    let p = csv
        .lines()
        .find(|l| l.starts_with("27,") && l.contains("P on CT in LT: Force X"))
        .unwrap();
    assert!(p.contains(",106.7,106.7,506,"), "{p}");
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(html.contains("<h2>Peak values of every printed channel</h2>"));
    assert!(html.contains("id=\"fig-head-resultant\""));
    assert!(out.join("figures/head-resultant.svg").exists());
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(md.contains("## Peak values of every printed channel"));
}
