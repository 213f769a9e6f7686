//! Cards G (initial positions, velocities, rotations) and the H-card summary
//! ("Tabular Time History Control Parameters") printed after them.

use serde::{Deserialize, Serialize};

use crate::cursor::{get, indexed_rows, vec3, Cursor};
use crate::fortran::numbers;
use crate::text::{Line, Span};

/// G.2: initial linear position (UNITL, IREF4 reference) and velocity
/// (UNITL/UNITT, inertial) of a segment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InitialPosition {
    pub segment: i64,
    pub symbol: String,
    pub position: [f64; 3],
    pub velocity: [f64; 3],
    pub iref2: i64,
    pub iref4: i64,
    pub span: Span,
}

/// G.3: initial yaw/pitch/roll (deg) and local angular velocity (deg/UNITT).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InitialRotation {
    pub segment: i64,
    pub symbol: String,
    pub angles_deg: [f64; 3],
    pub angular_velocity_deg: [f64; 3],
    /// IYPR: the rotation sequence (three axis numbers) and the reference.
    pub iypr: Vec<i64>,
    pub span: Span,
}

/// The G cards as echoed, with the notes ATB prints after them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct InitialConditions {
    pub positions: Vec<InitialPosition>,
    pub rotations: Vec<InitialRotation>,
    /// Prose and harness-play (HBPLAY) lines printed after G.3, kept verbatim.
    pub notes: Vec<(Span, String)>,
    pub span: Option<Span>,
}

/// One H-card request: which points, segments or joints, and their
/// reference segments.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimeHistoryRequest {
    /// `H.1` … `H.12`.
    pub card: String,
    pub count: i64,
    pub items: Vec<i64>,
    pub references: Vec<i64>,
    pub span: Span,
}

pub(crate) fn is_g(l: &Line<'_>) -> bool {
    l.starts_page() && l.body_starts_with("Subroutine INPUT_INITIAL Input")
}

pub(crate) fn parse(cur: &mut Cursor<'_>, out: &mut InitialConditions) {
    let head = cur.advance();
    out.span = head.map(|h| h.span());
    loop {
        cur.skip_furniture(&["Subroutine INPUT_INITIAL"]);
        let Some(l) = cur.peek() else { break };
        if l.starts_page() || l.contains("Tabular Time History Control Parameters") {
            break;
        }
        if l.contains("Initial Positions")
            || l.contains("Initial Angular Rotation")
            || is_g_header(&l)
        {
            cur.advance();
            continue;
        }
        let rows = indexed_rows(cur, 5, 9, None, &[]);
        if !rows.is_empty() {
            for r in rows {
                let v = &r.values;
                if v.len() == 8 {
                    out.positions.push(InitialPosition {
                        segment: r.index,
                        symbol: r.symbol,
                        position: vec3(v, 0),
                        velocity: vec3(v, 3),
                        iref2: get(v, 6) as i64,
                        iref4: get(v, 7) as i64,
                        span: r.span,
                    });
                } else if v.len() >= 6 {
                    out.rotations.push(InitialRotation {
                        segment: r.index,
                        symbol: r.symbol,
                        angles_deg: vec3(v, 0),
                        angular_velocity_deg: vec3(v, 3),
                        iypr: v.iter().skip(6).map(|x| *x as i64).collect(),
                        span: r.span,
                    });
                } else {
                    out.notes
                        .push((r.span, format!("{} {} {:?}", r.index, r.symbol, r.values)));
                }
            }
            continue;
        }
        if is_g_note(&l) {
            out.notes.push((l.span(), l.to_text().trim().to_string()));
            cur.advance();
            continue;
        }
        break;
    }
}

fn is_g_header(l: &Line<'_>) -> bool {
    l.contains("Segment ") && (l.contains("Position") || l.contains("Rotation"))
        || l.contains("(IREF4 Reference)")
        || l.contains("(IYPR4 Reference)")
        || l.contains("No. Seg")
}

fn is_g_note(l: &Line<'_>) -> bool {
    l.contains("velocities have been set")
        || l.contains("for all nonvehicle body segments")
        || l.contains("and angular velocities were determined")
        || l.contains("HBPLAY")
        || l.body_starts_with("NL(")
        || l.body_starts_with("BB ")
}

pub(crate) fn is_h(l: &Line<'_>) -> bool {
    l.contains("Tabular Time History Control Parameters")
}

/// The H-card summary: `H. n  KSG  items...` lines with their `Ref` lines.
pub(crate) fn parse_h(
    cur: &mut Cursor<'_>,
    out: &mut Vec<TimeHistoryRequest>,
    notes: &mut Vec<(Span, String)>,
) {
    cur.advance();
    loop {
        cur.skip_blank();
        let Some(l) = cur.peek() else { break };
        if l.starts_page() {
            break;
        }
        let body = l.body();
        if l.contains("Type  KSG") {
            cur.advance();
            continue;
        }
        if body.starts_with(b"H.") {
            let card_end = 4.min(body.len());
            let card = crate::text::decode(body.get(..card_end).unwrap_or(&[])).replace(' ', "");
            let v = numbers(body.get(card_end..).unwrap_or(&[])).unwrap_or_default();
            out.push(TimeHistoryRequest {
                card,
                count: v.first().copied().unwrap_or(0.0) as i64,
                items: v.iter().skip(1).map(|x| *x as i64).collect(),
                references: Vec::new(),
                span: l.span(),
            });
            cur.advance();
            continue;
        }
        if body.starts_with(b"Ref")
            && !body.starts_with(b"Ref Origin")
            && !body.starts_with(b"Ref Axes")
        {
            let refs = numbers(body.get(3..).unwrap_or(&[])).unwrap_or_default();
            if let Some(last) = out.last_mut() {
                last.references.extend(refs.into_iter().map(|x| x as i64));
            }
            cur.advance();
            continue;
        }
        if body.starts_with(b"Note:")
            || body.starts_with(b"All accelerometer output")
            || body.starts_with(b"Ref Origin")
            || body.starts_with(b"Ref Axes")
        {
            notes.push((l.span(), l.to_text().trim().to_string()));
            cur.advance();
            continue;
        }
        break;
    }
}
