//! Cards G (initial positions, velocities, rotations) and the H-card summary
//! ("Tabular Time History Control Parameters") printed after them.

use crate::cursor::{get, indexed_rows, vec3, Cursor};
use crate::fortran::numbers;
use crate::text::{Line, Span};
pub use atb_model::g::*;

pub(crate) fn is_g(l: &Line<'_>) -> bool {
    l.starts_page() && l.body_starts_with("Subroutine INPUT_INITIAL Input")
}

pub(crate) fn parse(cur: &mut Cursor<'_>, out: &mut InitialConditions) {
    let head = cur.advance();
    if let Some(h) = head {
        // `I1 =    0,  J1 =    0,  I3 =    0` on the page title (format 110).
        let kv = crate::cursor::key_values(h.bytes);
        out.i1 = crate::cursor::lookup(&kv, "I1").map(|v| v as i64);
        out.j1 = crate::cursor::lookup(&kv, "J1").map(|v| v as i64);
        out.i3 = crate::cursor::lookup(&kv, "I3").map(|v| v as i64);
    }
    out.span = head.map(|h| h.span());
    let mut note: Option<Note> = None;
    loop {
        cur.skip_furniture(&["Subroutine INPUT_INITIAL"]);
        let Some(l) = cur.peek() else { break };
        if l.starts_page() || is_h(&l) {
            break;
        }
        if is_hbplay(&l) {
            flush_note(&mut note, &mut out.notes);
            if let Some(hp) = parse_hbplay(cur) {
                out.harness_play.push(hp);
            }
            continue;
        }
        if l.contains("Initial Positions")
            || l.contains("Initial Angular Rotation")
            || is_g_header(&l)
        {
            flush_note(&mut note, &mut out.notes);
            cur.advance();
            continue;
        }
        let rows = indexed_rows(cur, 5, 9, None, &[]);
        if !rows.is_empty() {
            flush_note(&mut note, &mut out.notes);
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
                        projection: Vec::new(),
                        span: r.span,
                    });
                } else {
                    out.notes.push(Note {
                        kind: NoteKind::Other,
                        text: crate::text::decode(crate::text::trim(r_line(cur, r.span))),
                        span: r.span,
                    });
                }
            }
            continue;
        }
        // Prose: the velocity rule (formats 135/140/145), reader messages,
        // the G.3.b and G.4–G.6 echoes. A line that starts a paragraph (`0` in
        // column 1, or after a blank line) starts a new note.
        let text = l.to_text();
        let text = text.get(1..).unwrap_or("").trim();
        let starts = l.bytes.first() == Some(&b'0') || note.is_none();
        match note.as_mut() {
            Some(n) if !starts => {
                n.text.push(' ');
                n.text.push_str(text);
            }
            _ => {
                flush_note(&mut note, &mut out.notes);
                note = Some(Note {
                    kind: NoteKind::Other,
                    text: text.to_string(),
                    span: l.span(),
                });
            }
        }
        cur.advance();
        if cur.peek().is_some_and(|n| n.is_blank()) {
            flush_note(&mut note, &mut out.notes);
        }
    }
    flush_note(&mut note, &mut out.notes);
}

/// The text of the line at `span` (for a row that is kept as a note).
fn r_line<'a>(cur: &Cursor<'a>, span: Span) -> &'a [u8] {
    cur.lines
        .iter()
        .find(|l| l.number == span.line)
        .map(|l| l.bytes)
        .unwrap_or(&[])
}

fn flush_note(note: &mut Option<Note>, out: &mut Vec<Note>) {
    if let Some(mut n) = note.take() {
        n.kind = note_kind(&n.text);
        out.push(n);
    }
}

fn note_kind(text: &str) -> NoteKind {
    let t = text.to_ascii_lowercase();
    if t.contains("velocities have been set")
        || t.contains("velocities were determined")
        || (t.contains("initial velocit") && t.contains("card"))
    {
        NoteKind::VelocityRule
    } else if t.contains("ignored")
        || t.contains("designated as a vehicle")
        || t.contains("no longer used")
        || t.contains("computed from cards g.3.b")
        || t.contains("segment number")
    {
        NoteKind::ReaderMessage
    } else {
        NoteKind::Other
    }
}

fn is_g_header(l: &Line<'_>) -> bool {
    l.contains("Segment ") && (l.contains("Position") || l.contains("Rotation"))
        || l.contains("(IREF4 Reference)")
        || l.contains("(IYPR4 Reference)")
        || l.contains("No. Seg")
}

/// `0 HBPLAY Time =     0.000 msec. NH,NB,NPTS NT=     1     1    11   103`
pub(crate) fn is_hbplay(l: &Line<'_>) -> bool {
    l.body_starts_with("HBPLAY")
}

/// An HBPLAY block: the title line, then `NL(1)=` integers and `BB   =`
/// reals, each possibly continued on lines of numbers alone.
pub(crate) fn parse_hbplay(cur: &mut Cursor<'_>) -> Option<HarnessPlay> {
    let l = cur.advance()?;
    let kv = crate::cursor::key_values(l.bytes);
    let time_ms = crate::cursor::lookup(&kv, "Time").unwrap_or(f64::NAN);
    let header = l
        .find("NT=")
        .map(|i| numbers(l.cols(i + 3, l.bytes.len())).unwrap_or_default())
        .unwrap_or_default()
        .into_iter()
        .map(|x| x as i64)
        .collect();
    let mut hp = HarnessPlay {
        time_ms,
        header,
        nl: Vec::new(),
        bb: Vec::new(),
        span: l.span(),
    };
    let mut last_bb = false;
    while let Some(n) = cur.peek() {
        let body = n.body();
        if n.is_blank() || n.starts_page() || is_hbplay(&n) {
            break;
        }
        let after_eq = |b: &[u8]| {
            b.iter()
                .position(|c| *c == b'=')
                .map(|i| numbers(b.get(i + 1..).unwrap_or(&[])).unwrap_or_default())
                .unwrap_or_default()
        };
        if body.starts_with(b"NL(") {
            hp.nl.extend(after_eq(body).into_iter().map(|x| x as i64));
            last_bb = false;
        } else if body.starts_with(b"BB") {
            hp.bb.extend(after_eq(body));
            last_bb = true;
        } else if let Ok(v) = numbers(body) {
            if v.is_empty() {
                break;
            }
            if last_bb {
                hp.bb.extend(v);
            } else {
                hp.nl.extend(v.into_iter().map(|x| x as i64));
            }
        } else {
            break;
        }
        cur.advance();
    }
    Some(hp)
}

pub(crate) fn is_h(l: &Line<'_>) -> bool {
    l.contains("Tabular Time History Control Parameters")
}

/// The H-card summary: `H. n  KSG  items...` lines with their `Ref` lines.
pub(crate) fn parse_h(
    cur: &mut Cursor<'_>,
    out: &mut Vec<TimeHistoryRequest>,
    notes: &mut Vec<Note>,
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
                items: v.iter().skip(1).map(|x| *x as i64).collect(),
                ..TimeHistoryRequest::new(&card, v.first().copied().unwrap_or(0.0) as i64, l.span())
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
            notes.push(Note {
                kind: NoteKind::TimeHistory,
                text: l.to_text().trim().to_string(),
                span: l.span(),
            });
            cur.advance();
            continue;
        }
        break;
    }
}
