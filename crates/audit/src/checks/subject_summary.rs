//! `subject.summary` (info): who is in the model — bodies, segment count,
//! total weight, subject title. The reviewer compares these with the real
//! person (the paper's first step: "verify the occupant's weight and size
//! from page 2"); a model of the wrong size makes every force wrong.

use crate::{Ctx, Evidence, Item, Status};

pub fn check(ctx: &Ctx<'_>) -> Item {
    let f = ctx.file;
    let u = &f.header.units;
    let mut item = Item::new(
        "subject.summary",
        "Subject: segments and weight",
        "ATB's forces scale with the masses it is given. Before anything else the reviewer should \
         compare the modelled subject (title, segment count, total weight) with the person in the \
         case; symbols repeat when a model holds several occupants, so the weights are listed by index.",
    );
    item.status = Status::Info;
    let total = f.total_weight();
    let span = f.bodies.first().map(|b| b.span).unwrap_or(f.header.span);
    for b in &f.bodies {
        item.evidence.push(Evidence::text(
            "subject title",
            if b.title.is_empty() {
                "(blank)"
            } else {
                &b.title
            },
            b.span,
        ));
        item.evidence.push(Evidence::num(
            "segments (B.1)",
            b.segment_count as f64,
            "",
            b.span,
        ));
        item.evidence.push(Evidence::num(
            "joints (B.1)",
            b.joint_count as f64,
            "",
            b.span,
        ));
    }
    item.evidence.push(Evidence::num(
        "total weight of all segments",
        total,
        &u.mass,
        span,
    ));
    for s in &f.segments {
        item.evidence.push(Evidence::num(
            format!("segment {} {} weight", s.index, s.symbol),
            s.weight,
            &u.mass,
            s.span,
        ));
    }
    let title = f.bodies.first().map(|b| b.title.as_str()).unwrap_or("");
    item.summary = format!(
        "{} segments, {} joints, total weight {:.1} {} ({}); description: {:?}",
        f.segments.len(),
        f.joints.len(),
        total,
        u.mass,
        if title.is_empty() {
            "subject title blank".to_string()
        } else {
            format!("subject {title:?}")
        },
        f.header.description[1]
    );
    item
}
