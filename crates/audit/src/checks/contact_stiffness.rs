//! `contact.stiffness`: the force–deflection function F1 of every contact —
//! tangent stiffness per table segment (or of the polynomial), secant
//! stiffness at the tabulated points, and where the table looks like a
//! measured range followed by an extrapolation (the slope jumps by more than
//! a factor, or the point spacing widens). Seat backs, headrests and seat
//! cushions are flagged when their stiffness in the deflection range the run
//! reaches (or the first 2 in) exceeds plausible limits; floors, walls and
//! rigid panels are exempt unless configured.
//!
//! Why: the paper's subject case measured its backrest by hand to about 1 in
//! and ~50 lb/in, then extrapolated at ~2 500 lb/in; the inflated tail, not
//! the measurement, produced the forces.

use atb_aou::{ForceFunction, FunctionKind};

use super::{contacts, fname, span_near, table_points};
use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Finding, Item, Status};

/// Where a table's slope or spacing changes abruptly.
#[derive(Debug, Clone, PartialEq)]
pub struct Break {
    /// Abscissa where the new segment starts (file length units).
    pub at: f64,
    pub slope_before: f64,
    pub slope_after: f64,
    pub spacing_before: f64,
    pub spacing_after: f64,
}

/// Slope of each table segment: (x0, x1, slope).
pub fn segment_slopes(points: &[[f64; 2]]) -> Vec<(f64, f64, f64)> {
    points
        .windows(2)
        .filter_map(|w| {
            let (p, q) = (w.first()?, w.get(1)?);
            let dx = q[0] - p[0];
            (dx > 0.0).then(|| (p[0], q[0], (q[1] - p[1]) / dx))
        })
        .collect()
}

/// Breaks between consecutive table segments: a slope that grows by more
/// than `factor`, or a spacing that widens by more than `factor`.
pub fn breaks(points: &[[f64; 2]], factor: f64) -> Vec<Break> {
    let s = segment_slopes(points);
    s.windows(2)
        .filter_map(|w| {
            let (a, b) = (w.first()?, w.get(1)?);
            let jump = a.2 > 0.0 && b.2 > factor * a.2;
            // Wider spacing matters only where the slope changes with it: a
            // straight line sampled coarsely is not an extrapolation.
            let widen = (b.1 - b.0) > factor * (a.1 - a.0) && (b.2 - a.2).abs() > 0.1 * a.2.abs();
            (jump || widen).then_some(Break {
                at: b.0,
                slope_before: a.2,
                slope_after: b.2,
                spacing_before: a.1 - a.0,
                spacing_after: b.1 - b.0,
            })
        })
        .collect()
}

/// Largest tangent stiffness of F1 on [0, range] and where it occurs.
pub fn max_tangent(f1: &ForceFunction, range: f64) -> (f64, f64) {
    match table_points(f1) {
        Some((pts, _)) => segment_slopes(pts)
            .into_iter()
            .filter(|(x0, _, _)| *x0 < range)
            .fold(
                (0.0, 0.0),
                |best, (x0, _, k)| if k > best.0 { (k, x0) } else { best },
            ),
        None => (0..=50)
            .map(|i| range * i as f64 / 50.0)
            .map(|x| (f1.slope(x), x))
            .fold(
                (0.0, 0.0),
                |best, (k, x)| if k > best.0 { (k, x) } else { best },
            ),
    }
}

/// The "measured" part of a table: up to the first break (or the whole table).
pub fn measured_secant(f1: &ForceFunction, factor: f64) -> Option<(f64, f64)> {
    let (pts, _) = table_points(f1)?;
    let end = breaks(pts, factor)
        .first()
        .map(|b| b.at)
        .unwrap_or_else(|| pts.last().map(|p| p[0]).unwrap_or(0.0));
    (end > 0.0).then(|| (end, f1.eval(end) / end))
}

pub fn check(ctx: &Ctx<'_>) -> Item {
    let mut item = Item::new(
        "contact.stiffness",
        "Contact stiffness (force–deflection F1)",
        "A seat back, headrest or cushion is a compliant surface: measured stiffnesses are of the \
         order of 50–300 lb/in. A force–deflection table that is measured over a short range and then \
         continued at a much steeper slope makes ATB compute forces the seat could never produce. We \
         look at the slope of every table segment in the range the run reaches (from the printed time \
         history when there is one, else the first 2 in) and at where the table's slope or spacing \
         changes abruptly, which is where measurement usually ends and extrapolation begins.",
    );
    let t = ctx.t;
    let c = ctx.conv;
    let len_u = &ctx.file.header.units.length;
    let stiff_u = format!("{}/{}", ctx.file.header.units.mass, len_u);
    for v in contacts(ctx) {
        let Some(f1) = v.f1 else { continue };
        if f1.kind() == FunctionKind::Constant {
            continue;
        }
        let mut ev = vec![
            Evidence::text("surface kind", &v.surface, v.span),
            Evidence::text("F1", fname(f1), f1.span),
        ];
        let end = f1.range_end();
        ev.push(Evidence::num(
            "F1 range end |D1| (force saturates beyond)",
            end,
            len_u,
            f1.d_span,
        ));
        if let Some((text, span)) = &v.never_closed {
            ev.push(Evidence::text("printed history", text.as_str(), *span));
            item.add(Finding {
                subject: v.label.clone(),
                status: Status::NotApplicable,
                summary: format!("{text}: no deflection range to judge its stiffness in"),
                evidence: ev,
            });
            continue;
        }
        let default_range = t.stiffness_default_range_in / c.length_to_in;
        let (range, how) = match v.reached {
            Some((r, span)) if r > 0.0 => {
                ev.push(Evidence::num(
                    "largest deflection the run printed",
                    r,
                    len_u,
                    span,
                ));
                (r, "the deflection the run reached")
            }
            _ => (
                default_range,
                "the first 2 in (no time history of this contact)",
            ),
        };
        let range = range.min(end.max(f64::MIN_POSITIVE));
        let (kmax, at) = max_tangent(f1, range);
        let kmax_lb = kmax * c.stiffness_to_lb_in;
        ev.push(Evidence::num(
            format!("largest tangent stiffness on [0, {}]", fmt_num(range)),
            kmax,
            &stiff_u,
            span_near(f1, at),
        ));
        if let Some((pts, spans)) = table_points(f1) {
            for (x0, x1, k) in segment_slopes(pts) {
                let sp = spans
                    .get(pts.iter().position(|p| p[0] == x0).unwrap_or(0))
                    .copied()
                    .unwrap_or(f1.span);
                ev.push(Evidence::num(
                    format!("tangent stiffness {}–{}", fmt_num(x0), fmt_num(x1)),
                    k,
                    &stiff_u,
                    sp,
                ));
            }
            for (p, sp) in pts.iter().zip(spans) {
                if p[0] > 0.0 {
                    ev.push(Evidence::num(
                        format!("secant stiffness at {}", fmt_num(p[0])),
                        p[1] / p[0],
                        &stiff_u,
                        *sp,
                    ));
                }
            }
        }
        let mut notes = Vec::new();
        if let Some((pts, _)) = table_points(f1) {
            for b in breaks(pts, t.slope_jump_factor) {
                let sp = span_near(f1, b.at);
                ev.push(Evidence::num(
                    format!("slope before {}", fmt_num(b.at)),
                    b.slope_before,
                    &stiff_u,
                    sp,
                ));
                ev.push(Evidence::num(
                    format!("slope after {}", fmt_num(b.at)),
                    b.slope_after,
                    &stiff_u,
                    sp,
                ));
                notes.push(format!(
                    "at {} {len_u} the slope goes from {} to {} {stiff_u} and the spacing from {} to {}: a measured range followed by extrapolation?",
                    fmt_num(b.at),
                    fmt_num(b.slope_before),
                    fmt_num(b.slope_after),
                    fmt_num(b.spacing_before),
                    fmt_num(b.spacing_after)
                ));
            }
        }
        let checked = t.checked_surfaces.contains(&v.surface);
        let status = if !checked {
            Status::Info
        } else if kmax_lb > t.stiffness_fail_lb_in {
            Status::Fail
        } else if kmax_lb > t.stiffness_warn_lb_in {
            Status::Warn
        } else {
            Status::Pass
        };
        let verdict = if checked {
            format!(
                "{} surface: largest tangent stiffness {} lb/in at {} {len_u} within {how} (warn above {}, fail above {} lb/in)",
                v.surface,
                fmt_num(kmax_lb),
                fmt_num(at),
                fmt_num(t.stiffness_warn_lb_in),
                fmt_num(t.stiffness_fail_lb_in)
            )
        } else {
            format!(
                "{} surface, not checked against seat limits: largest tangent stiffness {} lb/in",
                v.surface,
                fmt_num(kmax_lb)
            )
        };
        notes.insert(0, verdict);
        item.add(Finding {
            subject: v.label.clone(),
            status,
            summary: notes.join("; "),
            evidence: ev,
        });
    }
    let flagged: Vec<&Finding> = item
        .findings
        .iter()
        .filter(|f| f.status >= Status::Warn)
        .collect();
    item.summary = if item.findings.is_empty() {
        "no contact has a force–deflection function".into()
    } else if flagged.is_empty() {
        format!(
            "{} contacts examined; none of the checked surfaces exceeds the limits",
            item.findings.len()
        )
    } else {
        format!(
            "{} of {} contacts exceed plausible stiffness: {}",
            flagged.len(),
            item.findings.len(),
            flagged
                .iter()
                .map(|f| f.subject.as_str())
                .collect::<Vec<_>>()
                .join("; ")
        )
    };
    item
}
