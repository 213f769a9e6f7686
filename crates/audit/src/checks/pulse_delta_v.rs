//! `pulse.delta_v`: the vehicle's change of velocity, recomputed from the
//! pulse ATB was given. For a tabulated pulse: Δv by the trapezoid rule and
//! by ATB's own rule (Simpson's rule over pairs of intervals on the G values,
//! FORMAT.md §1.3), peak G and duration; compared with ATB's printed
//! velocity column (they must agree to print precision) and with the Δv the
//! case claims (`--claimed-dv`). A simulation run at the wrong Δv answers a
//! different question than the one asked.

use atb_aou::{Vehicle, VehicleKind};

use crate::checklist::fmt_num;
use crate::units::{KMH_PER_M_S, MPH_PER_M_S};
use crate::{Ctx, Evidence, Finding, Item, Status};

pub fn check(ctx: &Ctx<'_>) -> Item {
    let mut item = Item::new(
        "pulse.delta_v",
        "Vehicle pulse: Δv",
        "The vehicle pulse is the input that drives the whole run. Integrating the tabulated \
         deceleration gives the Δv the run actually simulates; ATB integrates it itself (Simpson's \
         rule) and prints the result, so our integral must match the printed velocity to print \
         precision, and both must match the Δv the case is about.",
    );
    if ctx.file.vehicles.is_empty() {
        item.summary = "the file defines no vehicle".into();
        return item;
    }
    for (i, v) in ctx.file.vehicles.iter().enumerate() {
        item.add(vehicle(ctx, i, v));
    }
    item.summary = item
        .findings
        .iter()
        .map(|f| f.summary.clone())
        .collect::<Vec<_>>()
        .join("; ");
    item
}

/// Δv of a table by ATB's Simpson rule (pairs of intervals; an even point
/// count gets its last value repeated, as ATB does) and by trapezoids, both
/// as ∫A dt in G·time.
pub fn integrals(acc: &[f64], dt: f64) -> (f64, f64) {
    let trap: f64 = acc.windows(2).map(|w| (w[0] + w[1]) / 2.0 * dt).sum();
    let mut a = acc.to_vec();
    if a.len() % 2 == 0 {
        if let Some(l) = a.last().copied() {
            a.push(l);
        }
    }
    let simpson: f64 = a
        .windows(3)
        .step_by(2)
        .map(|w| dt / 3.0 * (w[0] + 4.0 * w[1] + w[2]))
        .sum();
    (trap, simpson)
}

fn vehicle(ctx: &Ctx<'_>, i: usize, v: &Vehicle) -> Finding {
    let f = ctx.file;
    let u = &f.header.units;
    let vel_unit = format!("{}/{}", u.length, u.time);
    let subject = format!("vehicle {} {:?}", i + 1, v.title);
    let to_mph = ctx.conv.velocity_to_m_s * MPH_PER_M_S;
    let to_kmh = ctx.conv.velocity_to_m_s * KMH_PER_M_S;
    let mut ev = Vec::new();
    let mut status = Status::Info;
    let mut notes = Vec::new();
    let time_unit_s = crate::units::time_s(&u.time).unwrap_or(1.0);
    let dv = match v.kind {
        VehicleKind::Table if v.pulse.len() >= 2 => {
            let acc: Vec<f64> = v.pulse.iter().map(|r| r.acc_g).collect();
            let t0 = v.pulse.first().map(|r| r.time_ms).unwrap_or(0.0);
            let dt_ms = v.pulse.get(1).map(|r| r.time_ms - t0).unwrap_or(0.0);
            let dt = dt_ms / 1000.0 / time_unit_s;
            let (trap, simpson) = integrals(&acc, dt);
            let g = f.header.g;
            let dv_trap = g * trap;
            let dv_simpson = g * simpson;
            let first = v.pulse.first().map(|r| (r.velocity, r.span));
            let last = v.pulse.last().map(|r| (r.velocity, r.span));
            let (peak_k, peak) = acc.iter().enumerate().fold((0, 0.0f64), |b, (k, a)| {
                if a.abs() > b.1.abs() {
                    (k, *a)
                } else {
                    b
                }
            });
            let peak_span = v.pulse.get(peak_k).map(|r| r.span).unwrap_or(v.span);
            let nonzero: Vec<usize> = acc
                .iter()
                .enumerate()
                .filter(|(_, a)| **a != 0.0)
                .map(|(k, _)| k)
                .collect();
            let (start, end) = match (nonzero.first(), nonzero.last()) {
                (Some(a), Some(b)) => (a.saturating_sub(1), (b + 1).min(acc.len() - 1)),
                _ => (0, 0),
            };
            let dur_ms = v.pulse.get(end).map(|r| r.time_ms).unwrap_or(0.0)
                - v.pulse.get(start).map(|r| r.time_ms).unwrap_or(0.0);
            let span0 = v.pulse.first().map(|r| r.span).unwrap_or(v.span);
            ev.push(Evidence::num(
                "G (card A.3)",
                g,
                format!("{}/{}²", u.length, u.time),
                f.header.units_span,
            ));
            ev.push(Evidence::num(
                "table points",
                v.pulse.len() as f64,
                "",
                v.params.span,
            ));
            ev.push(Evidence::num("table spacing", dt_ms, "ms", v.params.span));
            ev.push(Evidence::num(
                "G·∫A dt by trapezoid rule (positive: deceleration)",
                dv_trap,
                &vel_unit,
                span0,
            ));
            ev.push(Evidence::num(
                "|Δv| by trapezoid rule",
                dv_trap.abs() * to_mph,
                "mph",
                span0,
            ));
            ev.push(Evidence::num(
                "|Δv| by trapezoid rule",
                dv_trap.abs() * to_kmh,
                "km/h",
                span0,
            ));
            ev.push(Evidence::num(
                "G·∫A dt by ATB's Simpson rule",
                dv_simpson,
                &vel_unit,
                span0,
            ));
            ev.push(Evidence::num("peak deceleration", peak, "G", peak_span));
            ev.push(Evidence::num(
                "pulse duration",
                dur_ms,
                "ms",
                v.pulse.get(start).map(|r| r.span).unwrap_or(span0),
            ));
            if let (Some((v0, s0)), Some((v1, s1))) = (first, last) {
                let printed = v1 - v0;
                ev.push(Evidence::num(
                    "printed velocity, first row",
                    v0,
                    &vel_unit,
                    s0,
                ));
                ev.push(Evidence::num(
                    "printed velocity, last row",
                    v1,
                    &vel_unit,
                    s1,
                ));
                // The printed G values are rounded to 0.01 G: that bounds how
                // well any integral of them can match.
                let duration = dt * (acc.len() - 1) as f64;
                let tol = 5e-5 + 0.005 * g * duration;
                let diff = (-dv_simpson - printed).abs();
                ev.push(Evidence::num(
                    "difference, Simpson vs printed",
                    diff,
                    &vel_unit,
                    s1,
                ));
                ev.push(Evidence::num(
                    "print-precision tolerance",
                    tol,
                    &vel_unit,
                    s1,
                ));
                if diff <= tol {
                    status = Status::Pass;
                    notes.push(format!(
                        "ATB's own rule (Simpson) gives {} {vel_unit}, matching the printed velocity change {} {vel_unit}",
                        fmt_num(-dv_simpson),
                        fmt_num(printed)
                    ));
                } else {
                    status = Status::Fail;
                    notes.push(format!(
                        "ATB prints a velocity change of {} {vel_unit}, but its own table integrates to {} (difference {} beyond print precision {})",
                        fmt_num(printed),
                        fmt_num(-dv_simpson),
                        fmt_num(diff),
                        fmt_num(tol)
                    ));
                }
            }
            let direction = if dv_trap > 0.0 {
                "a deceleration along the vehicle x axis"
            } else {
                "an acceleration along the vehicle x axis (e.g. a rear impact)"
            };
            notes.insert(
                0,
                format!(
                    "|Δv| {} {vel_unit} = {} mph = {} km/h (trapezoid), {direction}, peak {} G, duration {} ms",
                    fmt_num(dv_trap.abs()),
                    fmt_num(dv_trap.abs() * to_mph),
                    fmt_num(dv_trap.abs() * to_kmh),
                    fmt_num(peak),
                    fmt_num(dur_ms)
                ),
            );
            Some((dv_trap.abs(), span0))
        }
        VehicleKind::Spline if v.linear_history.len() >= 2 => {
            let (Some(a), Some(b)) = (v.linear_history.first(), v.linear_history.last()) else {
                return empty(subject);
            };
            let d: Vec<f64> = (0..3).map(|k| b.velocity[k] - a.velocity[k]).collect();
            let dv = d.iter().map(|x| x * x).sum::<f64>().sqrt();
            let peak = v
                .linear_history
                .iter()
                .map(|r| r.acceleration.iter().map(|x| x * x).sum::<f64>().sqrt())
                .fold(0.0, f64::max);
            ev.push(Evidence::num(
                "printed velocity X, first row",
                a.velocity[0],
                &vel_unit,
                a.span,
            ));
            ev.push(Evidence::num(
                "printed velocity X, last row",
                b.velocity[0],
                &vel_unit,
                b.span,
            ));
            ev.push(Evidence::num(
                "Δv (printed linear time history)",
                dv,
                &vel_unit,
                b.span,
            ));
            ev.push(Evidence::num(
                "Δv (printed linear time history)",
                dv * to_mph,
                "mph",
                b.span,
            ));
            ev.push(Evidence::num(
                "peak resultant deceleration",
                peak,
                "G",
                a.span,
            ));
            notes.push(format!(
                "spline-fit vehicle: Δv {} {vel_unit} = {} mph over the printed history, peak {} G",
                fmt_num(dv),
                fmt_num(dv * to_mph),
                fmt_num(peak)
            ));
            Some((dv, b.span))
        }
        VehicleKind::HalfSine => {
            let dv = v.params.vips.abs();
            ev.push(Evidence::num(
                "VIPS (card C.2)",
                v.params.vips,
                &vel_unit,
                v.params.span,
            ));
            ev.push(Evidence::num(
                "VTIME (card C.2)",
                v.params.vtime,
                &u.time,
                v.params.span,
            ));
            notes.push(format!(
                "half-sine pulse: Δv = VIPS = {} {vel_unit} = {} mph",
                fmt_num(dv),
                fmt_num(dv * to_mph)
            ));
            Some((dv, v.params.span))
        }
        _ => {
            notes.push("no pulse rows to integrate".into());
            None
        }
    };
    if let (Some((dv, span)), Some(claim)) = (dv, ctx.claimed_dv_m_s) {
        let dv_m_s = dv * ctx.conv.velocity_to_m_s;
        let rel = if claim != 0.0 {
            (dv_m_s - claim.abs()) / claim.abs()
        } else {
            f64::INFINITY
        };
        ev.push(Evidence::num(
            "claimed Δv (--claimed-dv)",
            claim * MPH_PER_M_S,
            "mph",
            span,
        ));
        ev.push(Evidence::num(
            "simulated Δv relative to the claim",
            rel * 100.0,
            "%",
            span,
        ));
        let s = if rel.abs() > ctx.t.claimed_dv_fail {
            Status::Fail
        } else if rel.abs() > ctx.t.claimed_dv_warn {
            Status::Warn
        } else {
            Status::Pass
        };
        notes.push(format!(
            "the claimed Δv is {} mph; the run simulates {} mph ({:+.1} %)",
            fmt_num(claim * MPH_PER_M_S),
            fmt_num(dv_m_s * MPH_PER_M_S),
            rel * 100.0
        ));
        status = status.max(s);
    }
    Finding {
        subject,
        status,
        summary: notes.join("; "),
        evidence: ev,
    }
}

fn empty(subject: String) -> Finding {
    Finding {
        subject,
        status: Status::NotApplicable,
        summary: "no pulse".into(),
        evidence: vec![],
    }
}
