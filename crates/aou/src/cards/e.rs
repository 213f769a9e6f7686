//! Cards E: user-defined functions, and [`ForceFunction::eval`], which
//! evaluates them exactly as ATB's routine EVALFD does.
//!
//! The echo rounds table ordinates to four decimals (`860.0001`); we keep
//! what is printed, because that is what an expert can check against.

use serde::{Deserialize, Serialize};

use crate::cursor::Cursor;
use crate::error::{ReadError, Result};
use crate::fortran::{field_int, field_real, fixed_fields, numbers};
use crate::text::{Line, Span};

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

const SECTION: &str = "Cards E";

pub(crate) fn is_e(l: &Line<'_>) -> bool {
    l.body_starts_with("Function No.")
}

/// One function block, from its `Function No.` line.
pub(crate) fn parse(cur: &mut Cursor<'_>) -> Result<ForceFunction> {
    let l = cur.expect_line(SECTION, "a `Function No.` line")?;
    // ' Function No.', I4, 4X, A20
    let at = l.find("Function No.").unwrap_or(1);
    let nstart = at + "Function No.".len();
    let number = field_int(l.cols(nstart, nstart + 4)).map_err(|e| {
        ReadError::syntax(
            l.span().at_column(nstart + 1),
            format!("function number (I4): {e}"),
            l.to_text(),
        )
    })?;
    let title_start = nstart + 8;
    let title = crate::text::decode(crate::text::trim_end(l.cols(title_start, title_start + 20)));
    let nti = l
        .find("NTI(")
        .and_then(|p| {
            let eq = p + l.cols(p, l.bytes.len()).iter().position(|c| *c == b'=')?;
            let rest = l.cols(eq + 1, l.bytes.len());
            let end = rest
                .iter()
                .position(|c| c.is_ascii_alphabetic())
                .unwrap_or(rest.len());
            field_int(rest.get(..end)?).ok()
        })
        .unwrap_or(0);
    let what = format!("function {number}");
    // D0..D4 header and values (5F15.4).
    cur.skip_blank();
    let h = cur.expect_line(SECTION, &format!("the D0..D4 header of {what}"))?;
    if !h.contains("D0") {
        return Err(ReadError::syntax(
            h.span(),
            format!("the `D0 D1 D2 D3 D4` header of {what}"),
            h.to_text(),
        ));
    }
    let dl = cur.expect_line(SECTION, &format!("D0..D4 of {what}"))?;
    let d: [f64; 5] = read_fixed_n(&dl).ok_or_else(|| {
        ReadError::syntax(
            dl.span(),
            format!("five values D0..D4 (5F15.4) of {what}"),
            dl.to_text(),
        )
    })?;
    let mut f = ForceFunction {
        number,
        title,
        nti,
        d,
        parts: Vec::new(),
        span: l.span(),
        d_span: dl.span(),
    };
    cur.skip_blank();
    let Some(next) = cur.peek() else {
        return Err(cur.truncated(SECTION, format!("the first part of {what}")));
    };
    if let Some(p) = next.find("Function is Constant") {
        cur.advance();
        let v = field_real(next.cols(p + "Function is Constant".len(), next.bytes.len())).map_err(
            |e| {
                ReadError::syntax(
                    next.span(),
                    format!("the constant of {what}: {e}"),
                    next.to_text(),
                )
            },
        )?;
        f.parts.push(FunctionPart::Constant {
            value: v,
            span: next.span(),
        });
        if v != f.d[2] {
            cur.warn(
                next.span(),
                format!("{what}: printed constant {v} differs from D2 = {}", f.d[2]),
            );
        }
        return Ok(f);
    }
    for (which, present) in [("First", f.d[1] != 0.0), ("Second", f.d[2] != 0.0)] {
        if !present {
            continue;
        }
        cur.skip_furniture(&[]);
        let Some(pl) = cur.peek() else {
            return Err(cur.truncated(SECTION, format!("the {which} part of {what}")));
        };
        if !pl.contains(&format!("{which} Part of Function")) {
            if which == "Second" {
                cur.warn(
                    pl.span(),
                    format!(
                        "{what}: D2 = {} announces a second part that is not printed",
                        f.d[2]
                    ),
                );
                break;
            }
            return Err(ReadError::syntax(
                pl.span(),
                format!("`{which} Part of Function` of {what}"),
                pl.to_text(),
            ));
        }
        cur.advance();
        let part = if pl.contains("Polynomial") {
            parse_polynomial(cur, &what)?
        } else {
            parse_table(cur, &pl, &what)?
        };
        f.parts.push(part);
    }
    Ok(f)
}

fn read_fixed_n<const N: usize>(l: &Line<'_>) -> Option<[f64; N]> {
    read_fixed(l, &[15; N]).and_then(|v| <[f64; N]>::try_from(v).ok())
}

fn read_fixed(l: &Line<'_>, widths: &[usize]) -> Option<Vec<f64>> {
    let fields = fixed_fields(l.bytes, 0, widths);
    let fixed: Option<Vec<f64>> = fields.iter().map(|f| field_real(f).ok()).collect();
    match fixed {
        Some(v) if crate::text::trim(l.cols(widths.iter().sum(), l.bytes.len())).is_empty() => {
            Some(v)
        }
        _ => {
            // Columns shifted (a re-saved file): accept blank-separated numbers.
            let v = numbers(l.bytes).ok()?;
            (v.len() == widths.len()).then_some(v)
        }
    }
}

fn parse_polynomial(cur: &mut Cursor<'_>, what: &str) -> Result<FunctionPart> {
    cur.skip_blank();
    let h = cur.expect_line(SECTION, &format!("the coefficient header of {what}"))?;
    if !(h.contains("A0") || h.contains("B0")) {
        return Err(ReadError::syntax(
            h.span(),
            format!("the `A0 .. A5` header of {what}"),
            h.to_text(),
        ));
    }
    let cl = cur.expect_line(SECTION, &format!("the polynomial coefficients of {what}"))?;
    let c: [f64; 6] = read_fixed_n(&cl).ok_or_else(|| {
        ReadError::syntax(
            cl.span(),
            format!("six coefficients (6F15.6) of {what}"),
            cl.to_text(),
        )
    })?;
    Ok(FunctionPart::Polynomial {
        coefficients: c,
        span: cl.span(),
    })
}

fn parse_table(cur: &mut Cursor<'_>, pl: &Line<'_>, what: &str) -> Result<FunctionPart> {
    let dash = pl.find("- ").map(|p| p + 2).unwrap_or(0);
    let tp = pl.find("Tabular Points").unwrap_or(pl.bytes.len());
    let declared = field_int(pl.cols(dash, tp)).map_err(|e| {
        ReadError::syntax(
            pl.span(),
            format!("the point count of {what}: {e}"),
            pl.to_text(),
        )
    })?;
    cur.skip_blank();
    let h = cur.expect_line(SECTION, &format!("the `D F(D)` header of {what}"))?;
    if !h.contains("F(D)") {
        return Err(ReadError::syntax(
            h.span(),
            format!("the `D  F(D)` header of {what}"),
            h.to_text(),
        ));
    }
    let mut points = Vec::new();
    let mut spans = Vec::new();
    while (points.len() as i64) < declared {
        cur.skip_furniture(&[]);
        let Some(l) = cur.peek() else {
            return Err(cur.truncated(
                SECTION,
                format!("{what} declares {declared} points, {} read", points.len()),
            ));
        };
        match read_fixed_n::<2>(&l) {
            Some(v) => {
                points.push(v);
                spans.push(l.span());
                cur.advance();
            }
            None => break,
        }
    }
    if (points.len() as i64) != declared {
        cur.warn(
            pl.span(),
            format!(
                "{what} declares {declared} tabular points, {} are printed",
                points.len()
            ),
        );
    }
    Ok(FunctionPart::Table {
        points,
        spans,
        span: pl.span(),
    })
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
