//! Cross-references within one case's cards, whatever they were read from:
//! every F card names planes, segments and functions that exist, the counts
//! B.1 and D.1 state agree with the cards given, planes are numbered in
//! order, echoed titles agree with the definitions. A mismatch is a warning
//! with its span, never a failure: the user must see the cards as given.

use crate::{Cards, Span, Warning};

pub fn cross_check(cards: &Cards) -> Vec<Warning> {
    let mut w: Vec<Warning> = Vec::new();
    let mut warn = |span: Span, message: String| w.push(Warning { message, span });

    if let Some(b) = &cards.subject {
        if b.segment_count != cards.segments.len() as i64 {
            warn(
                b.span,
                format!(
                    "B.1 states {} segments, {} are given",
                    b.segment_count,
                    cards.segments.len()
                ),
            );
        }
        if b.joint_count != cards.joints.len() as i64 {
            warn(
                b.span,
                format!(
                    "B.1 states {} joints, {} are given",
                    b.joint_count,
                    cards.joints.len()
                ),
            );
        }
    }
    if let Some(c) = &cards.contact_counts {
        if c.npl != cards.planes.len() as i64 {
            warn(
                c.span,
                format!(
                    "D.1 states NPL = {}, {} planes are given",
                    c.npl,
                    cards.planes.len()
                ),
            );
        }
        if c.nelp != cards.ellipsoids.len() as i64 {
            warn(
                c.span,
                format!(
                    "D.1 states NELP = {}, {} additional ellipsoids are given",
                    c.nelp,
                    cards.ellipsoids.len()
                ),
            );
        }
        if c.nsd != cards.spring_dampers.len() as i64 {
            warn(
                c.span,
                format!(
                    "D.1 states NSD = {}, {} spring-dampers are given",
                    c.nsd,
                    cards.spring_dampers.len()
                ),
            );
        }
    }
    for (k, p) in cards.planes.iter().enumerate() {
        if p.number != k as i64 + 1 {
            warn(
                p.span,
                format!(
                    "plane {} is given in position {} (ATB requires them in order)",
                    p.number,
                    k + 1
                ),
            );
        }
    }
    let nseg = cards.segments.len() as i64;
    let vsegs = cards.vehicle_segments.clone();
    let ground = vsegs.ground;
    let seg_ok = |s: i64| (s >= 1 && s <= nseg) || vsegs.vehicle_at(s).is_some() || s == ground;
    let mut odd_segments: std::collections::BTreeMap<i64, (Span, usize)> =
        std::collections::BTreeMap::new();
    let fn_ok = |n: i64| n == 0 || cards.functions.iter().any(|f| f.number == n.abs());
    for c in &cards.plane_contacts {
        match cards.planes.iter().find(|p| p.number == c.plane) {
            None => warn(
                c.span,
                format!("F.1 contact names plane {}, which is not defined", c.plane),
            ),
            Some(p) if !c.echo.first.is_empty() && p.name.trim_end() != c.echo.first.trim_end() => {
                warn(
                    c.echo.span,
                    format!(
                        "F.1 echo names plane {} {:?}, D.2 names it {:?}",
                        c.plane, c.echo.first, p.name
                    ),
                )
            }
            _ => {}
        }
    }
    // Both kinds of contact: segments that exist, functions that are
    // defined, a friction function (stop code 105 without one).
    let plane = cards.plane_contacts.iter().map(|c| {
        (
            "F.1",
            c.span,
            [c.attached_segment, c.contact_segment],
            c.functions,
        )
    });
    let segment = cards
        .segment_contacts
        .iter()
        .map(|c| ("F.3", c.span, [c.segment, c.contact_segment], c.functions));
    for (card, span, segments, functions) in plane.chain(segment) {
        for s in segments {
            if !seg_ok(s) {
                odd_segments.entry(s).or_insert((span, 0)).1 += 1;
            }
        }
        for n in functions {
            if !fn_ok(n) {
                warn(
                    span,
                    format!("{card} contact names function {n}, which is not defined"),
                );
            }
        }
        if functions[4] == 0 {
            warn(
                span,
                format!("{card} contact has no friction function (ATB stops with code 105)"),
            );
        }
    }
    for (s, (span, n)) in odd_segments {
        warn(
            span,
            format!(
                "{n} contact card(s) name segment {s}, which is neither a body segment (1..={nseg}), a vehicle \
                 segment ({}) nor the ground ({ground}) (first use here)",
                if vsegs.vehicles.is_empty() {
                    "none".to_string()
                } else {
                    vsegs
                        .vehicles
                        .iter()
                        .map(|v| format!("{} {}", v.segment, v.name))
                        .collect::<Vec<_>>()
                        .join(", ")
                }
            ),
        );
    }
    for j in &cards.joints {
        if j.parent.abs() > nseg || j.child > nseg || j.parent.abs() >= j.child {
            warn(
                j.span,
                format!(
                    "joint {} joins segments {} and {}: ATB requires 0 ≤ |JNT| < J + 1 ≤ {nseg}",
                    j.index, j.parent, j.child
                ),
            );
        }
    }
    for s in &cards.segments {
        for np in &s.not_printed {
            warn(
                np.span,
                format!(
                    "segment {} {}: {} printed as {} (too wide for its field); its value is not known from this source",
                    s.index, s.symbol, np.field, np.printed
                ),
            );
        }
    }
    let mut seen = std::collections::HashSet::new();
    for f in &cards.functions {
        if !seen.insert(f.number) {
            warn(
                f.span,
                format!(
                    "function {} is defined again; ATB uses the later definition",
                    f.number
                ),
            );
        }
    }
    w
}
