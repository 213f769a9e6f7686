//! Cards B: the articulated bodies. B.1 header, B.2 segments, B.3 joints,
//! B.4 joint spring characteristics, B.5 joint viscous and lock data, B.6
//! integration convergence test inputs.

use serde::{Deserialize, Serialize};

use crate::{NotPrinted, Span};

/// Card B.1: the model's title and counts. (The articulated bodies the
/// segments form are derived from the B.3 joints: [`crate::bodies`].)
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SubjectCard {
    /// Subject title as printed (`95TH PERCENTILE MALE`; may be blank).
    pub title: String,
    pub segment_count: i64,
    pub joint_count: i64,
    /// NFBOD, the number of deformable bodies (deck only; the echo does not print it).
    #[serde(default)]
    pub nfbod: i64,
    pub span: Span,
}

/// Card B.2: one segment. Symbols repeat when a model holds several
/// occupants; identify segments by `index`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    pub index: i64,
    pub symbol: String,
    /// Weight, in force units (UNITM as printed, e.g. lb).
    pub weight: f64,
    /// Principal moments of inertia, in UNITM·UNITT²·UNITL.
    pub moments: [f64; 3],
    /// Contact-ellipsoid semi-axes a, b, c, in UNITL.
    pub semiaxes: [f64; 3],
    /// Ellipsoid centre in the segment frame, in UNITL.
    pub center: [f64; 3],
    /// Principal axes yaw, pitch, roll, in degrees.
    pub principal_axes_deg: [f64; 3],
    /// Fields the echo could not print (too wide for their Fortran field,
    /// printed as `*****`): their value above is NaN. Take them from the deck.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub not_printed: Vec<NotPrinted>,
    /// LPMI: 1 when a B.2.b card with the principal-axis angles follows
    /// (deck only; the echo prints the angles whatever LPMI was).
    #[serde(default)]
    pub lpmi: i64,
    pub span: Span,
}

/// One end of a joint's axis definition: rotation-axis ids (when printed) and
/// angles in degrees.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JointAxes {
    /// Axis numbers ID1..ID3 (printed by the sled layout only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ids: Option<[i64; 3]>,
    pub angles_deg: [f64; 3],
}

/// Card B.3: joint `index` joins segment `parent` (the JNT column) to segment
/// `child` = index + 1.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Joint {
    pub index: i64,
    pub symbol: String,
    pub parent: i64,
    pub child: i64,
    /// Joint type (PIN column).
    pub pin: i64,
    /// Joint location in the parent's frame and in the child's, UNITL.
    pub location_parent: [f64; 3],
    pub location_child: [f64; 3],
    pub axes_parent: JointAxes,
    pub axes_child: JointAxes,
    /// IEULER, the two unlock limits (tension, compression) and the third
    /// set of axis angles of card B.3 (deck only, except the unlock limits
    /// of slip joints).
    #[serde(default)]
    pub ieuler: i64,
    #[serde(default)]
    pub unlock: [f64; 2],
    #[serde(default)]
    pub euler_axes_deg: [f64; 3],
    pub span: Span,
}

/// Spring characteristics of one joint (B.4), flexural then torsional.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JointSpring {
    pub joint: i64,
    pub symbol: String,
    pub flexural: SpringCoefficients,
    pub torsional: SpringCoefficients,
    pub span: Span,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpringCoefficients {
    /// Linear, quadratic, cubic coefficient, in UNITL·UNITM/deg^J.
    pub coefficients: [f64; 3],
    pub energy_dissipation: f64,
    /// Joint stop, in degrees.
    pub stop_deg: f64,
}

/// Viscous and lock/unlock characteristics of one joint (B.5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JointViscous {
    pub joint: i64,
    pub symbol: String,
    /// In UNITL·UNITM·UNITT/deg.
    pub viscous: f64,
    /// In UNITL·UNITM.
    pub coulomb_friction: f64,
    /// In deg/UNITT.
    pub full_friction_velocity: f64,
    pub max_locked_torque: f64,
    pub min_unlocked_torque: f64,
    /// In rad/UNITT.
    pub min_unlocked_velocity: f64,
    pub impulse_restitution: f64,
    pub span: Span,
}

/// Integration convergence test inputs of one segment (B.6): magnitude test,
/// absolute and relative error for angular velocity, linear velocity, angular
/// acceleration and linear acceleration, in that order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConvergenceInput {
    pub segment: i64,
    pub symbol: String,
    pub values: [[f64; 3]; 4],
    pub span: Span,
}

/// Unlock conditions of a slip joint (|JTYPE| ≥ 5), from the B.3 card's two
/// unlock limits (tension, compression) or the echo's `Unlock Conditions for
/// Slip Joints` table. The echo layout of that table is not in FORMAT.md: the
/// values are kept in printed order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SlipJointUnlock {
    pub joint: i64,
    pub symbol: String,
    /// The numbers of the row (or the B.3 card's tension and compression
    /// limits), in printed order.
    pub values: Vec<f64>,
    pub span: Span,
}
