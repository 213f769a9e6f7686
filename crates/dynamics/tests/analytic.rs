//! Issue 5 acceptance: analytic verification of the rod model and the sweep.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use atb_dynamics::closed_form;
use atb_dynamics::law::ContactLaw;
use atb_dynamics::model::RodModel;
use atb_dynamics::pulse::Pulse;
use atb_dynamics::sweep::{sweep, SweepSpec};

const G: f64 = 386.088;
/// The demo occupant's split (lb): upper torso, neck, head, arms; centre
/// torso; lower torso and legs.
const W: [f64; 3] = [67.3, 6.2, 78.7];

fn masses() -> Vec<f64> {
    W.iter().map(|w| w / G).collect()
}

fn rod(k: f64, dv: f64) -> RodModel {
    RodModel {
        masses: masses(),
        laws: vec![ContactLaw::linear(k); 3],
        mu: 0.0,
        g: G,
        pulse: Pulse::None,
        closing_speed: dv,
        coupling: None,
        t_end: 0.3,
        step: None,
    }
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn closing_speed_peaks_match_the_appendix() {
    let m: f64 = masses().iter().sum();
    for (k, dv) in [
        (100.0, 8.5 * 17.6),
        (1000.0, 4.0 * 17.6),
        (50.0, 2.0 * 17.6),
    ] {
        let r = rod(k, dv).run();
        let f = closed_form::peak_total_force(dv, k, m, 3);
        let c = closed_form::c_max(dv, k, m, 3);
        assert!(
            rel(r.peak_total_contact_force, f) < 1e-6,
            "k={k} dv={dv}: {} vs {f}",
            r.peak_total_contact_force
        );
        assert!(rel(r.c_max, c) < 1e-6, "{} vs {c}", r.c_max);
        // The rigid model's joint force at the peak: (1/3 − m3/M)·ΣF (μ = 0).
        let m3 = masses()[2];
        let bound = closed_form::shear_bound(dv, k, m3, m, G, 0.0);
        assert!(
            rel(r.peak_joint_forces[1].value.abs(), bound.abs()) < 1e-6,
            "{:?} vs {bound}",
            r.peak_joint_forces[1]
        );
        // and F12 = m1·a − F1 = (m1/M − 1/3)·ΣF.
        let m1 = masses()[0];
        let f12 = (1.0 / 3.0 - m1 / m) * f;
        assert!(rel(r.peak_joint_forces[0].value.abs(), f12.abs()) < 1e-6);
    }
}

#[test]
fn energy_is_conserved_without_damping() {
    let (k, dv) = (250.0, 100.0);
    let r = rod(k, dv).run();
    let m: f64 = masses().iter().sum();
    let e0 = 0.5 * m * dv * dv;
    for i in 0..r.time.len() {
        let c = r.deflection[0][i];
        let v = r.rate[0][i];
        let e = 0.5 * m * v * v + if c > 0.0 { 0.5 * 3.0 * k * c * c } else { 0.0 };
        assert!(rel(e, e0) < 1e-6, "t={} e={e} e0={e0}", r.time[i]);
    }
}

#[test]
fn halving_the_step_changes_peaks_by_less_than_a_tenth_of_a_percent() {
    for law in [ContactLaw::linear(500.0)] {
        let mut a = rod(500.0, 150.0);
        a.laws = vec![law.clone(); 3];
        a.pulse = Pulse::HalfSine {
            dv: 150.0,
            duration: 0.1,
        };
        a.closing_speed = 0.0;
        a.mu = 0.3;
        let h = a.chosen_step();
        let ra = a.run();
        let mut b = a.clone();
        b.step = Some(h / 2.0);
        let rb = b.run();
        assert!(rel(ra.peak_total_contact_force, rb.peak_total_contact_force) < 1e-3);
        assert!(rel(ra.peak_joint_forces[1].value, rb.peak_joint_forces[1].value) < 1e-3);
        assert!(rel(ra.c_max, rb.c_max) < 1e-3);
    }
}

#[test]
fn coupled_variant_approaches_rigid_for_stiff_joints() {
    let rigid = rod(200.0, 100.0).run();
    let mut c = rod(200.0, 100.0);
    c.coupling = Some(vec![(2.0e6, 50.0), (2.0e6, 50.0)]);
    let coupled = c.run();
    assert!(
        rel(
            coupled.peak_total_contact_force,
            rigid.peak_total_contact_force
        ) < 0.02
    );
    let mut soft = rod(200.0, 100.0);
    soft.coupling = Some(vec![(200.0, 0.0), (200.0, 0.0)]);
    let s = soft.run();
    assert!(
        rel(
            s.peak_joint_forces[1].value.abs(),
            rigid.peak_joint_forces[1].value.abs()
        ) > 0.05,
        "soft joints change the shear"
    );
}

/// Shear ∝ Δv and ∝ √k where friction is negligible (μ = 0): fit the
/// exponents of log(shear) on log(Δv) and log(k) over the default grid.
#[test]
fn sweep_exponents() {
    let spec = SweepSpec::paper_grid(masses(), G);
    let r = sweep(&spec);
    assert_eq!(r.table.len(), 40);
    let fit = |xs: &[f64], ys: &[f64]| {
        let n = xs.len() as f64;
        let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
        xs.iter()
            .zip(ys)
            .map(|(x, y)| (x - mx) * (y - my))
            .sum::<f64>()
            / xs.iter().map(|x| (x - mx).powi(2)).sum::<f64>()
    };
    for &k in &spec.ks {
        let cells: Vec<_> = r.table.iter().filter(|c| c.k == k).collect();
        let b = fit(
            &cells.iter().map(|c| c.dv.ln()).collect::<Vec<_>>(),
            &cells.iter().map(|c| c.peak_shear.ln()).collect::<Vec<_>>(),
        );
        assert!((b - 1.0).abs() < 0.05, "k={k}: Δv exponent {b}");
    }
    for &dv in &spec.dvs {
        let cells: Vec<_> = r.table.iter().filter(|c| c.dv == dv).collect();
        let b = fit(
            &cells.iter().map(|c| c.k.ln()).collect::<Vec<_>>(),
            &cells.iter().map(|c| c.peak_shear.ln()).collect::<Vec<_>>(),
        );
        assert!((b - 0.5).abs() < 0.05, "Δv={dv}: k exponent {b}");
    }
    // Amplification of 1000 lb/in over 250 lb/in: √4 = 2 without friction.
    let a = r
        .amplification
        .iter()
        .find(|a| a.k == 250.0 && a.dv == spec.dvs[2])
        .unwrap();
    assert!((a.factor - 2.0).abs() < 1e-3, "{a:?}");
    // Contours: a 100 lb line exists and lies inside the grid.
    let c100 = r.contours.iter().find(|c| c.level == 100.0).unwrap();
    assert!(!c100.lines.is_empty());
    for p in c100.lines.iter().flatten() {
        assert!(p[0] >= spec.dvs[0] - 1e-9 && p[0] <= spec.dvs[4] + 1e-9);
        assert!(p[1] >= 50.0 - 1e-9 && p[1] <= 1000.0 + 1e-9);
    }
}
