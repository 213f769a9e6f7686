//! Cards F (routines INPUT_PLANE_FORCE, INPUT_SEG_SEG_FORCE and the harness
//! reader): how many contacts each plane has (F.1.a, 18 a card) and one card
//! per plane contact (F.1.b); the same per segment (F.3.a, F.3.b); the F.4.a
//! counts (one per joint); and the harness belts (F.8). Belt contacts (F.2)
//! and the air-bag groups are kept by label.

use atb_model::f::{Harness, HarnessBelt};
use atb_model::{Cards, PlaneContact, SegmentContact};

use super::{at, i, r, read_array, rs, span0, take_by_label, write_array, write_extra, Result};
use crate::sink::Sink;
use crate::source::Source;

const F1B: &str = "18I4";
const F3B: &str = "9I4, 4X, I4";

fn no_echo() -> atb_model::f::ContactEchoTitles {
    atb_model::f::ContactEchoTitles {
        first: String::new(),
        segment: String::new(),
        functions: Default::default(),
        span: Default::default(),
    }
}

/// The contacts an F.1.a / F.3.a array announces (negative counts are
/// none; the sum cannot overflow).
fn contact_count(per: &[crate::source::Val]) -> i64 {
    per.iter()
        .map(|v| v.i().max(0))
        .fold(0, i64::saturating_add)
}

/// The five function slots of an F.1.b / F.3.b card (fields 5–9).
fn slots(v: &[crate::source::Val]) -> [i64; 5] {
    [4, 5, 6, 7, 8].map(|k| at(v, k).i())
}

pub fn read(src: &mut dyn Source, cards: &mut Cards) -> Result<()> {
    src.skip_comments();
    let npl = cards.planes.len();
    let per_plane = read_array(src, "F.1.a", npl)?;
    let total = contact_count(&per_plane);
    for _ in 0..total {
        let v = src.read("F.1.b", F1B, 11)?;
        let fs = slots(&v);
        cards.plane_contacts.push(PlaneContact {
            plane: at(&v, 0).i(),
            attached_segment: at(&v, 1).i(),
            contact_segment: at(&v, 2).i(),
            ellipsoid: at(&v, 3).i(),
            functions: fs,
            option: at(&v, 9).i(),
            output: at(&v, 10).i(),
            echo: no_echo(),
            span: span0(&v),
        });
    }
    if cards.contact_counts.as_ref().is_some_and(|c| c.nblt > 0) {
        take_by_label(src, "F.2", "F.1", cards)?;
    }
    src.skip_comments();
    let nseg = cards.segments.len();
    let per_seg = read_array(src, "F.3.a", nseg)?;
    let total = contact_count(&per_seg);
    for _ in 0..total {
        let v = src.read("F.3.b", F3B, 10)?;
        let fs = slots(&v);
        cards.segment_contacts.push(SegmentContact {
            segment: at(&v, 0).i(),
            ellipsoid: at(&v, 1).i(),
            contact_segment: at(&v, 2).i(),
            other_ellipsoid: at(&v, 3).i(),
            functions: fs,
            option: None,
            output: at(&v, 9).i(),
            echo: no_echo(),
            span: span0(&v),
        });
    }
    let njnt = cards.joints.len();
    let f4 = read_array(src, "F.4.a", njnt)?;
    cards.f4_counts = f4.iter().map(|v| v.i()).collect();
    if cards.f4_counts.iter().any(|c| *c > 0) {
        take_by_label(src, "F.4.b", "F.4", cards)?;
    }
    for prefix in ["F.5", "F.6", "F.7"] {
        take_by_label(src, prefix, "F.4", cards)?;
    }
    let nh = cards
        .contact_counts
        .as_ref()
        .map(|c| c.nhrnss)
        .unwrap_or(0)
        .max(0) as usize;
    if nh > 0 {
        read_harness(src, cards, nh)?;
    }
    Ok(())
}

fn read_harness(src: &mut dyn Source, cards: &mut Cards, nh: usize) -> Result<()> {
    let a = read_array(src, "F.8.a", nh)?;
    let belts_per: Vec<i64> = a.iter().map(|v| v.i()).collect();
    let mut h = Harness {
        harness_count: nh as i64,
        belts_per_harness: belts_per.clone(),
        points_per_belt: Vec::new(),
        maxitr: None,
        epsdel: None,
        belts: Vec::new(),
        span: span0(&a),
    };
    let mut per_belt = Vec::new();
    for nb in &belts_per {
        let b = read_array(src, "F.8.b", (*nb).max(0) as usize)?;
        per_belt.push(b.iter().map(|v| v.i()).collect::<Vec<_>>());
    }
    let mut k = 0i64;
    for (hn, points) in per_belt.iter().enumerate() {
        h.points_per_belt.extend(points);
        for (bn, np) in points.iter().enumerate() {
            let c = src.read("F.8.c", "5I4, F12.0", 6)?;
            let mut belt = HarnessBelt {
                harness: hn as i64 + 1,
                belt: bn as i64 + 1,
                functions: (0..5).map(|j| at(&c, j).i()).collect(),
                reference_slack: at(&c, 5).f(),
                points: Vec::new(),
                references: Vec::new(),
                span: span0(&c),
            };
            for _ in 0..(*np).max(0) {
                k += 1;
                let p = src.read("F.8.d", "9I4, 3F12.0", 12)?;
                let q = src.read("F.8.e", "6F12.0", 6)?;
                // The echo's row: K KS KE NT NPD NDR and five functions (NT
                // is computed by ATB; the deck has none).
                let mut row = vec![
                    k,
                    at(&p, 0).i(),
                    at(&p, 1).i(),
                    0,
                    at(&p, 2).i(),
                    at(&p, 3).i(),
                ];
                row.extend((4..9).map(|j| at(&p, j).i()));
                belt.points.push(row);
                let base = [at(&p, 9).f(), at(&p, 10).f(), at(&p, 11).f()];
                let mut refs = vec![k as f64];
                refs.extend(base);
                refs.extend(base);
                refs.extend((0..6).map(|j| at(&q, j).f()));
                belt.references.push(refs);
            }
            h.belts.push(belt);
        }
    }
    cards.harness = Some(h);
    Ok(())
}

pub fn write(sink: &mut dyn Sink, cards: &Cards) {
    let npl = cards.planes.len();
    let mut per_plane = vec![0i64; npl];
    for c in &cards.plane_contacts {
        if let Some(k) = cards.planes.iter().position(|p| p.number == c.plane) {
            if let Some(n) = per_plane.get_mut(k) {
                *n += 1;
            }
        }
    }
    write_array(sink, "F.1.a", &per_plane);
    // Grouped by plane, in plane order, as F.1.a counts them.
    for p in &cards.planes {
        for c in cards.plane_contacts.iter().filter(|c| c.plane == p.number) {
            let mut v = vec![
                i(c.plane),
                i(c.attached_segment),
                i(c.contact_segment),
                i(c.ellipsoid),
            ];
            v.extend(c.functions.iter().map(|x| i(*x)));
            v.extend([i(c.option), i(c.output)]);
            sink.write("F.1.b", F1B, &v);
        }
    }
    write_extra(sink, cards, "F.1");
    let nseg = cards.segments.len();
    let mut per_seg = vec![0i64; nseg];
    for c in &cards.segment_contacts {
        if let Some(n) = usize::try_from(c.segment - 1)
            .ok()
            .and_then(|k| per_seg.get_mut(k))
        {
            *n += 1;
        }
    }
    write_array(sink, "F.3.a", &per_seg);
    for seg in 1..=nseg as i64 {
        for c in cards.segment_contacts.iter().filter(|c| c.segment == seg) {
            let mut v = vec![
                i(c.segment),
                i(c.ellipsoid),
                i(c.contact_segment),
                i(c.other_ellipsoid),
            ];
            v.extend(c.functions.iter().map(|x| i(*x)));
            v.push(i(c.output));
            sink.write("F.3.b", F3B, &v);
        }
    }
    let mut f4 = cards.f4_counts.clone();
    f4.resize(cards.joints.len(), 0);
    write_array(sink, "F.4.a", &f4);
    write_extra(sink, cards, "F.4");
    if let Some(h) = &cards.harness {
        write_array(sink, "F.8.a", &h.belts_per_harness);
        let mut k = 0usize;
        for nb in &h.belts_per_harness {
            let n = (*nb).max(0) as usize;
            let pts: Vec<i64> = h.points_per_belt.iter().skip(k).take(n).copied().collect();
            write_array(sink, "F.8.b", &pts);
            k += n;
        }
        for b in &h.belts {
            let mut v: Vec<_> = b.functions.iter().take(5).map(|x| i(*x)).collect();
            v.resize(5, i(0));
            v.push(r(b.reference_slack));
            sink.write("F.8.c", "5I4, F12.0", &v);
            for (row, refs) in b.points.iter().zip(&b.references) {
                let g = |j: usize| row.get(j).copied().unwrap_or(0);
                let mut p = vec![i(g(1)), i(g(2)), i(g(4)), i(g(5))];
                p.extend((6..11).map(|j| i(g(j))));
                let f = |j: usize| refs.get(j).copied().unwrap_or(0.0);
                p.extend(rs(&[f(1), f(2), f(3)]));
                sink.write("F.8.d", "9I4, 3F12.0", &p);
                sink.write(
                    "F.8.e",
                    "6F12.0",
                    &rs(&[f(7), f(8), f(9), f(10), f(11), f(12)]),
                );
            }
        }
    }
}
