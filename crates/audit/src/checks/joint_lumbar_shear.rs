//! `joint.lumbar_shear`: the peak anterior–posterior (x) force at the joint
//! between the lower and centre torso (or the joint the config names), from
//! the H.9 joint-force time history, with its time and reference frame. This
//! is the number an expert compares with lumbar shear tolerance data; when
//! the run did not ask for it, the item says which H.9 card would.

use atb_aou::{SeriesItem, SeriesKind};

use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Item, Status};

pub fn check(ctx: &Ctx<'_>) -> Item {
    let f = ctx.file;
    let mut item = Item::new(
        "joint.lumbar_shear",
        "Lumbar A-P shear (lower–centre torso joint)",
        "The paper's quantity of interest is the A-P shear at the joint joining the lower and centre \
         torso. ATB prints it only when an H.9 card asks for that joint; the x component is resolved in \
         the axes of the reference segment named in the table heading (the vehicle when KREF = 0).",
    );
    let joint = match ctx.t.lumbar_joint {
        Some(j) => f.joint(j),
        None => f.joints.iter().find(|j| {
            f.segment(j.parent).is_some_and(|s| s.symbol == "LT")
                && f.segment(j.child).is_some_and(|s| s.symbol == "CT")
        }),
    };
    let Some(j) = joint else {
        item.summary = "no joint joins a lower torso (LT) to a centre torso (CT); name one with `lumbar_joint` in the config".into();
        return item;
    };
    item.evidence.push(Evidence::text(
        "joint",
        format!(
            "joint {} {} joins segment {} to {}",
            j.index, j.symbol, j.parent, j.child
        ),
        j.span,
    ));
    let series = f.time_histories.iter().find(|s| {
        s.kind == SeriesKind::JointForce
            && s.items.iter().any(
                |i| matches!(i, SeriesItem::JointForce { joint: Some(k), .. } if *k == j.index),
            )
    });
    let Some(s) = series else {
        item.summary = format!(
            "no joint-force time history for joint {} {}: add the H.9 card `     1  0{:3}` (KSG = 1, vehicle reference, joint {}) to print it",
            j.index, j.symbol, j.index, j.index
        );
        return item;
    };
    let reference = match s.items.first() {
        Some(SeriesItem::JointForce { reference, .. }) => reference.clone(),
        _ => String::new(),
    };
    let Some(x) = s.series(0, "Force X") else {
        return item;
    };
    let (k, v) =
        x.iter().enumerate().fold(
            (0, 0.0f64),
            |b, (k, v)| if v.abs() > b.1.abs() { (k, *v) } else { b },
        );
    let span = s.rows.get(k).copied().unwrap_or(s.source.span);
    let unit = s
        .columns
        .first()
        .map(|c| c.unit.clone())
        .unwrap_or_default();
    item.evidence
        .push(Evidence::num("peak A-P (x) joint force", v, &unit, span));
    item.evidence.push(Evidence::num(
        "time of the peak",
        s.time_ms.get(k).copied().unwrap_or(f64::NAN),
        "ms",
        span,
    ));
    item.evidence.push(Evidence::text(
        "reference frame",
        reference.as_str(),
        s.source.span,
    ));
    item.status = Status::Info;
    item.summary = format!(
        "peak A-P force {} {unit} at {} ms in the {reference} frame (unit {}, printed ×100)",
        fmt_num(v),
        fmt_num(s.time_ms.get(k).copied().unwrap_or(f64::NAN)),
        s.unit
    );
    item
}
