//! `integration.convergence`: ATB's integrator (DINTG) reports every step
//! whose convergence test failed and goes on with the step it has. A few are
//! harmless; many, or a cluster during the impact, mean the printed forces
//! of that period rest on steps the integrator itself did not accept.

use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Item, Status};

pub fn check(ctx: &Ctx<'_>) -> Item {
    let f = ctx.file;
    let cf = &f.diagnostics.convergence_failures;
    let mut item = Item::new(
        "integration.convergence",
        "Integrator convergence failures",
        "Each `DINTG Conv. Test` / `Test failed at time` pair is a step on which ATB's integrator did \
         not meet its own tolerance and continued anyway. Results around such steps, especially for the \
         segments named, are less reliable; a run with many should be re-run with a smaller HMIN or a \
         looser test before its forces are relied on.",
    );
    let tu = &f.header.units.time;
    if cf.is_empty() {
        item.status = Status::Pass;
        item.summary = "no convergence failures".into();
        item.evidence.push(Evidence::num(
            "convergence failures",
            0.0,
            "",
            f.run_files
                .as_ref()
                .map(|r| r.span)
                .unwrap_or(f.header.span),
        ));
        return item;
    }
    let (Some(first), Some(last)) = (cf.first(), cf.last()) else {
        return item;
    };
    let mut per_seg: Vec<(String, usize)> = Vec::new();
    for c in cf {
        match per_seg.iter_mut().find(|(s, _)| *s == c.segment) {
            Some(e) => e.1 += 1,
            None => per_seg.push((c.segment.clone(), 1)),
        }
    }
    per_seg.sort_by(|a, b| b.1.cmp(&a.1));
    item.evidence.push(Evidence::num(
        "convergence failures",
        cf.len() as f64,
        "",
        first.span,
    ));
    item.evidence
        .push(Evidence::num("first failure", first.time_s, tu, first.span));
    item.evidence
        .push(Evidence::num("last failure", last.time_s, tu, last.span));
    item.evidence.push(Evidence::num(
        "warning threshold",
        ctx.t.convergence_warn as f64,
        "",
        first.span,
    ));
    for (s, n) in &per_seg {
        let sp = cf
            .iter()
            .find(|c| c.segment == *s)
            .map(|c| c.span)
            .unwrap_or(first.span);
        item.evidence.push(Evidence::num(
            format!("failures on segment {s}"),
            *n as f64,
            "",
            sp,
        ));
    }
    for c in cf.iter().take(5) {
        item.evidence.push(Evidence::text(
            format!("failure at {} {tu}", fmt_num(c.time_s)),
            format!(
                "{} {} (step H = {} {tu})",
                c.segment,
                c.quantity,
                fmt_num(c.step)
            ),
            c.span,
        ));
    }
    item.status = if cf.len() > ctx.t.convergence_warn {
        Status::Warn
    } else {
        Status::Pass
    };
    item.summary = format!(
        "{} convergence failures from {} to {} {tu}, first on {} ({}); most on {}",
        cf.len(),
        fmt_num(first.time_s),
        fmt_num(last.time_s),
        first.segment,
        first.quantity,
        per_seg
            .iter()
            .take(3)
            .map(|(s, n)| format!("{s} ({n})"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    item
}
