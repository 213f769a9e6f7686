//! Counterfactual decks: only the named cards change, and each deck reads
//! back to the values asked for.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use std::path::PathBuf;

use atb_rerun::counterfactual::{severity, Request};

use atb_testkit::{corpus, repo};

fn tmp(name: &str) -> PathBuf {
    let d = atb_testkit::tmp("atb-rerun", name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

const G: f64 = 386.088;
const IN_S_PER_MPH: f64 = 17.6;

fn table1() -> Request {
    Request {
        ks_lb_in: vec![50.0, 100.0, 150.0, 200.0, 250.0, 500.0, 1000.0],
        dvs_mph: vec![2.0, 4.0, 6.0, 8.0, 10.0],
        rate_terms_off: true,
        ..Request::default()
    }
}

/// The label of each line of a `.LIN` (continuation lines take the card of
/// the line before).
fn labelled(text: &str) -> Vec<(String, String)> {
    let mut card = String::new();
    text.lines()
        .map(|l| {
            if let Some(i) = l.find("CARD ") {
                card = l[i + 5..].trim().to_string();
            }
            (card.clone(), l.to_string())
        })
        .collect()
}

#[test]
fn the_sled_table1_grid_changes_only_the_named_cards() {
    let Some(c) = corpus() else { return };
    let file = atb_aou::read_path(c.join("sled/sledout.aou")).unwrap();
    let dir = tmp("sled-table1");
    let t = atb_checks::Thresholds::default();
    let m = atb_rerun::write_decks(
        &file,
        "sledout.aou",
        &table1(),
        atb_deck::DeckFormat::Lin,
        &t,
        &dir,
        false,
    )
    .unwrap();
    assert_eq!(m.runs.len(), 35);
    assert_eq!(m.seat_back_contacts.len(), 3, "{:?}", m.seat_back_contacts);
    let sev = m.severity.as_ref().unwrap();
    assert!((sev.dv - 308.8704).abs() < 1e-3, "{sev:?}");
    let original = std::fs::read_to_string(dir.join(&m.original)).unwrap();
    let orig_lines = labelled(&original);
    for run in &m.runs {
        let text = std::fs::read_to_string(dir.join(&run.deck)).unwrap();
        let new_lines = labelled(&text);
        let diff = similar::TextDiff::from_lines(&original, &text);
        let (mut removed, mut added) = (Vec::new(), Vec::new());
        for op in diff.ops() {
            for ch in diff.iter_changes(op) {
                let k = ch.old_index().or(ch.new_index()).unwrap();
                match ch.tag() {
                    similar::ChangeTag::Delete => removed.push(orig_lines[k].clone()),
                    similar::ChangeTag::Insert => {
                        added.push(new_lines[ch.new_index().unwrap()].clone())
                    }
                    similar::ChangeTag::Equal => {}
                }
            }
        }
        // Removed: the pulse and the three seat-back contacts (plane 2).
        for (card, line) in &removed {
            let ok = card == "C.3" || (card == "F.1.b" && line.trim_start().starts_with("2 "));
            assert!(ok, "{}: removed {card}: {line}", run.name);
        }
        assert_eq!(
            removed.iter().filter(|(c, _)| c == "F.1.b").count(),
            3,
            "{}",
            run.name
        );
        // Added: their replacements and the new function's E cards.
        for (card, line) in &added {
            let ok = card == "C.3"
                || card.starts_with("E.")
                || (card == "F.1.b" && line.trim_start().starts_with("2 "));
            assert!(ok, "{}: added {card}: {line}", run.name);
        }
        assert_eq!(
            added.iter().filter(|(c, _)| c.starts_with("E.")).count(),
            4,
            "{}",
            run.name
        );
        // It reads back to what was asked.
        let d = atb_deck::read(text.as_bytes(), &run.deck).unwrap();
        assert!(d.unparsed.is_empty());
        let k = run.k_lb_in.unwrap();
        for pc in d.plane_contacts.iter().filter(|p| p.plane == 2) {
            let f1 = d.function(pc.functions[0]).unwrap();
            let atb_model::FunctionPart::Table { points, .. } = &f1.parts[0] else {
                panic!("{f1:?}")
            };
            let last = points.last().unwrap();
            assert_eq!(last[0], 4.0, "the range of function 13 (to 4 in)");
            assert!(
                (last[1] / last[0] - k).abs() < 1e-9,
                "{}: slope {}",
                run.name,
                last[1] / last[0]
            );
            assert!(
                pc.functions[1..4].iter().all(|s| *s >= 0),
                "{}: {:?}",
                run.name,
                pc.functions
            );
        }
        // The other contacts keep their laws.
        for (a, b) in d
            .plane_contacts
            .iter()
            .zip(&file.plane_contacts)
            .filter(|(a, _)| a.plane != 2)
        {
            assert_eq!(a.functions, b.functions);
        }
        let v = &d.vehicles[0];
        let acc: Vec<f64> = v.pulse.iter().map(|r| r.acc_g).collect();
        let end = v.params.adt * (acc.len() - 1) as f64;
        let dv = G * atb_checks::checks::pulse_delta_v::atb_integral(
            &acc,
            v.params.at0,
            v.params.adt,
            end,
        );
        let want = run.dv_mph.unwrap() * IN_S_PER_MPH;
        assert!(
            (dv - want).abs() / want < 1e-4,
            "{}: Δv {dv} in/s, want {want}",
            run.name
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_single_backrest_keeps_the_pulse_and_the_rate_terms() {
    let file = atb_aou::read_path(repo().join("fixtures/rear-impact-demo.aou")).unwrap();
    let dir = tmp("demo-100");
    let t = atb_checks::Thresholds::default();
    let req = Request {
        backrest_lb_in: Some(100.0),
        ..Request::default()
    };
    let m = atb_rerun::write_decks(
        &file,
        "rear-impact-demo.aou",
        &req,
        atb_deck::DeckFormat::Lin,
        &t,
        &dir,
        false,
    )
    .unwrap();
    assert_eq!(m.runs.len(), 1);
    let run = &m.runs[0];
    assert_eq!(run.name, "k100");
    // Three seat-back contacts (LT, CT, UT) get function 22; one new function.
    let slots: Vec<_> = run
        .changes
        .iter()
        .filter(|c| c.field == "slot 1 (F1)")
        .collect();
    assert_eq!(slots.len(), 3);
    assert!(slots.iter().all(|c| c.old == "1" && c.new == "22"));
    assert_eq!(run.changes.len(), 4, "{:#?}", run.changes);
    let d = atb_deck::read_path(dir.join(&run.deck)).unwrap();
    let back = d
        .plane_contacts
        .iter()
        .filter(|p| p.plane == 2)
        .collect::<Vec<_>>();
    assert!(
        back.iter().all(|p| p.functions == [22, -20, -21, 0, 14]),
        "{back:?}"
    );
    assert_eq!(d.function(22).unwrap().eval(2.0), 200.0);
    // The demo's manifest names the case's own stiffnesses.
    assert!(
        m.backrest_lb_in.measured.unwrap() > 49.0 && m.backrest_lb_in.measured.unwrap() < 51.0,
        "{:?}",
        m.backrest_lb_in
    );
    // A second write into the same directory needs force.
    let again = atb_rerun::write_decks(
        &file,
        "rear-impact-demo.aou",
        &req,
        atb_deck::DeckFormat::Lin,
        &t,
        &dir,
        false,
    );
    assert!(again.unwrap_err().to_string().contains("--force"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn severity_is_scaled_where_each_kind_of_case_carries_it() {
    let t = atb_checks::Thresholds::default();
    // A braking car into a pedestrian: the spline vehicle's initial speed.
    let car = atb_aou::read_path(repo().join("fixtures/pedestrian-moving-vehicle.aou")).unwrap();
    let s = severity(&car).unwrap();
    assert_eq!(s.kind, atb_checks::case_kind::DeliveryKind::MovingVehicle);
    let (base, _) = atb_deck::echo::writable(&car.cards, &Default::default());
    let req = Request {
        dvs_mph: vec![s.dv_mph / 2.0],
        ..Request::default()
    };
    let p = &atb_rerun::counterfactual::points(&car, &base, &req, &t).unwrap()[0];
    assert!((p.scale - 0.5).abs() < 1e-12);
    let v0 = base.vehicles[0].spline.as_ref().unwrap().initial_velocity;
    let v1 = p.cards.vehicles[0]
        .spline
        .as_ref()
        .unwrap()
        .initial_velocity;
    assert!(
        (v1[0] - v0[0] / 2.0).abs() < 1e-4 * v0[0].abs(),
        "{v0:?} → {v1:?}"
    );
    // A car built of segments: its G.2 velocities.
    let seg = atb_aou::read_path(repo().join("fixtures/struck-by-segment-car.aou")).unwrap();
    let s = severity(&seg).unwrap();
    assert_eq!(s.kind, atb_checks::case_kind::DeliveryKind::MovingBody);
    let (base, _) = atb_deck::echo::writable(&seg.cards, &Default::default());
    let req = Request {
        dvs_mph: vec![s.dv_mph * 2.0],
        ..Request::default()
    };
    let p = &atb_rerun::counterfactual::points(&seg, &base, &req, &t).unwrap()[0];
    assert!(
        p.changes.iter().all(|c| c.card.starts_with("G.")),
        "{:#?}",
        p.changes
    );
    assert!(!p.changes.is_empty());
    // A fall has no Δv to scale.
    if let Some(c) = corpus() {
        let fall = atb_aou::read_path(c.join("2657/2657_4.aou")).unwrap();
        let e = severity(&fall).unwrap_err().to_string();
        assert!(e.contains("fall"), "{e}");
    }
}
