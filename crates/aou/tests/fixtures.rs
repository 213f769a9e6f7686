//! Card parsers on our synthetic fixtures (fixtures/, built by
//! fixtures/tools/make_fixtures.py): every card group, CRLF and NUL bytes,
//! run-together fields, truncation.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

mod support;

use atb_aou::{FunctionPart, ReadError, VehicleKind};
use support::fixture;

#[test]
fn minimal_every_card_group() {
    let f = atb_aou::read(&fixture("minimal.aou")).unwrap();
    // Cards A
    assert_eq!(f.header.date, "13 DEC 2026");
    assert_eq!(
        f.header.description[1],
        "WRITTEN BY ATB-AUDIT TESTS, NOT AN ATB RUN"
    );
    assert_eq!(f.header.nsteps, 50);
    assert_eq!(f.header.hmin, 0.000063, "printed F8.6 rounds 6.25e-5");
    assert_eq!(f.header.nprt(1), Some(1));
    assert_eq!(f.header.nprt(36), Some(1));
    // Cards B
    assert_eq!(f.subject.as_ref().unwrap().title, "SYNTHETIC SUBJECT");
    assert_eq!(f.segments.len(), 3);
    assert_eq!(f.segments[1].symbol, "CT");
    assert_eq!(f.segments[1].weight, 12.25);
    assert_eq!(f.segments[2].center, [0.0, 0.0, -0.8]);
    assert_eq!(f.total_weight(), 92.75);
    assert_eq!(f.joints[1].parent, 2);
    assert_eq!(f.joints[1].child, 3);
    assert_eq!(f.joints[1].location_child, [0.0, 0.0, 6.44]);
    // Cards C
    let v = &f.vehicles[0];
    assert_eq!(v.kind, VehicleKind::Table);
    assert_eq!(v.pulse.len(), 5);
    assert_eq!(v.pulse[2].acc_g, 10.0);
    assert_eq!(v.pulse[1].velocity, -9.6522);
    assert_eq!(v.pulse[4].velocity, -77.2176);
    assert_eq!(v.pulse[4].span.line, v.pulse[0].span.line + 4);
    // Cards D
    assert_eq!(f.planes[1].name, "BACK PANEL");
    assert_eq!(f.planes[1].points[1], [10.0, 9.0, -10.0]);
    assert_eq!(f.contact_counts.as_ref().unwrap().npl, 2);
    // Cards E
    let f13 = f.function(13).unwrap();
    assert_eq!(f13.title, "SYNTHETIC STIFFNESS");
    assert_eq!(f13.eval(0.75), 125.0);
    assert_eq!(f13.eval(5.0), 4000.0);
    assert_eq!(f.function(14).unwrap().constant(), Some(0.3));
    match &f.function(20).unwrap().parts[0] {
        FunctionPart::Polynomial { coefficients, .. } => assert_eq!(coefficients[1], 500.0),
        p => panic!("{p:?}"),
    }
    // Cards F
    let c = &f.plane_contacts[1];
    assert_eq!(
        (c.plane, c.attached_segment, c.contact_segment, c.ellipsoid),
        (2, 4, 3, -3)
    );
    assert_eq!(c.functions, [13, -20, 0, 0, 14]);
    assert_eq!(c.output, 1);
    assert_eq!(c.echo.functions[1], "DAMPING C=500");
    let s = &f.segment_contacts[0];
    assert_eq!(
        (s.segment, s.contact_segment, s.output, s.option),
        (2, 3, 0, None)
    );
    // Cards G
    assert_eq!(
        f.initial_conditions.positions[2].position,
        [11.0, 0.0, -27.0]
    );
    assert_eq!(f.initial_conditions.rotations[2].angles_deg[1], 13.3);
    // After the echo
    let rf = f.run_files.as_ref().unwrap();
    assert_eq!(rf.input_file.as_deref(), Some("minimal.ain"));
    assert_eq!(rf.time_history_base.as_deref(), Some("minimal"));
    let cf = &f.diagnostics.convergence_failures[0];
    assert_eq!((cf.time_s, cf.time_ms, cf.step), (0.032, 32.0, 0.001));
    assert_eq!(cf.segment, "UT");
    assert_eq!(cf.segment_index, Some(3));
    assert_eq!(cf.values.len(), 6);
    assert_eq!(cf.values[0], 2.5);
    assert_eq!(f.cpu.as_ref().unwrap().total_seconds, 0.02);
    assert!(f.unparsed.is_empty(), "{:#?}", f.unparsed);
    assert!(
        f.diagnostics.warnings.is_empty(),
        "{:#?}",
        f.diagnostics.warnings
    );
}

#[test]
fn crlf_and_nul_read_the_same_values() {
    let lf = atb_aou::read(&fixture("minimal.aou")).unwrap();
    let crlf = atb_aou::read(&fixture("minimal-crlf-nul.aou")).unwrap();
    assert_eq!(lf.segments, crlf.segments);
    assert_eq!(lf.functions, crlf.functions);
    assert_eq!(lf.plane_contacts, crlf.plane_contacts);
    let rf = crlf.run_files.as_ref().unwrap();
    assert_eq!(rf.input_file, None);
    assert_eq!(rf.input_file_nul_bytes, 32);
}

#[test]
fn truncated_inside_cards_e_is_a_clear_error() {
    let e = atb_aou::read(&fixture("truncated-in-cards-e.aou")).unwrap_err();
    match &e {
        ReadError::Truncated {
            section, expected, ..
        } => {
            assert_eq!(section, "Cards E");
            assert!(
                expected.contains("function 13 declares 6 points, 2 read"),
                "{expected}"
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn truncated_after_the_echo_reads_with_a_warning() {
    let text = fixture("minimal.aou");
    let cut = std::str::from_utf8(&text)
        .unwrap()
        .find(" DINTG Conv. Test")
        .unwrap();
    let f = atb_aou::read(&text[..cut]).unwrap();
    assert!(f.cpu.is_none());
    assert!(
        f.diagnostics
            .warnings
            .iter()
            .any(|w| w.contains("did not finish")),
        "{:?}",
        f.diagnostics.warnings
    );
}

#[test]
fn run_together_joint_parameter_fields_split() {
    // H.7 layout from the sled output: state, then E-format fields without blanks.
    let v = atb_aou::fortran::numbers(
        b"    2.000   0.0.102E+02-.498E-06-.389E-05  0.000E+000.144E+000.144E+00",
    )
    .unwrap();
    assert_eq!(
        v,
        vec![2.0, 0.0, 10.2, -0.498e-6, -0.389e-5, 0.0, 0.144, 0.144]
    );
}

#[test]
fn not_atb_output() {
    for (bytes, want) in [
        (&b""[..], "empty"),
        (
            &b"\x7fELF\x02\x01\x01\x00\x00\x00\x00\x00\x00\x00\x00\x00\x02\x00\x3e\x00"[..],
            "binary",
        ),
        (
            &b"EXAMPLE 1: BASIC SLED TEST SIMULATION\n   0   0.0\n"[..],
            "no ATB banner on page 1",
        ),
    ] {
        let e = atb_aou::read(bytes).unwrap_err();
        assert!(matches!(e, ReadError::NotAtbOutput { .. }), "{e:?}");
        assert!(e.to_string().contains(want), "{e}");
    }
    let banner_only = b"1                              AAMRL Articulated Total Body (ATB) Model       PAGE    1\n";
    let e = atb_aou::read(banner_only).unwrap_err();
    assert_eq!(
        e.to_string(),
        "Cards A not found (searched to page 1, line 1)"
    );
}

#[test]
fn size_limit() {
    let e = atb_aou::read_with_limit(&fixture("minimal.aou"), 100).unwrap_err();
    assert!(matches!(e, ReadError::TooLarge { limit: 100, .. }));
}
