//! Every kind of real case: what the model is, how the crash is delivered,
//! and no noise — on the corpus and on our synthetic cases of the kinds the
//! corpus lacks (a car built of segments, a moving vehicle into a pedestrian).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use std::collections::BTreeMap;
mod support;
use support::{all_aou, corpus, fixture};

use atb_aou::AouFile;
use atb_checks::{audit, Checklist, Evidence, Finding, Options, Status, Value};

fn read(p: &std::path::Path) -> (AouFile, Checklist) {
    let file = atb_aou::read_path(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let list = audit(
        &file,
        &Options {
            file_name: p.display().to_string(),
            ..Options::default()
        },
    );
    (file, list)
}

fn num(ev: &[Evidence], label: &str) -> f64 {
    match ev.iter().find(|e| e.label == label).map(|e| &e.value) {
        Some(Value::Number(x)) => *x,
        _ => panic!(
            "no number {label:?} in {:#?}",
            ev.iter().map(|e| &e.label).collect::<Vec<_>>()
        ),
    }
}

fn finding<'a>(list: &'a Checklist, id: &str, subject_starts: &str) -> &'a Finding {
    list.item(id)
        .unwrap()
        .findings
        .iter()
        .find(|f| f.subject.starts_with(subject_starts))
        .unwrap_or_else(|| panic!("{id}: no finding {subject_starts:?}"))
}

#[test]
fn fall_2657_with_its_companions() {
    let Some(c) = corpus() else { return };
    let (f, list) = read(&c.join("2657/2657_4.aou"));
    // How the crash is delivered: a fall; the vehicle only gives the walking speed.
    let dv = list.item("pulse.delta_v").unwrap();
    assert_eq!(dv.status, Status::Info);
    assert!(
        dv.summary.starts_with("a fall: the subject starts with 24 IN./SEC. (2 ft/s, 1.36 mph), walking pace: the primary vehicle's (G.1 I3 = 0)"),
        "{}",
        dv.summary
    );
    assert!(
        dv.summary
            .contains("carries no contact (the planes are on the ground segment, 17)"),
        "{}",
        dv.summary
    );
    // The subject: 15 segments, 180.0 lb against the stated 180 lb.
    let s = list.item("subject.summary").unwrap();
    assert_eq!(s.status, Status::Pass);
    let subj = finding(&list, "subject.summary", "subject occupant 1");
    assert!((num(&subj.evidence, "weight of the 15 standard segments") - 180.0).abs() < 0.01);
    assert_eq!(num(&subj.evidence, "stated weight"), 180.0);
    assert_eq!(f.bodies.list.len(), 1);
    // Lumbar shear from unit 27 (×100): 106.7 lb at 506 ms in the LT frame.
    let ls = list.item("joint.lumbar_shear").unwrap();
    assert!((num(&ls.evidence, "peak A-P (x) joint force") - 106.7).abs() < 1e-9);
    assert_eq!(num(&ls.evidence, "time of the peak"), 506.0);
    assert!(
        ls.summary.contains("106.7 LB. at 506 ms in the LT frame"),
        "{}",
        ls.summary
    );
    // The start: the right foot 0.101 in inside Floor_2 (101.15 lb, then
    // 11.52 lb at 2 ms), the left 0.157 in above Floor_3: a drop onto one foot.
    let ic = list.item("geometry.initial_contact").unwrap();
    assert_eq!(ic.status, Status::Warn);
    let eq = finding(&list, "geometry.initial_contact", "equilibrium at t = 0");
    assert!(
        eq.summary
            .contains("RF Floor_2 (101.15 → 11.52 LB. in 2 ms)")
            && eq.summary.contains("LF is 0.157 IN. above Floor_3")
            && eq.summary.contains("a drop onto one foot"),
        "{}",
        eq.summary
    );
    let rf = finding(
        &list,
        "geometry.initial_contact",
        "plane 2 Floor_2 vs segment 8 RF",
    );
    assert_eq!(num(&rf.evidence, "printed deflection, first row"), 0.101);
    assert_eq!(num(&rf.evidence, "printed normal force, first row"), 101.15);
    assert_eq!(num(&rf.evidence, "printed normal force, second row"), 11.52);
    // Both rows cited from 2657_4.t31 (lines 13 and 14).
    let e = rf
        .evidence
        .iter()
        .find(|e| e.label == "printed deflection, first row")
        .unwrap();
    assert_eq!(f.cite(e.span), "2657_4.t31, line 13");
    let e = rf
        .evidence
        .iter()
        .find(|e| e.label == "printed normal force, second row")
        .unwrap();
    assert_eq!(f.cite(e.span), "2657_4.t31, line 14");
    // Our deflection formula on the initial geometry agrees with ATB's print.
    let g = num(
        &rf.evidence,
        "deflection at t = 0 from the initial geometry, √(nᵀMn) − n·(c − P1)",
    );
    assert!((g - 0.101).abs() < 0.0006, "{g}");
    let lf = eq
        .evidence
        .iter()
        .find(|e| {
            e.label
                .contains("Floor_3 vs segment 11 LF: printed deflection")
        })
        .unwrap();
    assert_eq!(lf.value, Value::Number(-0.157));
    assert_eq!(f.cite(lf.span), "2657_4.t31, line 13");
    // F_UNITY = 1 is constant 0, used by no card: information.
    let f2 = finding(&list, "function.title_value", "function 2 ");
    assert_eq!(f2.status, Status::Info);
    assert!(
        f2.summary
            .contains("no contact, belt or applied-force card names function 2"),
        "{}",
        f2.summary
    );
    // The rating over the samples it compares.
    let rc = finding(&list, "reconstruct.contact_force", "panel 2 Floor_2 vs RF");
    assert!(
        rc.summary
            .contains("ISO/TS 18571 0.858 (good) over 203 samples"),
        "{}",
        rc.summary
    );
    let rc = finding(&list, "reconstruct.contact_force", "panel 3 Floor_3 vs LF");
    assert!(
        rc.summary
            .contains("ISO/TS 18571 0.806 (good) over 335 samples"),
        "{}",
        rc.summary
    );
}

#[test]
fn three_bodies_2589() {
    let Some(c) = corpus() else { return };
    let (f, list) = read(&c.join("2589/2589_10.aou"));
    let names: Vec<(&str, String, f64)> = f
        .bodies
        .list
        .iter()
        .map(|b| (b.name.as_str(), b.segment_range(), b.weight))
        .collect();
    assert_eq!(names.len(), 3);
    assert_eq!((names[0].0, names[0].1.as_str()), ("BAG", "segment 1"));
    assert!((names[0].2 - 27.5).abs() < 1e-9);
    assert_eq!(
        (names[1].0, names[1].1.as_str()),
        ("occupant 1", "segments 2–16")
    );
    assert!((names[1].2 - 144.0).abs() < 0.005);
    assert_eq!(
        (names[2].0, names[2].1.as_str()),
        ("occupant 2", "segments 17–31")
    );
    assert!((names[2].2 - 117.35).abs() < 0.005);
    assert_eq!(
        f.bodies.subject,
        Some(1),
        "occupant 1 fits the stated 144 lb"
    );
    assert_eq!(list.item("subject.summary").unwrap().status, Status::Pass);
    let f2 = finding(&list, "function.title_value", "function 2 ");
    assert_eq!(f2.status, Status::Info);
    assert!(f2.summary.contains("names function 2"), "{}", f2.summary);
}

#[test]
fn attached_segments_2496() {
    let Some(c) = corpus() else { return };
    let (f, list) = read(&c.join("2496/2496_2.aou"));
    let b = f.bodies.subject().unwrap();
    let h = b.human.as_ref().unwrap();
    assert!((h.weight - 170.0).abs() < 0.005);
    assert_eq!(h.attached, vec![16, 17]);
    let subj = finding(&list, "subject.summary", "subject ");
    assert_eq!(subj.status, Status::Pass);
    let body = finding(&list, "subject.summary", "body 1 ");
    assert!(
        body.summary.contains("segments 16 RG (12 LB.), 17 LG (0.12 LB.) are jointed to the human and not counted in its weight"),
        "{}",
        body.summary
    );
}

#[test]
fn sled_deceleration_table() {
    let Some(c) = corpus() else { return };
    let (_, list) = read(&c.join("sled/sledout.aou"));
    let dv = list.item("pulse.delta_v").unwrap();
    assert!(
        dv.summary
            .starts_with("vehicle deceleration table: Δv 308.87 IN./SEC. = 17.55 mph"),
        "{}",
        dv.summary
    );
    let gp = list.item("geometry.planes").unwrap();
    let groups: Vec<&Finding> = gp
        .findings
        .iter()
        .filter(|f| f.subject.starts_with("identical"))
        .collect();
    assert_eq!(groups.len(), 1);
    assert_eq!(groups[0].subject, "identical planes 2, 6");
    assert_eq!(groups[0].status, Status::Info, "no segment contacts both");
}

#[test]
fn restart_2638() {
    let Some(c) = corpus() else { return };
    let (f, list) = read(&c.join("2638/2638_135_Restart_2a.aou"));
    let v: Vec<(i64, &str)> = f
        .vehicle_segments
        .vehicles
        .iter()
        .map(|v| (v.segment, v.name.as_str()))
        .collect();
    assert_eq!(v, vec![(16, "VEH1"), (17, "VEH")]);
    assert_eq!(f.vehicle_segments.ground, 18);
    assert_eq!(f.vehicle_paths.len(), 2);
    assert_eq!(f.vehicle_paths[0].names, vec!["VEH1", "GRND", "GRND"]);
    // The subject starts with the rotating restart frame's velocity.
    let dv = list.item("pulse.delta_v").unwrap();
    assert!(
        dv.summary
            .starts_with("a fall: the subject starts with 187.66 IN./SEC."),
        "{}",
        dv.summary
    );
    // The frames we compute reproduce ATB's chained positions.
    let frames = f.initial_frames();
    assert!(
        frames.chain_residual.values().all(|r| *r < 2e-3),
        "{:?}",
        frames.chain_residual
    );
}

/// Our reading of the G-card angles rebuilds every position ATB printed
/// through the joints, in every corpus file and in the synthetic cases whose
/// positions our fixture tool computes through the joints (the demo and the
/// minimal fixture are placed by hand).
#[test]
fn frames_reproduce_the_printed_chain() {
    for p in all_aou().into_iter().filter(|p| {
        let n = p.file_name().unwrap().to_string_lossy();
        n != "rear-impact-demo.aou" && n != "minimal.aou"
    }) {
        let f = atb_aou::read_path(&p).unwrap();
        let fr = f.initial_frames();
        for (seg, r) in &fr.chain_residual {
            assert!(*r < 2e-3, "{}: segment {seg} off by {r}", p.display());
        }
    }
}

#[test]
fn car_built_of_segments() {
    let (f, list) = read(&fixture("struck-by-segment-car.aou"));
    // The overflowed B.2 row keeps its segment and readable fields.
    assert_eq!(f.segments.len(), 20);
    let cg = &f.segments[0];
    assert_eq!((cg.index, cg.symbol.as_str(), cg.weight), (1, "CG", 3114.0));
    assert_eq!(cg.moments[0], 5700.0);
    assert!(cg.moments[1].is_nan() && cg.moments[2].is_nan());
    assert_eq!(cg.semiaxes, [90.0, 34.0, 24.0]);
    let np: Vec<(&str, u32, Option<u32>)> = cg
        .not_printed
        .iter()
        .map(|n| (n.field.as_str(), n.span.line, n.span.column))
        .collect();
    assert_eq!(
        np,
        vec![
            ("moments[1]", cg.span.line, Some(34)),
            ("moments[2]", cg.span.line, Some(43))
        ]
    );
    // Numbering never shifts: segment 6 is LT, joint 19 LE joins 19 to 20.
    assert_eq!(f.segment(6).unwrap().symbol, "LT");
    let le = f.joint(19).unwrap();
    assert_eq!((le.symbol.as_str(), le.parent, le.child), ("LE", 19, 20));
    assert!(
        !f.diagnostics
            .warnings
            .iter()
            .any(|w| w.contains("neither a body segment") || w.contains("outside")),
        "{:#?}",
        f.diagnostics.warnings
    );
    // Two bodies: the car (3 234 lb) and the 260.02 lb subject.
    assert_eq!(f.bodies.list.len(), 2);
    assert_eq!(
        f.bodies.list[0].name,
        "vehicle built of segments (CG and 4 wheels)"
    );
    assert_eq!(f.bodies.subject, Some(1));
    let subj = finding(&list, "subject.summary", "subject occupant 1");
    assert_eq!(subj.status, Status::Pass);
    assert!((num(&subj.evidence, "weight of the 15 standard segments") - 260.02).abs() < 1e-9);
    // Delivered by the car's own velocity.
    let dv = list.item("pulse.delta_v").unwrap();
    assert!(dv.summary.starts_with("a moving body: vehicle built of segments (CG and 4 wheels) (segments 1–5) starts at 528 IN./SEC. = 30.00 mph"), "{}", dv.summary);
    // Sections FORMAT.md names without a layout: kept as typed rows.
    assert!(f.unparsed.is_empty(), "{:#?}", f.unparsed);
    let kinds: Vec<atb_aou::BlockKind> = f.blocks.iter().map(|b| b.kind).collect();
    assert_eq!(
        kinds,
        vec![
            atb_aou::BlockKind::SlipJointUnlock,
            atb_aou::BlockKind::AppliedForces
        ]
    );
    assert_eq!(f.slip_joints.len(), 4);
    assert_eq!(f.slip_joints[0].symbol, "FRP");
    assert_eq!(f.slip_joints[0].values, vec![2000.0, 2000.0]);
    assert_eq!(
        (f.applied_forces[0].segment, f.applied_forces[0].function),
        (1, 8)
    );
    assert_eq!(f.run_harness_play.len(), 1);
    assert_eq!(f.run_harness_play[0].time_ms, 12.0);
    assert_eq!(f.run_harness_play[0].nl, vec![1, 2, 3, 4]);
    assert_eq!(f.initial_conditions.i3, Some(1));
    assert_eq!(
        f.initial_conditions.notes.first().map(|n| n.kind),
        Some(atb_aou::model::g::NoteKind::VelocityRule)
    );
    // No rod model for a struck pedestrian.
    assert!(atb_checks::case_model::rod_model_fit(
        &f,
        &Default::default(),
        &atb_checks::units::Conv::new(&f.header.units)
    )
    .is_err());
}

#[test]
fn moving_vehicle_into_a_pedestrian() {
    let (f, list) = read(&fixture("pedestrian-moving-vehicle.aou"));
    let dv = list.item("pulse.delta_v").unwrap();
    assert_eq!(
        dv.status,
        Status::Warn,
        "the vehicle reverses within the run"
    );
    assert!(
        dv.summary
            .starts_with("a moving vehicle: starts at 264 IN./SEC. = 15.00 mph"),
        "{}",
        dv.summary
    );
    assert!(
        dv.summary
            .contains("at first contact (Bumper vs RLL, 14 ms)"),
        "{}",
        dv.summary
    );
    assert!(
        dv.summary.contains("it stops and reverses within the run"),
        "{}",
        dv.summary
    );
    let v = finding(&list, "pulse.delta_v", "vehicle 1 ");
    assert_eq!(num(&v.evidence, "vehicle speed at t = 0"), 264.0);
    assert!(
        (num(&v.evidence, "vehicle speed at first contact") - (264.0 - 386.088 * 0.014)).abs()
            < 1e-3
    );
    // The run is 2 s; the printed history runs to 5 s: nothing after 2 s used.
    assert!(
        v.summary
            .contains("rows after the run's 2000 ms are not used"),
        "{}",
        v.summary
    );
    // The hood never touches the head.
    let head = finding(&list, "reconstruct.contact_force", "panel 3 Hood vs H");
    assert_eq!(head.status, Status::NotApplicable);
    assert!(
        head.summary.contains("closest approach 0.42 IN. at 96 ms"),
        "{}",
        head.summary
    );
    let st = finding(&list, "contact.stiffness", "plane 3 Hood vs segment 5 H");
    assert_eq!(st.status, Status::NotApplicable);
    // The bumper faces the pedestrian once the vehicle's initial position is used.
    let b = finding(&list, "geometry.planes", "plane 2 Bumper");
    assert!(b.status <= Status::Pass, "{}", b.summary);
    assert!(!list
        .item("geometry.planes")
        .unwrap()
        .summary
        .contains("points away"));
    let _ = f;
}

/// The evidence rows of a vehicle pulse or history, with their times (ms).
fn vehicle_rows(f: &AouFile) -> BTreeMap<u32, f64> {
    let mut m = BTreeMap::new();
    for v in &f.vehicles {
        for r in &v.pulse {
            m.insert(r.span.line, r.time_ms);
        }
        for r in v.linear_history.iter().chain(&v.angular_history) {
            m.insert(r.span.line, r.time_ms);
        }
    }
    m
}

/// For every checklist of every file: no pass over zero samples, every
/// table summary at most 200 characters, no Δv evidence from rows after
/// NSTEPS·DT, and every body of the reader in the subject check.
#[test]
fn no_noise_anywhere() {
    for p in all_aou() {
        let (f, list) = read(&p);
        let name = p.display().to_string();
        for item in &list.items {
            assert!(
                item.summary.chars().count() <= 200,
                "{name}: {} summary has {} chars",
                item.id,
                item.summary.chars().count()
            );
            let mut statuses: Vec<(Status, &[Evidence], &str)> =
                vec![(item.status, &item.evidence, &item.summary)];
            statuses.extend(
                item.findings
                    .iter()
                    .map(|x| (x.status, x.evidence.as_slice(), x.summary.as_str())),
            );
            for (s, ev, summary) in statuses {
                if s != Status::Pass {
                    continue;
                }
                assert!(
                    !summary.contains("over 0 samples"),
                    "{name}: {}: {summary}",
                    item.id
                );
                for e in ev.iter().filter(|e| e.label.contains("sample")) {
                    assert_ne!(
                        e.value,
                        Value::Number(0.0),
                        "{name}: {} passes on zero samples ({})",
                        item.id,
                        e.label
                    );
                }
            }
        }
        let end_ms = f.header.run_length() * 1000.0;
        let rows = vehicle_rows(&f);
        for e in &list.item("pulse.delta_v").unwrap().evidence {
            if e.span.file.is_some() {
                continue;
            }
            if let Some(t) = rows.get(&e.span.line) {
                assert!(
                    *t <= end_ms + 1e-6,
                    "{name}: {} cites a vehicle row at {t} ms after the run's end {end_ms} ms",
                    e.label
                );
            }
        }
        let bodies = list
            .item("subject.summary")
            .unwrap()
            .findings
            .iter()
            .filter(|x| x.subject.starts_with("body "))
            .count();
        assert_eq!(bodies, f.bodies.list.len(), "{name}");
    }
}
