//! One time-domain rod run and the full default sweep.

use atb_dynamics::law::ContactLaw;
use atb_dynamics::model::RodModel;
use atb_dynamics::pulse::Pulse;
use atb_dynamics::sweep::{sweep, SweepSpec};
use criterion::{criterion_group, criterion_main, Criterion};

const G: f64 = 386.088;

fn bench(c: &mut Criterion) {
    let masses: Vec<f64> = [67.3, 6.2, 78.7].iter().map(|w| w / G).collect();
    let rod = RodModel {
        masses: masses.clone(),
        laws: vec![ContactLaw::linear(1000.0); 3],
        mu: 0.3,
        g: G,
        pulse: Pulse::HalfSine {
            dv: 8.5 * 17.6,
            duration: 0.1,
        },
        closing_speed: 0.0,
        coupling: None,
        t_end: 0.3,
        step: None,
    };
    c.bench_function("rod/half-sine 8.5 mph, 1000 lb/in, 0.3 s", |b| {
        b.iter(|| rod.run().peak_total_contact_force)
    });
    let spec = SweepSpec::paper_grid(masses, G);
    c.bench_function("sweep/default grid 8 k x 5 dv", |b| {
        b.iter(|| sweep(&spec).table.len())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
