//! Page 1 banner and Cards A: program version, date, run description,
//! units, gravity, integration control and the NPRT print-control array.

use crate::cursor::{key_values, lookup, Cursor};
use crate::error::{ReadError, Result};
use crate::fortran::{field_int, fixed_fields};
use crate::text::{card_tag, decode, trim, Span};
pub use atb_model::a::*;

const SECTION: &str = "Cards A";

/// Read the banner (page 1) up to and including Cards A.
pub(crate) fn parse(cur: &mut Cursor<'_>) -> Result<Header> {
    let first =
        cur.lines
            .iter()
            .find(|l| !l.is_blank())
            .ok_or_else(|| ReadError::NotAtbOutput {
                reason: "the file is empty".into(),
            })?;
    let banner_ok = first.starts_page()
        && (first.contains("Articulated Total Body") || first.contains("(ATB)"));
    if !banner_ok {
        return Err(ReadError::NotAtbOutput {
            reason: format!(
                "no ATB banner on page 1 (line {} reads {:?})",
                first.number,
                truncate(&first.to_text(), 60)
            ),
        });
    }
    let mut program = None;
    let mut cards_a = None;
    for (i, l) in cur.lines.iter().enumerate() {
        if program.is_none() && l.contains("PROGRAM ATB") {
            program = Some(*l);
        }
        if card_tag(l).as_deref() == Some("A") {
            cards_a = Some(i);
            break;
        }
        if l.number > 400 {
            break;
        }
    }
    let a_idx = cards_a.ok_or_else(|| ReadError::Missing {
        what: "Cards A".into(),
        after: cur
            .lines
            .get(400.min(cur.lines.len().saturating_sub(1)))
            .map(|l| l.span()),
    })?;
    let (program_line, program_version, program_span) = match program {
        Some(l) => {
            let text = l.to_text().trim().to_string();
            let version = text
                .split_whitespace()
                .skip_while(|w| *w != "Version")
                .nth(1)
                .unwrap_or("")
                .to_string();
            (text, version, l.span())
        }
        None => (String::new(), String::new(), Span::default()),
    };
    cur.pos = a_idx;
    let a_line = cur.expect_line(SECTION, "the Cards A line")?;
    let tag_at = a_line.find("Cards").unwrap_or(a_line.bytes.len());
    let date = decode(trim(a_line.cols(1, tag_at)));

    // Lines up to the UNITL line hold the two description lines.
    let rest = cur.lines.get(cur.pos..).unwrap_or(&[]);
    let units_rel = rest
        .iter()
        .take(12)
        .position(|l| l.contains("UNITL"))
        .ok_or_else(|| cur.truncated(SECTION, "the UNITL/UNITM/UNITT line (card A.3)"))?;
    let between = rest.get(..units_rel).unwrap_or(&[]);
    let (description, description_spans) = if let [_, d1, d2, _, _] = between {
        // Printed layout: blank, comment 1, comment 2, blank, blank.
        ([d1.text(1, 81), d2.text(1, 81)], [d1.span(), d2.span()])
    } else {
        let mut d = between.iter().filter(|l| !l.is_blank());
        let (a, b) = (d.next(), d.next());
        let text = |l: Option<&crate::text::Line<'_>>| l.map(|l| l.text(1, 81)).unwrap_or_default();
        let span = |l: Option<&crate::text::Line<'_>>| l.map(|l| l.span()).unwrap_or(a_line.span());
        ([text(a), text(b)], [span(a), span(b)])
    };
    cur.pos += units_rel;
    let ul = cur.expect_line(SECTION, "card A.3")?;
    let unit = |key: &str| -> String {
        ul.find(key)
            .map(|i| {
                let start = i + key.len();
                // `UNITL = ` then an A4 field.
                let eq = ul
                    .cols(start, start + 3)
                    .iter()
                    .position(|c| *c == b'=')
                    .map(|p| start + p + 2);
                let s = eq.unwrap_or(start + 3);
                ul.text(s, s + 4)
            })
            .unwrap_or_default()
    };
    let units = Units {
        length: unit("UNITL"),
        mass: unit("UNITM"),
        time: unit("UNITT"),
    };
    let gravity = ul
        .find("(")
        .and_then(|o| {
            let close = ul.bytes.iter().skip(o).position(|c| *c == b')')? + o;
            let inner = ul.cols(o + 1, close);
            let v: Vec<f64> = inner
                .split(|c| *c == b',')
                .map(crate::fortran::field_real)
                .collect::<std::result::Result<_, _>>()
                .ok()?;
            <[f64; 3]>::try_from(v).ok()
        })
        .ok_or_else(|| {
            ReadError::syntax(
                ul.span(),
                "a gravity vector `( x, y, z)` on card A.3",
                ul.to_text(),
            )
        })?;
    let kv_units = key_values(ul.cols(ul.find(")").unwrap_or(0), ul.bytes.len()));
    let g = lookup(&kv_units, "G")
        .ok_or_else(|| ReadError::syntax(ul.span(), "`G = value` on card A.3", ul.to_text()))?;

    cur.skip_blank();
    let il = cur.expect_line(SECTION, "card A.4 (NDINT, NSTEPS, DT, H0, HMAX, HMIN)")?;
    let kv = key_values(il.bytes);
    let need = |k: &str| {
        lookup(&kv, k).ok_or_else(|| {
            ReadError::syntax(
                il.span(),
                format!("`{k} = value` on card A.4"),
                il.to_text(),
            )
        })
    };
    let ndint = need("NDINT")? as i64;
    let nsteps = need("NSTEPS")? as i64;
    let dt = need("DT")?;
    let h0 = need("H0")?;
    let hmax = need("HMAX")?;
    let hmin = need("HMIN")?;

    // `0 NPRT Array`, a header of 1..36, then the values in I3 fields from column 4.
    cur.skip_blank();
    let nl = cur.expect_line(SECTION, "the NPRT array (card A.5)")?;
    if !nl.contains("NPRT") {
        return Err(ReadError::syntax(
            nl.span(),
            "`NPRT Array` (card A.5)",
            nl.to_text(),
        ));
    }
    let _header = cur.expect_line(SECTION, "the NPRT index header")?;
    let vl = cur.expect_line(SECTION, "the 36 NPRT values")?;
    let fields = fixed_fields(vl.bytes, 3, &[3; 36]);
    let mut nprt = Vec::with_capacity(36);
    for (k, f) in fields.iter().enumerate() {
        match field_int(f) {
            Ok(v) => nprt.push(v),
            Err(e) => {
                return Err(ReadError::syntax(
                    vl.span().at_column(4 + 3 * k),
                    format!("NPRT({}) as an I3 field: {e}", k + 1),
                    vl.to_text(),
                ))
            }
        }
    }
    Ok(Header {
        program_version,
        program_line,
        program_span,
        date,
        description,
        description_spans,
        units,
        gravity,
        g,
        ndint,
        nsteps,
        dt,
        h0,
        hmax,
        hmin,
        nprt,
        span: a_line.span(),
        units_span: ul.span(),
        integration_span: il.span(),
        nprt_span: vl.span(),
    })
}

fn truncate(s: &str, n: usize) -> String {
    s.chars().take(n).collect()
}
