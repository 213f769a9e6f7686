//! Cards F: which functions act on which contact. F.1 plane–segment
//! contacts, F.3 segment–segment contacts (both read by the field layout of
//! the echo, not by its misleading column headers), and the F.8 harness-belt
//! summary.

use serde::{Deserialize, Serialize};

use crate::Span;

/// What a function slot of an F.1/F.3 card means, from its sign.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "role", content = "function", rename_all = "snake_case")]
pub enum SlotRole {
    None,
    /// Slot 1: the force–deflection function F1(C).
    ForceDeflection(i64),
    /// Slot 1 = 0: a rolling/sliding constraint instead of a force law.
    Constraint,
    /// Slot 2 > 0: inertial spike added to F1 while loading.
    InertialSpike(i64),
    /// Slot 2 < 0: F2(C) of the rate-dependent law.
    RateDeflection(i64),
    /// Slot 3 > 0: R factor (unloading energy ratio) of the maximum deflection.
    RFactor(i64),
    /// Slot 3 < 0: F3(Ċ).
    RateFactor(i64),
    /// Slot 4 > 0: G factor (permanent-set fraction).
    GFactor(i64),
    /// Slot 4 < 0: F4(Ċ).
    RateForce(i64),
    /// Slot 5: friction coefficient as a function of deflection.
    Friction(i64),
}

/// Roles of the five slots as ATB interprets them (FORMAT.md §1.6).
pub fn slot_roles(functions: &[i64; 5]) -> [SlotRole; 5] {
    let [f1, f2, f3, f4, f5] = *functions;
    [
        if f1 > 0 {
            SlotRole::ForceDeflection(f1)
        } else if f1 == 0 {
            SlotRole::Constraint
        } else {
            SlotRole::ForceDeflection(f1)
        },
        match f2.signum() {
            1 => SlotRole::InertialSpike(f2),
            -1 => SlotRole::RateDeflection(-f2),
            _ => SlotRole::None,
        },
        match f3.signum() {
            1 => SlotRole::RFactor(f3),
            -1 => SlotRole::RateFactor(-f3),
            _ => SlotRole::None,
        },
        match f4.signum() {
            1 => SlotRole::GFactor(f4),
            -1 => SlotRole::RateForce(-f4),
            _ => SlotRole::None,
        },
        if f5 == 0 {
            SlotRole::None
        } else {
            SlotRole::Friction(f5)
        },
    ]
}

/// The titles the echo prints under a contact's numbers (for cross-checks;
/// the numbers are authoritative).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContactEchoTitles {
    /// Plane title (F.1) or first segment's name (F.3), as echoed.
    pub first: String,
    /// Contacting (F.1) or other (F.3) segment's name, as echoed.
    pub segment: String,
    pub functions: [String; 5],
    pub span: Span,
}

/// An F.1.b card: segment `contact_segment` (ellipsoid |`ellipsoid`|) against
/// plane `plane`, whose points are in the frame of `attached_segment`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlaneContact {
    pub plane: i64,
    pub attached_segment: i64,
    pub contact_segment: i64,
    /// Negative: the time-history contact point is in the contacting
    /// segment's frame.
    pub ellipsoid: i64,
    /// Function numbers of slots 1–5 with their printed signs.
    pub functions: [i64; 5],
    /// NX edge/boundary option.
    pub option: i64,
    /// NOUT: 1 writes this contact's time history.
    pub output: i64,
    pub echo: ContactEchoTitles,
    pub span: Span,
}

/// An F.3.b card: `segment` (ellipsoid `ellipsoid`) against `contact_segment`
/// (ellipsoid `other_ellipsoid`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SegmentContact {
    pub segment: i64,
    pub ellipsoid: i64,
    pub contact_segment: i64,
    pub other_ellipsoid: i64,
    pub functions: [i64; 5],
    /// F.3 has no NX field; always `null`.
    pub option: Option<i64>,
    /// NOUT (printed under the header word "Opt").
    pub output: i64,
    pub echo: ContactEchoTitles,
    pub span: Span,
}

impl PlaneContact {
    pub fn roles(&self) -> [SlotRole; 5] {
        slot_roles(&self.functions)
    }
    /// Uses the rate-dependent law F1 + F2·F3 + F4 (a negative slot 2–4).
    pub fn is_rate_dependent(&self) -> bool {
        self.functions.iter().skip(1).take(3).any(|f| *f < 0)
    }
}

impl SegmentContact {
    pub fn roles(&self) -> [SlotRole; 5] {
        slot_roles(&self.functions)
    }
    pub fn is_rate_dependent(&self) -> bool {
        self.functions.iter().skip(1).take(3).any(|f| *f < 0)
    }
}

/// One belt of a harness (card F.8).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HarnessBelt {
    pub harness: i64,
    pub belt: i64,
    pub functions: Vec<i64>,
    /// Reference slack, UNITL.
    pub reference_slack: f64,
    /// Point rows `K KS KE NT NPD NDR` and five function numbers.
    pub points: Vec<Vec<i64>>,
    /// Reference rows: K, base reference, adjusted reference, offset,
    /// preferred direction (UNITL).
    pub references: Vec<Vec<f64>>,
    pub span: Span,
}

/// Card F.8 summary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Harness {
    pub harness_count: i64,
    pub belts_per_harness: Vec<i64>,
    pub points_per_belt: Vec<i64>,
    pub maxitr: Option<f64>,
    pub epsdel: Option<f64>,
    pub belts: Vec<HarnessBelt>,
    pub span: Span,
}
