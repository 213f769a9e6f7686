//! Cards C: vehicle motion. Title, C.2 parameters, and the motion the run
//! uses: a unidirectional deceleration table (with ATB's integrated velocity
//! and position), a spline fit (with the printed linear and angular time
//! histories), or a half-sine. Also the "Vehicle Paths to Ground" page.

use serde::{Deserialize, Serialize};

use crate::Span;

/// Card C.2 as echoed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    /// Vehicle yaw, pitch, roll, degrees.
    pub yaw: f64,
    pub pitch: f64,
    pub roll: f64,
    /// Initial velocity, UNITL/UNITT.
    pub vips: f64,
    /// Half-sine duration, UNITT.
    pub vtime: f64,
    /// Initial position, UNITL.
    pub x0: [f64; 3],
    /// 0 half-sine, > 0 table points, < 0 six-degree-of-freedom/spline options.
    pub natab: i64,
    /// Table start time and spacing, UNITT.
    pub at0: f64,
    pub adt: f64,
    pub i1: i64,
    pub i3: i64,
    pub mseg: i64,
    pub span: Span,
}

/// Which motion a vehicle has.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VehicleKind {
    /// Option 2: unidirectional deceleration table (C.3), integrated by
    /// Simpson's rule.
    Table,
    /// Option 4: spline fit of position, velocity or acceleration data
    /// (NATAB < 0, LTYPE 1–3).
    Spline,
    /// Option 3: six-degree-of-freedom table (NATAB < 0, LTYPE 0, C.4 cards).
    SixDof,
    /// Option 1: half-sine of duration VTIME removing VIPS.
    HalfSine,
}

/// One row of the unidirectional table: time in ms, deceleration in G (positive
/// = deceleration along the vehicle's x), ATB's integrated velocity in
/// UNITL/UNITT and position in UNITL.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PulseRow {
    pub time_ms: f64,
    pub acc_g: f64,
    pub velocity: f64,
    pub position: f64,
    pub span: Span,
}

/// Spline-fit input (NATAB < 0, "Spline-Fit Tabular Input").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SplineInput {
    pub ltype: i64,
    pub lfit: i64,
    pub npts: i64,
    /// C.2.b VMEG: the option-3 initial angular velocity, deg/UNITT.
    #[serde(default)]
    pub vmeg: [f64; 3],
    /// Initial linear position (UNITL) and angular position yaw/pitch/roll (deg).
    pub initial_position: [f64; 3],
    pub initial_angles_deg: [f64; 3],
    /// Initial linear velocity (UNITL/UNITT) and angular velocity (deg/UNITT).
    pub initial_velocity: [f64; 3],
    pub initial_angular_velocity_deg: [f64; 3],
    /// Input table: time (UNITT), linear deceleration x/y/z (G), angular
    /// acceleration x/y/z (deg/UNITT²).
    pub points: Vec<SplinePoint>,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SplinePoint {
    pub time: f64,
    pub linear_decel_g: [f64; 3],
    pub angular_acc_deg: [f64; 3],
    pub span: Span,
}

/// A row of "Vehicle Linear Time History" (decelerations G, velocities
/// UNITL/UNITT, displacements UNITL) or "Vehicle Angular Time History"
/// (accelerations deg/UNITT², velocities deg/UNITT, displacements deg).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleHistoryRow {
    pub time_ms: f64,
    pub acceleration: [f64; 3],
    pub velocity: [f64; 3],
    pub displacement: [f64; 3],
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    pub title: String,
    pub kind: VehicleKind,
    pub params: VehicleParams,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub pulse: Vec<PulseRow>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spline: Option<SplineInput>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub linear_history: Vec<VehicleHistoryRow>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub angular_history: Vec<VehicleHistoryRow>,
    /// Messages ATB printed with this vehicle's cards (VINTST warnings about
    /// ignored fields), verbatim.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub notes: Vec<(Span, String)>,
    pub span: Span,
}

impl Vehicle {
    /// A vehicle of card C.1's `title` and card C.2's `params`, its kind
    /// from NATAB (0 half-sine, > 0 table, < 0 the 6-DOF or spline options,
    /// which card C.2.b tells apart), its tables still empty.
    pub fn new(title: String, params: VehicleParams, span: Span) -> Self {
        let kind = match params.natab {
            0 => VehicleKind::HalfSine,
            n if n > 0 => VehicleKind::Table,
            _ => VehicleKind::Spline,
        };
        Vehicle {
            title,
            kind,
            params,
            pulse: Vec::new(),
            spline: None,
            linear_history: Vec::new(),
            angular_history: Vec::new(),
            notes: Vec::new(),
            span,
        }
    }
}

/// A vehicle's state at the start of its motion table, as the echo gives it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleState {
    /// Position, UNITL (inertial for I1 = 0).
    pub position: [f64; 3],
    /// Yaw, pitch, roll, degrees (rotation order 3, 2, 1).
    pub angles_deg: [f64; 3],
    /// Linear velocity, UNITL/UNITT.
    pub velocity: [f64; 3],
    /// Angular velocity, deg/UNITT.
    pub angular_velocity_deg: [f64; 3],
    /// Where the position and the velocity were read.
    pub position_span: Span,
    pub velocity_span: Span,
}

impl Vehicle {
    /// Unit vector AX = (cos yaw·cos pitch, sin yaw·cos pitch, sin pitch) of
    /// options 1 and 2 (FORMAT.md §1.3).
    pub fn direction(&self) -> [f64; 3] {
        let (y, p) = (self.params.yaw.to_radians(), self.params.pitch.to_radians());
        [y.cos() * p.cos(), y.sin() * p.cos(), p.sin()]
    }

    /// The state at the start of the motion: the first row of the printed
    /// linear and angular histories (3 decimals) when the echo has them, else
    /// the spline-fit initial conditions, else the C.2 card (X0, angles, VIPS
    /// along AX for options 1 and 2; along the vehicle x axis for option 3).
    pub fn initial_state(&self) -> VehicleState {
        let p = &self.params;
        let ax = self.direction();
        let mut s = VehicleState {
            position: p.x0,
            angles_deg: [p.yaw, p.pitch, p.roll],
            velocity: [p.vips * ax[0], p.vips * ax[1], p.vips * ax[2]],
            angular_velocity_deg: [0.0; 3],
            position_span: p.span,
            velocity_span: p.span,
        };
        if let Some(sp) = &self.spline {
            if sp.ltype >= 2 {
                s.position = sp.initial_position;
                s.angles_deg = sp.initial_angles_deg;
                s.position_span = sp.span;
            }
            if sp.ltype >= 3 {
                s.velocity = sp.initial_velocity;
                s.angular_velocity_deg = sp.initial_angular_velocity_deg;
                s.velocity_span = sp.span;
            }
        }
        if let Some(r) = self.linear_history.first() {
            s.position = r.displacement;
            s.velocity = r.velocity;
            s.position_span = r.span;
            s.velocity_span = r.span;
        }
        if let Some(r) = self.angular_history.first() {
            s.angles_deg = r.displacement;
            s.angular_velocity_deg = r.velocity;
        }
        s
    }

    /// True when the vehicle's motion is not uniform: some printed
    /// deceleration or pulse value within the table is non-zero.
    pub fn accelerates(&self) -> bool {
        self.pulse.iter().any(|r| r.acc_g != 0.0)
            || self
                .linear_history
                .iter()
                .chain(&self.angular_history)
                .any(|r| r.acceleration.iter().any(|a| *a != 0.0))
            || (self.kind == VehicleKind::HalfSine && self.params.vips != 0.0)
    }
}

/// A vehicle's segment number and name (FORMAT.md §1.3.6).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleSegment {
    /// Index into the model's vehicles (C-card group order).
    pub vehicle: usize,
    pub segment: i64,
    /// `VEH` (the primary vehicle), `VEH1`…`VEH5`, or the body segment's own
    /// name when a group prescribes a body segment's motion.
    pub name: String,
    /// The group prescribes the motion of a body segment (MSEG ≤ NSEG).
    pub body_segment: bool,
}

/// The segment numbers beyond the bodies: one per vehicle, then the ground.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct VehicleSegments {
    pub vehicles: Vec<VehicleSegment>,
    /// NGRND = NVEH + 1, named `GRND` (17 with 15 segments and one vehicle).
    pub ground: i64,
}

impl VehicleSegments {
    /// The vehicle whose segment is `index`.
    pub fn vehicle_at(&self, index: i64) -> Option<&VehicleSegment> {
        self.vehicles.iter().find(|v| v.segment == index)
    }
    /// The primary vehicle (the group with MSEG = 0), segment NVEH.
    pub fn primary(&self) -> Option<&VehicleSegment> {
        self.vehicles.iter().find(|v| v.name == "VEH")
    }
}

/// Number the vehicle segments: a group with MSEG = 0 is the primary vehicle
/// NVEH = NSEG + (earlier groups that created non-body segments) + 1, named
/// `VEH`; MSEG > NSEG a non-body vehicle segment of that number, named
/// `VEH<group>`; MSEG in 1…NSEG prescribes a body segment. The ground is
/// NVEH + 1 (routine INPUT_VEHICLE).
pub fn vehicle_segments(segments: &[crate::Segment], vehicles: &[Vehicle]) -> VehicleSegments {
    let nseg = segments.iter().map(|s| s.index).max().unwrap_or(0);
    let names = |m: i64| {
        segments
            .iter()
            .find(|s| s.index == m)
            .map(|s| s.symbol.clone())
    };
    let mut out = VehicleSegments::default();
    let mut created = 0;
    for (k, v) in vehicles.iter().enumerate() {
        let m = v.params.mseg;
        if m == 0 {
            out.vehicles.push(VehicleSegment {
                vehicle: k,
                segment: nseg + created + 1,
                name: "VEH".into(),
                body_segment: false,
            });
        } else if m > nseg {
            created += 1;
            out.vehicles.push(VehicleSegment {
                vehicle: k,
                segment: m,
                name: format!("VEH{}", k + 1),
                body_segment: false,
            });
        } else {
            out.vehicles.push(VehicleSegment {
                vehicle: k,
                segment: m,
                name: names(m).unwrap_or_default(),
                body_segment: true,
            });
        }
    }
    let nveh = out
        .vehicles
        .iter()
        .filter(|v| !v.body_segment)
        .map(|v| v.segment)
        .max()
        .unwrap_or(nseg + 1)
        .max(nseg + 1);
    out.ground = nveh + 1;
    out
}

/// "Vehicle Paths to Ground": vehicle segment, coordinate category, path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehiclePath {
    /// The name line above the numbers: vehicle, coordinate system, path
    /// (`VEH1  GRND    GRND`).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub names: Vec<String>,
    pub vehicle_segment: i64,
    pub coord: i64,
    pub path: Vec<i64>,
    pub span: Span,
}
