//! `run.completed`: the run reached its last step and printed its elapsed
//! CPU time. A listing without the CPU-time page is a run that aborted or a
//! file that was cut short: whatever it shows stops before the end the deck
//! asked for.

use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Item, Status};

pub fn check(ctx: &Ctx<'_>) -> Item {
    let f = ctx.file;
    let h = &f.header;
    let mut item = Item::new(
        "run.completed",
        "The run completed",
        "ATB prints the elapsed CPU time and the run's end stamp only when it reaches the last step. \
         Their absence means an aborted run or a truncated file; the time histories, if any, must then \
         end before NSTEPS·DT.",
    );
    let end_ms = h.run_length() * crate::units::time_s(&h.units.time).unwrap_or(1.0) * 1000.0;
    item.evidence.push(Evidence::num(
        "NSTEPS",
        h.nsteps as f64,
        "",
        h.integration_span,
    ));
    item.evidence
        .push(Evidence::num("DT", h.dt, &h.units.time, h.integration_span));
    item.evidence.push(Evidence::num(
        "run length NSTEPS·DT",
        end_ms,
        "ms",
        h.integration_span,
    ));
    let mut ok = true;
    let mut notes = Vec::new();
    match &f.cpu {
        Some(c) => {
            item.evidence.push(Evidence::num(
                "elapsed CPU time",
                c.total_seconds,
                "s",
                c.span,
            ));
            if let Some(e) = &c.ended {
                item.evidence
                    .push(Evidence::text("run ended at", e.as_str(), c.span));
            }
            notes.push(format!(
                "ATB printed its elapsed CPU time ({} s)",
                fmt_num(c.total_seconds)
            ));
        }
        None => {
            ok = false;
            let last = f
                .unparsed
                .last()
                .map(|u| u.span)
                .or_else(|| f.diagnostics.convergence_failures.last().map(|c| c.span))
                .unwrap_or(h.span);
            item.evidence
                .push(Evidence::text("elapsed CPU time page", "missing", last));
            notes.push("no elapsed-CPU-time page: the run aborted or the file is cut short".into());
        }
    }
    for s in &f.time_histories {
        if let (Some(t), Some(sp)) = (s.time_ms.last(), s.rows.last()) {
            if (t - end_ms).abs() > 1e-6 * end_ms.max(1.0) + 1e-9 {
                ok = false;
                notes.push(format!(
                    "unit {} ends at {} ms, before the run length {} ms",
                    s.unit,
                    fmt_num(*t),
                    fmt_num(end_ms)
                ));
                item.evidence.push(Evidence::num(
                    format!("last time of unit {}", s.unit),
                    *t,
                    "ms",
                    *sp,
                ));
            }
        }
    }
    item.status = if ok { Status::Pass } else { Status::Fail };
    item.summary = notes.join("; ");
    item
}
