//! Issue 2 acceptance: real values from the real corpus files.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

mod support;

use atb_aou::{FunctionKind, FunctionPart, VehicleKind};
use support::{aou_files, corpus_file};

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs().max(1.0)
}

#[test]
fn sled_echo() {
    let Some(bytes) = corpus_file("sled/sledout.aou") else {
        return;
    };
    let f = atb_aou::read(&bytes).unwrap();
    let h = &f.header;
    assert_eq!(h.program_version, "5.3.1");
    assert_eq!(
        (
            h.units.length.as_str(),
            h.units.mass.as_str(),
            h.units.time.as_str()
        ),
        ("IN.", "LB.", "SEC.")
    );
    assert_eq!(h.g, 386.088);
    assert_eq!(h.gravity, [0.0, 0.0, 386.088]);
    assert_eq!(h.dt, 0.002);
    assert_eq!(h.nsteps, 40);
    assert_eq!(h.nprt.len(), 36);
    assert_eq!(h.nprt(3), Some(40));
    assert_eq!(h.nprt(4), Some(2));
    assert_eq!(h.description[0], "EXAMPLE 1:  BASIC SLED TEST SIMULATION");
    assert_eq!(h.date, "2 SEPT 1988");

    assert_eq!(f.segments.len(), 15);
    assert_eq!(f.segments[0].symbol, "LT");
    assert_eq!(f.segments[0].weight, 34.772);
    assert_eq!(f.segments[0].span.line, 76);
    assert_eq!(f.segments[0].span.page, 2);
    assert_eq!(f.segments[0].semiaxes, [5.168, 7.436, 3.778]);
    assert_eq!(f.joints.len(), 14);
    let j1 = &f.joints[0];
    assert_eq!((j1.symbol.as_str(), j1.parent, j1.child), ("P", 1, 2));
    assert_eq!(j1.location_parent, [0.0, 0.0, -3.85]);
    assert_eq!(j1.axes_child.ids, Some([3, 2, 1]));
    assert_eq!(j1.axes_child.angles_deg, [0.0, 5.0, 0.0]);
    assert_eq!(f.joint_springs.len(), 14);
    assert_eq!(f.joint_springs[0].flexural.stop_deg, 20.0);
    assert_eq!(f.joint_viscous.len(), 14);
    assert_eq!(f.convergence_inputs.len(), 15);

    assert_eq!(f.vehicles.len(), 1);
    let v = &f.vehicles[0];
    assert_eq!(v.kind, VehicleKind::Table);
    assert_eq!(v.title, "SLED ACCELERATION - 20G PEAK");
    assert_eq!(v.params.natab, 15);
    assert_eq!(v.params.adt, 0.01);
    assert_eq!(v.pulse.len(), 15);
    let r40 = v.pulse.iter().find(|r| r.time_ms == 40.0).unwrap();
    assert_eq!((r40.acc_g, r40.velocity), (20.0, -154.4352));
    assert_eq!(v.pulse.last().unwrap().velocity, -308.8704);
    assert_eq!(f.vehicle_paths.len(), 1);
    assert_eq!(f.vehicle_paths[0].vehicle_segment, 16);

    assert_eq!(f.planes.len(), 12);
    let p2 = f.plane(2).unwrap();
    assert_eq!(p2.name, "BACK PANEL.  13 DEGR");
    assert_eq!(p2.points[0], [1.0, 9.0, -48.97]);
    assert_eq!(
        f.plane(3).unwrap().name,
        "FLOOR.",
        "trailing blanks trimmed"
    );
    assert_eq!(f.ellipsoids.len(), 3);
    assert_eq!(f.ellipsoids[2].number, 24);
    assert_eq!(f.ellipsoids[2].powers, [15.0, 15.0, 15.0]);
    assert_eq!(f.symmetry.as_ref().unwrap().nsym.len(), 15);

    assert_eq!(f.functions.len(), 15);
    let f13 = f.function(13).unwrap();
    assert_eq!(f13.kind(), FunctionKind::Table);
    match &f13.parts[0] {
        FunctionPart::Table { points, .. } => {
            assert_eq!(points.len(), 8);
            assert!(points.contains(&[1.0, 860.0001]));
        }
        other => panic!("function 13 is {other:?}"),
    }
    let f20 = f.function(20).unwrap();
    match &f20.parts[0] {
        FunctionPart::Polynomial { coefficients, .. } => assert_eq!(coefficients[1], 900.0),
        other => panic!("function 20 is {other:?}"),
    }
    assert_eq!(f20.eval(0.5), 450.0);
    assert_eq!(f20.eval(3.0), 900.0, "held at |D1| = 1");
    let f21 = f.function(21).unwrap();
    assert_eq!(f21.d[0], -40.0);
    assert_eq!(f21.range_end(), 150.0);
    match &f21.parts[0] {
        FunctionPart::Table { points, .. } => assert_eq!(points.len(), 21),
        other => panic!("function 21 is {other:?}"),
    }
    assert_eq!(f21.eval(5.0), 1.0);
    assert_eq!(f21.eval(150.0), 0.0);
    assert_eq!(f21.eval(500.0), 0.0);
    assert_eq!(f.function(14).unwrap().constant(), Some(0.5));
    assert!(close(f13.eval(0.9), 726.66675));

    assert_eq!(f.plane_contacts.len(), 11);
    let c = &f.plane_contacts[0];
    assert_eq!(
        (c.plane, c.attached_segment, c.contact_segment, c.ellipsoid),
        (1, 16, 1, 1)
    );
    assert_eq!(c.functions, [13, -20, -21, 0, 14]);
    assert_eq!((c.option, c.output), (1, 0));
    assert_eq!(c.echo.first, "SEAT. 6 DEGREE OFF H");
    assert_eq!(f.plane_contacts[6].option, -1, "floor contact has NX = -1");
    assert_eq!(f.segment_contacts.len(), 6);
    let s5 = &f.segment_contacts[4];
    assert_eq!(
        (
            s5.segment,
            s5.ellipsoid,
            s5.contact_segment,
            s5.other_ellipsoid
        ),
        (13, 13, 16, 24)
    );
    assert_eq!(s5.functions, [13, -22, -21, 0, 14]);
    assert!(f.diagnostics.convergence_failures.is_empty());

    let h = f.harness.as_ref().unwrap();
    assert_eq!(h.harness_count, 1);
    assert_eq!(h.belts.len(), 2);
    assert_eq!(h.belts[0].points.len(), 12);
    assert_eq!(h.belts[1].points.len(), 15);
    assert_eq!(f.initial_conditions.positions.len(), 15);
    assert_eq!(
        f.initial_conditions.positions[0].position,
        [14.381, 0.0, -13.75]
    );
    assert_eq!(
        f.initial_conditions.rotations[0].angles_deg,
        [0.0, 12.9, 0.0]
    );
    assert_eq!(f.time_history_requests.len(), 10);
    assert_eq!(f.time_history_requests[8].card, "H.9");
    assert_eq!(f.time_history_requests[8].items, vec![4]);
    assert_eq!(f.time_history_requests[8].references, vec![5]);

    let rf = f.run_files.as_ref().unwrap();
    assert_eq!(rf.input_file.as_deref(), Some("sled.ain"));
    assert_eq!(rf.tape8_file.as_deref(), Some("sledout.tp8"));
    assert!(rf.time_history_base.is_none());
    let kinds: Vec<(&str, f64)> = f
        .snapshots
        .iter()
        .map(|s| (s.kind.as_str(), s.time_ms))
        .collect();
    assert_eq!(
        kinds,
        vec![("main3d", 0.0), ("harness_belts", 0.0), ("main3d", 80.0)]
    );
    // MAIN3D inertial joint force of joint 1 (P) at 0 ms: -0.177D+02 lb in x.
    let jf = f.snapshots[0]
        .tables
        .iter()
        .find(|t| t.heading.iter().any(|h| h.contains("Joint Forces")))
        .unwrap();
    assert_eq!(jf.rows[0].symbol, "P");
    assert_eq!(jf.rows[0].values[1], -17.7);
    assert_eq!(jf.rows[3].values[3], -12.2);
    let cpu = f.cpu.as_ref().unwrap();
    assert_eq!(cpu.total_seconds, 0.03);
    assert!(cpu.ended.is_some());
    assert_eq!(f.table_pages.len(), 11);
    assert_eq!(f.table_pages[0].unit, 21);
    assert!(f.unparsed.is_empty(), "{:#?}", f.unparsed);
    assert!(
        f.diagnostics.warnings.is_empty(),
        "{:#?}",
        f.diagnostics.warnings
    );
}

#[test]
fn case_2657_echo() {
    let Some(bytes) = corpus_file("2657/2657_4.aou") else {
        return;
    };
    assert!(bytes.windows(2).any(|w| w == b"\r\n"), "the file is CRLF");
    assert!(
        bytes.windows(32).any(|w| w.iter().all(|b| *b == 0)),
        "the file holds 32 NULs"
    );
    let f = atb_aou::read(&bytes).unwrap();
    assert_eq!(f.header.description[0], "Case # 2657: Slip & Fall");
    assert_eq!(f.header.units.length, "IN.");
    assert_eq!(f.header.nsteps, 500);
    assert_eq!(f.segments.len(), 15);
    assert_eq!(f.subject.as_ref().unwrap().title, "");
    assert_eq!(f.planes.len(), 3);
    assert_eq!(f.plane(2).unwrap().name, "Floor_2");
    assert_eq!(f.functions.len(), 10);
    let f2 = f.function(2).unwrap();
    assert_eq!(f2.title, "F_UNITY = 1");
    assert_eq!(f2.constant(), Some(0.0));
    assert_eq!(f.plane_contacts.len(), 15);
    assert!(f.plane_contacts.iter().all(|c| c.ellipsoid < 0));
    let rf_lf = f
        .plane_contacts
        .iter()
        .find(|c| c.contact_segment == 10)
        .unwrap();
    assert_eq!(rf_lf.ellipsoid, -10, "printed `10--10`");
    let outs: Vec<(i64, i64)> = f
        .plane_contacts
        .iter()
        .filter(|c| c.output == 1)
        .map(|c| (c.plane, c.contact_segment))
        .collect();
    assert_eq!(outs, vec![(2, 8), (3, 11)]);
    assert_eq!(f.segment_contacts.len(), 24);
    assert_eq!(f.vehicles[0].kind, VehicleKind::Spline);
    let sp = f.vehicles[0].spline.as_ref().unwrap();
    assert_eq!((sp.ltype, sp.lfit, sp.npts), (3, 1, 3));
    assert_eq!(sp.initial_velocity, [24.0, 0.0, 0.0]);
    assert_eq!(sp.points.len(), 3);
    assert_eq!(
        f.vehicles[0].linear_history.first().unwrap().velocity[0],
        24.0
    );
    assert_eq!(f.vehicles[0].linear_history.last().unwrap().time_ms, 5000.0);
    assert_eq!(f.vehicles[0].linear_history.len(), 501);
    assert_eq!(f.vehicles[0].angular_history.len(), 501);
    assert_eq!(f.spring_dampers.len(), 1);
    assert_eq!(f.spring_dampers[0].segment_m, 17);
    let cf = &f.diagnostics.convergence_failures;
    assert_eq!(cf.len(), 57);
    assert_eq!(cf[0].time_s, 0.032);
    assert_eq!(cf[0].segment, "LF");
    assert_eq!(cf[0].segment_index, Some(11));
    assert_eq!(cf[0].quantity, "ANG VEL");
    assert_eq!(cf[0].step, 0.001);
    let rf = f.run_files.as_ref().unwrap();
    assert_eq!(rf.input_file, None);
    assert_eq!(rf.input_file_nul_bytes, 32);
    assert_eq!(rf.time_history_base.as_deref(), Some("2657_4"));
    let forces = rf
        .time_history_files
        .iter()
        .find(|a| a.kind == "Plane/segment force")
        .unwrap();
    assert_eq!((forces.first_unit, forces.last_unit), (31, 31));
    assert_eq!(rf.announced_units(), (21..=32).collect::<Vec<_>>());
    assert!(f.unparsed.is_empty(), "{:#?}", f.unparsed);
}

#[test]
fn case_2589_echo() {
    let Some(bytes) = corpus_file("2589/2589_10.aou") else {
        return;
    };
    let f = atb_aou::read(&bytes).unwrap();
    assert_eq!(f.segments.len(), 31);
    assert_eq!(
        (f.segments[0].symbol.as_str(), f.segments[0].weight),
        ("BAG", 27.5)
    );
    assert_eq!(f.segments[16].symbol, "LT");
    assert_eq!(f.segments[16].index, 17);
    assert_eq!(f.segments.iter().filter(|s| s.symbol == "LT").count(), 2);
    assert_eq!(f.joints.len(), 30);
    assert_eq!(f.joints[0].symbol, "NULL");
    assert_eq!(f.joints[0].axes_parent.ids, None);
    assert_eq!(f.joints[6].axes_parent.angles_deg, [0.0, 0.0, 0.0]);
    assert_eq!(f.joints[7].axes_parent.angles_deg, [0.0, 90.0, 0.0]);
    assert_eq!(f.planes.len(), 23);
    assert_eq!(f.functions.len(), 12);
    assert_eq!(f.plane_contacts.len(), 15);
    assert!(f.unparsed.is_empty(), "{:#?}", f.unparsed);
}

#[test]
fn case_2496_echo() {
    let Some(bytes) = corpus_file("2496/2496_2.aou") else {
        return;
    };
    let f = atb_aou::read(&bytes).unwrap();
    assert_eq!(f.segments.len(), 17);
    assert_eq!(f.planes.len(), 38);
    assert_eq!(f.plane(38).unwrap().name, "Laddder side east");
    assert_eq!(f.plane(38).unwrap().points[2], [193.0, 28.3, -281.0]);
    assert_eq!(f.functions.len(), 12);
    assert_eq!(f.plane_contacts.len(), 39);
    assert_eq!(f.segment_contacts.len(), 44);
    assert_eq!(f.ellipsoids.len(), 57);
    assert_eq!(f.diagnostics.convergence_failures.len(), 102);
    assert!(f.unparsed.is_empty(), "{:#?}", f.unparsed);
}

/// For every corpus file (the folder walked, the restart run included):
/// nothing unparsed anywhere, no section left as uninterpreted rows, and the
/// counts the echo states (B.1, D.1) equal what was read.
#[test]
fn every_file_echo_complete_and_counts_agree() {
    let files = aou_files();
    if support::corpus().is_some() {
        assert!(files.len() >= 5, "walked only {files:?}");
    }
    for rel in &files {
        let Some(bytes) = corpus_file(rel) else {
            return;
        };
        let f = atb_aou::read(&bytes).unwrap_or_else(|e| panic!("{rel}: {e}"));
        assert!(f.unparsed.is_empty(), "{rel}: {:#?}", f.unparsed);
        assert!(f.blocks.is_empty(), "{rel}: {:#?}", f.blocks);
        let b1 = f.subject.as_ref().unwrap();
        assert_eq!(b1.segment_count, f.segments.len() as i64, "{rel}");
        assert_eq!(b1.joint_count, f.joints.len() as i64, "{rel}");
        let d1 = f.contact_counts.as_ref().unwrap();
        assert_eq!(d1.npl, f.planes.len() as i64, "{rel}");
        assert_eq!(d1.nelp, f.ellipsoids.len() as i64, "{rel}");
        assert_eq!(d1.nsd, f.spring_dampers.len() as i64, "{rel}");
        // Every contact names functions that exist, and every plane number
        // is that of a plane.
        for c in &f.plane_contacts {
            assert!(f.plane(c.plane).is_some(), "{rel}: plane {}", c.plane);
            for n in c.functions.iter().filter(|n| **n != 0) {
                assert!(f.function(n.abs()).is_some(), "{rel}: function {n}");
            }
            assert_eq!(
                f.plane(c.plane).unwrap().name,
                c.echo.first,
                "{rel}: echoed plane title"
            );
        }
        assert!(f.cpu.is_some(), "{rel}: run completed");
        // Every numeric item carries a real span.
        assert!(f
            .segments
            .iter()
            .all(|s| s.span.line > 0 && s.span.page > 0));
        assert!(f
            .functions
            .iter()
            .all(|s| s.span.line > 0 && s.span.page > 0));
    }
}

#[test]
fn json_contract_keys() {
    let Some(bytes) = corpus_file("sled/sledout.aou") else {
        return;
    };
    let f = atb_aou::read(&bytes).unwrap();
    let v = serde_json::to_value(&f).unwrap();
    for k in [
        "header",
        "subject",
        "bodies",
        "vehicle_segments",
        "blocks",
        "segments",
        "joints",
        "vehicles",
        "planes",
        "functions",
        "plane_contacts",
        "segment_contacts",
        "run_files",
        "diagnostics",
        "unparsed",
    ] {
        assert!(v.get(k).is_some(), "top-level key {k}");
    }
    let h = &v["header"];
    assert_eq!(h["units"]["length"], "IN.");
    assert_eq!(h["gravity"][2], 386.088);
    for k in [
        "g",
        "dt",
        "nsteps",
        "h0",
        "hmax",
        "hmin",
        "nprt",
        "program_version",
    ] {
        assert!(h.get(k).is_some(), "header.{k}");
    }
    assert_eq!(h["nprt"].as_array().unwrap().len(), 36);
    assert_eq!(v["segments"][0]["weight"], 34.772);
    assert_eq!(v["segments"][0]["span"]["line"], 76);
    assert_eq!(v["segments"][0]["span"]["page"], 2);
    assert_eq!(v["joints"][0]["parent"], 1);
    assert_eq!(v["joints"][0]["child"], 2);
    assert_eq!(v["vehicles"][0]["kind"], "table");
    assert_eq!(v["vehicles"][0]["pulse"][4]["acc_g"], 20.0);
    assert_eq!(v["vehicles"][0]["pulse"][4]["velocity"], -154.4352);
    assert_eq!(v["vehicles"][0]["pulse"][4]["time_ms"], 40.0);
    assert_eq!(v["planes"][1]["points"][0][2], -48.97);
    let f13 = v["functions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["number"] == 13)
        .unwrap();
    assert_eq!(f13["parts"][0]["kind"], "table");
    assert_eq!(f13["parts"][0]["points"][5][1], 860.0001);
    assert_eq!(f13["d"][1], -4.0);
    let f20 = v["functions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["number"] == 20)
        .unwrap();
    assert_eq!(f20["parts"][0]["kind"], "polynomial");
    assert_eq!(f20["parts"][0]["coefficients"][1], 900.0);
    let f14 = v["functions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["number"] == 14)
        .unwrap();
    assert_eq!(f14["parts"][0]["kind"], "constant");
    assert_eq!(f14["parts"][0]["value"], 0.5);
    let c = &v["plane_contacts"][0];
    assert_eq!(c["functions"], serde_json::json!([13, -20, -21, 0, 14]));
    for k in [
        "plane",
        "attached_segment",
        "contact_segment",
        "ellipsoid",
        "option",
        "output",
        "span",
    ] {
        assert!(c.get(k).is_some(), "plane_contacts[].{k}");
    }
    let s = &v["segment_contacts"][0];
    for k in [
        "segment",
        "contact_segment",
        "ellipsoid",
        "other_ellipsoid",
        "functions",
        "option",
        "output",
        "span",
    ] {
        assert!(s.get(k).is_some(), "segment_contacts[].{k}");
    }
    assert!(v["diagnostics"]["convergence_failures"].is_array());
    assert!(v["diagnostics"]["warnings"].is_array());
}

#[test]
fn input_deck_is_refused() {
    let Some(bytes) = corpus_file("sled/sled.ain") else {
        return;
    };
    let e = atb_aou::read(&bytes).unwrap_err();
    assert!(e.to_string().contains("no ATB banner on page 1"), "{e}");
}
