//! `integration.convergence`: ATB's integrator (DINTG) reports every step
//! whose convergence test failed and goes on with the step it has. A few are
//! harmless; many, or a cluster during the impact, mean the printed forces
//! of that period rest on steps the integrator itself did not accept. For
//! each peak the run prints (a contact's normal force, each joint-force
//! component), the nearest failure in time and the nearest on the same or
//! an adjacent segment are named; a failure within 5 ms of a peak on the
//! same or an adjacent segment makes that peak a warning.

use atb_aou::{AouFile, SeriesItem, SeriesKind, Span};

use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Finding, Item, Status};

/// A failure this close to a peak, on its segments or their neighbours,
/// puts the peak in doubt.
const NEAR_MS: f64 = 5.0;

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
    let base = if cf.len() > ctx.t.convergence_warn {
        Status::Warn
    } else {
        Status::Pass
    };
    let ms = crate::units::time_s(tu).unwrap_or(1.0) * 1000.0;
    let peaks = peaks(f);
    let mut doubtful = 0;
    for p in &peaks {
        let fd = peak_finding(f, p, ms);
        doubtful += usize::from(fd.status == Status::Warn);
        item.add(fd);
    }
    item.status = item
        .findings
        .iter()
        .map(|x| x.status)
        .fold(base, Status::max);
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
    if !peaks.is_empty() {
        item.summary.push_str(&format!(
            "; {doubtful} of {} printed peak(s) within {} ms of a failure on their segments",
            peaks.len(),
            fmt_num(NEAR_MS)
        ));
    }
    item
}

/// A peak of a printed channel and the segments it belongs to.
struct Peak {
    label: String,
    value: f64,
    unit: String,
    time_ms: f64,
    span: Span,
    segments: Vec<i64>,
}

/// The peaks the run prints: each plane contact's normal force, each
/// joint-force component.
fn peaks(f: &AouFile) -> Vec<Peak> {
    let mut out = Vec::new();
    for s in &f.time_histories {
        for (i, item) in s.items.iter().enumerate() {
            let (names, segments, label): (&[&str], Vec<i64>, String) = match (s.kind, item) {
                (
                    SeriesKind::PlaneContact,
                    SeriesItem::PlaneContact {
                        panel,
                        panel_name,
                        segment,
                        segment_name,
                        contact,
                        ..
                    },
                ) => {
                    let mut segs = vec![*segment];
                    if let Some(c) = contact.and_then(|k| f.plane_contacts.get(k)) {
                        segs.push(c.attached_segment);
                    }
                    (
                        &["Normal Force"],
                        segs,
                        format!("plane {panel} {panel_name} vs {segment_name}"),
                    )
                }
                (
                    SeriesKind::JointForce,
                    SeriesItem::JointForce {
                        name,
                        joint: Some(j),
                        ..
                    },
                ) => {
                    let segs = f
                        .joint(*j)
                        .map(|jt| vec![jt.parent, jt.child])
                        .unwrap_or_default();
                    (
                        &["Force X", "Force Y", "Force Z"],
                        segs,
                        format!("joint {j} {name}"),
                    )
                }
                _ => continue,
            };
            for n in names {
                let Some(v) = s.series(i, n) else { continue };
                let Some((r, x)) = v
                    .iter()
                    .enumerate()
                    .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
                else {
                    continue;
                };
                if *x == 0.0 {
                    continue;
                }
                let unit = s
                    .column(i, n)
                    .and_then(|c| s.columns.get(c))
                    .map(|c| c.unit.clone())
                    .unwrap_or_default();
                out.push(Peak {
                    label: format!("{label}: {}", n.to_lowercase()),
                    value: *x,
                    unit,
                    time_ms: s.time_ms.get(r).copied().unwrap_or(f64::NAN),
                    span: s.rows.get(r).copied().unwrap_or(s.source.span),
                    segments: segments.clone(),
                });
            }
        }
    }
    out
}

/// The segments joined to `segs` by a joint, and `segs` themselves.
fn neighbourhood(f: &AouFile, segs: &[i64]) -> Vec<i64> {
    let mut out: Vec<i64> = segs.to_vec();
    for j in &f.joints {
        if segs.contains(&j.parent) {
            out.push(j.child);
        }
        if segs.contains(&j.child) {
            out.push(j.parent);
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

fn failure_segment(f: &AouFile, c: &atb_aou::ConvergenceFailure) -> Option<i64> {
    c.segment_index.or_else(|| {
        f.segments
            .iter()
            .find(|s| s.symbol == c.segment.trim())
            .map(|s| s.index)
    })
}

fn peak_finding(f: &AouFile, p: &Peak, ms: f64) -> Finding {
    let cf = &f.diagnostics.convergence_failures;
    let tu = &f.header.units.time;
    let near = neighbourhood(f, &p.segments);
    let dist = |c: &atb_aou::ConvergenceFailure| (c.time_s * ms - p.time_ms).abs();
    let nearest = cf.iter().min_by(|a, b| dist(a).total_cmp(&dist(b)));
    let nearest_here = cf
        .iter()
        .filter(|c| failure_segment(f, c).is_some_and(|s| near.contains(&s)))
        .min_by(|a, b| dist(a).total_cmp(&dist(b)));
    let mut ev = vec![
        Evidence::num(format!("peak of {}", p.label), p.value, &p.unit, p.span),
        Evidence::num("time of the peak", p.time_ms, "ms", p.span),
    ];
    let mut notes = vec![format!(
        "peak {} {} at {} ms",
        fmt_num(p.value),
        p.unit,
        fmt_num(p.time_ms)
    )];
    let failure = |label: &str, c: &atb_aou::ConvergenceFailure| {
        Evidence::text(
            label,
            format!(
                "{} {} at {} {tu} ({} ms from the peak)",
                c.segment,
                c.quantity,
                fmt_num(c.time_s),
                fmt_num(dist(c))
            ),
            c.span,
        )
    };
    if let Some(c) = nearest {
        ev.push(failure("nearest failure in time", c));
        notes.push(format!(
            "nearest failure {} ms away ({} {})",
            fmt_num(dist(c)),
            c.segment,
            c.quantity
        ));
    }
    let status = match nearest_here {
        Some(c) => {
            ev.push(failure(
                "nearest failure on the same or an adjacent segment",
                c,
            ));
            if dist(c) <= NEAR_MS {
                notes.push(format!("a failure on {} {} ms from it: the peak rests on a step the integrator did not accept", c.segment, fmt_num(dist(c))));
                Status::Warn
            } else {
                notes.push(format!(
                    "the nearest on its segments ({}) is {} ms away",
                    c.segment,
                    fmt_num(dist(c))
                ));
                Status::Info
            }
        }
        None => {
            notes.push("no failure on its segments or their neighbours".into());
            Status::Info
        }
    };
    Finding {
        subject: p.label.clone(),
        status,
        summary: notes.join("; "),
        evidence: ev,
    }
}
