//! Issue 3 acceptance: time histories inside the .aou and in .tNN files.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

mod support;

use atb_aou::{SeriesItem, SeriesKind, TimeSeries};
use support::{corpus, corpus_file, fixture};

fn approx(a: f64, b: f64) {
    assert!((a - b).abs() < 1e-9, "{a} != {b}");
}

fn check_2657_t31(s: &TimeSeries) {
    assert_eq!(s.unit, 31);
    assert_eq!(s.kind, SeriesKind::PlaneContact);
    match &s.items[..] {
        [SeriesItem::PlaneContact {
            panel: 2,
            panel_name: a,
            segment: 8,
            segment_name: sa,
            ellipsoid: 8,
            reference: ra,
            ..
        }, SeriesItem::PlaneContact {
            panel: 3,
            panel_name: b,
            segment: 11,
            segment_name: sb,
            ellipsoid: 11,
            reference: rb,
            ..
        }] => {
            assert_eq!(
                (a.as_str(), sa.as_str(), ra.as_str()),
                ("Floor_2", "RF", "RF")
            );
            assert_eq!(
                (b.as_str(), sb.as_str(), rb.as_str()),
                ("Floor_3", "LF", "LF")
            );
        }
        other => panic!("{other:#?}"),
    }
    assert_eq!(s.time_ms.len(), 501);
    assert_eq!(s.time_ms[0], 0.0);
    assert_eq!(*s.time_ms.last().unwrap(), 1000.0);
    assert!(
        s.time_ms
            .windows(2)
            .all(|w| (w[1] - w[0] - 2.0).abs() < 1e-9),
        "every 2 ms"
    );
    let k0 = s.row_at(0.0).unwrap();
    assert_eq!(s.series(0, "Deflection").unwrap()[k0], 0.101);
    assert_eq!(s.series(0, "Normal Force").unwrap()[k0], 101.15);
    assert_eq!(s.series(0, "Friction Force").unwrap()[k0], 5.06);
    assert_eq!(s.series(0, "Resultant Force").unwrap()[k0], 101.27);
    assert_eq!(s.series(0, "Z").unwrap()[k0], -3.42);
    let k96 = s.row_at(96.0).unwrap();
    assert_eq!(s.series(1, "Deflection").unwrap()[k96], 0.058);
    assert_eq!(s.series(1, "Normal Force").unwrap()[k96], 56.60);
    // No contact: negative deflections are kept as printed.
    assert_eq!(s.series(1, "Deflection").unwrap()[k0], -0.157);
    assert_eq!(
        s.series(0, "Deflection").unwrap()[s.row_at(1000.0).unwrap()],
        -0.137
    );
    let c = s.column(0, "Normal Force").unwrap();
    assert_eq!(s.columns[c].unit, "LB.");
    assert_eq!(s.columns[s.column(0, "Deflection").unwrap()].unit, "IN.");
    assert_eq!(s.rows[k0].line, 13);
}

#[test]
fn t31_read_on_its_own() {
    let Some(bytes) = corpus_file("2657/2657_4.t31") else {
        return;
    };
    let (series, warnings) = atb_aou::read_time_histories(&bytes, "2657_4.t31");
    assert!(warnings.is_empty(), "{warnings:#?}");
    assert_eq!(series.len(), 1);
    check_2657_t31(&series[0]);
    assert_eq!(series[0].source.file, "2657_4.t31");
}

#[test]
fn t31_found_through_the_aou() {
    let Some(dir) = corpus() else { return };
    let f = atb_aou::read_path(dir.join("2657/2657_4.aou")).unwrap();
    // The full companion set is beside the .aou: every announced unit read.
    let units: Vec<u32> = f.time_histories.iter().map(|s| s.unit).collect();
    assert_eq!(units, (21..=32).collect::<Vec<_>>());
    assert_eq!(f.companions.len(), 12);
    assert!(f.companions.iter().all(|c| c.found), "{:?}", f.companions);
    assert!(
        !f.diagnostics
            .warnings
            .iter()
            .any(|w| w.contains("not found")),
        "{:#?}",
        f.diagnostics.warnings
    );
    for s in &f.time_histories {
        assert_eq!(s.time_ms.len(), 501, "unit {}", s.unit);
        assert_eq!(s.source.file, format!("2657_4.t{}", s.unit));
    }
    let s = f.series(31).unwrap();
    check_2657_t31(s);
    // Linked to the F.1 cards that asked for the output (NOUT = 1).
    for (i, (plane, seg)) in [(2, 8), (3, 11)].into_iter().enumerate() {
        match &s.items[i] {
            SeriesItem::PlaneContact {
                contact: Some(k), ..
            } => {
                let c = &f.plane_contacts[*k];
                assert_eq!((c.plane, c.contact_segment, c.output), (plane, seg, 1));
                assert!(s
                    .requested_by
                    .iter()
                    .any(|r| r.card == "F.1" && r.span == c.span));
            }
            other => panic!("{other:?}"),
        }
    }
    // Every unit names the card that asked for it: H.1–H.6 for 21–26, the
    // H.9 card for the four joint-force units (P, W, NP, HP on 27–30), the
    // D.8 spring-damper for 32.
    let card_of = |u: u32| {
        let s = f.series(u).unwrap();
        assert!(
            !s.requested_by.is_empty(),
            "unit {u} has no requesting card"
        );
        s.requested_by[0].card.clone()
    };
    for (u, card) in [
        (21, "H.1"),
        (22, "H.2"),
        (23, "H.3"),
        (24, "H.4"),
        (25, "H.5"),
        (26, "H.6"),
        (27, "H.9"),
        (28, "H.9"),
        (29, "H.9"),
        (30, "H.9"),
        (31, "F.1"),
        (32, "D.8"),
    ] {
        assert_eq!(card_of(u), card, "unit {u}");
    }
    let h1 = f.series(21).unwrap();
    let req = f
        .time_history_requests
        .iter()
        .find(|r| r.card == "H.1")
        .unwrap();
    assert_eq!(h1.requested_by[0].span, req.span);
    assert_eq!(req.items, vec![1, 5]);
    // H.9 units link to their joints in order.
    for (u, j) in [(27, 1), (28, 2), (29, 3), (30, 4)] {
        match &f.series(u).unwrap().items[0] {
            SeriesItem::JointForce { joint, .. } => assert_eq!(*joint, Some(j), "unit {u}"),
            other => panic!("{other:?}"),
        }
    }
    // A value from a companion cites that file's line.
    let p = f.series(27).unwrap();
    assert_eq!(
        f.cite(p.rows[0]),
        format!("2657_4.t27, line {}", p.rows[0].line)
    );
}

#[test]
fn sled_embedded_tables() {
    let Some(bytes) = corpus_file("sled/sledout.aou") else {
        return;
    };
    let f = atb_aou::read_named(&bytes, "sledout.aou").unwrap();
    let units: Vec<u32> = f.time_histories.iter().map(|s| s.unit).collect();
    assert_eq!(units, (21..=31).collect::<Vec<_>>());
    let u21 = f.series(21).unwrap();
    assert_eq!(u21.kind, SeriesKind::PointAcceleration);
    assert_eq!(u21.time_ms.len(), 41);
    assert_eq!((u21.time_ms[0], u21.time_ms[40]), (0.0, 80.0));
    match &u21.items[1] {
        SeriesItem::Point {
            segment,
            segment_name,
            frame,
            ..
        } => {
            assert_eq!(
                (*segment, segment_name.as_str(), frame.as_str()),
                (-5, "H", "Accelerometer (1G)")
            );
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(u21.series(1, "Z").unwrap()[0], -1.055);
    assert_eq!(u21.series(2, "Res").unwrap()[40], 0.098);
    let u28 = f.series(28).unwrap();
    assert_eq!(u28.kind, SeriesKind::JointForce);
    match &u28.items[0] {
        SeriesItem::JointForce {
            name,
            on,
            reference,
            joint,
        } => {
            assert_eq!(
                (name.as_str(), on.as_str(), reference.as_str(), *joint),
                ("HP", "H", "H", Some(4))
            );
        }
        other => panic!("{other:?}"),
    }
    approx(u28.series(0, "Force Z").unwrap()[0], -12.6);
    approx(u28.series(0, "Torque Y").unwrap()[1], 0.124);
    assert_eq!(u28.columns[0].unit, "LB.");
    let u27 = f.series(27).unwrap();
    assert_eq!(u27.kind, SeriesKind::JointParameters);
    assert_eq!(u27.series(0, "Flexure").unwrap()[1], 10.2);
    assert_eq!(u27.series(0, "Azimuth").unwrap()[1], -0.498e-6);
    assert_eq!(u27.series(1, "Viscous").unwrap()[1], 0.124);
    let u29 = f.series(29).unwrap();
    assert_eq!(u29.series(0, "CG X").unwrap()[0], 18.183);
    let u31 = f.series(31).unwrap();
    assert_eq!(u31.kind, SeriesKind::HarnessBelt);
    assert_eq!(u31.items.len(), 4);
    assert_eq!(u31.series(3, "Force").unwrap()[40], 3.77);
    assert_eq!(u31.series(0, "Strain").unwrap()[1], 0.000023);
    assert!(f
        .time_histories
        .iter()
        .all(|s| s.source.file == "sledout.aou" && s.time_ms.len() == 41));
    assert!(
        f.diagnostics.warnings.is_empty(),
        "{:#?}",
        f.diagnostics.warnings
    );
}

#[test]
fn three_pages_join_and_a_contact_without_contact() {
    let (series, warnings) = atb_aou::read_time_histories(
        &fixture("three-page-contacts.t31"),
        "three-page-contacts.t31",
    );
    assert!(warnings.is_empty(), "{warnings:#?}");
    let s = &series[0];
    assert_eq!(s.pages.len(), 3);
    assert_eq!(s.time_ms.len(), 21);
    assert_eq!(s.time_ms[20], 40.0);
    assert_eq!(s.series(0, "Deflection").unwrap()[10], 0.2);
    assert_eq!(s.series(0, "Normal Force").unwrap()[10], 20.0);
    assert!(s
        .series(1, "Normal Force")
        .unwrap()
        .iter()
        .all(|v| *v == 0.0));
    assert_eq!(s.series(1, "Deflection").unwrap()[20], -0.52);
    match &s.items[1] {
        SeriesItem::PlaneContact {
            panel_name,
            reference,
            ..
        } => {
            assert_eq!(
                (panel_name.as_str(), reference.as_str()),
                ("BACK PANEL", "UT")
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn truncated_last_row_keeps_earlier_rows() {
    let (series, warnings) =
        atb_aou::read_time_histories(&fixture("truncated-row.t31"), "truncated-row.t31");
    let s = &series[0];
    assert_eq!(s.time_ms.len(), 20);
    assert_eq!(*s.time_ms.last().unwrap(), 38.0);
    assert_eq!(warnings.len(), 1);
    assert!(
        warnings[0].message.contains("row not read"),
        "{:?}",
        warnings[0]
    );
    assert_eq!(warnings[0].span.line, 57);
}

#[test]
fn time_going_backwards_is_a_diagnostic() {
    let text = String::from_utf8(fixture("three-page-contacts.t31")).unwrap();
    let swapped = text.replacen("    4.000    0.040", "    1.000    0.040", 1);
    let (_, warnings) = atb_aou::read_time_histories(swapped.as_bytes(), "x.t31");
    assert!(
        warnings
            .iter()
            .any(|w| w.message.contains("goes back from")),
        "{warnings:#?}"
    );
}
