//! Cards G (routines INPUT_INITIAL_CONDITIONS, INPUT_LINEAR, INPUT_ORIENT):
//! G.1 (I1 and I3; a fixed deck also J1), one G.2 card per articulated body
//! (its reference segment's position and velocity), one G.3.a card per
//! segment (angles, angular velocity, IYPR), G.3.b when IYPR(1) < 0, and the
//! equilibrium cards G.4–G.6 when I1 = 15 (kept by label).

use atb_model::g::{InitialPosition, InitialRotation};
use atb_model::Cards;

use super::{at, f3, i, rs, span0, take_by_label, write_extra, Result};
use crate::sink::Sink;
use crate::source::Source;

const G2: &str = "6F10.0, 2I3";
const G3: &str = "6F10.0, 4I3";

/// Reference segments: segment 1 and every segment after a null joint.
pub fn reference_segments(cards: &Cards) -> Vec<i64> {
    let mut r = vec![1];
    r.extend(
        cards
            .joints
            .iter()
            .filter(|j| j.parent == 0)
            .map(|j| j.child),
    );
    r.retain(|k| *k <= cards.segments.len() as i64);
    r
}

pub fn read(src: &mut dyn Source, cards: &mut Cards) -> Result<()> {
    src.skip_comments();
    let ic = &mut cards.initial_conditions;
    if src.fixed() {
        let g1 = src.read("G.1", "30X, 2I4, 8X, I4", 3)?;
        ic.i1 = Some(at(&g1, 0).i());
        ic.j1 = Some(at(&g1, 1).i());
        ic.i3 = Some(at(&g1, 2).i());
        ic.span = Some(span0(&g1));
        if at(&g1, 1).i() != 0 {
            // G.1.b: no longer used (INPUT_INITIAL_CONDITIONS).
            src.skip_record("G.1.b")?;
        }
    } else {
        let g1 = src.read("G.1", "2I4", 2)?;
        ic.i1 = Some(at(&g1, 0).i());
        ic.j1 = Some(0);
        ic.i3 = Some(at(&g1, 1).i());
        ic.span = Some(span0(&g1));
    }
    let refs = reference_segments(cards);
    src.skip_comments();
    for k in &refs {
        let v = src.read("G.2", G2, 8)?;
        let symbol = cards
            .segment(*k)
            .map(|s| s.symbol.clone())
            .unwrap_or_default();
        cards.initial_conditions.positions.push(InitialPosition {
            segment: *k,
            symbol,
            position: f3(&v, 0),
            velocity: f3(&v, 3),
            iref2: at(&v, 6).i(),
            iref4: at(&v, 7).i(),
            span: span0(&v),
        });
    }
    src.skip_comments();
    for k in 1..=cards.segments.len() as i64 {
        let v = src.read("G.3.a", G3, 10)?;
        let iypr: Vec<i64> = (6..10).map(|j| at(&v, j).i()).collect();
        let projection = if iypr.first().is_some_and(|x| *x < 0) {
            src.read("G.3.b", G3, 10)?.iter().map(|x| x.f()).collect()
        } else {
            Vec::new()
        };
        let symbol = cards
            .segment(k)
            .map(|s| s.symbol.clone())
            .unwrap_or_default();
        cards.initial_conditions.rotations.push(InitialRotation {
            segment: k,
            symbol,
            angles_deg: f3(&v, 0),
            angular_velocity_deg: f3(&v, 3),
            iypr,
            projection,
            span: span0(&v),
        });
    }
    if cards.initial_conditions.i1 == Some(15) {
        for p in ["G.4", "G.5", "G.6"] {
            take_by_label(src, p, "G", cards)?;
        }
    }
    Ok(())
}

pub fn write(sink: &mut dyn Sink, cards: &Cards) {
    let ic = &cards.initial_conditions;
    let (i1, i3) = (ic.i1.unwrap_or(0), ic.i3.unwrap_or(0));
    if sink.fixed() {
        sink.write("G.1", "30X, 2I4, 8X, I4", &[i(i1), i(0), i(i3)]);
    } else {
        sink.write("G.1", "2I4", &[i(i1), i(i3)]);
    }
    for k in reference_segments(cards) {
        let p = ic.positions.iter().find(|p| p.segment == k);
        let mut v = rs(&p.map(|p| p.position).unwrap_or_default());
        v.extend(rs(&p.map(|p| p.velocity).unwrap_or_default()));
        v.extend([
            i(p.map(|p| p.iref2).unwrap_or(0)),
            i(p.map(|p| p.iref4).unwrap_or(0)),
        ]);
        sink.write("G.2", G2, &v);
    }
    for k in 1..=cards.segments.len() as i64 {
        let g = ic.rotations.iter().find(|r| r.segment == k);
        let mut v = rs(&g.map(|g| g.angles_deg).unwrap_or_default());
        v.extend(rs(&g.map(|g| g.angular_velocity_deg).unwrap_or_default()));
        let mut iypr = g.map(|g| g.iypr.clone()).unwrap_or_default();
        iypr.resize(4, 0);
        v.extend(iypr.iter().map(|x| i(*x)));
        sink.write("G.3.a", G3, &v);
        if let Some(g) = g.filter(|g| !g.projection.is_empty()) {
            let p: Vec<_> = g
                .projection
                .iter()
                .enumerate()
                .map(|(j, x)| if j < 6 { super::r(*x) } else { i(*x as i64) })
                .collect();
            sink.write("G.3.b", G3, &p);
        }
    }
    write_extra(sink, cards, "G");
}
