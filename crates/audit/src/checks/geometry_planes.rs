//! `geometry.planes`: every contact plane's normal n = (P2−P1)×(P3−P1) and
//! area, collinear points, planes that repeat another's three points, and
//! whether the normal faces the segments that contact the plane at t = 0.
//!
//! ATB measures penetration along n, so a normal pointing away from the
//! occupant makes the contact push from the wrong side. Real decks repeat a
//! plane on purpose (one copy per group of segments or per function set), so
//! identical planes are reported once per group, as information; they are a
//! fault only when one segment contacts two of the same group with the same
//! frame, because its force is then counted twice.
//!
//! The direction test places the plane in the frame it lives in at t = 0
//! (the vehicle's initial position and yaw–pitch–roll, the ground, or a body
//! segment's G-card position and orientation; see `atb_model::frames`) and the
//! contacting segment's ellipsoid centre likewise, and judges only segments
//! that lie over the finite parallelogram: beside a table top, being "below"
//! its plane says nothing. Where the file lacks the frames the test is not
//! applicable, with the reason.

use std::collections::BTreeMap;

use atb_aou::frames::{normal_area, place_plane, InitialFrames};
use nalgebra::{Point3, Vector3};

use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Finding, Item, Status};

/// A unit vector for reading: components below 1e-9 (rounding of the
/// rotations) print as 0.
fn v3(n: &Vector3<f64>) -> String {
    let c = |x: f64| fmt_num(if x.abs() < 1e-9 { 0.0 } else { x });
    format!("({}, {}, {})", c(n.x), c(n.y), c(n.z))
}

/// The contacting ellipsoid's centre in the inertial frame at t = 0: the
/// segment's B.2 ellipsoid, or a D.5 additional ellipsoid's offset when the
/// F.1 card names one.
fn ellipsoid_center(
    ctx: &Ctx<'_>,
    frames: &InitialFrames,
    seg: i64,
    ell: i64,
) -> Option<Point3<f64>> {
    let f = ctx.file;
    let frame = frames.get(seg)?;
    let nseg = f.segments.len() as i64;
    let local = if ell.abs() > nseg {
        f.ellipsoids.iter().find(|e| e.number == ell.abs())?.offset
    } else {
        f.segment(seg)?.center
    };
    Some(frame.to_inertial(local))
}

/// Parallelogram coordinates (s, t) of the foot of `x` on the plane P1 +
/// s·(P2−P1) + t·(P3−P1).
fn plane_coords(corners: &[Point3<f64>; 4], x: &Point3<f64>) -> Option<(f64, f64)> {
    let [p1, p2, p3, _] = corners;
    let (u, v, d) = (p2 - p1, p3 - p1, x - p1);
    let g = nalgebra::Matrix2::new(u.dot(&u), u.dot(&v), u.dot(&v), v.dot(&v));
    let st = g.try_inverse()? * nalgebra::Vector2::new(d.dot(&u), d.dot(&v));
    Some((st.x, st.y))
}

pub fn check(ctx: &Ctx<'_>) -> Item {
    let f = ctx.file;
    let u = &f.header.units.length;
    let mut item = Item::new(
        "geometry.planes",
        "Contact-plane geometry",
        "A plane is the parallelogram P1, P2, P3, P2+P3−P1 and ATB measures penetration along \
         (P2−P1)×(P3−P1), which must point toward the occupant. Collinear points give no plane; a \
         normal pointing away from a segment lying over the plane at t = 0 makes the contact push from \
         the wrong side; a segment in contact with two identical planes has its force counted twice. \
         Identical planes used by different segments are a normal modelling device and only noted.",
    );
    if f.planes.is_empty() {
        item.summary = "no contact planes".into();
        return item;
    }
    let frames = f.initial_frames();
    // Groups of identical planes.
    let mut groups: BTreeMap<String, Vec<i64>> = BTreeMap::new();
    for p in &f.planes {
        groups
            .entry(format!("{:?}", p.points))
            .or_default()
            .push(p.number);
    }
    for members in groups.values().filter(|m| m.len() > 1) {
        item.add(group_finding(ctx, members));
    }
    for p in &f.planes {
        let (n, area) = normal_area(&p.points);
        let mut ev = vec![
            Evidence::text(
                "normal (P2−P1)×(P3−P1), unit, in the plane's frame",
                v3(&n),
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
        let scale = p
            .points
            .iter()
            .map(|x| Vector3::from(*x).norm())
            .fold(1.0, f64::max);
        if area <= 1e-9 * scale * scale {
            status = Status::Warn;
            notes.push("P1, P2, P3 are collinear: no plane".to_string());
        }
        let mut judged = 0;
        let mut unplaced: Vec<String> = Vec::new();
        for c in f.plane_contacts.iter().filter(|c| c.plane == p.number) {
            let seg_name = f.segment_name(c.contact_segment).unwrap_or_default();
            let placed = place_plane(p, c.attached_segment, &frames);
            let centre = ellipsoid_center(ctx, &frames, c.contact_segment, c.ellipsoid);
            let (Some(pl), Some(centre)) = (placed, centre) else {
                let why = frames
                    .missing
                    .get(&c.attached_segment)
                    .or_else(|| frames.missing.get(&c.contact_segment))
                    .cloned()
                    .unwrap_or_else(|| "no initial frame in the echo".into());
                unplaced.push(format!("segment {} {seg_name}: {why}", c.contact_segment));
                continue;
            };
            if area <= 0.0 {
                continue;
            }
            let side = pl.normal.dot(&(centre - pl.corners[0]));
            let over = plane_coords(&pl.corners, &centre)
                .is_some_and(|(s, t)| (-0.05..=1.05).contains(&s) && (-0.05..=1.05).contains(&t));
            if !over {
                continue;
            }
            judged += 1;
            let span = frames
                .get(c.contact_segment)
                .map(|fr| fr.position_span)
                .unwrap_or(c.span);
            ev.push(Evidence::num(
                format!(
                    "n·(centre of segment {} {seg_name} − P1) at t = 0, plane in the frame of segment {}",
                    c.contact_segment, c.attached_segment
                ),
                side,
                u.as_str(),
                span,
            ));
            if side < 0.0 {
                status = status.max(Status::Warn);
                notes.push(format!(
                    "the normal points away from segment {} {seg_name}, which lies over the plane at t = 0 (n·d = {} {u})",
                    c.contact_segment,
                    fmt_num(side)
                ));
            }
        }
        if !unplaced.is_empty() {
            ev.push(Evidence::text(
                "direction test not applicable",
                unplaced.join("; "),
                p.span,
            ));
            notes.push(format!(
                "direction not tested for {} contact(s): {}",
                unplaced.len(),
                unplaced.first().cloned().unwrap_or_default()
            ));
            if status == Status::Pass && judged == 0 {
                status = Status::NotApplicable;
            }
        }
        let summary = if notes.is_empty() {
            let n_in = f
                .plane_contacts
                .iter()
                .find(|c| c.plane == p.number)
                .and_then(|c| place_plane(p, c.attached_segment, &frames))
                .map(|pl| pl.normal)
                .unwrap_or(n);
            if judged == 0 {
                format!(
                    "normal {} (inertial at t = 0), area {} {u}²; no contacting segment lies over it at t = 0",
                    v3(&n_in),
                    fmt_num(area)
                )
            } else {
                format!(
                    "normal {} (inertial at t = 0), area {} {u}², faces the {judged} contacting segment(s) over it",
                    v3(&n_in),
                    fmt_num(area)
                )
            }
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
    let bad: Vec<&Finding> = item
        .findings
        .iter()
        .filter(|x| x.status >= Status::Warn)
        .collect();
    let n_groups = groups.values().filter(|m| m.len() > 1).count();
    item.summary = if bad.is_empty() {
        format!(
            "{} planes: none degenerate or facing away from a segment over it; {} group(s) of identical planes, none contacted twice by one segment",
            f.planes.len(),
            n_groups
        )
    } else {
        bad.iter()
            .map(|x| format!("{}: {}", x.subject, x.summary))
            .collect::<Vec<_>>()
            .join("; ")
    };
    item
}

/// One group of planes with the same three points: info, or a fail when a
/// segment contacts two of them in the same frame (its force counted twice).
fn group_finding(ctx: &Ctx<'_>, members: &[i64]) -> Finding {
    let f = ctx.file;
    let names: Vec<String> = members
        .iter()
        .filter_map(|n| f.plane(*n))
        .map(|p| format!("{} {}", p.number, p.name))
        .collect();
    let mut ev: Vec<Evidence> = members
        .iter()
        .filter_map(|n| f.plane(*n))
        .map(|p| {
            Evidence::text(
                "identical plane",
                format!("plane {} {}", p.number, p.name),
                p.span,
            )
        })
        .collect();
    // (contacting segment, frame) → planes of the group it touches.
    let mut uses: BTreeMap<(i64, i64), Vec<(i64, atb_aou::Span)>> = BTreeMap::new();
    for c in f
        .plane_contacts
        .iter()
        .filter(|c| members.contains(&c.plane))
    {
        uses.entry((c.contact_segment, c.attached_segment))
            .or_default()
            .push((c.plane, c.span));
    }
    let mut doubles = Vec::new();
    for ((seg, frame), planes) in &uses {
        let mut distinct: Vec<i64> = planes.iter().map(|p| p.0).collect();
        distinct.dedup();
        if distinct.len() > 1 {
            let name = f.segment_name(*seg).unwrap_or_default();
            doubles.push(format!(
                "segment {seg} {name} contacts planes {distinct:?} (frame of segment {frame}): its force is counted {} times",
                distinct.len()
            ));
            for (pl, span) in planes {
                ev.push(Evidence::text(
                    format!("F.1 card: plane {pl} vs segment {seg} {name}"),
                    format!("plane {pl}, frame {frame}"),
                    *span,
                ));
            }
        }
    }
    let users: usize = uses.len();
    let (status, summary) = if doubles.is_empty() {
        (
            Status::Info,
            format!(
                "planes {} have the same three points; {users} segment/frame pair(s) use them, each one plane only",
                names.join(", ")
            ),
        )
    } else {
        (
            Status::Fail,
            format!(
                "identical planes {}: {}",
                names.join(", "),
                doubles.join("; ")
            ),
        )
    };
    Finding {
        subject: format!(
            "identical planes {}",
            members
                .iter()
                .map(|m| m.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
        status,
        summary,
        evidence: ev,
    }
}
