//! Cards D: contact surfaces. D.1 counts, D.2 planes, D.5 additional
//! ellipsoids, D.7 segment symmetry, D.8 spring-dampers.

use serde::{Deserialize, Serialize};

use crate::Span;

/// Card D.1: how many of each contact-surface kind the run defines.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContactCounts {
    pub npl: i64,
    pub nblt: i64,
    pub nbag: i64,
    pub nelp: i64,
    pub nq: i64,
    pub nsd: i64,
    pub nhrnss: i64,
    pub nwindf: i64,
    pub njntfold: i64,
    pub nforce: i64,
    pub nwater: i64,
    pub nextcd: i64,
    pub span: Span,
}

/// Card D.2: a contact plane (a parallelogram P1, P2, P3, P2+P3−P1), points in
/// UNITL in the frame of the segment it is attached to (F.1 field 2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plane {
    pub number: i64,
    /// 20-character title as printed, trailing blanks removed.
    pub name: String,
    pub points: [[f64; 3]; 3],
    pub span: Span,
    pub point_spans: [Span; 3],
}

/// Card D.5: an additional contact ellipsoid (hyper-ellipsoid when the powers
/// are non-zero).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AdditionalEllipsoid {
    pub number: i64,
    /// Semi-axes and offset, UNITL; rotation yaw/pitch/roll, degrees.
    pub semiaxes: [f64; 3],
    pub offset: [f64; 3],
    pub rotation_deg: [f64; 3],
    pub powers: [f64; 3],
    pub span: Span,
}

/// Card D.7: NSYM(J) for every segment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Symmetry {
    pub nsym: Vec<i64>,
    pub span: Span,
}

/// Card D.8: a spring-damper between segments M and N.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpringDamper {
    pub number: i64,
    pub segment_m: i64,
    pub segment_n: i64,
    /// Attachment points in segment M's and N's frames, UNITL.
    pub point_m: [f64; 3],
    pub point_n: [f64; 3],
    /// Spring force function D0, A1, A2 and damping B1, B2 as printed.
    pub d0: f64,
    pub spring: [f64; 2],
    pub damping: [f64; 2],
    pub span: Span,
}

/// Card D.9: a force applied to a segment as a function of time (one of the
/// D.1 NFORCE cards): segment, function number, point of application in the
/// segment's axes and direction (yaw, pitch, roll), as the 2893 deck gives
/// them (`1 20 -28.9 36 2.8 -90 0 0`). The field meanings beyond the segment
/// and the function are inferred from the deck, not from FORMAT.md.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AppliedForce {
    pub segment: i64,
    pub function: i64,
    /// Every number of the card or echo row, in order.
    pub values: Vec<f64>,
    pub span: Span,
}
