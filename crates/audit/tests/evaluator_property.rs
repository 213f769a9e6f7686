//! Property test: `ForceFunction::eval` against an independent, literal
//! implementation of FORMAT.md §2 over random tables, polynomials and
//! arguments (below D0, inside part 1, between |D1| and |D2|, beyond the last
//! point). Seeded, deterministic.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use atb_aou::{ForceFunction, FunctionPart, Span};

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
}

enum Part {
    Poly([f64; 6]),
    Table(Vec<(f64, f64)>),
}

/// The rules as FORMAT.md states them, written out case by case.
fn reference(d: [f64; 5], p1: &Part, p2: Option<&Part>, x: f64) -> f64 {
    let poly = |a: &[f64; 6], x: f64| {
        a[0] + a[1] * x + a[2] * x * x + a[3] * x.powi(3) + a[4] * x.powi(4) + a[5] * x.powi(5)
    };
    // EVALFD_TABLE: first k >= 2 with x <= D(k); else the last ordinate.
    let table = |t: &Vec<(f64, f64)>, x: f64| {
        for k in 1..t.len() {
            if x <= t[k].0 {
                let (x0, f0) = t[k - 1];
                let (x1, f1) = t[k];
                return ((x - x0) * f1 + (x1 - x) * f0) / (x1 - x0);
            }
        }
        t[t.len() - 1].1
    };
    let eval_part = |p: &Part, x: f64| match p {
        Part::Poly(a) => poly(a, x),
        Part::Table(t) => table(t, x),
    };
    if d[1] == 0.0 {
        return d[2];
    }
    if x < d[0] {
        return match p1 {
            Part::Poly(a) => poly(a, d[0]),
            Part::Table(t) => t[0].1,
        };
    }
    let e1 = d[1].abs();
    if x < e1 {
        return eval_part(p1, x);
    }
    match (d[2] == 0.0, p2) {
        (true, _) | (_, None) => match p1 {
            Part::Poly(a) => poly(a, e1),
            Part::Table(t) => table(t, x),
        },
        (false, Some(p2)) => {
            let e2 = d[2].abs();
            if x < e2 {
                eval_part(p2, x)
            } else {
                match p2 {
                    Part::Poly(a) => poly(a, e2),
                    Part::Table(t) => table(t, x),
                }
            }
        }
    }
}

fn random_part(r: &mut Rng, lo: f64, hi: f64) -> Part {
    if r.next() < 0.5 {
        let mut a = [0.0; 6];
        for c in a.iter_mut().take(1 + (r.next() * 5.0) as usize) {
            *c = r.range(-50.0, 50.0);
        }
        Part::Poly(a)
    } else {
        let n = 2 + (r.next() * 8.0) as usize;
        let mut xs: Vec<f64> = (0..n).map(|_| r.range(lo, hi)).collect();
        xs.sort_by(f64::total_cmp);
        xs.dedup();
        if xs.len() < 2 {
            xs = vec![lo, hi];
        }
        Part::Table(
            xs.into_iter()
                .map(|x| (x, r.range(-100.0, 1000.0)))
                .collect(),
        )
    }
}

fn to_fn(d: [f64; 5], parts: &[&Part]) -> ForceFunction {
    let conv = |p: &Part| match p {
        Part::Poly(a) => FunctionPart::Polynomial {
            coefficients: *a,
            span: Span::default(),
        },
        Part::Table(t) => FunctionPart::Table {
            points: t.iter().map(|(x, f)| [*x, *f]).collect(),
            spans: vec![],
            span: Span::default(),
        },
    };
    ForceFunction {
        number: 1,
        title: String::new(),
        nti: 0,
        d,
        parts: parts.iter().map(|p| conv(p)).collect(),
        span: Span::default(),
        d_span: Span::default(),
    }
}

#[test]
fn eval_matches_the_written_rules() {
    let mut r = Rng(0x9E37_79B9_7F4A_7C15);
    let mut checked = 0;
    for _ in 0..4000 {
        let d0 = r.range(-10.0, 2.0);
        let e1 = d0 + r.range(0.5, 10.0);
        let (lo1, hi1) = (d0 + r.range(-1.0, 1.0), e1 + r.range(-1.0, 1.0));
        let p1 = random_part(&mut r, lo1, hi1);
        let sign1 = if matches!(p1, Part::Poly(_)) {
            1.0
        } else {
            -1.0
        };
        let has_p2 = r.next() < 0.4;
        let e2 = e1 + r.range(0.5, 5.0);
        let hi2 = e2 + r.range(-0.5, 2.0);
        let p2 = random_part(&mut r, e1, hi2);
        let sign2 = if matches!(p2, Part::Poly(_)) {
            1.0
        } else {
            -1.0
        };
        let d = [
            d0,
            sign1 * e1,
            if has_p2 { sign2 * e2 } else { 0.0 },
            0.0,
            0.0,
        ];
        let f = if has_p2 {
            to_fn(d, &[&p1, &p2])
        } else {
            to_fn(d, &[&p1])
        };
        for _ in 0..10 {
            // Arguments anywhere: below D0, in part 1, in part 2, far beyond.
            let x = r.range(d0 - 5.0, e2 + 10.0);
            let want = reference(d, &p1, has_p2.then_some(&p2), x);
            let got = f.eval(x);
            assert!(
                (got - want).abs() <= 1e-9 * want.abs().max(1.0),
                "d={d:?} x={x}: got {got}, want {want}"
            );
            checked += 1;
        }
        // And exactly at the boundaries.
        for x in [d0, e1, e2] {
            let want = reference(d, &p1, has_p2.then_some(&p2), x);
            assert!(
                (f.eval(x) - want).abs() <= 1e-9 * want.abs().max(1.0),
                "boundary x={x} d={d:?}"
            );
        }
    }
    assert_eq!(checked, 40_000);
}

#[test]
fn constants_ignore_parts() {
    let f = to_fn([0.0, 0.0, 0.7, 0.0, 0.0], &[]);
    let mut f = f;
    f.parts = vec![FunctionPart::Constant {
        value: 0.7,
        span: Span::default(),
    }];
    assert_eq!(f.eval(-100.0), 0.7);
    assert_eq!(f.eval(100.0), 0.7);
    assert_eq!(f.slope(1.0), 0.0);
}
