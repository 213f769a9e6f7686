//! `pulse.delta_v`: what the vehicle motion does within the run, by how the
//! crash is delivered ([`crate::case_kind`]).
//!
//! - A deceleration table (C.3): the Δv over the simulated interval
//!   [0, NSTEPS·DT] by ATB's own rule — the pulse interpolated by quadratics
//!   over pairs of intervals, the integral Simpson's rule gives, the last value
//!   held past the table's end — which must match ATB's printed velocity
//!   column to print precision; the trapezoid rule as a cross-check; peak G,
//!   duration, and the Δv the case claims (`--claimed-dv`).
//! - A half-sine: the part of VIPS removed within the run.
//! - A vehicle moving at t = 0 (spline-fit or 6-DOF motion): its speed at
//!   t = 0 and at first contact (the first non-zero printed force on a contact
//!   it carries), its own Δv within the run, and a warning when its velocity
//!   changes sign within the run (the deck's deceleration outlasts the stop).
//! - A moving body: its initial speed (G cards). A fall: no Δv; the subject's
//!   initial velocity and where it comes from.
//!
//! Never a Δv from rows after NSTEPS·DT: a printed vehicle history often runs
//! on for seconds past the end of the run, and a Δv taken over it describes a
//! motion the run never simulated.

use atb_aou::{AouFile, Span, Vehicle, VehicleKind};

use crate::case_kind::{self, carried_by, norm, speed_text, DeliveryKind};
use crate::checklist::{fmt_2, fmt_num};
use crate::units::{KMH_PER_M_S, MPH_PER_M_S};
use crate::{Ctx, Evidence, Finding, Item, Status};

pub fn check(ctx: &Ctx<'_>) -> Item {
    let mut item = Item::new(
        "pulse.delta_v",
        "Crash delivery and vehicle Δv",
        "The vehicle motion is the input that drives the run. For a deceleration table the Δv the \
         run simulates is the integral of the pulse over [0, NSTEPS·DT] by ATB's own rule, which must \
         match ATB's printed velocity and the Δv the case is about. For a moving vehicle the numbers \
         that matter are its speed at t = 0 and at first contact, and its printed history is read only \
         up to the end of the run. A fall has no Δv: the subject's initial conditions drive it.",
    );
    let d = case_kind::delivery(ctx.file, &ctx.conv);
    item.evidence
        .extend(d.evidence.iter().cloned().map(|mut e| {
            e.label = format!("delivery: {}", e.label);
            e
        }));
    let mut lead: Option<String> = None;
    for (i, v) in ctx.file.vehicles.iter().enumerate() {
        let delivering = d.vehicle == Some(i);
        let (finding, dv) = vehicle(ctx, i, v, delivering);
        if delivering {
            // The first two clauses, and any reversal.
            let clauses: Vec<&str> = finding.summary.split("; ").collect();
            let mut keep: Vec<&str> = clauses.iter().take(2).copied().collect();
            keep.extend(clauses.iter().skip(2).filter(|c| c.contains("reverses")));
            lead = Some(keep.join("; "));
            if let Some((dv, span)) = dv {
                if let Some(c) = claim(ctx, dv, span) {
                    item.add(c);
                }
            }
        }
        item.add(finding);
    }
    match d.kind {
        DeliveryKind::MovingBody | DeliveryKind::Fall => {
            let f = Finding {
                subject: d.kind.label().to_string(),
                status: Status::Info,
                summary: d.line.clone(),
                evidence: d.evidence.clone(),
            };
            item.add(f);
            if let Some(claim) = ctx.claimed_dv_m_s {
                item.add(Finding {
                    subject: "claimed Δv".into(),
                    status: Status::Warn,
                    summary: format!(
                        "a Δv of {} mph is claimed, but no vehicle pulse drives this run ({}): there is no vehicle Δv to compare",
                        fmt_2(claim * MPH_PER_M_S),
                        d.kind.label()
                    ),
                    evidence: vec![Evidence::num(
                        "claimed Δv (--claimed-dv)",
                        claim * MPH_PER_M_S,
                        "mph",
                        ctx.file.header.span,
                    )],
                });
            }
        }
        _ => {}
    }
    item.summary = match (&d.kind, lead) {
        (DeliveryKind::MovingBody | DeliveryKind::Fall, _) => d.line.clone(),
        (_, Some(l)) => format!("{}: {l}", d.kind.label()),
        (_, None) => d.line.clone(),
    };
    if item.findings.is_empty() {
        item.summary = "the file defines no vehicle".into();
    }
    item
}

/// A piecewise-quadratic integral of a table at `times` (strictly
/// increasing), as ATB's VEHPOS interpolates option-2 tables: quadratics
/// through points (0, 1, 2), (2, 3, 4), … — an even point count has its last
/// value repeated — and the last value held past the end. Returns
/// ∫ from the first time to `t_end`. With `t_end` at a pair boundary this is
/// Simpson's rule.
pub fn atb_integral(acc: &[f64], t0: f64, h: f64, t_end: f64) -> f64 {
    let mut a = acc.to_vec();
    if a.len() % 2 == 0 {
        if let Some(l) = a.last().copied() {
            a.push(l);
        }
    }
    if a.is_empty() || h <= 0.0 {
        return 0.0;
    }
    let mut sum = 0.0;
    let last_t = t0 + h * (a.len() - 1) as f64;
    for (p, w) in a.windows(3).step_by(2).enumerate() {
        let start = t0 + 2.0 * h * p as f64;
        if t_end <= start {
            break;
        }
        let u = ((t_end - start) / h).min(2.0);
        let (l0, l1, l2) = (
            u * u * u / 6.0 - 0.75 * u * u + u,
            u * u - u * u * u / 3.0,
            u * u * u / 6.0 - u * u / 4.0,
        );
        sum += h * (w[0] * l0 + w[1] * l1 + w[2] * l2);
    }
    if t_end > last_t {
        sum += a.last().copied().unwrap_or(0.0) * (t_end - last_t);
    }
    sum
}

/// The trapezoid rule over the same interval (linear between points, last
/// value held).
pub fn trapezoid_integral(acc: &[f64], t0: f64, h: f64, t_end: f64) -> f64 {
    let mut sum = 0.0;
    for (k, w) in acc.windows(2).enumerate() {
        let a = t0 + h * k as f64;
        if t_end <= a {
            break;
        }
        let s = ((t_end - a) / h).min(1.0);
        let at_s = w[0] + (w[1] - w[0]) * s;
        sum += h * s * (w[0] + at_s) / 2.0;
    }
    let last_t = t0 + h * acc.len().saturating_sub(1) as f64;
    if t_end > last_t {
        sum += acc.last().copied().unwrap_or(0.0) * (t_end - last_t);
    }
    sum
}

fn vehicle(
    ctx: &Ctx<'_>,
    i: usize,
    v: &Vehicle,
    delivering: bool,
) -> (Finding, Option<(f64, Span)>) {
    let subject = format!("vehicle {} {:?}", i + 1, v.title);
    match v.kind {
        VehicleKind::Table if v.pulse.len() >= 2 => table(ctx, subject, v, delivering),
        VehicleKind::HalfSine => half_sine(ctx, subject, v, delivering),
        _ if !v.linear_history.is_empty() => history(ctx, subject, i, v, delivering),
        _ => (
            Finding {
                subject,
                status: Status::NotApplicable,
                summary: "no motion rows to integrate".into(),
                evidence: vec![],
            },
            None,
        ),
    }
}

/// What every vehicle finding needs from the header: the velocity unit,
/// milliseconds per time unit, G and the end of the run.
struct RunUnits {
    vel_unit: String,
    ms: f64,
    g: f64,
    t_end: f64,
}

impl RunUnits {
    fn of(f: &AouFile) -> Self {
        let u = &f.header.units;
        RunUnits {
            vel_unit: format!("{}/{}", u.length, u.time),
            ms: crate::units::time_s(&u.time).unwrap_or(1.0) * 1000.0,
            g: f.header.g,
            t_end: f.header.run_length(),
        }
    }
}

fn table(
    ctx: &Ctx<'_>,
    subject: String,
    v: &Vehicle,
    delivering: bool,
) -> (Finding, Option<(f64, Span)>) {
    let f = ctx.file;
    let u = &f.header.units;
    let RunUnits {
        vel_unit,
        ms,
        g,
        t_end,
    } = RunUnits::of(f);
    let acc: Vec<f64> = v.pulse.iter().map(|r| r.acc_g).collect();
    let t0 = v.pulse.first().map(|r| r.time_ms / ms).unwrap_or(0.0);
    let h = v
        .pulse
        .get(1)
        .map(|r| r.time_ms / ms - t0)
        .unwrap_or(v.params.adt);
    let span0 = v.pulse.first().map(|r| r.span).unwrap_or(v.span);
    let simpson = g * atb_integral(&acc, t0, h, t_end);
    let trap = g * trapezoid_integral(&acc, t0, h, t_end);
    let to_mph = ctx.conv.velocity_to_m_s * MPH_PER_M_S;
    let to_kmh = ctx.conv.velocity_to_m_s * KMH_PER_M_S;
    let in_run: Vec<&atb_aou::PulseRow> = v
        .pulse
        .iter()
        .filter(|r| r.time_ms <= t_end * ms + 1e-6)
        .collect();
    let last_row = in_run.last().copied();
    let (peak_k, peak) = in_run.iter().enumerate().fold((0, 0.0f64), |b, (k, r)| {
        if r.acc_g.abs() > b.1.abs() {
            (k, r.acc_g)
        } else {
            b
        }
    });
    let peak_span = in_run.get(peak_k).map(|r| r.span).unwrap_or(v.span);
    let nonzero: Vec<usize> = in_run
        .iter()
        .enumerate()
        .filter(|(_, r)| r.acc_g != 0.0)
        .map(|(k, _)| k)
        .collect();
    let duration = match (nonzero.first(), nonzero.last()) {
        (Some(a), Some(b)) => {
            let a = a.saturating_sub(1);
            let b = (b + 1).min(in_run.len().saturating_sub(1));
            in_run.get(b).map(|r| r.time_ms).unwrap_or(0.0)
                - in_run.get(a).map(|r| r.time_ms).unwrap_or(0.0)
        }
        _ => 0.0,
    };
    let mut ev =
        vec![
        Evidence::num("G (card A.3)", g, format!("{}/{}²", u.length, u.time), f.header.units_span),
        Evidence::num("end of the run NSTEPS·DT", t_end * ms, "ms", f.header.integration_span),
        Evidence::num("table points", v.pulse.len() as f64, "", v.params.span),
        Evidence::num("table spacing", h * ms, "ms", v.params.span),
        Evidence::num(
            "|Δv| over [0, NSTEPS·DT] by ATB's rule (quadratics over pairs of intervals = Simpson)",
            simpson.abs(),
            &vel_unit,
            span0,
        ),
        Evidence::num("|Δv| by ATB's rule", simpson.abs() * to_mph, "mph", span0),
        Evidence::num("|Δv| by ATB's rule", simpson.abs() * to_kmh, "km/h", span0),
        Evidence::num(
            "|Δv| over the same interval by the trapezoid rule (cross-check)",
            trap.abs(),
            &vel_unit,
            span0,
        ),
        Evidence::num("|Δv| by the trapezoid rule", trap.abs() * to_mph, "mph", span0),
        Evidence::num("peak deceleration within the run", peak, "G", peak_span),
        Evidence::num(
            "pulse duration within the run",
            duration,
            "ms",
            nonzero
                .first()
                .and_then(|k| in_run.get(k.saturating_sub(1)))
                .map(|r| r.span)
                .unwrap_or(span0),
        ),
    ];
    let direction = if simpson > 0.0 {
        "a deceleration along the vehicle's AX (it slows)"
    } else if simpson < 0.0 {
        "an acceleration along the vehicle's AX (e.g. a rear impact)"
    } else {
        "no velocity change"
    };
    ev.push(Evidence::text("direction", direction, span0));
    let mut notes = vec![format!(
        "Δv {} = {} mph over the run's {} ms by ATB's rule (trapezoid {} mph), peak {} G",
        format!("{} {vel_unit}", fmt_num(simpson.abs())),
        fmt_2(simpson.abs() * to_mph),
        fmt_num(t_end * ms),
        fmt_2(trap.abs() * to_mph),
        fmt_num(peak),
    )];
    notes.push(format!(
        "{direction}, pulse duration {} ms",
        fmt_num(duration)
    ));
    let mut status = Status::Info;
    // ATB's printed velocity at every printed row within the run.
    if let (Some(first), Some(last)) = (in_run.first(), last_row) {
        let mut worst: (f64, Span) = (0.0, first.span);
        for r in &in_run {
            let ours = -g * atb_integral(&acc, t0, h, r.time_ms / ms);
            let printed = r.velocity - first.velocity;
            let diff = (ours - printed).abs();
            if diff > worst.0 {
                worst = (diff, r.span);
            }
        }
        let dur = (last.time_ms - first.time_ms) / ms;
        let tol = 5e-5 + 0.005 * g * dur.max(h);
        ev.push(Evidence::num(
            "printed velocity, first row",
            first.velocity,
            &vel_unit,
            first.span,
        ));
        ev.push(Evidence::num(
            "printed velocity, last row within the run",
            last.velocity,
            &vel_unit,
            last.span,
        ));
        ev.push(Evidence::num(
            "largest difference, ATB's rule vs the printed velocity, over the rows within the run",
            worst.0,
            &vel_unit,
            worst.1,
        ));
        ev.push(Evidence::num(
            "print-precision tolerance",
            tol,
            &vel_unit,
            last.span,
        ));
        if worst.0 <= tol {
            status = Status::Pass;
            notes.insert(
                1,
                format!(
                    "ATB's printed velocity agrees ({} {vel_unit} at {} ms)",
                    fmt_num(last.velocity),
                    fmt_num(last.time_ms)
                ),
            );
        } else {
            status = Status::Fail;
            notes.push(format!(
                "ATB's printed velocity differs from its own table's integral by {} {vel_unit} (beyond print precision {})",
                fmt_num(worst.0),
                fmt_num(tol)
            ));
        }
    }
    if let Some(l) = v.pulse.last() {
        if l.time_ms > t_end * ms + 1e-6 {
            notes.push(format!(
                "the table runs to {} ms, past the end of the run: later rows are not used",
                fmt_num(l.time_ms)
            ));
        } else if l.time_ms < t_end * ms - 1e-6 && l.acc_g != 0.0 {
            notes.push(format!(
                "the table ends at {} ms with {} G, which ATB holds to the end of the run",
                fmt_num(l.time_ms),
                fmt_num(l.acc_g)
            ));
        }
    }
    if !delivering {
        notes.push("this vehicle carries no contact".into());
        status = status.min(Status::Info);
    }
    (
        Finding {
            subject,
            status,
            summary: notes.join("; "),
            evidence: ev,
        },
        Some((simpson.abs(), span0)),
    )
}

fn half_sine(
    ctx: &Ctx<'_>,
    subject: String,
    v: &Vehicle,
    delivering: bool,
) -> (Finding, Option<(f64, Span)>) {
    let f = ctx.file;
    let u = &f.header.units;
    let RunUnits {
        vel_unit, t_end, ..
    } = RunUnits::of(f);
    let p = &v.params;
    // a = −AX·(VIPS·ω/2)·sin(ωt), t clamped to VTIME: within the run the
    // vehicle loses VIPS·(1 − cos(ω·min(T, VTIME)))/2.
    let frac = if p.vtime > 0.0 {
        let w = std::f64::consts::PI / p.vtime;
        (1.0 - (w * t_end.min(p.vtime)).cos()) / 2.0
    } else {
        0.0
    };
    let dv = p.vips.abs() * frac;
    let ev = vec![
        Evidence::num("VIPS (card C.2)", p.vips, &vel_unit, p.span),
        Evidence::num("VTIME (card C.2)", p.vtime, &u.time, p.span),
        Evidence::num(
            "end of the run NSTEPS·DT",
            t_end,
            &u.time,
            f.header.integration_span,
        ),
        Evidence::num("|Δv| within the run", dv, &vel_unit, p.span),
    ];
    let mut summary = format!(
        "half-sine pulse: Δv {} within the run ({} % of VIPS)",
        speed_text(dv, &vel_unit, &ctx.conv),
        fmt_num(frac * 100.0)
    );
    if !delivering {
        summary.push_str("; this vehicle carries no contact");
    }
    (
        Finding {
            subject,
            status: Status::Info,
            summary,
            evidence: ev,
        },
        Some((dv, p.span)),
    )
}

/// Velocity (vector) at time `t_ms` from the printed linear history: the
/// last row at or before it plus the linearly interpolated deceleration
/// integrated to `t_ms` (VEHPOS interpolates options 3 and 4 linearly).
fn velocity_at(v: &Vehicle, g: f64, ms: f64, t_ms: f64) -> Option<([f64; 3], Span)> {
    let rows = &v.linear_history;
    let k = rows.iter().rposition(|r| r.time_ms <= t_ms + 1e-9)?;
    let r = rows.get(k)?;
    let next = rows.get(k + 1);
    let dt = (t_ms - r.time_ms) / ms;
    let mut out = r.velocity;
    if dt > 0.0 {
        for (c, o) in out.iter_mut().enumerate() {
            let a0 = r.acceleration[c];
            let a1 = match next {
                Some(n) if n.time_ms > r.time_ms => {
                    a0 + (n.acceleration[c] - a0) * (t_ms - r.time_ms) / (n.time_ms - r.time_ms)
                }
                _ => a0,
            };
            *o -= g * dt * (a0 + a1) / 2.0;
        }
    }
    Some((out, r.span))
}

fn history(
    ctx: &Ctx<'_>,
    subject: String,
    i: usize,
    v: &Vehicle,
    delivering: bool,
) -> (Finding, Option<(f64, Span)>) {
    let f = ctx.file;
    let RunUnits {
        vel_unit,
        ms,
        g,
        t_end,
    } = RunUnits::of(f);
    let t_end_ms = t_end * ms;
    let (Some(first), Some((v_end, end_span))) =
        (v.linear_history.first(), velocity_at(v, g, ms, t_end_ms))
    else {
        return (
            Finding {
                subject,
                status: Status::NotApplicable,
                summary: "no vehicle history within the run".into(),
                evidence: vec![],
            },
            None,
        );
    };
    let v0 = first.velocity;
    let s0 = norm(v0);
    let dv = norm([v_end[0] - v0[0], v_end[1] - v0[1], v_end[2] - v0[2]]);
    let in_run: Vec<_> = v
        .linear_history
        .iter()
        .filter(|r| r.time_ms <= t_end_ms + 1e-6)
        .collect();
    let peak = in_run
        .iter()
        .map(|r| (norm(r.acceleration), r.span))
        .fold((0.0, first.span), |b, x| if x.0 > b.0 { x } else { b });
    let mut ev = vec![
        Evidence::num(
            "end of the run NSTEPS·DT",
            t_end_ms,
            "ms",
            f.header.integration_span,
        ),
        Evidence::num("vehicle speed at t = 0", s0, &vel_unit, first.span),
        Evidence::num(
            "vehicle speed at t = 0",
            s0 * ctx.conv.velocity_to_m_s * MPH_PER_M_S,
            "mph",
            first.span,
        ),
        Evidence::num(
            "vehicle speed at the end of the run",
            norm(v_end),
            &vel_unit,
            end_span,
        ),
        Evidence::num("vehicle's own |Δv| within the run", dv, &vel_unit, end_span),
        Evidence::num(
            "peak resultant deceleration within the run",
            peak.0,
            "G",
            peak.1,
        ),
    ];
    let mut status = Status::Info;
    let mut notes = Vec::new();
    if s0 > 1e-9 {
        notes.push(format!(
            "starts at {}",
            speed_text(s0, &vel_unit, &ctx.conv)
        ));
    } else {
        notes.push("starts at rest".into());
    }
    // First contact: the first non-zero printed force of a contact it carries.
    let vsegs = &f.vehicle_segments;
    let seg = vsegs
        .vehicles
        .iter()
        .find(|x| x.vehicle == i)
        .map(|x| x.segment);
    let carried = seg.map(|s| carried_by(f, s)).unwrap_or_default();
    if let Some((tc, label, span)) = first_contact(f, &carried.plane_contacts) {
        if let Some((vc, _)) = velocity_at(v, g, ms, tc) {
            ev.push(Evidence::num(
                "first contact (first non-zero printed force)",
                tc,
                "ms",
                span,
            ));
            ev.push(Evidence::num(
                "vehicle speed at first contact",
                norm(vc),
                &vel_unit,
                span,
            ));
            notes.push(format!(
                "{} at first contact ({label}, {} ms)",
                speed_text(norm(vc), &vel_unit, &ctx.conv),
                fmt_num(tc)
            ));
        }
    } else if delivering {
        notes.push(
            "no contact force it carries is printed, so the time of first contact is not known"
                .into(),
        );
    }
    if dv > 1e-9 || s0 > 1e-9 {
        notes.push(format!(
            "its own Δv within the run {}",
            speed_text(dv, &vel_unit, &ctx.conv)
        ));
    }
    // Reversal within the run: a velocity component that changes sign.
    for c in 0..3 {
        if v0[c].abs() <= 1.0 {
            continue;
        }
        let rev = in_run
            .iter()
            .find(|r| r.velocity[c] * v0[c] < 0.0)
            .map(|r| (r.time_ms, r.span))
            .or_else(|| (v_end[c] * v0[c] < 0.0).then_some((t_end_ms, end_span)));
        if let Some((t, span)) = rev {
            status = Status::Warn;
            let axis = ["X", "Y", "Z"].get(c).copied().unwrap_or("?");
            ev.push(Evidence::num(
                format!("velocity {axis} has changed sign by"),
                t,
                "ms",
                span,
            ));
            ev.push(Evidence::text(
                "reversal",
                "the velocity changes sign under the deck's deceleration: the pulse outlasts the stop",
                span,
            ));
            notes.push(format!(
                "it stops and reverses within the run (velocity {axis} changes sign by {} ms; the run ends at {} ms)",
                fmt_num(t),
                fmt_num(t_end_ms)
            ));
        }
    }
    if let Some(l) = v.linear_history.last() {
        if l.time_ms > t_end_ms + 1e-6 {
            notes.push(format!(
                "the printed history runs to {} ms; rows after the run's {} ms are not used",
                fmt_num(l.time_ms),
                fmt_num(t_end_ms)
            ));
        }
    }
    if !delivering {
        if carried.is_empty() {
            notes.push(
                "it carries no contact: its motion only sets initial velocities (G.1 I3 = 0 or IREF2)".into(),
            );
        }
        status = Status::Info;
    }
    (
        Finding {
            subject,
            status,
            summary: notes.join("; "),
            evidence: ev,
        },
        Some((dv, end_span)),
    )
}

/// Time (ms) of the first non-zero printed normal force among plane
/// contacts `contacts` (indices into `plane_contacts`), with a label and the
/// row's span.
pub fn first_contact(f: &AouFile, contacts: &[usize]) -> Option<(f64, String, Span)> {
    let mut best: Option<(f64, String, Span)> = None;
    for s in &f.time_histories {
        for (i, item) in s.items.iter().enumerate() {
            let atb_aou::SeriesItem::PlaneContact {
                contact: Some(k),
                panel_name,
                segment_name,
                ..
            } = item
            else {
                continue;
            };
            if !contacts.contains(k) {
                continue;
            }
            let Some(force) = s.series(i, "Normal Force") else {
                continue;
            };
            if let Some(r) = force.iter().position(|x| *x > 0.0) {
                let t = s.time_ms.get(r).copied().unwrap_or(f64::NAN);
                if best.as_ref().is_none_or(|b| t < b.0) {
                    best = Some((
                        t,
                        format!("{} vs {}", panel_name.trim(), segment_name.trim()),
                        s.rows.get(r).copied().unwrap_or(s.source.span),
                    ));
                }
            }
        }
    }
    best
}

fn claim(ctx: &Ctx<'_>, dv: f64, span: Span) -> Option<Finding> {
    let claim = ctx.claimed_dv_m_s?;
    let dv_m_s = dv * ctx.conv.velocity_to_m_s;
    let rel = if claim != 0.0 {
        (dv_m_s - claim.abs()) / claim.abs()
    } else {
        f64::INFINITY
    };
    let status = if rel.abs() > ctx.t.claimed_dv_fail {
        Status::Fail
    } else if rel.abs() > ctx.t.claimed_dv_warn {
        Status::Warn
    } else {
        Status::Pass
    };
    Some(Finding {
        subject: "claimed Δv".into(),
        status,
        summary: format!(
            "the claimed Δv is {} mph; the run simulates {} mph ({:+.1} %)",
            fmt_2(claim * MPH_PER_M_S),
            fmt_2(dv_m_s * MPH_PER_M_S),
            rel * 100.0
        ),
        evidence: vec![
            Evidence::num(
                "claimed Δv (--claimed-dv)",
                claim * MPH_PER_M_S,
                "mph",
                span,
            ),
            Evidence::num("simulated Δv", dv_m_s * MPH_PER_M_S, "mph", span),
            Evidence::num("simulated Δv relative to the claim", rel * 100.0, "%", span),
        ],
    })
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn pairs_integrate_like_simpson_and_hold_the_end() {
        // Sled: 0,5,10,15,20,15,10,5,0 G every 10 ms: Simpson 0.8 G·s.
        let a = [0.0, 5.0, 10.0, 15.0, 20.0, 15.0, 10.0, 5.0, 0.0];
        let full = atb_integral(&a, 0.0, 0.01, 0.08);
        assert!((full - 0.8).abs() < 1e-12, "{full}");
        // Half way through the first pair: the quadratic's integral.
        let half = atb_integral(&a, 0.0, 0.01, 0.01);
        assert!((half - 0.01 / 12.0 * (5.0 * 0.0 + 8.0 * 5.0 - 10.0)).abs() < 1e-12);
        // Past the end the last value is held.
        let held = atb_integral(&[1.0, 1.0, 1.0], 0.0, 0.01, 0.05);
        assert!((held - 0.05).abs() < 1e-12);
        let trap = trapezoid_integral(&a, 0.0, 0.01, 0.08);
        assert!((trap - 0.8).abs() < 1e-12);
        // A cut inside a segment.
        let t = trapezoid_integral(&[0.0, 10.0], 0.0, 0.01, 0.005);
        assert!((t - 0.005 * 5.0 / 2.0).abs() < 1e-12);
    }
}
