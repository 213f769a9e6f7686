//! `joint.lumbar_shear`: the peak anterior–posterior (x) force at the joint
//! between the lower and centre torso (or the joint the config names), from
//! the H.9 joint-force time history, with its time and reference frame. This
//! is the number an expert compares with lumbar shear tolerance data; when
//! the run did not ask for it, the item says which H.9 card would.

use atb_aou::{SeriesItem, SeriesKind};

use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Item, Status};

/// The peak A-P (x) force at the lumbar joint, as the H.9 table prints it.
#[derive(Debug, Clone, PartialEq)]
pub struct LumbarShear {
    pub joint: i64,
    pub joint_symbol: String,
    pub joint_span: atb_aou::Span,
    /// Signed value at the largest |x|, in `unit`.
    pub value: f64,
    pub unit: String,
    pub time_ms: f64,
    /// Row of the peak.
    pub span: atb_aou::Span,
    /// Reference segment of the table (`VEH`, `CT`).
    pub reference: String,
    pub table_span: atb_aou::Span,
    pub unit_number: u32,
}

/// Why there is no peak: no lumbar joint, or no H.9 table for it.
#[derive(Debug, Clone, PartialEq)]
pub enum NoShear {
    NoJoint,
    NotPrinted {
        joint: i64,
        symbol: String,
        span: atb_aou::Span,
    },
}

impl std::fmt::Display for NoShear {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            NoShear::NoJoint => f.write_str("no joint joins a lower torso (LT) to a centre torso (CT); name one with `lumbar_joint` in the config"),
            NoShear::NotPrinted { joint, symbol, .. } => write!(
                f,
                "no joint-force time history for joint {joint} {symbol}: add the H.9 card `     1  0{joint:3}` (KSG = 1, vehicle reference, joint {joint}) to print it"
            ),
        }
    }
}

/// The lumbar joint (`lumbar_joint` of the config, else the joint from LT
/// to CT) and the peak of its printed A-P force.
pub fn peak_lumbar_shear(
    f: &atb_aou::AouFile,
    t: &crate::Thresholds,
) -> Result<LumbarShear, NoShear> {
    let joint = match t.lumbar_joint {
        Some(j) => f.joint(j),
        None => f.joints.iter().find(|j| {
            f.segment(j.parent).is_some_and(|s| s.symbol == "LT")
                && f.segment(j.child).is_some_and(|s| s.symbol == "CT")
        }),
    };
    let Some(j) = joint else {
        return Err(NoShear::NoJoint);
    };
    let not_printed = || NoShear::NotPrinted {
        joint: j.index,
        symbol: j.symbol.clone(),
        span: j.span,
    };
    let series = f.time_histories.iter().find(|s| {
        s.kind == SeriesKind::JointForce
            && s.items.iter().any(
                |i| matches!(i, SeriesItem::JointForce { joint: Some(k), .. } if *k == j.index),
            )
    });
    let Some(s) = series else {
        return Err(not_printed());
    };
    let reference = match s.items.first() {
        Some(SeriesItem::JointForce { reference, .. }) => reference.clone(),
        _ => String::new(),
    };
    let Some(x) = s.series(0, "Force X") else {
        return Err(not_printed());
    };
    let (k, v) =
        x.iter().enumerate().fold(
            (0, 0.0f64),
            |b, (k, v)| if v.abs() > b.1.abs() { (k, *v) } else { b },
        );
    Ok(LumbarShear {
        joint: j.index,
        joint_symbol: j.symbol.clone(),
        joint_span: j.span,
        value: v,
        unit: s
            .columns
            .first()
            .map(|c| c.unit.clone())
            .unwrap_or_default(),
        time_ms: s.time_ms.get(k).copied().unwrap_or(f64::NAN),
        span: s.rows.get(k).copied().unwrap_or(s.source.span),
        reference,
        table_span: s.source.span,
        unit_number: s.unit,
    })
}

pub fn check(ctx: &Ctx<'_>) -> Item {
    let f = ctx.file;
    let mut item = Item::new(
        "joint.lumbar_shear",
        "Lumbar A-P shear (lower–centre torso joint)",
        "The paper's quantity of interest is the A-P shear at the joint joining the lower and centre \
         torso. ATB prints it only when an H.9 card asks for that joint; the x component is resolved in \
         the axes of the reference segment named in the table heading (the vehicle when KREF = 0).",
    );
    let p = match peak_lumbar_shear(f, ctx.t) {
        Ok(p) => p,
        Err(why) => {
            if let NoShear::NotPrinted {
                joint,
                symbol,
                span,
            } = &why
            {
                item.evidence.push(Evidence::text(
                    "joint",
                    format!("joint {joint} {symbol}"),
                    *span,
                ));
            }
            item.summary = why.to_string();
            return item;
        }
    };
    if let Some(j) = f.joint(p.joint) {
        item.evidence.push(Evidence::text(
            "joint",
            format!(
                "joint {} {} joins segment {} to {}",
                j.index, j.symbol, j.parent, j.child
            ),
            j.span,
        ));
    }
    item.evidence.push(Evidence::num(
        "peak A-P (x) joint force",
        p.value,
        &p.unit,
        p.span,
    ));
    item.evidence
        .push(Evidence::num("time of the peak", p.time_ms, "ms", p.span));
    item.evidence.push(Evidence::text(
        "reference frame",
        p.reference.as_str(),
        p.table_span,
    ));
    item.status = Status::Info;
    item.summary = format!(
        "peak A-P force {} {} at {} ms in the {} frame (unit {}, printed ×100)",
        fmt_num(p.value),
        p.unit,
        fmt_num(p.time_ms),
        p.reference,
        p.unit_number
    );
    item
}
