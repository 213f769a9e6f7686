//! Each check on small synthetic models: our minimal fixture, edited in
//! memory to provoke one finding at a time.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use std::path::PathBuf;

use atb_checks::{audit, Checklist, Options, Status, Thresholds};

fn minimal_text() -> String {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/minimal.aou");
    std::fs::read_to_string(p).unwrap()
}

fn audit_text(text: &str, t: Thresholds) -> Checklist {
    let file = atb_aou::read(text.as_bytes()).unwrap();
    audit(
        &file,
        &Options {
            thresholds: t,
            ..Options::default()
        },
    )
}

fn status(list: &Checklist, id: &str) -> Status {
    list.item(id).unwrap().status
}

#[test]
fn unedited_minimal() {
    let l = audit_text(&minimal_text(), Thresholds::default());
    assert_eq!(status(&l, "subject.summary"), Status::Info);
    assert!(
        l.item("subject.summary")
            .unwrap()
            .summary
            .contains("1 body, none the standard 15-segment human: object of 3 segments (LT, CT, UT) 92.75 LB."),
        "{}",
        l.item("subject.summary").unwrap().summary
    );
    assert_eq!(status(&l, "pulse.delta_v"), Status::Pass);
    assert!(l
        .item("pulse.delta_v")
        .unwrap()
        .summary
        .contains("77.22 IN./SEC."));
    // Table 13: slopes 50, 112.5, 300, 800, 3000 lb/in; in the first 2 in the
    // largest is 800 → warn on the seat back and the cushion.
    let st = l.item("contact.stiffness").unwrap();
    assert_eq!(st.status, Status::Warn);
    assert!(
        st.findings[0]
            .summary
            .contains("largest tangent stiffness 800 lb/in"),
        "{}",
        st.findings[0].summary
    );
    // Plane 2 has F2 but no F3: the law is evaluated, the rate term is absent,
    // and F1 alone has a secant stiffness of 1000/2 = 500 lb/in at 2 in (warn).
    let cl = l.item("contact.combined_law").unwrap();
    assert_eq!(cl.status, Status::Warn, "{}", cl.summary);
    assert!(
        cl.findings[0]
            .summary
            .contains("quasi-static 1000 LB., peak over rates 1000 LB."),
        "{}",
        cl.findings[0].summary
    );
    assert_eq!(
        status(&l, "function.rate_factor_shape"),
        Status::NotApplicable
    );
    let fp = l.item("function.example_fingerprint").unwrap();
    let f20 = fp
        .findings
        .iter()
        .find(|f| f.subject.starts_with("function 20 "))
        .unwrap();
    assert!(
        f20.summary.contains("0.5556×"),
        "a 500 lb/in polynomial is the example's 900 scaled: {}",
        f20.summary
    );
    assert_eq!(status(&l, "function.title_value"), Status::Pass);
    assert_eq!(status(&l, "integration.convergence"), Status::Pass);
    assert_eq!(status(&l, "run.completed"), Status::Pass);
    assert_eq!(status(&l, "geometry.planes"), Status::Pass);
    assert_eq!(status(&l, "joint.lumbar_shear"), Status::NotApplicable);
    assert!(l
        .item("joint.lumbar_shear")
        .unwrap()
        .summary
        .contains("`     1  0  1`"));
}

#[test]
fn printed_velocity_that_does_not_follow_from_the_table_fails() {
    let t = minimal_text().replace("     -77.2176", "     -79.2176");
    let l = audit_text(&t, Thresholds::default());
    assert_eq!(status(&l, "pulse.delta_v"), Status::Fail);
}

#[test]
fn title_contradicting_value_warns() {
    let t = minimal_text().replace("FRICTION MU=0.3     ", "FRICTION MU=0.5     ");
    let l = audit_text(&t, Thresholds::default());
    let i = l.item("function.title_value").unwrap();
    assert_eq!(i.status, Status::Warn);
    assert!(
        i.summary.contains("MU=0.5 but the constant is 0.3"),
        "{}",
        i.summary
    );
}

#[test]
fn convergence_threshold() {
    let t = Thresholds {
        convergence_warn: 0,
        ..Thresholds::default()
    };
    assert_eq!(
        status(&audit_text(&minimal_text(), t), "integration.convergence"),
        Status::Warn
    );
}

#[test]
fn truncated_run_fails_run_completed() {
    let text = minimal_text();
    let cut = text.find("1 Elapsed CPU Time").unwrap();
    let l = audit_text(&text[..cut], Thresholds::default());
    assert_eq!(status(&l, "run.completed"), Status::Fail);
}

#[test]
fn duplicate_collinear_and_reversed_planes() {
    // Plane 2 given plane 1's points: duplicates.
    let dup = minimal_text()
        .replace(
            "  Point 1        1.0000      9.0000    -49.0000",
            "  Point 1       10.0000      8.0000    -10.0000",
        )
        .replace(
            "  Point 2       10.0000      9.0000    -10.0000",
            "  Point 2       28.0000      8.0000    -12.0000",
        )
        .replace(
            "  Point 3        1.0000     -9.0000    -49.0000",
            "  Point 3       10.0000     -8.0000    -10.0000",
        );
    // Used by different segments (LT on plane 1, UT on plane 2): a normal
    // modelling device, reported once as information.
    let l = audit_text(&dup, Thresholds::default());
    let g = l.item("geometry.planes").unwrap();
    assert_eq!(g.status, Status::Pass, "{}", g.summary);
    let grp = g
        .findings
        .iter()
        .find(|f| f.subject == "identical planes 1, 2")
        .unwrap();
    assert_eq!(grp.status, Status::Info);
    assert!(
        grp.summary.contains("each one plane only"),
        "{}",
        grp.summary
    );
    // The same segment (LT) on both identical planes: its force counts twice.
    let both = dup.replace("0      2-  4          3- -3", "0      2-  4          1-  1");
    let l = audit_text(&both, Thresholds::default());
    let g = l.item("geometry.planes").unwrap();
    assert_eq!(g.status, Status::Fail, "{}", g.summary);
    assert!(
        g.summary.contains("segment 1 LT contacts planes [1, 2]"),
        "{}",
        g.summary
    );
    // Plane 1 with P2 and P3 swapped: its normal points down, away from LT.
    let rev = minimal_text()
        .replacen(
            "  Point 2       28.0000      8.0000    -12.0000",
            "  Point 2       10.0000     -8.0000    -10.0000",
            1,
        )
        .replacen(
            "  Point 3       10.0000     -8.0000    -10.0000",
            "  Point 3       28.0000      8.0000    -12.0000",
            1,
        );
    let l = audit_text(&rev, Thresholds::default());
    let g = l.item("geometry.planes").unwrap();
    assert!(
        g.summary
            .contains("the normal points away from segment 1 LT"),
        "{}",
        g.summary
    );
    // Collinear points.
    let col = minimal_text().replacen(
        "  Point 3       10.0000     -8.0000    -10.0000",
        "  Point 3       19.0000      8.0000    -11.0000",
        1,
    );
    let l = audit_text(&col, Thresholds::default());
    assert!(l
        .item("geometry.planes")
        .unwrap()
        .summary
        .contains("collinear"));
}

#[test]
fn stiffness_limits_and_exempt_surfaces() {
    let strict = Thresholds {
        stiffness_fail_lb_in: 700.0,
        ..Thresholds::default()
    };
    assert_eq!(
        status(&audit_text(&minimal_text(), strict), "contact.stiffness"),
        Status::Fail
    );
    let lax = Thresholds {
        checked_surfaces: vec![],
        ..Thresholds::default()
    };
    let l = audit_text(&minimal_text(), lax);
    assert!(l
        .item("contact.stiffness")
        .unwrap()
        .findings
        .iter()
        .all(|f| f.status == Status::Info));
}
