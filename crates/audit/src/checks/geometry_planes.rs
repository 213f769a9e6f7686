//! `geometry.planes`: every contact plane's normal n = (P2−P1)×(P3−P1),
//! its area, degenerate (collinear) points, duplicate planes (the same
//! three points under two names), and whether the normal points toward the
//! segments that contact it at the start (G.2 positions). ATB measures
//! penetration along n: a normal pointing away from the occupant means the
//! contact acts from the wrong side.

use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Finding, Item, Status};

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// Unit normal and parallelogram area of a plane.
pub fn normal_area(p: &[[f64; 3]; 3]) -> ([f64; 3], f64) {
    let c = cross(sub(p[1], p[0]), sub(p[2], p[0]));
    let a = norm(c);
    if a > 0.0 {
        ([c[0] / a, c[1] / a, c[2] / a], a)
    } else {
        ([0.0; 3], 0.0)
    }
}

pub fn check(ctx: &Ctx<'_>) -> Item {
    let f = ctx.file;
    let u = &f.header.units.length;
    let nseg = f.segments.len() as i64;
    let mut item = Item::new(
        "geometry.planes",
        "Contact-plane geometry",
        "A plane is the parallelogram P1, P2, P3, P2+P3−P1 and ATB measures penetration along \
         (P2−P1)×(P3−P1), which must point toward the occupant. Collinear points give no plane, two \
         planes with the same points double the contact if both are used, and a normal pointing away \
         from the segments that touch the plane means the contact pushes from the wrong side.",
    );
    for p in &f.planes {
        let (n, area) = normal_area(&p.points);
        let mut ev = vec![
            Evidence::text(
                "normal (P2−P1)×(P3−P1), unit",
                format!("({}, {}, {})", fmt_num(n[0]), fmt_num(n[1]), fmt_num(n[2])),
                p.span,
            ),
            Evidence::num(
                "area of the parallelogram",
                area,
                format!("{u}²"),
                p.point_spans[0],
            ),
        ];
        let mut status = Status::Pass;
        let mut notes = Vec::new();
        let scale = p.points.iter().map(|x| norm(*x)).fold(1.0, f64::max);
        if area <= 1e-9 * scale * scale {
            status = Status::Warn;
            notes.push("P1, P2, P3 are collinear: no plane".to_string());
        }
        for q in f
            .planes
            .iter()
            .filter(|q| q.number != p.number && q.points == p.points)
        {
            status = status.max(Status::Warn);
            notes.push(format!(
                "same three points as plane {} {:?}",
                q.number, q.name
            ));
            ev.push(Evidence::text(
                "duplicate of",
                format!("plane {} {:?}", q.number, q.name),
                q.span,
            ));
        }
        // Direction: toward the initial positions of the contacting segments,
        // when the plane is attached to a vehicle/ground segment (its frame is
        // the inertial one at t = 0 for a vehicle starting at rest at the origin).
        for c in f
            .plane_contacts
            .iter()
            .filter(|c| c.plane == p.number && c.attached_segment > nseg)
        {
            let Some(pos) = f
                .initial_conditions
                .positions
                .iter()
                .find(|g| g.segment == c.contact_segment)
            else {
                continue;
            };
            let side = dot(n, sub(pos.position, p.points[0]));
            ev.push(Evidence::num(
                format!(
                    "n·(position of segment {} {} − P1)",
                    c.contact_segment, pos.symbol
                ),
                side,
                u.as_str(),
                pos.span,
            ));
            if side < 0.0 && area > 0.0 {
                status = status.max(Status::Warn);
                notes.push(format!(
                    "the normal points away from segment {} {} (n·d = {})",
                    c.contact_segment,
                    pos.symbol,
                    fmt_num(side)
                ));
            }
        }
        let summary = if notes.is_empty() {
            format!(
                "normal ({}, {}, {}), area {} {u}²",
                fmt_num(n[0]),
                fmt_num(n[1]),
                fmt_num(n[2]),
                fmt_num(area)
            )
        } else {
            notes.join("; ")
        };
        item.add(Finding {
            subject: format!("plane {} {}", p.number, p.name),
            status,
            summary,
            evidence: ev,
        });
    }
    let bad: Vec<String> = item
        .findings
        .iter()
        .filter(|f| f.status >= Status::Warn)
        .map(|f| format!("{}: {}", f.subject, f.summary))
        .collect();
    item.summary = if item.findings.is_empty() {
        "no contact planes".into()
    } else if bad.is_empty() {
        format!(
            "{} planes: no degenerate, duplicate or reversed plane",
            item.findings.len()
        )
    } else {
        bad.join("; ")
    };
    item
}
