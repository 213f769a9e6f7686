//! How the crash is delivered: what drives the run, said in one line.
//!
//! Every check downstream depends on it. A vehicle deceleration table has a
//! Δv; a moving vehicle that strikes a pedestrian has an impact speed, and its
//! printed history may run on past the end of the run; a fall has neither. We
//! decide from the cards:
//!
//! - a vehicle *delivers* the crash when it carries a contact (a plane
//!   attached to its segment, a segment contact, a spring-damper or the
//!   harness) and it moves or is driven: a C.3 deceleration table or a
//!   half-sine (the sled), a six-degree-of-freedom or spline table that
//!   accelerates, or a non-zero initial speed (a moving vehicle);
//! - otherwise a body other than the subject that starts with a velocity of
//!   its own (G.2 velocities under G.1 I3 = 1 or 2) is a *moving body* (a car
//!   built of segments striking an occupant);
//! - otherwise the run is a *fall*: gravity does the work, and the subject's
//!   initial position and velocity (which under I3 = 0 is the primary
//!   vehicle's, even when that vehicle carries nothing) are what matter.

use atb_aou::{AouFile, Span, Vehicle, VehicleKind};
use serde::{Deserialize, Serialize};

use crate::checklist::{fmt_2, fmt_num};
use crate::units::{Conv, MPH_PER_M_S};
use crate::Evidence;

/// What drives the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DeliveryKind {
    /// A vehicle carrying the contacts, driven by a C.3 deceleration table.
    DecelerationTable,
    /// A vehicle carrying the contacts, driven by a half-sine (VIPS, VTIME).
    HalfSine,
    /// A vehicle carrying the contacts, driven by a 6-DOF or spline table
    /// that starts at (near) rest: a crash pulse given as motion data.
    PrescribedMotion,
    /// A vehicle carrying contacts that moves at t = 0 (spline-fit or table
    /// motion with an initial speed): it strikes what it meets.
    MovingVehicle,
    /// A body other than the subject with an initial velocity of its own.
    MovingBody,
    /// Nothing drives the run but gravity and the initial conditions.
    Fall,
}

impl DeliveryKind {
    pub fn label(self) -> &'static str {
        match self {
            DeliveryKind::DecelerationTable => "vehicle deceleration table",
            DeliveryKind::HalfSine => "half-sine vehicle pulse",
            DeliveryKind::PrescribedMotion => "prescribed vehicle motion",
            DeliveryKind::MovingVehicle => "a moving vehicle",
            DeliveryKind::MovingBody => "a moving body",
            DeliveryKind::Fall => "a fall",
        }
    }
}

/// The contacts a segment carries.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize)]
pub struct Carried {
    /// Indices into `plane_contacts` whose plane is attached to the segment.
    pub plane_contacts: Vec<usize>,
    /// Indices into `segment_contacts` that involve the segment.
    pub segment_contacts: Vec<usize>,
    /// Indices into `spring_dampers` attached to it.
    pub spring_dampers: Vec<usize>,
}

impl Carried {
    pub fn is_empty(&self) -> bool {
        self.plane_contacts.is_empty()
            && self.segment_contacts.is_empty()
            && self.spring_dampers.is_empty()
    }
    pub fn count(&self) -> usize {
        self.plane_contacts.len() + self.segment_contacts.len() + self.spring_dampers.len()
    }
}

/// What segment `seg` carries.
pub fn carried_by(f: &AouFile, seg: i64) -> Carried {
    Carried {
        plane_contacts: f
            .plane_contacts
            .iter()
            .enumerate()
            .filter(|(_, c)| c.attached_segment == seg)
            .map(|(k, _)| k)
            .collect(),
        segment_contacts: f
            .segment_contacts
            .iter()
            .enumerate()
            .filter(|(_, c)| c.segment == seg || c.contact_segment == seg)
            .map(|(k, _)| k)
            .collect(),
        spring_dampers: f
            .spring_dampers
            .iter()
            .enumerate()
            .filter(|(_, d)| d.segment_m == seg || d.segment_n == seg)
            .map(|(k, _)| k)
            .collect(),
    }
}

/// The answer, with what it rests on.
#[derive(Debug, Clone, Serialize)]
pub struct Delivery {
    pub kind: DeliveryKind,
    /// The delivering vehicle (index into `vehicles`), when one delivers.
    pub vehicle: Option<usize>,
    /// The moving body (index into `bodies.list`), for a moving body.
    pub body: Option<usize>,
    /// One line for the case summary.
    pub line: String,
    pub evidence: Vec<Evidence>,
}

/// Magnitude of a velocity (or any 3-vector) as printed.
pub fn norm(v: [f64; 3]) -> f64 {
    nalgebra::Vector3::from(v).norm()
}

/// `24 in/s (2 ft/s, 1.36 mph)`
pub fn speed_text(v: f64, vel_unit: &str, conv: &Conv) -> String {
    let mph = v * conv.velocity_to_m_s * MPH_PER_M_S;
    let fts = v * conv.velocity_to_m_s / 0.3048;
    if mph < 5.0 && v > 0.0 {
        format!(
            "{} {vel_unit} ({} ft/s, {} mph)",
            fmt_num(v),
            fmt_num(fts),
            fmt_2(mph)
        )
    } else {
        format!("{} {vel_unit} = {} mph", fmt_num(v), fmt_2(mph))
    }
}

/// Decide how the crash is delivered.
pub fn delivery(f: &AouFile, conv: &Conv) -> Delivery {
    let u = &f.header.units;
    let vel_unit = format!("{}/{}", u.length, u.time);
    let mut ev = Vec::new();
    let vsegs = &f.vehicle_segments;
    // 1. A vehicle that carries contacts and is driven or moving.
    for vs in &vsegs.vehicles {
        let Some(v) = f.vehicles.get(vs.vehicle) else {
            continue;
        };
        let carried = carried_by(f, vs.segment);
        let prescribed_body = vs.body_segment;
        if carried.is_empty() && !prescribed_body {
            continue;
        }
        let s0 = v.initial_state();
        let speed0 = norm(s0.velocity);
        let kind = match v.kind {
            VehicleKind::Table if v.accelerates() => Some(DeliveryKind::DecelerationTable),
            VehicleKind::HalfSine if v.params.vips != 0.0 => Some(DeliveryKind::HalfSine),
            _ if speed0 > 1e-9 => Some(DeliveryKind::MovingVehicle),
            VehicleKind::Spline | VehicleKind::SixDof if v.accelerates() => {
                Some(DeliveryKind::PrescribedMotion)
            }
            _ => None,
        };
        let Some(kind) = kind else { continue };
        ev.push(Evidence::text(
            "delivering vehicle",
            format!("{} {} ({:?})", vs.segment, vs.name, v.title),
            v.span,
        ));
        ev.push(Evidence::num(
            "contacts the vehicle carries",
            carried.count() as f64,
            "",
            carried
                .plane_contacts
                .first()
                .and_then(|k| f.plane_contacts.get(*k))
                .map(|c| c.span)
                .unwrap_or(v.span),
        ));
        ev.push(Evidence::num(
            "vehicle speed at t = 0",
            speed0,
            &vel_unit,
            s0.velocity_span,
        ));
        let what = match kind {
            DeliveryKind::DecelerationTable => format!(
                "{}: {:?}, {} points every {} ms, drives the vehicle ({} {}) that carries {} contact(s)",
                kind.label(),
                v.title,
                v.pulse.len(),
                fmt_num(v.params.adt * time_ms_factor(&u.time)),
                vs.segment,
                vs.name,
                carried.count()
            ),
            DeliveryKind::HalfSine => format!(
                "{}: VIPS {} removed over VTIME {} {} by the vehicle ({} {}) that carries {} contact(s)",
                kind.label(),
                speed_text(v.params.vips.abs(), &vel_unit, conv),
                fmt_num(v.params.vtime),
                u.time,
                vs.segment,
                vs.name,
                carried.count()
            ),
            DeliveryKind::MovingVehicle => format!(
                "{} ({}): {:?} ({} {}) starts at {} and carries {} contact(s)",
                kind.label(),
                motion_name(v),
                v.title,
                vs.segment,
                vs.name,
                speed_text(speed0, &vel_unit, conv),
                carried.count()
            ),
            _ => format!(
                "{} ({}): {:?} ({} {}) carries {} contact(s)",
                kind.label(),
                motion_name(v),
                v.title,
                vs.segment,
                vs.name,
                carried.count()
            ),
        };
        return Delivery {
            kind,
            vehicle: Some(vs.vehicle),
            body: None,
            line: what,
            evidence: ev,
        };
    }
    // 2. A body other than the subject with a velocity of its own.
    let subject = f.bodies.subject;
    let i3 = f.initial_conditions.i3;
    for (k, b) in f.bodies.list.iter().enumerate() {
        if Some(k) == subject || b.prescribed_by_vehicle.is_some() {
            continue;
        }
        let Some(p) = f
            .initial_conditions
            .positions
            .iter()
            .find(|p| p.segment == b.reference_segment)
        else {
            continue;
        };
        let own = matches!(i3, Some(1)) || (matches!(i3, Some(2)) && p.iref2 == 0);
        let speed = norm(p.velocity);
        if !own || speed <= 1e-9 {
            continue;
        }
        ev.push(Evidence::text(
            "moving body",
            format!("body {} {} ({})", b.number, b.name, b.segment_range()),
            b.span,
        ));
        ev.push(Evidence::num(
            "initial speed of its reference segment (G.2)",
            speed,
            &vel_unit,
            p.span,
        ));
        return Delivery {
            kind: DeliveryKind::MovingBody,
            vehicle: None,
            body: Some(k),
            line: format!(
                "{}: {} ({}) starts at {} (G.2 velocity, G.1 I3 = {})",
                DeliveryKind::MovingBody.label(),
                b.name,
                b.segment_range(),
                speed_text(speed, &vel_unit, conv),
                i3.unwrap_or(-1)
            ),
            evidence: ev,
        };
    }
    // 3. A fall.
    let mut parts: Vec<String> = Vec::new();
    let mut source_vehicle: Option<i64> = None;
    if let Some(b) = f.bodies.subject() {
        if let Some(p) = f
            .initial_conditions
            .positions
            .iter()
            .find(|p| p.segment == b.reference_segment)
        {
            let speed = norm(p.velocity);
            ev.push(Evidence::num(
                format!("initial speed of the subject's {} (G.2 echo)", p.symbol),
                speed,
                &vel_unit,
                p.span,
            ));
            let source = match (i3, p.iref2) {
                (Some(0) | None, 0) => {
                    source_vehicle = vsegs.primary().map(|v| v.segment);
                    "the primary vehicle's (G.1 I3 = 0)".to_string()
                }
                (_, k) if k != 0 => {
                    source_vehicle = Some(k);
                    format!("that of vehicle segment {k} (IREF2 = {k})")
                }
                (Some(i), _) => format!("its own (G.2, G.1 I3 = {i})"),
                (None, _) => "as the G.2 echo prints it".to_string(),
            };
            if speed > 1e-9 {
                let walking = speed * conv.velocity_to_m_s;
                let pace = if (0.3..=2.5).contains(&walking) {
                    ", walking pace"
                } else {
                    ""
                };
                parts.push(format!(
                    "the subject starts with {}{pace}: {source}",
                    speed_text(speed, &vel_unit, conv)
                ));
            } else {
                source_vehicle = None;
                parts.push("the subject starts at rest".into());
            }
        }
    } else {
        parts.push("no human subject".into());
    }
    // The vehicle that gave the subject its velocity, when it carries nothing.
    if let Some(vs) = source_vehicle.and_then(|s| vsegs.vehicle_at(s)) {
        if carried_by(f, vs.segment).is_empty() {
            let ground = carried_by(f, vsegs.ground);
            let mut names: Vec<String> = Vec::new();
            for c in ground
                .plane_contacts
                .iter()
                .filter_map(|k| f.plane_contacts.get(*k))
            {
                if let Some(p) = f.plane(c.plane) {
                    if !names.contains(&p.name) {
                        names.push(p.name.clone());
                    }
                }
            }
            let where_ = if names.is_empty() {
                String::new()
            } else {
                format!(" (the planes are on the ground segment, {})", vsegs.ground)
            };
            parts.push(format!(
                "the vehicle {} carries no contact{where_}",
                vs.name
            ));
            if let Some(v) = f.vehicles.get(vs.vehicle) {
                let s0 = v.initial_state();
                ev.push(Evidence::num(
                    format!("speed of vehicle {} at t = 0", vs.name),
                    norm(s0.velocity),
                    &vel_unit,
                    s0.velocity_span,
                ));
            }
            if !names.is_empty() {
                ev.push(Evidence::text(
                    format!("planes on the ground segment {}", vsegs.ground),
                    names.join(", "),
                    ground
                        .plane_contacts
                        .first()
                        .and_then(|k| f.plane_contacts.get(*k))
                        .map(|c| c.span)
                        .unwrap_or_default(),
                ));
            }
        }
    }
    Delivery {
        kind: DeliveryKind::Fall,
        vehicle: None,
        body: None,
        line: format!("{}: {}", DeliveryKind::Fall.label(), parts.join("; ")),
        evidence: ev,
    }
}

fn motion_name(v: &Vehicle) -> &'static str {
    match v.kind {
        VehicleKind::Spline => "spline-fit vehicle motion",
        VehicleKind::SixDof => "six-degree-of-freedom table",
        VehicleKind::Table => "deceleration table",
        VehicleKind::HalfSine => "half-sine",
    }
}

/// Milliseconds per unit of time.
fn time_ms_factor(unit: &str) -> f64 {
    crate::units::time_s(unit).unwrap_or(1.0) * 1000.0
}

/// The span of the first evidence, for a summary row.
pub fn first_span(d: &Delivery) -> Span {
    d.evidence.first().map(|e| e.span).unwrap_or_default()
}
