//! Cards G (initial positions, velocities, rotations) and the H-card summary
//! ("Tabular Time History Control Parameters") printed after them.

use serde::{Deserialize, Serialize};

use crate::Span;

/// G.2: initial linear position (UNITL, IREF4 reference) and velocity
/// (UNITL/UNITT, inertial) of a segment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InitialPosition {
    pub segment: i64,
    pub symbol: String,
    pub position: [f64; 3],
    pub velocity: [f64; 3],
    pub iref2: i64,
    pub iref4: i64,
    pub span: Span,
}

/// G.3: initial yaw/pitch/roll (deg) and local angular velocity (deg/UNITT).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InitialRotation {
    pub segment: i64,
    pub symbol: String,
    pub angles_deg: [f64; 3],
    pub angular_velocity_deg: [f64; 3],
    /// IYPR: the rotation sequence (three axis numbers) and the reference.
    pub iypr: Vec<i64>,
    /// The G.3.b card (primary and secondary axes, II, IK, JJ, JK) when
    /// IYPR(1) < 0 (deck only).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub projection: Vec<f64>,
    pub span: Span,
}

/// The G cards as echoed, with the notes ATB prints after them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct InitialConditions {
    /// Card G.1: I1 (15 calls the equilibrium routine EQUILB), J1 (0 for a
    /// `.LIN` deck) and I3 (0, 1, 2: which initial velocities the bodies take,
    /// FORMAT.md §1.8.3). `None` when the G.1 line was not read.
    #[serde(default)]
    pub i1: Option<i64>,
    #[serde(default)]
    pub j1: Option<i64>,
    #[serde(default)]
    pub i3: Option<i64>,
    pub positions: Vec<InitialPosition>,
    pub rotations: Vec<InitialRotation>,
    /// Messages and notes printed with the G cards (the velocity rule that
    /// was applied, reader messages, the H-card notes), one per paragraph.
    pub notes: Vec<Note>,
    /// Harness-belt play diagnostics (HBPLAY) printed at input time.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub harness_play: Vec<HarnessPlay>,
    pub span: Option<Span>,
}

/// What a printed note is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NoteKind {
    /// Which initial velocities were applied (formats 135/140/145 of
    /// INPUT_INITIAL_CONDITIONS, one per G.1 I3 value).
    VelocityRule,
    /// A message of the G.2/G.3 readers (values ignored, a body segment
    /// designated as a vehicle, G.1b no longer used, G.3.b angles computed).
    ReaderMessage,
    /// Notes of the H-card summary (accelerometer option, reference origin).
    TimeHistory,
    /// Anything else printed in the G section.
    Other,
}

/// A note as printed: its lines joined, with the span of its first line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Note {
    pub kind: NoteKind,
    pub text: String,
    pub span: Span,
}

/// One HBPLAY diagnostic: the harness-belt routine's report of a belt's
/// points (`NL`) and the play distances (`BB`) at a time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HarnessPlay {
    pub time_ms: f64,
    /// The four integers printed after `NH,NB,NPTS NT=`: harness, belt,
    /// number of points, and NT.
    pub header: Vec<i64>,
    pub nl: Vec<i64>,
    pub bb: Vec<f64>,
    pub span: Span,
}

/// One H-card request: which points, segments or joints, and their
/// reference segments.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimeHistoryRequest {
    /// `H.1` … `H.12`.
    pub card: String,
    pub count: i64,
    pub items: Vec<i64>,
    pub references: Vec<i64>,
    /// H.1–H.3: the point of each item in its segment's axes (UNITL) and
    /// its NODPR flag (deck only; the echo's summary does not print them).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub points: Vec<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub flags: Vec<i64>,
    pub span: Span,
}

impl TimeHistoryRequest {
    /// A request of card `card` for `count` items, the lists empty.
    pub fn new(card: &str, count: i64, span: Span) -> Self {
        TimeHistoryRequest {
            card: card.to_string(),
            count,
            items: Vec::new(),
            references: Vec::new(),
            points: Vec::new(),
            flags: Vec::new(),
            span,
        }
    }
}
