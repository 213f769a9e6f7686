//! Cards E: user-defined functions, and [`ForceFunction::eval`], which
//! evaluates them exactly as ATB's routine EVALFD does.
//!
//! The echo rounds table ordinates to four decimals (`860.0001`); we keep
//! what is printed, because that is what an expert can check against.

use serde::{Deserialize, Serialize};

use crate::Span;

/// One part of a function.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum FunctionPart {
    /// D1 = 0: the value D2 for every argument.
    Constant { value: f64, span: Span },
    /// A0..A5 of A0 + A1·x + … + A5·x⁵ (in the raw argument, not x − D0).
    Polynomial { coefficients: [f64; 6], span: Span },
    /// Points (x, F(x)), piecewise linear; `spans[k]` is the line of point k.
    Table {
        points: Vec<[f64; 2]>,
        spans: Vec<Span>,
        span: Span,
    },
}

/// An E-card function: a force–deflection curve, a rate factor, a friction
/// coefficient, an R or G factor: ATB does not know which until an F card
/// names it in a slot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ForceFunction {
    pub number: i64,
    /// 20-character title, trailing blanks removed. Only a label: titles can
    /// contradict values.
    pub title: String,
    /// NTI: where ATB stored the function in its TAB array.
    pub nti: i64,
    /// D0..D4 as printed.
    pub d: [f64; 5],
    /// Empty parts never occur in a well-formed echo: a constant has one
    /// `Constant` part; otherwise part 1 and an optional part 2.
    pub parts: Vec<FunctionPart>,
    pub span: Span,
    pub d_span: Span,
}

/// The kind of a function's first part, decided by the sign of D1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FunctionKind {
    Constant,
    Polynomial,
    Table,
}

fn poly(c: &[f64; 6], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, a| acc * x + a)
}

fn poly_slope(c: &[f64; 6], x: f64) -> f64 {
    let [_, a1, a2, a3, a4, a5] = *c;
    (((5.0 * a5 * x + 4.0 * a4) * x + 3.0 * a3) * x + 2.0 * a2) * x + a1
}

/// EVALFD_TABLE: the first k ≥ 2 with x ≤ D(k) gives the segment
/// [D(k−1), D(k)] (so the first segment extends below D(1)); beyond the
/// last point, the last ordinate. Returns (value, slope).
fn table(points: &[[f64; 2]], x: f64) -> (f64, f64) {
    let Some(last) = points.last() else {
        return (f64::NAN, f64::NAN);
    };
    for w in points.windows(2) {
        let (Some(p), Some(q)) = (w.first(), w.get(1)) else {
            continue;
        };
        if x <= q[0] {
            let dx = q[0] - p[0];
            if dx == 0.0 {
                return (q[1], 0.0);
            }
            let v = ((x - p[0]) * q[1] + (q[0] - x) * p[1]) / dx;
            return (v, (q[1] - p[1]) / dx);
        }
    }
    (last[1], 0.0)
}

fn part_value(part: &FunctionPart, x: f64) -> (f64, f64) {
    match part {
        FunctionPart::Constant { value, .. } => (*value, 0.0),
        FunctionPart::Polynomial { coefficients, .. } => {
            (poly(coefficients, x), poly_slope(coefficients, x))
        }
        FunctionPart::Table { points, .. } => table(points, x),
    }
}

impl ForceFunction {
    pub fn kind(&self) -> FunctionKind {
        let d1 = self.d[1];
        if d1 == 0.0 {
            FunctionKind::Constant
        } else if d1 > 0.0 {
            FunctionKind::Polynomial
        } else {
            FunctionKind::Table
        }
    }

    /// Lower end of part 1's range (D0).
    pub fn d0(&self) -> f64 {
        self.d[0]
    }

    /// End of the range ATB treats as the function's range: |D1|, or |D2|
    /// when there is a part 2. For a force–deflection function this is the
    /// DMAX at which ATB saturates the elastic force (§3.3 of FORMAT.md).
    pub fn range_end(&self) -> f64 {
        if self.kind() != FunctionKind::Constant && self.d[2] != 0.0 {
            self.d[2].abs()
        } else {
            self.d[1].abs()
        }
    }

    /// The constant value, for a constant function.
    pub fn constant(&self) -> Option<f64> {
        match self.parts.first() {
            Some(FunctionPart::Constant { value, .. }) => Some(*value),
            _ => None,
        }
    }

    /// Value and slope at `x`, by the rules of routine EVALFD:
    /// constant → D2; below D0 → P1(D0) (polynomial) or the first ordinate
    /// (table), slope 0; on [D0, |D1|) → part 1; beyond |D1| without part 2 →
    /// a polynomial held at P1(|D1|), a table interpolated up to its last
    /// point and then held; with part 2 → P2 on [|D1|, |D2|) and beyond |D2|
    /// the same end rule for part 2.
    pub fn eval_with_slope(&self, x: f64) -> (f64, f64) {
        let d0 = self.d[0];
        let d1 = self.d[1].abs();
        let d2 = self.d[2];
        let p1 = self.parts.first();
        let p2 = self.parts.get(1);
        let Some(p1) = p1 else {
            return (f64::NAN, f64::NAN);
        };
        if self.kind() == FunctionKind::Constant {
            return (self.d[2], 0.0);
        }
        if x < d0 {
            return match p1 {
                FunctionPart::Polynomial { coefficients, .. } => (poly(coefficients, d0), 0.0),
                FunctionPart::Table { points, .. } => {
                    (points.first().map(|p| p[1]).unwrap_or(f64::NAN), 0.0)
                }
                FunctionPart::Constant { value, .. } => (*value, 0.0),
            };
        }
        if x < d1 {
            return part_value(p1, x);
        }
        if d2 == 0.0 || p2.is_none() {
            return match p1 {
                FunctionPart::Polynomial { coefficients, .. } => (poly(coefficients, d1), 0.0),
                other => part_value(other, x),
            };
        }
        let Some(p2) = p2 else {
            return part_value(p1, x);
        };
        let d2a = d2.abs();
        if x < d2a {
            return part_value(p2, x);
        }
        match p2 {
            FunctionPart::Polynomial { coefficients, .. } => (poly(coefficients, d2a), 0.0),
            other => part_value(other, x),
        }
    }

    /// Value at `x` (see [`eval_with_slope`](Self::eval_with_slope)).
    pub fn eval(&self, x: f64) -> f64 {
        self.eval_with_slope(x).0
    }

    /// Slope dF/dx at `x`, as EVALFD's derivative selector returns it.
    pub fn slope(&self, x: f64) -> f64 {
        self.eval_with_slope(x).1
    }

    /// The points where the evaluation rule changes: D0, |D1|, |D2| and the
    /// table abscissas (sorted, de-duplicated).
    pub fn breakpoints(&self) -> Vec<f64> {
        let mut b = vec![self.d[0], self.d[1].abs()];
        if self.d[2] != 0.0 && self.kind() != FunctionKind::Constant {
            b.push(self.d[2].abs());
        }
        for p in &self.parts {
            if let FunctionPart::Table { points, .. } = p {
                b.extend(points.iter().map(|p| p[0]));
            }
        }
        b.retain(|x| x.is_finite());
        b.sort_by(f64::total_cmp);
        b.dedup();
        b
    }

    /// ∫ F from D0 to `x` (EVALFD with L = 2), used for ATB's R-factor
    /// unloading energy. Exact: between breakpoints F is a polynomial of
    /// degree ≤ 5, which three-point Gauss–Legendre integrates exactly.
    pub fn integral(&self, x: f64) -> f64 {
        let d0 = self.d[0];
        if x == d0 {
            return 0.0;
        }
        let (lo, hi, sign) = if x > d0 { (d0, x, 1.0) } else { (x, d0, -1.0) };
        let mut cuts: Vec<f64> = self
            .breakpoints()
            .into_iter()
            .filter(|b| *b > lo && *b < hi)
            .collect();
        cuts.insert(0, lo);
        cuts.push(hi);
        let g = (0.6f64).sqrt();
        let w = [5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0];
        let nodes = [-g, 0.0, g];
        let mut sum = 0.0;
        for seg in cuts.windows(2) {
            let (Some(a), Some(b)) = (seg.first(), seg.get(1)) else {
                continue;
            };
            let (m, h) = ((a + b) / 2.0, (b - a) / 2.0);
            for (wi, ni) in w.iter().zip(nodes) {
                sum += wi * h * self.eval(m + h * ni);
            }
        }
        sign * sum
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    fn table_fn(d: [f64; 5], pts: &[[f64; 2]]) -> ForceFunction {
        ForceFunction {
            number: 1,
            title: String::new(),
            nti: 0,
            d,
            parts: vec![FunctionPart::Table {
                points: pts.to_vec(),
                spans: vec![],
                span: Span::default(),
            }],
            span: Span::default(),
            d_span: Span::default(),
        }
    }

    #[test]
    fn sled_13_rules() {
        let f = table_fn(
            [0.0, -4.0, 0.0, 0.0, 1.0],
            &[
                [0.0, 0.0],
                [0.1, 5.0],
                [0.2, 20.0],
                [0.3, 40.0],
                [0.4, 60.0],
                [1.0, 860.0001],
                [2.0, 2400.0],
                [3.0, 4000.0],
            ],
        );
        assert_eq!(f.eval(0.1), 5.0);
        assert!((f.eval(0.9) - 726.66675).abs() < 1e-4);
        assert_eq!(f.eval(3.5), 4000.0);
        assert_eq!(f.eval(10.0), 4000.0);
        assert_eq!(f.eval(-1.0), 0.0, "below D0: the first ordinate");
        assert!((f.slope(0.9) - 1333.3335).abs() < 1e-3);
        assert_eq!(f.slope(3.5), 0.0);
        assert_eq!(f.range_end(), 4.0);
    }

    #[test]
    fn first_segment_extends_below_first_point() {
        // D0 = -1 < D(1) = 0: the first segment extends down to D0.
        let f = table_fn([-1.0, -5.0, 0.0, 0.0, 0.0], &[[0.0, 10.0], [1.0, 20.0]]);
        assert_eq!(f.eval(-0.5), 5.0);
        assert_eq!(f.eval(-2.0), 10.0);
    }

    #[test]
    fn polynomial_held_and_second_part() {
        let mut f = ForceFunction {
            number: 20,
            title: String::new(),
            nti: 0,
            d: [0.0, 1.0, 0.0, 0.0, 1.0],
            parts: vec![FunctionPart::Polynomial {
                coefficients: [0.0, 900.0, 0.0, 0.0, 0.0, 0.0],
                span: Span::default(),
            }],
            span: Span::default(),
            d_span: Span::default(),
        };
        assert_eq!(f.eval(0.5), 450.0);
        assert_eq!(f.eval(2.0), 900.0);
        assert_eq!(f.slope(0.5), 900.0);
        assert_eq!(f.slope(2.0), 0.0);
        assert_eq!(f.eval(-1.0), 0.0);
        assert!((f.integral(1.0) - 450.0).abs() < 1e-9);
        assert!((f.integral(2.0) - 1350.0).abs() < 1e-9);
        // Part 2: a table on [1, 3).
        f.d[2] = -3.0;
        f.parts.push(FunctionPart::Table {
            points: vec![[1.0, 900.0], [3.0, 100.0]],
            spans: vec![],
            span: Span::default(),
        });
        assert_eq!(f.eval(2.0), 500.0);
        assert_eq!(f.eval(5.0), 100.0);
        assert_eq!(f.range_end(), 3.0);
    }
}
