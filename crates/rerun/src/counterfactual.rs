//! Counterfactual decks: the input deck regenerated from the echo
//! ([`atb_deck::echo::writable`]), with only what the expert names changed —
//! the paper's method of re-running the engineer's own simulation.
//!
//! - **Backrest** (`backrest`, or each `ks` of a grid): every seat-back
//!   contact's F1 is replaced by a new linear function of that stiffness,
//!   over the same range as the F1 it replaces (a new function, since the old
//!   one may serve other contacts).
//! - **Rate terms off**: the seat-back contacts' rate-dependent slots (a
//!   negative F2, F3 or F4, FORMAT.md §1.6) are set to 0.
//! - **Δv** (each `dvs` of a grid): whatever delivers the crash is scaled so
//!   that its severity becomes the Δv: the C.3 deceleration table, the
//!   half-sine's VIPS, a 6-DOF or spline vehicle's velocity history (initial
//!   velocity and accelerations), or a moving body's G-card velocities.
//!
//! Every change is listed with its old and new value and the echo line the
//! old value came from.

use atb_aou::{AouFile, Span};
use atb_checks::case_kind::{delivery, DeliveryKind};
use atb_checks::checklist::fmt_num;
use atb_checks::units::{Conv, MPH_PER_M_S};
use atb_checks::Thresholds;
use atb_model::{Cards, ForceFunction, FunctionPart};
use serde::{Deserialize, Serialize};

use crate::RerunError;

/// lb/in per (file force / file length) is `Conv::stiffness_to_lb_in`.
const IN_S_PER_MPH: f64 = 1.0 / (0.0254 * MPH_PER_M_S);

/// What the expert asks for.
#[derive(Debug, Clone, Default)]
pub struct Request {
    /// One backrest stiffness, lb/in (ignored when `ks` is given).
    pub backrest_lb_in: Option<f64>,
    /// Set the seat-back contacts' rate-dependent slots to 0.
    pub rate_terms_off: bool,
    /// Grid stiffnesses, lb/in.
    pub ks_lb_in: Vec<f64>,
    /// Grid severities, mph.
    pub dvs_mph: Vec<f64>,
    /// The seat-back planes, when the plane titles do not say (empty:
    /// every plane whose title names a seat back).
    pub planes: Vec<i64>,
}

/// One value a counterfactual deck changes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Change {
    /// `F.1 plane 2 BACK PANEL vs segment 1 LT`, `E function 25`, `C.3`.
    pub card: String,
    pub field: String,
    pub old: String,
    pub new: String,
    /// Where the old value stands in the `.aou` echo.
    pub echo: Span,
}

/// How severe the case's crash is, and what carries that severity.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Severity {
    pub kind: DeliveryKind,
    /// Δv (or impact speed), in `dv_unit`, the file's velocity unit.
    pub dv: f64,
    pub dv_unit: String,
    pub dv_mph: f64,
    /// `the C.3 deceleration table of vehicle 1 "SLED ACCELERATION - 20G PEAK"`.
    pub carried_by: String,
    pub span: Span,
    /// The vehicle (index into `vehicles`) or the body's segments scaled.
    #[serde(skip)]
    target: Target,
}

#[derive(Debug, Clone, PartialEq, Default)]
enum Target {
    #[default]
    None,
    Table(usize),
    HalfSine(usize),
    Motion(usize),
    Body(Vec<i64>),
}

/// A deck of the grid: its parameters, cards and changes.
#[derive(Debug, Clone)]
pub struct Point {
    pub name: String,
    pub k_lb_in: Option<f64>,
    pub dv_mph: Option<f64>,
    /// Velocity scale factor applied to the crash (1 without a Δv).
    pub scale: f64,
    pub cards: Cards,
    pub changes: Vec<Change>,
}

/// The seat-back plane contacts (indices into `plane_contacts`): those of
/// `planes` when given, else those whose plane title names a seat back.
pub fn seat_back(file: &AouFile, planes: &[i64], t: &Thresholds) -> Vec<usize> {
    if planes.is_empty() {
        atb_checks::case_model::seat_back_contacts(file, t)
    } else {
        file.plane_contacts
            .iter()
            .enumerate()
            .filter(|(_, c)| planes.contains(&c.plane))
            .map(|(k, _)| k)
            .collect()
    }
}

fn contact_label(file: &AouFile, k: usize) -> String {
    match file.plane_contacts.get(k) {
        Some(c) => format!("F.1 {}", atb_checks::checks::plane_contact_label(file, c)),
        None => format!("F.1 contact {k}"),
    }
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// The case's severity and what carries it.
pub fn severity(file: &AouFile) -> Result<Severity, RerunError> {
    let conv = Conv::new(&file.header.units);
    let d = delivery(file, &conv);
    let vel = format!("{}/{}", file.header.units.length, file.header.units.time);
    let mph = |v: f64| v * conv.velocity_to_m_s * MPH_PER_M_S;
    let vehicle = d.vehicle.and_then(|k| file.vehicles.get(k).map(|v| (k, v)));
    let g = file.header.g;
    let (dv, carried_by, span, target) = match (d.kind, vehicle) {
        (DeliveryKind::DecelerationTable, Some((k, v))) => {
            let acc: Vec<f64> = v.pulse.iter().map(|r| r.acc_g).collect();
            let p = &v.params;
            // The whole table, as ATB integrates it (VEHPOS's quadratic pairs).
            let end = p.at0 + p.adt * (acc.len().max(1) - 1) as f64;
            let dv = g * atb_checks::checks::pulse_delta_v::atb_integral(&acc, p.at0, p.adt, end);
            (dv.abs(), format!("the C.3 deceleration table of vehicle {} {:?}", k + 1, v.title), p.span, Target::Table(k))
        }
        (DeliveryKind::HalfSine, Some((k, v))) => (
            v.params.vips.abs(),
            format!("the half-sine VIPS of vehicle {} {:?}", k + 1, v.title),
            v.params.span,
            Target::HalfSine(k),
        ),
        (DeliveryKind::PrescribedMotion | DeliveryKind::MovingVehicle, Some((k, v))) => {
            if v.spline.as_ref().is_some_and(|s| s.ltype == 1) {
                return Err(RerunError::Case(format!(
                    "vehicle {} {:?} is given as positions (LTYPE 1): scaling its cards does not scale its speed; edit the deck by hand",
                    k + 1,
                    v.title
                )));
            }
            let first = v.linear_history.first().map(|r| r.velocity).unwrap_or([0.0; 3]);
            let dv = if d.kind == DeliveryKind::MovingVehicle {
                norm(first)
            } else {
                let end_ms = file.header.run_length() * 1000.0;
                v.linear_history
                    .iter()
                    .filter(|r| r.time_ms <= end_ms + 1e-9)
                    .map(|r| norm([r.velocity[0] - first[0], r.velocity[1] - first[1], r.velocity[2] - first[2]]))
                    .fold(0.0, f64::max)
            };
            let what = if d.kind == DeliveryKind::MovingVehicle { "initial speed" } else { "velocity change" };
            (
                dv,
                format!("the {what} of vehicle {} {:?} (its initial velocity and accelerations)", k + 1, v.title),
                v.linear_history.first().map(|r| r.span).unwrap_or(v.span),
                Target::Motion(k),
            )
        }
        (DeliveryKind::MovingBody, _) => {
            let body = d.body.and_then(|b| file.bodies.list.get(b));
            let Some(body) = body else {
                return Err(RerunError::Case("the moving body is not identified".into()));
            };
            let p = file
                .initial_conditions
                .positions
                .iter()
                .find(|p| body.segments.contains(&p.segment) && norm(p.velocity) > 0.0);
            let Some(p) = p else {
                return Err(RerunError::Case(format!("body {} has no G.2 velocity to scale", body.name)));
            };
            (
                norm(p.velocity),
                format!("the G.2 velocities of body {} (segments {})", body.name, body.segment_range()),
                p.span,
                Target::Body(body.segments.clone()),
            )
        }
        (DeliveryKind::Fall, _) => {
            return Err(RerunError::Case(
                "this case is a fall: gravity and the initial conditions drive it, so there is no Δv to scale".into(),
            ))
        }
        _ => return Err(RerunError::Case(format!("the crash is delivered as {} but no vehicle carries it", d.kind.label()))),
    };
    if dv.is_nan() || dv <= 0.0 {
        return Err(RerunError::Case(format!(
            "{carried_by} has no severity ({} {vel}) to scale",
            fmt_num(dv)
        )));
    }
    Ok(Severity {
        kind: d.kind,
        dv,
        dv_unit: vel,
        dv_mph: mph(dv),
        carried_by,
        span,
        target,
    })
}

/// Grid point names: `k100-dv8` (lb/in, mph), `k100`, `dv8`, or `rerun`.
pub fn point_name(k: Option<f64>, dv: Option<f64>) -> String {
    let n = |x: f64| fmt_num(x).replace('.', "p");
    match (k, dv) {
        (Some(k), Some(d)) => format!("k{}-dv{}", n(k), n(d)),
        (Some(k), None) => format!("k{}", n(k)),
        (None, Some(d)) => format!("dv{}", n(d)),
        (None, None) => "rerun".into(),
    }
}

/// Every deck the request asks for, from `base` (the echo made writable).
pub fn points(
    file: &AouFile,
    base: &Cards,
    req: &Request,
    t: &Thresholds,
) -> Result<Vec<Point>, RerunError> {
    let ks: Vec<Option<f64>> = if req.ks_lb_in.is_empty() {
        vec![req.backrest_lb_in]
    } else {
        req.ks_lb_in.iter().map(|k| Some(*k)).collect()
    };
    let dvs: Vec<Option<f64>> = if req.dvs_mph.is_empty() {
        vec![None]
    } else {
        req.dvs_mph.iter().map(|d| Some(*d)).collect()
    };
    let contacts = seat_back(file, &req.planes, t);
    let needs_backrest = ks.iter().any(Option::is_some) || req.rate_terms_off;
    if needs_backrest && contacts.is_empty() {
        return Err(RerunError::Case(
            "no plane title names a seat back, so there is no backrest law to replace; name the planes with --planes".into(),
        ));
    }
    let sev = if dvs.iter().any(Option::is_some) {
        Some(severity(file)?)
    } else {
        None
    };
    let mut out = Vec::new();
    for k in &ks {
        for dv in &dvs {
            let mut cards = base.clone();
            let mut changes = Vec::new();
            if let Some(k) = k {
                replace_backrest(file, &mut cards, &contacts, *k, &mut changes)?;
            }
            if req.rate_terms_off {
                rate_terms_off(file, &mut cards, &contacts, &mut changes);
            }
            let mut scale = 1.0;
            if let (Some(dv), Some(sev)) = (dv, &sev) {
                scale = dv / sev.dv_mph;
                scale_severity(&mut cards, sev, scale, &mut changes);
            }
            out.push(Point {
                name: point_name(*k, *dv),
                k_lb_in: *k,
                dv_mph: *dv,
                scale,
                cards,
                changes,
            });
        }
    }
    Ok(out)
}

fn unit_word(u: &str) -> String {
    u.trim().trim_end_matches('.').to_string()
}

/// Replace the seat-back contacts' F1 by a linear function of `k_lb_in`.
fn replace_backrest(
    file: &AouFile,
    cards: &mut Cards,
    contacts: &[usize],
    k_lb_in: f64,
    changes: &mut Vec<Change>,
) -> Result<(), RerunError> {
    let conv = Conv::new(&file.header.units);
    let k = k_lb_in / conv.stiffness_to_lb_in;
    let u = &file.header.units;
    let mut made: Vec<(i64, i64)> = Vec::new();
    for &c in contacts {
        let Some(contact) = cards.plane_contacts.get(c) else {
            continue;
        };
        let old = contact.functions[0];
        let new = match made.iter().find(|(o, _)| *o == old) {
            Some((_, n)) => *n,
            None => {
                let Some(orig) = cards.function(old).cloned() else {
                    return Err(RerunError::Case(format!(
                        "{}: its F1, function {old}, is not in the cards",
                        contact_label(file, c)
                    )));
                };
                let n = free_number(cards)?;
                let f = linear(
                    &orig,
                    n,
                    k,
                    &format!(
                        "LINEAR K={} {}/{}",
                        fmt_num(k),
                        unit_word(&u.mass),
                        unit_word(&u.length)
                    ),
                );
                changes.push(Change {
                    card: format!("E function {n}"),
                    field: "new function (the backrest's F1)".into(),
                    old: String::new(),
                    new: describe(&f),
                    echo: orig.span,
                });
                cards.functions.push(f);
                made.push((old, n));
                n
            }
        };
        if let Some(pc) = cards.plane_contacts.get_mut(c) {
            pc.functions[0] = new;
            changes.push(Change {
                card: contact_label(file, c),
                field: "slot 1 (F1)".into(),
                old: old.to_string(),
                new: new.to_string(),
                echo: pc.span,
            });
        }
    }
    Ok(())
}

/// The lowest function number above every number in use, below ATB's end
/// marker (999), else the lowest free one.
fn free_number(cards: &Cards) -> Result<i64, RerunError> {
    let used: Vec<i64> = cards.functions.iter().map(|f| f.number).collect();
    let above = used.iter().copied().max().unwrap_or(0) + 1;
    let end = cards.functions_end.unwrap_or(999);
    if above < end {
        return Ok(above);
    }
    (1..end).find(|n| !used.contains(n)).ok_or_else(|| {
        RerunError::Case("no free function number below the E-card end marker".into())
    })
}

/// `k·x` over the range of `orig` (its D0 to its last abscissa), keeping
/// RHO (D4).
fn linear(orig: &ForceFunction, number: i64, k: f64, title: &str) -> ForceFunction {
    let d0 = orig.d[0];
    let mut end = orig.range_end();
    if end <= 0.0 {
        // A constant F1 has no range: cover ATB's sled range (4 in).
        end = 4.0;
    }
    let mut xs = vec![d0.min(0.0), 0.0, end];
    xs.dedup();
    let points: Vec<[f64; 2]> = xs.iter().map(|x| [*x, k * x.max(0.0)]).collect();
    ForceFunction {
        number,
        title: title.chars().take(20).collect(),
        nti: 0,
        d: [d0, -end, 0.0, 0.0, orig.d[4]],
        parts: vec![FunctionPart::Table {
            spans: vec![Span::default(); points.len()],
            points,
            span: Span::default(),
        }],
        span: Span::default(),
        d_span: Span::default(),
    }
}

fn describe(f: &ForceFunction) -> String {
    let pts = match f.parts.first() {
        Some(FunctionPart::Table { points, .. }) => points
            .iter()
            .map(|p| format!("({}, {})", fmt_num(p[0]), fmt_num(p[1])))
            .collect::<Vec<_>>()
            .join(" "),
        _ => String::new(),
    };
    format!(
        "{:?}: D0 {} D1 {} D4 {}, table {pts}",
        f.title,
        fmt_num(f.d[0]),
        fmt_num(f.d[1]),
        fmt_num(f.d[4])
    )
}

const SLOTS: [&str; 5] = ["F1", "F2", "F3", "F4", "friction"];

fn rate_terms_off(
    file: &AouFile,
    cards: &mut Cards,
    contacts: &[usize],
    changes: &mut Vec<Change>,
) {
    for &c in contacts {
        let label = contact_label(file, c);
        let Some(pc) = cards.plane_contacts.get_mut(c) else {
            continue;
        };
        for (slot, name) in pc.functions.iter_mut().zip(SLOTS).skip(1).take(3) {
            if *slot < 0 {
                changes.push(Change {
                    card: label.clone(),
                    field: format!("slot {name} (rate term)"),
                    old: slot.to_string(),
                    new: "0".into(),
                    echo: pc.span,
                });
                *slot = 0;
            }
        }
    }
}

/// Six significant digits: what a deck reader keeps of a scaled value.
fn round6(x: f64) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let mag = 10f64.powi(5 - x.abs().log10().floor() as i32);
    (x * mag).round() / mag
}

fn scaled(card: &str, field: &str, old: f64, s: f64, echo: Span, changes: &mut Vec<Change>) -> f64 {
    let new = round6(old * s);
    if new != old {
        changes.push(Change {
            card: card.into(),
            field: field.into(),
            old: fmt_num(old),
            new: fmt_num(new),
            echo,
        });
    }
    new
}

fn scale3(
    card: &str,
    field: &str,
    v: &mut [f64; 3],
    s: f64,
    echo: Span,
    changes: &mut Vec<Change>,
) {
    for (x, axis) in v.iter_mut().zip(["x", "y", "z"]) {
        *x = scaled(card, &format!("{field} {axis}"), *x, s, echo, changes);
    }
}

fn scale_severity(cards: &mut Cards, sev: &Severity, s: f64, changes: &mut Vec<Change>) {
    match &sev.target {
        Target::Table(k) => {
            if let Some(v) = cards.vehicles.get_mut(*k) {
                for (j, r) in v.pulse.iter_mut().enumerate() {
                    r.acc_g = scaled(
                        "C.3",
                        &format!("deceleration {} (G) at {} ms", j + 1, fmt_num(r.time_ms)),
                        r.acc_g,
                        s,
                        r.span,
                        changes,
                    );
                    r.velocity *= s;
                }
            }
        }
        Target::HalfSine(k) => {
            if let Some(v) = cards.vehicles.get_mut(*k) {
                v.params.vips = scaled("C.2", "VIPS", v.params.vips, s, v.params.span, changes);
            }
        }
        Target::Motion(k) => {
            if let Some(v) = cards.vehicles.get_mut(*k) {
                v.params.vips = scaled("C.2", "VIPS", v.params.vips, s, v.params.span, changes);
                if let Some(sp) = &mut v.spline {
                    let card = if sp.ltype == 0 { "C.4" } else { "C.5" };
                    scale3(
                        card,
                        "initial velocity",
                        &mut sp.initial_velocity,
                        s,
                        sp.span,
                        changes,
                    );
                    for (j, p) in sp.points.iter_mut().enumerate() {
                        let field = if sp.ltype == 2 {
                            "velocity"
                        } else {
                            "linear deceleration (G)"
                        };
                        scale3(
                            card,
                            &format!("point {} {field}", j + 1),
                            &mut p.linear_decel_g,
                            s,
                            p.span,
                            changes,
                        );
                    }
                }
            }
        }
        Target::Body(segments) => {
            for p in cards
                .initial_conditions
                .positions
                .iter_mut()
                .filter(|p| segments.contains(&p.segment))
            {
                scale3(
                    &format!("G.2 segment {}", p.segment),
                    "velocity",
                    &mut p.velocity,
                    s,
                    p.span,
                    changes,
                );
            }
            for r in cards
                .initial_conditions
                .rotations
                .iter_mut()
                .filter(|r| segments.contains(&r.segment))
            {
                scale3(
                    &format!("G.3 segment {}", r.segment),
                    "angular velocity",
                    &mut r.angular_velocity_deg,
                    s,
                    r.span,
                    changes,
                );
            }
        }
        Target::None => {}
    }
}

/// in/s of a speed in mph (the rod model's units).
pub fn mph_to_in_s(mph: f64) -> f64 {
    mph * IN_S_PER_MPH
}
