//! Cards F: which functions act on which contact. F.1 plane–segment
//! contacts, F.3 segment–segment contacts (both read by the field layout of
//! the echo, not by its misleading column headers), and the F.8 harness-belt
//! summary.

use crate::cursor::{key_values, lookup, Cursor};
use crate::error::{ReadError, Result};
use crate::fortran::{field_int, field_int_or_zero, fixed_fields, numbers};
use crate::text::{Line, Span};
pub use atb_model::f::*;

pub(crate) fn is_f(l: &Line<'_>) -> bool {
    l.starts_page() && l.body_starts_with("Allowed Contacts and Associated Functions")
}

#[derive(Clone, Copy, PartialEq)]
enum Mode {
    Plane,
    Segment,
}

/// F.1 and F.3 echoes, across page breaks.
pub(crate) fn parse(
    cur: &mut Cursor<'_>,
    planes: &mut Vec<PlaneContact>,
    segs: &mut Vec<SegmentContact>,
) -> Result<()> {
    cur.advance();
    let mut mode = Mode::Plane;
    loop {
        cur.skip_furniture(&["Allowed Contacts"]);
        let Some(l) = cur.peek() else { break };
        if let Some(tag) = crate::text::card_tag(&l) {
            match tag.as_str() {
                "F.1" => mode = Mode::Plane,
                "F.3" => mode = Mode::Segment,
                _ => break,
            }
            cur.advance();
            continue;
        }
        if l.contains("Force Deflection") {
            mode = if l.contains("Plane") {
                Mode::Plane
            } else {
                Mode::Segment
            };
            cur.advance();
            continue;
        }
        if !is_numeric_line(&l) {
            break;
        }
        cur.advance();
        let titles_line = cur
            .peek()
            .filter(|t| !t.is_blank() && !is_numeric_line(t) && !t.starts_page());
        if titles_line.is_some() {
            cur.advance();
        }
        match mode {
            Mode::Plane => planes.push(plane_contact(&l, titles_line.as_ref())?),
            Mode::Segment => segs.push(segment_contact(&l, titles_line.as_ref())?),
        }
    }
    Ok(())
}

/// `'0', I7, '-', I3, I11, '-', I3, ...`: a `-` in column 9.
fn is_numeric_line(l: &Line<'_>) -> bool {
    l.bytes.first() == Some(&b'0')
        && l.bytes.get(8) == Some(&b'-')
        && field_int(l.cols(1, 8)).is_ok()
}

// '0', I7, '-', I3, I11, '-', I3, I8, 4I16, I12, I12
const WIDTHS: [usize; 13] = [7, 1, 3, 11, 1, 3, 8, 16, 16, 16, 16, 12, 12];

fn ints(l: &Line<'_>, n_fields: usize) -> Result<Vec<i64>> {
    let f = fixed_fields(l.bytes, 1, WIDTHS.get(..n_fields).unwrap_or(&WIDTHS));
    let mut out = Vec::new();
    let mut col = 2;
    for (k, field) in f.iter().enumerate() {
        let w = WIDTHS.get(k).copied().unwrap_or(0);
        if k == 1 || k == 4 {
            col += w;
            continue; // the '-' separators
        }
        let v = if k >= 11 {
            field_int_or_zero(field)
        } else {
            field_int(field)
        };
        match v {
            Ok(v) => out.push(v),
            Err(e) => {
                return Err(ReadError::syntax(
                    l.span().at_column(col),
                    format!(
                        "an integer field of {w} columns at column {col} of a contact card: {e}"
                    ),
                    l.to_text(),
                ))
            }
        }
        col += w;
    }
    Ok(out)
}

fn titles(t: Option<&Line<'_>>) -> ContactEchoTitles {
    match t {
        Some(t) => ContactEchoTitles {
            first: t.text(1, 21),
            segment: t.text(22, 26),
            functions: [
                t.text(27, 47),
                t.text(48, 68),
                t.text(69, 89),
                t.text(90, 110),
                t.text(111, 131),
            ],
            span: t.span(),
        },
        None => ContactEchoTitles {
            first: String::new(),
            segment: String::new(),
            functions: Default::default(),
            span: Span::default(),
        },
    }
}

fn at(v: &[i64], i: usize) -> i64 {
    v.get(i).copied().unwrap_or(0)
}

fn plane_contact(l: &Line<'_>, t: Option<&Line<'_>>) -> Result<PlaneContact> {
    let v = ints(l, 13)?;
    Ok(PlaneContact {
        plane: at(&v, 0),
        attached_segment: at(&v, 1),
        contact_segment: at(&v, 2),
        ellipsoid: at(&v, 3),
        functions: [at(&v, 4), at(&v, 5), at(&v, 6), at(&v, 7), at(&v, 8)],
        option: at(&v, 9),
        output: at(&v, 10),
        echo: titles(t),
        span: l.span(),
    })
}

fn segment_contact(l: &Line<'_>, t: Option<&Line<'_>>) -> Result<SegmentContact> {
    let v = ints(l, 12)?;
    Ok(SegmentContact {
        segment: at(&v, 0),
        ellipsoid: at(&v, 1),
        contact_segment: at(&v, 2),
        other_ellipsoid: at(&v, 3),
        functions: [at(&v, 4), at(&v, 5), at(&v, 6), at(&v, 7), at(&v, 8)],
        option: None,
        output: at(&v, 9),
        echo: titles(t),
        span: l.span(),
    })
}

pub(crate) fn is_f8(l: &Line<'_>) -> bool {
    l.starts_page() && l.body_starts_with("Harness-Belt System Input")
}

/// F.8 harness-belt input pages.
pub(crate) fn parse_f8(cur: &mut Cursor<'_>) -> Result<Harness> {
    let head = cur.expect_line("Cards F.8", "the harness page")?;
    let mut h = Harness {
        harness_count: 0,
        belts_per_harness: Vec::new(),
        points_per_belt: Vec::new(),
        maxitr: None,
        epsdel: None,
        belts: Vec::new(),
        span: head.span(),
    };
    loop {
        cur.skip_furniture(&["Harness-Belt System Input"]);
        let Some(l) = cur.peek() else { break };
        if l.starts_page() {
            break;
        }
        let kv = key_values(l.bytes);
        if l.contains("No. of Harnesses") {
            h.harness_count = lookup(&kv, "Harnesses").unwrap_or(0.0) as i64;
        } else if l.contains("No. of Belts per Harness") {
            let eq = l.find("=").unwrap_or(0);
            let mx = l.find("MAXITR").unwrap_or(l.bytes.len());
            h.belts_per_harness = numbers(l.cols(eq + 1, mx))
                .unwrap_or_default()
                .into_iter()
                .map(|x| x as i64)
                .collect();
            h.maxitr = lookup(&kv, "MAXITR");
            h.epsdel = lookup(&kv, "EPSDEL");
        } else if l.contains("No. of Points per Belt") {
            let eq = l.find("Belt =").map(|p| p + 6).unwrap_or(0);
            h.points_per_belt = numbers(l.cols(eq, l.bytes.len()))
                .unwrap_or_default()
                .into_iter()
                .map(|x| x as i64)
                .collect();
        } else if l.contains("Belt No.") && l.contains("Function Nos.") {
            let fpos = l.find("Function Nos.").map(|p| p + 13).unwrap_or(0);
            let slack = l.find("Reference Slack").unwrap_or(l.bytes.len());
            let hn = l.find("Harness No.").map(|p| p + 11).unwrap_or(0);
            let bn = l.find("Belt No.").unwrap_or(0);
            let harness = numbers(l.cols(hn, bn))
                .ok()
                .and_then(|v| v.first().copied())
                .unwrap_or(0.0) as i64;
            let belt = numbers(l.cols(bn + 8, fpos - 13))
                .ok()
                .and_then(|v| v.first().copied())
                .unwrap_or(0.0) as i64;
            let functions = numbers(l.cols(fpos, slack))
                .unwrap_or_default()
                .into_iter()
                .map(|x| x as i64)
                .collect();
            h.belts.push(HarnessBelt {
                harness,
                belt,
                functions,
                reference_slack: lookup(&kv, "Slack").unwrap_or(0.0),
                points: Vec::new(),
                references: Vec::new(),
                span: l.span(),
            });
        } else if l.contains("KS    KE")
            || l.contains("Base Reference")
            || l.body_starts_with("K ")
            || l.body_starts_with("K        X")
        {
            // table headers
        } else {
            match numbers(l.bytes) {
                Ok(v) if v.len() == 11 && v.iter().all(|x| x.fract() == 0.0) => {
                    if let Some(b) = h.belts.last_mut() {
                        b.points.push(v.into_iter().map(|x| x as i64).collect());
                    }
                }
                Ok(v) if v.len() == 13 => {
                    if let Some(b) = h.belts.last_mut() {
                        b.references.push(v);
                    }
                }
                _ => break,
            }
        }
        cur.advance();
    }
    Ok(h)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    fn line(s: &str) -> Line<'_> {
        Line {
            bytes: s.as_bytes(),
            number: 1,
            page: 1,
        }
    }

    #[test]
    fn negative_ellipsoid_runs_together() {
        let l = line("0      2- 17         10--10       7               0               8               3               9          -2           0");
        let c = plane_contact(&l, None).unwrap();
        assert_eq!(
            (c.plane, c.attached_segment, c.contact_segment, c.ellipsoid),
            (2, 17, 10, -10)
        );
        assert_eq!(c.functions, [7, 0, 8, 3, 9]);
        assert_eq!((c.option, c.output), (-2, 0));
        assert_eq!(c.roles()[2], SlotRole::RFactor(8));
        assert!(!c.is_rate_dependent());
    }

    #[test]
    fn sled_first_card_and_titles() {
        let n = line("0      1- 16          1-  1      13             -20             -21               0              14           1           0");
        let t = line(" SEAT. 6 DEGREE OFF H  LT  STIFF SURFACES       DAMPING COEFF. C=900 RATE OF DEFLEC.                           FRICTION FUNC.      ");
        let c = plane_contact(&n, Some(&t)).unwrap();
        assert_eq!(c.functions, [13, -20, -21, 0, 14]);
        assert_eq!(c.echo.first, "SEAT. 6 DEGREE OFF H");
        assert_eq!(c.echo.segment, "LT");
        assert_eq!(c.echo.functions[1], "DAMPING COEFF. C=900");
        assert_eq!(c.echo.functions[3], "");
        assert_eq!(c.echo.functions[4], "FRICTION FUNC.");
        assert!(c.is_rate_dependent());
        assert_eq!(c.roles()[1], SlotRole::RateDeflection(20));
    }

    #[test]
    fn bad_field_names_its_column() {
        let l = line("0      1- 16          1-  1      1x             -20");
        let e = plane_contact(&l, None).unwrap_err().to_string();
        assert!(e.contains("column 28"), "{e}");
    }
}
