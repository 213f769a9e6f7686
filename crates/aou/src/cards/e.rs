//! Cards E: user-defined functions, and [`ForceFunction::eval`], which
//! evaluates them exactly as ATB's routine EVALFD does.
//!
//! The echo rounds table ordinates to four decimals (`860.0001`); we keep
//! what is printed, because that is what an expert can check against.

use crate::cursor::Cursor;
use crate::error::{ReadError, Result};
use crate::fortran::{field_int, field_real, fixed_fields, numbers};
use crate::text::Line;
pub use atb_model::e::*;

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
