//! Cards D (routines INPUT_DCARDS, INPUT_PLANES): the counts of each
//! surface kind (D.1), the contact planes (D.2: number and title, then the
//! three points), additional ellipsoids (D.5), segment symmetry (D.7),
//! spring-dampers (D.8) and applied forces (D.9). Belts (D.3), air bags
//! (D.4), constraints (D.6) and the later groups have no layout here; their
//! cards are kept by label.

use atb_model::d::{AdditionalEllipsoid, AppliedForce, ContactCounts, SpringDamper, Symmetry};
use atb_model::{Cards, Plane};

use super::{
    at, f3, i, r, read_array, rs, s, span0, take_by_label, write_array, write_extra, Result,
};
use crate::sink::Sink;
use crate::source::Source;

const D1: &str = "12I6";
const D5: &str = "I6, 9F6.0, 3F4.0";
/// D.8 and D.9 are not in the sled deck: their fixed layouts are our guess
/// (integers in I4, reals in F8.0); a list-directed deck needs no columns.
const D8: &str = "2I4, 11F8.0";
const D9: &str = "2I4, 6F8.0";

pub fn read(src: &mut dyn Source, cards: &mut Cards) -> Result<()> {
    src.skip_comments();
    let v = src.read("D.1.a", D1, 12)?;
    let n = |k: usize| at(&v, k).i().max(0) as usize;
    cards.contact_counts = Some(ContactCounts {
        npl: at(&v, 0).i(),
        nblt: at(&v, 1).i(),
        nbag: at(&v, 2).i(),
        nelp: at(&v, 3).i(),
        nq: at(&v, 4).i(),
        nsd: at(&v, 5).i(),
        nhrnss: at(&v, 6).i(),
        nwindf: at(&v, 7).i(),
        njntfold: at(&v, 8).i(),
        nforce: at(&v, 9).i(),
        nwater: at(&v, 10).i(),
        nextcd: at(&v, 11).i(),
        span: span0(&v),
    });
    for _ in 0..n(0) {
        src.skip_comments();
        let a = src.read("D.2.a", "I4, 4X, A20", 2)?;
        let p1 = src.read("D.2.b", "3F12.0", 3)?;
        let p2 = src.read("D.2.c", "3F12.0", 3)?;
        let p3 = src.read("D.2.d", "3F12.0", 3)?;
        cards.planes.push(Plane {
            number: at(&a, 0).i(),
            name: at(&a, 1).s().trim_end().to_string(),
            points: [f3(&p1, 0), f3(&p2, 0), f3(&p3, 0)],
            span: span0(&a),
            point_spans: [span0(&p1), span0(&p2), span0(&p3)],
        });
    }
    if n(1) > 0 {
        take_by_label(src, "D.3", "D.2", cards)?;
    }
    if n(2) > 0 {
        take_by_label(src, "D.4", "D.2", cards)?;
    }
    for _ in 0..n(3) {
        let e = src.read("D.5", D5, 13)?;
        cards.ellipsoids.push(AdditionalEllipsoid {
            number: at(&e, 0).i(),
            semiaxes: f3(&e, 1),
            offset: f3(&e, 4),
            rotation_deg: f3(&e, 7),
            powers: f3(&e, 10),
            span: span0(&e),
        });
    }
    if n(4) > 0 {
        take_by_label(src, "D.6", "D.5", cards)?;
    }
    let nseg = cards.segments.len();
    let sym = read_array(src, "D.7", nseg)?;
    cards.symmetry = Some(Symmetry {
        nsym: sym.iter().map(|x| x.i()).collect(),
        span: span0(&sym),
    });
    for k in 0..n(5) {
        let d = src.read("D.8", D8, 13)?;
        cards.spring_dampers.push(SpringDamper {
            number: k as i64 + 1,
            segment_m: at(&d, 0).i(),
            segment_n: at(&d, 1).i(),
            point_m: f3(&d, 2),
            point_n: f3(&d, 5),
            d0: at(&d, 8).f(),
            spring: [at(&d, 9).f(), at(&d, 10).f()],
            damping: [at(&d, 11).f(), at(&d, 12).f()],
            span: span0(&d),
        });
    }
    for _ in 0..n(9) {
        let a = src.read("D.9", D9, 8)?;
        cards.applied_forces.push(AppliedForce {
            segment: at(&a, 0).i(),
            function: at(&a, 1).i(),
            values: a.iter().map(|x| x.f()).collect(),
            span: span0(&a),
        });
    }
    if n(7) > 0 || n(10) > 0 || n(11) > 0 {
        for prefix in ["D.10", "D.11", "D.12"] {
            take_by_label(src, prefix, "D.9", cards)?;
        }
    }
    Ok(())
}

pub fn write(sink: &mut dyn Sink, cards: &Cards) {
    let c = cards.contact_counts.clone().unwrap_or(ContactCounts {
        npl: 0,
        nblt: 0,
        nbag: 0,
        nelp: 0,
        nq: 0,
        nsd: 0,
        nhrnss: 0,
        nwindf: 0,
        njntfold: 0,
        nforce: 0,
        nwater: 0,
        nextcd: 0,
        span: Default::default(),
    });
    let counts = [
        cards.planes.len() as i64,
        c.nblt,
        c.nbag,
        cards.ellipsoids.len() as i64,
        c.nq,
        cards.spring_dampers.len() as i64,
        if cards.harness.is_some() {
            c.nhrnss.max(1)
        } else {
            0
        },
        c.nwindf,
        c.njntfold,
        cards.applied_forces.len() as i64,
        c.nwater,
        c.nextcd,
    ];
    sink.write(
        "D.1.a",
        D1,
        &counts.iter().map(|x| i(*x)).collect::<Vec<_>>(),
    );
    for p in &cards.planes {
        sink.write("D.2.a", "I4, 4X, A20", &[i(p.number), s(&p.name)]);
        for (k, q) in p.points.iter().enumerate() {
            let card = ["D.2.b", "D.2.c", "D.2.d"]
                .get(k)
                .copied()
                .unwrap_or("D.2.d");
            sink.write(card, "3F12.0", &rs(q));
        }
    }
    write_extra(sink, cards, "D.2");
    for e in &cards.ellipsoids {
        let mut v = vec![i(e.number)];
        for x in [&e.semiaxes, &e.offset, &e.rotation_deg, &e.powers] {
            v.extend(rs(x));
        }
        sink.write("D.5", D5, &v);
    }
    write_extra(sink, cards, "D.5");
    let nsym: Vec<i64> = match &cards.symmetry {
        Some(s) => s.nsym.clone(),
        None => vec![0; cards.segments.len()],
    };
    write_array(sink, "D.7", &nsym);
    for d in &cards.spring_dampers {
        let mut v = vec![i(d.segment_m), i(d.segment_n)];
        v.extend(rs(&d.point_m));
        v.extend(rs(&d.point_n));
        v.extend(rs(&[
            d.d0,
            d.spring[0],
            d.spring[1],
            d.damping[0],
            d.damping[1],
        ]));
        sink.write("D.8", D8, &v);
    }
    for a in &cards.applied_forces {
        let mut v = vec![i(a.segment), i(a.function)];
        v.extend(a.values.iter().skip(2).map(|x| r(*x)));
        v.resize(8, r(0.0));
        sink.write("D.9", D9, &v);
    }
    write_extra(sink, cards, "D.9");
}
