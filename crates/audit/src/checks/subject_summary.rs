//! `subject.summary`: what the model is — its articulated bodies (the B.3
//! joint tree split at the null joints), which of them is the human subject,
//! and whether the subject's weight and stature match what the run
//! description says of the person ("5 ft 4 in tall 180 lb").
//!
//! Why: ATB's forces scale with the masses it is given, and the paper's first
//! step is to verify the occupant's weight and size. A model often holds more
//! than the person — a bag, a second occupant, a car built of segments — so
//! "total weight of all segments" compares nothing; only the subject's own
//! fifteen segments do. Segments jointed to the subject (hands, a held object)
//! are listed but not counted, since the stated weight is the person's.

use atb_aou::bodies::HumanMatch;
use atb_aou::{ArticulatedBody, BodyKind};

use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Finding, Item, Status};

pub fn check(ctx: &Ctx<'_>) -> Item {
    let f = ctx.file;
    let u = &f.header.units;
    let mut item = Item::new(
        "subject.summary",
        "What the model is: bodies, subject weight and stature",
        "ATB's forces scale with the masses it is given, so the modelled person must be the person in \
         the case. The joint table divides the segments into articulated bodies (a null joint, JNT = 0, \
         starts a new one); the subject is the body holding the standard 15-segment human whose weight \
         the description states. Its weight (those 15 segments only) and its standing stature (from the \
         joint locations) are compared with the description: within the tolerance passes, beyond warns.",
    );
    let bodies = &f.bodies;
    if bodies.list.is_empty() {
        item.summary = "the file defines no segment".into();
        return item;
    }
    for b in &bodies.list {
        item.add(body_finding(ctx, b, bodies.subject() == Some(b)));
    }
    match bodies.subject() {
        Some(s) => item.add(subject_finding(ctx, s)),
        None => item.add(Finding {
            subject: "subject".into(),
            status: Status::Info,
            summary: format!("no human subject: {}", bodies.subject_reason),
            evidence: vec![],
        }),
    }
    // Lead with the comparison, then the bodies.
    let n = bodies.list.len();
    let count = format!("{n} bod{}", if n == 1 { "y" } else { "ies" });
    let others: Vec<String> = bodies
        .list
        .iter()
        .filter(|b| Some(*b) != bodies.subject())
        .map(|b| format!("{} {} {}", b.name, fmt_num(b.weight), u.mass))
        .collect();
    item.summary = match (bodies.subject(), item.findings.last()) {
        (Some(_), Some(lead)) if others.is_empty() => format!("{count}: {}", lead.summary),
        (Some(_), Some(lead)) => format!("{count}: {}; also {}", lead.summary, others.join(", ")),
        _ => format!(
            "{count}, none the standard 15-segment human: {}",
            others.join(", ")
        ),
    };
    item
}

fn body_finding(ctx: &Ctx<'_>, b: &ArticulatedBody, is_subject: bool) -> Finding {
    let f = ctx.file;
    let u = &f.header.units.mass;
    let mut ev = Vec::new();
    for s in b.segments.iter().filter_map(|k| f.segment(*k)) {
        ev.push(Evidence::num(
            format!("segment {} {} weight", s.index, s.symbol),
            s.weight,
            u.as_str(),
            s.span,
        ));
    }
    ev.push(Evidence::num(
        "weight of the body's segments",
        b.weight,
        u.as_str(),
        b.span,
    ));
    if let Some(j) = b.null_joint.and_then(|j| f.joint(j)) {
        ev.push(Evidence::text(
            "starts after the null joint",
            format!("joint {} {} (JNT = 0)", j.index, j.symbol),
            j.span,
        ));
    }
    let mut notes = vec![format!(
        "{}, {} {}",
        b.segment_range(),
        fmt_num(b.weight),
        u
    )];
    if !b.weight_not_printed.is_empty() {
        notes.push(format!(
            "weight of segment(s) {:?} not printed",
            b.weight_not_printed
        ));
    }
    if let Some(h) = &b.human {
        if h.matched_by == HumanMatch::Names {
            notes.push("standard segment names, non-standard joint tree".into());
        }
        if !h.attached.is_empty() {
            let list: Vec<String> = h
                .attached
                .iter()
                .filter_map(|k| f.segment(*k))
                .map(|s| format!("{} {} ({} {u})", s.index, s.symbol, fmt_num(s.weight)))
                .collect();
            notes.push(format!(
                "segments {} are jointed to the human and not counted in its weight",
                list.join(", ")
            ));
        }
    }
    if let Some(v) = b.prescribed_by_vehicle {
        notes.push(format!(
            "its motion is prescribed by C-card group {}",
            v + 1
        ));
    }
    if is_subject {
        notes.push("the subject".into());
    }
    let kind = match b.kind {
        BodyKind::Human => "human",
        BodyKind::Vehicle => "vehicle",
        BodyKind::Object => "object",
    };
    Finding {
        subject: format!("body {} {} ({kind})", b.number, b.name),
        status: Status::Info,
        summary: format!("{}: {}", b.name, notes.join("; ")),
        evidence: ev,
    }
}

fn subject_finding(ctx: &Ctx<'_>, b: &ArticulatedBody) -> Finding {
    let f = ctx.file;
    let units = &f.header.units;
    let stated = &f.bodies.stated;
    let Some(h) = &b.human else {
        return Finding {
            subject: "subject".into(),
            status: Status::Info,
            summary: format!("{} holds no standard human", b.name),
            evidence: vec![],
        };
    };
    let first_span = h
        .segments
        .first()
        .and_then(|k| f.segment(*k))
        .map(|s| s.span)
        .unwrap_or(b.span);
    let to_lb = units.force_to_lbf().unwrap_or(1.0);
    let to_in = units.length_to_in().unwrap_or(1.0);
    let mut ev = vec![
        Evidence::text(
            "subject",
            format!("{} ({})", b.name, f.bodies.subject_reason),
            b.span,
        ),
        Evidence::num(
            "weight of the 15 standard segments",
            h.weight,
            units.mass.as_str(),
            first_span,
        ),
    ];
    let desc_span = stated.span.unwrap_or(f.header.span);
    let mut status = Status::Info;
    let mut parts = Vec::new();
    let tol_w = ctx.t.subject_weight_tolerance;
    let tol_h = ctx.t.subject_height_tolerance;
    let w_lb = h.weight * to_lb;
    match stated.weight_lb {
        Some(sw) => {
            let rel = (w_lb - sw) / sw;
            ev.push(Evidence::text(
                "stated weight (run description)",
                stated.weight_text.clone().unwrap_or_default(),
                desc_span,
            ));
            ev.push(Evidence::num("stated weight", sw, "lb", desc_span));
            ev.push(Evidence::num(
                "model − stated",
                rel * 100.0,
                "%",
                first_span,
            ));
            let s = if rel.abs() <= tol_w {
                Status::Pass
            } else {
                Status::Warn
            };
            status = status.max(s).max(Status::Pass);
            parts.push(format!(
                "{} lb against the stated {} ({})",
                fmt_num(w_lb),
                stated.weight_text.clone().unwrap_or_default(),
                crate::checklist::fmt_pct(rel * 100.0)
            ));
        }
        None => parts.push(format!(
            "{} lb; the description states no weight",
            fmt_num(w_lb)
        )),
    }
    let stature_span = h
        .segments
        .get(4)
        .and_then(|k| f.segment(*k))
        .map(|s| s.span)
        .unwrap_or(first_span);
    if let Some(st) = h.stature {
        let st_in = st * to_in;
        ev.push(Evidence::num(
            "standing stature from the joint locations and the head and foot ellipsoids",
            st,
            units.length.as_str(),
            stature_span,
        ));
        match stated.height_in {
            Some(sh) => {
                let rel = (st_in - sh) / sh;
                ev.push(Evidence::text(
                    "stated height (run description)",
                    stated.height_text.clone().unwrap_or_default(),
                    desc_span,
                ));
                ev.push(Evidence::num("stated height", sh, "in", desc_span));
                ev.push(Evidence::num(
                    "model − stated height",
                    rel * 100.0,
                    "%",
                    stature_span,
                ));
                let s = if rel.abs() <= tol_h {
                    Status::Pass
                } else {
                    Status::Warn
                };
                status = status.max(s).max(Status::Pass);
                parts.push(format!(
                    "stature {} in against the stated {} ({})",
                    fmt_num(st_in),
                    stated.height_text.clone().unwrap_or_default(),
                    crate::checklist::fmt_pct(rel * 100.0)
                ));
            }
            None => parts.push(format!("stature {} in", fmt_num(st_in))),
        }
    }
    Finding {
        subject: format!("subject {}", b.name),
        status,
        summary: format!(
            "subject {} ({}, 15 segments): {}",
            b.name,
            b.segment_range(),
            parts.join(", ")
        ),
        evidence: ev,
    }
}
