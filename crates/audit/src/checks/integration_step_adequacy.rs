//! `integration.step_adequacy`: whether the integrator's largest step and
//! the print interval can resolve the contacts that make the peaks.
//!
//! For each contact that closes (a printed force; without a printed
//! history it is assumed to close over the first 2 in, and a ratio that
//! would fail only warns, since closing is not shown), the contact's natural period
//! T = 2π√(m/k): m the contacting segment's mass (the reduced mass when both
//! sides are body segments), k the stiffest branch of the law in the reached
//! range — the loading tangent (F1, its spike, or the combined law at the
//! configured rates) and, with a positive R slot, the unloading quadratic
//! ATB builds at the reached deflection (FORMAT.md §3.7), which for G = 0.9
//! is about ten times stiffer. HMAX (card A.4) above T/10 warns, above T/4
//! fails: a step that long cannot follow the contact's oscillation, and the
//! peak it prints is the integrator's, not the model's. Each printed contact
//! pulse is also counted in print samples: fewer than five over a pulse means
//! the printed peak is not the peak.
//!
//! Why: an independent rebuild of the archive found cases whose peaks moved
//! up to five-fold when the step was refined. A peak the integrator did not
//! resolve is not evidence.

use atb_aou::{AouFile, ForceFunction, FunctionPart, Span};

use super::{contact_combined_law::law, printed_plane_contact, PrintedPlaneContact};
use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Finding, Item, Status};

/// HMAX/T above which a contact is under-resolved.
const WARN_RATIO: f64 = 0.1;
const FAIL_RATIO: f64 = 0.25;
/// Printed samples a pulse needs for its printed peak to stand for the peak.
const MIN_PULSE_SAMPLES: usize = 5;

pub fn check(ctx: &Ctx<'_>) -> Item {
    let f = ctx.file;
    let h = &f.header;
    let u = &h.units;
    let mut item = Item::new(
        "integration.step_adequacy",
        "Integrator step and print interval against the contacts' periods",
        "A contact of stiffness k on a segment of mass m oscillates with period T = 2π√(m/k); the \
         integrator must take several steps per period to follow it (HMAX ≤ T/10 passes, above T/4 \
         fails), and a force pulse printed with fewer than five samples has its true peak between \
         them. The stiffest branch counts: the loading tangent in the reached range, the combined law \
         at its rates, and the unloading branch ATB builds from R and G.",
    );
    item.evidence.push(Evidence::num(
        "HMAX (card A.4)",
        h.hmax,
        &u.time,
        h.integration_span,
    ));
    item.evidence.push(Evidence::num(
        "H0 (card A.4)",
        h.h0,
        &u.time,
        h.integration_span,
    ));
    item.evidence.push(Evidence::num(
        "HMIN (card A.4)",
        h.hmin,
        &u.time,
        h.integration_span,
    ));
    item.evidence.push(Evidence::num(
        "print interval DT (card A.4)",
        h.dt,
        &u.time,
        h.integration_span,
    ));
    if !(h.hmax > 0.0) || !(h.g > 0.0) {
        item.summary =
            "card A.4 gives no HMAX (or A.3 no G), so the step cannot be compared".into();
        return item;
    }
    let mut rows: Vec<(f64, bool, Finding)> = Vec::new();
    let mut never = 0;
    for (k, c) in f.plane_contacts.iter().enumerate() {
        let printed = printed_plane_contact(f, k);
        if printed.as_ref().is_some_and(|p| p.never_closed()) {
            never += 1;
            continue;
        }
        let label = super::plane_contact_label(f, c);
        let sides = [c.contact_segment, c.attached_segment];
        if let Some(r) = contact(ctx, &label, &c.functions, &sides, c.span, printed.as_ref()) {
            rows.push(r);
        }
    }
    for c in &f.segment_contacts {
        let label = super::segment_contact_label(f, c);
        let sides = [c.segment, c.contact_segment];
        if let Some(r) = contact(ctx, &label, &c.functions, &sides, c.span, None) {
            rows.push(r);
        }
    }
    // Worst first.
    rows.sort_by(|a, b| b.0.total_cmp(&a.0));
    let n = rows.len();
    let assumed = rows.iter().filter(|r| r.1).count();
    let worst = rows.first().map(|r| (r.0, r.2.subject.clone()));
    for (_, _, fd) in rows {
        item.add(fd);
    }
    let skipped = if never > 0 {
        format!("; {never} printed contact(s) never closed")
    } else {
        String::new()
    };
    item.summary = match worst {
        None => format!("no contact closes{skipped}"),
        Some((ratio, who)) => {
            let t = h.hmax / ratio;
            let closing = if assumed > 0 {
                format!("{n} contact(s), {} printed closing and {assumed} assumed to close (no printed history)", n - assumed)
            } else {
                format!("{n} closing contact(s)")
            };
            format!(
                "{closing}; the shortest period is {} {} ({who}), HMAX {} {} = T/{}{}",
                fmt_num(t),
                u.time,
                fmt_num(h.hmax),
                u.time,
                fmt_num(1.0 / ratio),
                skipped
            )
        }
    };
    if item.findings.is_empty() {
        item.status = Status::NotApplicable;
    }
    item
}

/// Mass (file units: weight / G) of a body segment; `None` for a vehicle or
/// the ground (prescribed motion: infinite mass).
fn body_mass(f: &AouFile, seg: i64) -> Option<(f64, Span)> {
    let s = f.segment(seg)?;
    (s.weight > 0.0).then(|| (s.weight / f.header.g, s.span))
}

/// One contact's finding, with its worst ratio HMAX/T.
fn contact(
    ctx: &Ctx<'_>,
    label: &str,
    functions: &[i64; 5],
    sides: &[i64; 2],
    span: Span,
    printed: Option<&PrintedPlaneContact<'_>>,
) -> Option<(f64, bool, Finding)> {
    let f = ctx.file;
    let h = &f.header;
    let u = &h.units;
    let stiff_u = format!("{}/{}", u.mass, u.length);
    let f1 = f.function(functions[0]).filter(|_| functions[0] > 0)?;
    let masses: Vec<(f64, Span)> = sides.iter().filter_map(|s| body_mass(f, *s)).collect();
    let m = match masses.as_slice() {
        [] => return None,
        [one] => one.0,
        [a, b, ..] => a.0 * b.0 / (a.0 + b.0),
    };
    let mut ev = Vec::new();
    for (s, (mass, sp)) in sides
        .iter()
        .filter(|s| body_mass(f, **s).is_some())
        .zip(&masses)
    {
        ev.push(Evidence::num(
            format!(
                "segment {} {} weight",
                s,
                f.segment_name(*s).unwrap_or_default()
            ),
            mass * h.g,
            &u.mass,
            *sp,
        ));
    }
    if masses.len() > 1 {
        ev.push(Evidence::num(
            "reduced mass of the two segments",
            m,
            format!("{}·{}²/{}", u.mass, u.time, u.length),
            span,
        ));
    }
    // The reached deflection: the printed maximum, else the default range.
    let default_reach = ctx.t.stiffness_default_range_in / ctx.conv.length_to_in;
    let (reach, reach_span, assumed) = match printed.and_then(|p| max_deflection(p)) {
        Some((d, sp)) if d > 0.0 => (d, sp, false),
        _ => (default_reach, span, true),
    };
    ev.push(Evidence::num(
        if assumed {
            "deflection range assumed (no printed history)"
        } else {
            "largest printed deflection"
        },
        reach,
        &u.length,
        reach_span,
    ));
    let rates: Vec<f64> = ctx
        .t
        .rates_in_s
        .iter()
        .map(|r| r / ctx.conv.velocity_to_in_s)
        .collect();
    let combined = law(f, functions);
    let spike = (functions[1] > 0)
        .then(|| f.function(functions[1]))
        .flatten();
    let load = |c: f64, r: f64| -> f64 {
        match &combined {
            Some(l) => l.force(c, r),
            None => {
                let dmax = f1.range_end();
                f1.eval(c.min(dmax)) + spike.map(|s| s.eval(c)).unwrap_or(0.0)
            }
        }
    };
    let rate_set: Vec<f64> = if combined.is_some() { rates } else { vec![0.0] };
    let (k_load, at) = max_tangent(reach, &abscissae(f1), &rate_set, load);
    if !(k_load > 0.0) {
        return None;
    }
    let t_load = period(m, k_load);
    ev.push(Evidence::num(
        "stiffest loading tangent in the range",
        k_load,
        &stiff_u,
        super::span_near(f1, at),
    ));
    ev.push(Evidence::num(
        "period of the loading branch 2π√(m/k)",
        t_load,
        &u.time,
        f1.span,
    ));
    let mut worst = (t_load, "loading");
    // The unloading branch with a positive R function (FORMAT.md §3.7).
    if let Some((k_un, r, g)) = unloading_tangent(f, f1, functions, reach) {
        let t_un = period(m, k_un);
        let rf = f.function(functions[2]).map(|x| x.span).unwrap_or(span);
        ev.push(Evidence::num("R at the reached deflection", r, "", rf));
        ev.push(Evidence::num(
            "G at the reached deflection",
            g,
            "",
            f.function(functions[3]).map(|x| x.span).unwrap_or(span),
        ));
        ev.push(Evidence::num(
            "unloading branch tangent at the reached deflection",
            k_un,
            &stiff_u,
            rf,
        ));
        ev.push(Evidence::num(
            "period of the unloading branch",
            t_un,
            &u.time,
            rf,
        ));
        if t_un < worst.0 {
            worst = (t_un, "unloading");
        }
    }
    let ratio = h.hmax / worst.0;
    ev.push(Evidence::num(
        "HMAX / shortest period",
        ratio,
        "",
        h.integration_span,
    ));
    ev.push(Evidence::num(
        "print interval DT / shortest period",
        h.dt / worst.0,
        "",
        h.integration_span,
    ));
    let mut status = if ratio > FAIL_RATIO {
        Status::Fail
    } else if ratio > WARN_RATIO {
        Status::Warn
    } else {
        Status::Pass
    };
    let mut notes = vec![format!(
        "{} branch period {} {} against HMAX {} {} (HMAX = T/{})",
        worst.1,
        fmt_num(worst.0),
        u.time,
        fmt_num(h.hmax),
        u.time,
        fmt_num(1.0 / ratio)
    )];
    if assumed {
        // Without a printed history we cannot show that it closes: what the
        // ratio would mean is a warning, not a failure we can cite.
        if status == Status::Fail {
            notes.push(format!("no printed history to show it closes: if it closes over the first {} {}, this fails", fmt_num(reach), u.length));
            status = Status::Warn;
        } else {
            notes.push(format!(
                "no printed history: assumed to close over the first {} {}",
                fmt_num(reach),
                u.length
            ));
        }
    }
    if let Some(p) = printed {
        let pulses = pulses(p);
        let thin: Vec<&Pulse> = pulses
            .iter()
            .filter(|q| q.samples < MIN_PULSE_SAMPLES)
            .collect();
        for q in &pulses {
            ev.push(Evidence::num(
                format!(
                    "printed samples of the pulse {}–{} ms (peak {} {})",
                    fmt_num(q.start_ms),
                    fmt_num(q.end_ms),
                    fmt_num(q.peak),
                    u.mass
                ),
                q.samples as f64,
                "",
                q.span,
            ));
        }
        if !thin.is_empty() {
            status = status.max(Status::Warn);
            notes.push(format!(
                "{} of {} printed pulse(s) have fewer than {MIN_PULSE_SAMPLES} samples (the first {}–{} ms, {} samples): their printed peaks are not the peaks",
                thin.len(),
                pulses.len(),
                thin.first().map(|q| fmt_num(q.start_ms)).unwrap_or_default(),
                thin.first().map(|q| fmt_num(q.end_ms)).unwrap_or_default(),
                thin.first().map(|q| q.samples).unwrap_or(0)
            ));
        } else if !pulses.is_empty() {
            let fewest = pulses.iter().map(|q| q.samples).min().unwrap_or(0);
            notes.push(format!(
                "{} printed pulse(s), the shortest with {fewest} samples",
                pulses.len()
            ));
        }
    }
    Some((
        ratio,
        assumed,
        Finding {
            subject: label.to_string(),
            status,
            summary: notes.join("; "),
            evidence: ev,
        },
    ))
}

fn period(m: f64, k: f64) -> f64 {
    2.0 * std::f64::consts::PI * (m / k).sqrt()
}

fn max_deflection(p: &PrintedPlaneContact<'_>) -> Option<(f64, Span)> {
    let (r, d) = p
        .deflection
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))?;
    Some((*d, p.row(r)))
}

/// Table abscissae of a function's parts (so that a short steep segment is
/// never stepped over).
fn abscissae(f: &ForceFunction) -> Vec<f64> {
    f.parts
        .iter()
        .flat_map(|p| match p {
            FunctionPart::Table { points, .. } => points.iter().map(|q| q[0]).collect(),
            _ => Vec::new(),
        })
        .collect()
}

/// The largest slope of `force(·, rate)` over (0, reach], for each rate,
/// and the deflection where it is.
fn max_tangent(
    reach: f64,
    knots: &[f64],
    rates: &[f64],
    force: impl Fn(f64, f64) -> f64,
) -> (f64, f64) {
    let mut xs: Vec<f64> = (1..=400).map(|i| reach * i as f64 / 400.0).collect();
    xs.extend(knots.iter().copied().filter(|x| *x > 0.0 && *x <= reach));
    xs.push(1e-9 * reach.max(1.0));
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let mut best = (0.0, 0.0);
    for r in rates {
        for w in xs.windows(2) {
            let (Some(a), Some(b)) = (w.first(), w.get(1)) else {
                continue;
            };
            let s = (force(*b, *r) - force(*a, *r)) / (b - a);
            if s.is_finite() && s > best.0 {
                best = (s, (a + b) / 2.0);
            }
        }
    }
    best
}

/// The unloading quadratic ATB builds when loading stops at `c`: its
/// steepest slope, with R and G (None without a positive R function or for
/// R = 1).
fn unloading_tangent(
    f: &AouFile,
    f1: &ForceFunction,
    functions: &[i64; 5],
    c: f64,
) -> Option<(f64, f64, f64)> {
    let rf = f.function(functions[2]).filter(|_| functions[2] > 0)?;
    let r = rf.eval(c);
    if (r - 1.0).abs() < 1e-12 {
        return None;
    }
    let g = f
        .function(functions[3])
        .filter(|_| functions[3] > 0)
        .map(|x| x.eval(c))
        .unwrap_or(0.0);
    let d0 = f1.d[0];
    let dg = d0 + g * (c - d0);
    let dx = c - dg;
    if dx <= 0.0 {
        return None;
    }
    let y2 = f1.eval(c.min(f1.range_end()));
    // AREA = ∫ F1 from D0 to C (trapezoid on a fine grid).
    let n = 400;
    let area: f64 = (0..n)
        .map(|i| {
            let a = d0 + (c - d0) * i as f64 / n as f64;
            let b = d0 + (c - d0) * (i + 1) as f64 / n as f64;
            (f1.eval(a.min(f1.range_end())) + f1.eval(b.min(f1.range_end()))) / 2.0 * (b - a)
        })
        .sum();
    let mut a1 = ((2.0 / dx) * (3.0 * r * area / dx - y2)).max(0.0);
    let mut a2 = (y2 / dx - a1) / dx;
    if a2 < 0.0 {
        a1 = y2 / dx;
        a2 = 0.0;
    }
    // A convex quadratic is steepest at the top of its interval.
    Some(((a1 + 2.0 * a2 * dx).max(a1), r, g))
}

struct Pulse {
    start_ms: f64,
    end_ms: f64,
    samples: usize,
    peak: f64,
    span: Span,
}

/// Runs of printed rows with a non-zero normal force.
fn pulses(p: &PrintedPlaneContact<'_>) -> Vec<Pulse> {
    let mut out: Vec<Pulse> = Vec::new();
    let mut cur: Option<Pulse> = None;
    for (r, v) in p.normal.iter().enumerate() {
        if *v != 0.0 {
            let q = cur.get_or_insert(Pulse {
                start_ms: p.time(r),
                end_ms: p.time(r),
                samples: 0,
                peak: 0.0,
                span: p.row(r),
            });
            q.end_ms = p.time(r);
            q.samples += 1;
            if v.abs() > q.peak.abs() {
                q.peak = *v;
                q.span = p.row(r);
            }
        } else if let Some(q) = cur.take() {
            out.push(q);
        }
    }
    out.extend(cur);
    out
}
