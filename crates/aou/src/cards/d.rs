//! Cards D: contact surfaces. D.1 counts, D.2 planes, D.5 additional
//! ellipsoids, D.7 segment symmetry, D.8 spring-dampers.

use crate::cursor::{get, vec3, Cursor};
use crate::error::{ReadError, Result};
use crate::fortran::{field_int, numbers};
use crate::text::{Line, Span};
pub use atb_model::d::*;

const D2: &str = "Cards D.2";

pub(crate) fn is_d1(l: &Line<'_>) -> bool {
    l.contains("NPL") && l.contains("NBLT") && l.contains("NEXTCD")
}

pub(crate) fn parse_d1(cur: &mut Cursor<'_>) -> Result<ContactCounts> {
    cur.advance();
    let l = cur.expect_line("Card D.1", "the D.1 counts")?;
    let body = match l.find("Card") {
        Some(p) => l.cols(0, p),
        None => l.bytes,
    };
    let v = numbers(body).map_err(|(c, t)| {
        ReadError::syntax(l.span().at_column(c + 1), "12 integers of card D.1", t)
    })?;
    if v.len() != 12 {
        return Err(ReadError::syntax(
            l.span(),
            format!("12 integers of card D.1, found {}", v.len()),
            l.to_text(),
        ));
    }
    let i = |k: usize| get(&v, k) as i64;
    Ok(ContactCounts {
        npl: i(0),
        nblt: i(1),
        nbag: i(2),
        nelp: i(3),
        nq: i(4),
        nsd: i(5),
        nhrnss: i(6),
        nwindf: i(7),
        njntfold: i(8),
        nforce: i(9),
        nwater: i(10),
        nextcd: i(11),
        span: l.span(),
    })
}

pub(crate) fn is_d2(l: &Line<'_>) -> bool {
    l.contains("Plane Inputs") || plane_number_line(l)
}

fn plane_number_line(l: &Line<'_>) -> bool {
    l.body_starts_with("Plane No.")
}

/// Planes, from a `Plane Inputs` line through every `Plane No.` block,
/// across the page breaks ATB puts every seven planes.
pub(crate) fn parse_d2(cur: &mut Cursor<'_>, out: &mut Vec<Plane>) -> Result<()> {
    loop {
        cur.skip_furniture(&["Plane Inputs"]);
        let Some(l) = cur.peek() else { break };
        if l.contains("Plane Inputs") && !l.starts_page() {
            cur.advance();
            continue;
        }
        if !plane_number_line(&l) {
            break;
        }
        cur.advance();
        // '0 Plane No.', I4, 4X, A20
        let at = l.find("Plane No.").unwrap_or(2);
        let nstart = at + "Plane No.".len();
        let number = field_int(l.cols(nstart, nstart + 4)).map_err(|e| {
            ReadError::syntax(
                l.span().at_column(nstart + 1),
                format!("plane number (I4): {e}"),
                l.to_text(),
            )
        })?;
        let name_start = nstart + 8;
        let raw = l.cols(name_start, name_start + 20);
        let name = crate::text::decode(crate::text::trim_end(raw));
        let mut points = [[f64::NAN; 3]; 3];
        let mut point_spans = [Span::default(); 3];
        let mut k = 0;
        while k < 3 {
            let p = cur.expect_line(D2, &format!("point {} of plane {number}", k + 1))?;
            if p.is_blank()
                || (p.contains("X") && p.contains("Y") && p.contains("Z") && !p.contains("Point"))
            {
                continue;
            }
            let label = format!("Point {}", k + 1);
            let Some(pa) = p.find(&label) else {
                return Err(ReadError::syntax(
                    p.span(),
                    format!("`{label}` of plane {number}"),
                    p.to_text(),
                ));
            };
            let v = numbers(p.cols(pa + label.len(), p.bytes.len())).map_err(|(c, t)| {
                ReadError::syntax(
                    p.span().at_column(pa + label.len() + c + 1),
                    "three coordinates",
                    t,
                )
            })?;
            if v.len() != 3 {
                return Err(ReadError::syntax(
                    p.span(),
                    format!("three coordinates of {label}"),
                    p.to_text(),
                ));
            }
            if let (Some(slot), Some(sp)) = (points.get_mut(k), point_spans.get_mut(k)) {
                *slot = vec3(&v, 0);
                *sp = p.span();
            }
            k += 1;
        }
        out.push(Plane {
            number,
            name,
            points,
            span: l.span(),
            point_spans,
        });
    }
    Ok(())
}

pub(crate) fn is_d5(l: &Line<'_>) -> bool {
    l.starts_page() && l.body_starts_with("Additional Ellipsoid Input")
}

pub(crate) fn parse_d5(cur: &mut Cursor<'_>, out: &mut Vec<AdditionalEllipsoid>) {
    cur.advance();
    loop {
        cur.skip_furniture(&["Additional Ellipsoid Input"]);
        let Some(l) = cur.peek() else { break };
        if l.contains("Semiaxes") || l.contains("No.") && l.contains("X") {
            cur.advance();
            continue;
        }
        match numbers(l.bytes) {
            Ok(v) if v.len() == 13 => {
                out.push(AdditionalEllipsoid {
                    number: get(&v, 0) as i64,
                    semiaxes: vec3(&v, 1),
                    offset: vec3(&v, 4),
                    rotation_deg: vec3(&v, 7),
                    powers: vec3(&v, 10),
                    span: l.span(),
                });
                cur.advance();
            }
            _ => break,
        }
    }
}

pub(crate) fn is_d7(l: &Line<'_>) -> bool {
    l.contains("Body Segment Symmetry Input")
}

pub(crate) fn parse_d7(cur: &mut Cursor<'_>) -> Option<Symmetry> {
    cur.advance();
    let mut nsym = Vec::new();
    let mut span = None;
    loop {
        cur.skip_blank();
        let Some(l) = cur.peek() else { break };
        if l.contains("Seg No.") {
            cur.advance();
        } else if let Some(p) = l.find("NSYM(J)") {
            match numbers(l.cols(p + 7, l.bytes.len())) {
                Ok(v) => nsym.extend(v.into_iter().map(|x| x as i64)),
                Err(_) => break,
            }
            span.get_or_insert(l.span());
            cur.advance();
        } else {
            break;
        }
    }
    span.map(|span| Symmetry { nsym, span })
}

pub(crate) fn is_d8(l: &Line<'_>) -> bool {
    l.contains("Spring  Dampers  Function  Input")
}

pub(crate) fn parse_d8(cur: &mut Cursor<'_>, out: &mut Vec<SpringDamper>) {
    cur.advance();
    loop {
        cur.skip_furniture(&[]);
        let Some(l) = cur.peek() else { break };
        if l.contains("Coordinates of Attachment")
            || l.contains("Segment M")
            || l.contains("No.  M")
        {
            cur.advance();
            continue;
        }
        match numbers(l.bytes) {
            Ok(v) if v.len() == 14 => {
                out.push(SpringDamper {
                    number: get(&v, 0) as i64,
                    segment_m: get(&v, 1) as i64,
                    segment_n: get(&v, 2) as i64,
                    point_m: vec3(&v, 3),
                    point_n: vec3(&v, 6),
                    d0: get(&v, 9),
                    spring: [get(&v, 10), get(&v, 11)],
                    damping: [get(&v, 12), get(&v, 13)],
                    span: l.span(),
                });
                cur.advance();
            }
            _ => break,
        }
    }
}
