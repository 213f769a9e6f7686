//! [`Cards`]: everything an ATB input deck says, card group by card group,
//! and the two things derived from it that every reader needs (the
//! articulated bodies and the vehicle segment numbers).
//!
//! The echo reader fills a `Cards` from the `.aou` (its `AouFile`
//! dereferences to it), the deck reader from a `.LIN` or `.ain`; the writer
//! turns one back into a deck. Values keep the spans of the source they were
//! read from, so two `Cards` compare with both places cited.

use serde::{Deserialize, Serialize};

use crate::b::{ConvergenceInput, JointSpring, JointViscous, SlipJointUnlock, SubjectCard};
use crate::c::VehicleSegments;
use crate::d::{AdditionalEllipsoid, AppliedForce, ContactCounts, SpringDamper, Symmetry};
use crate::f::Harness;
use crate::g::{InitialConditions, TimeHistoryRequest};
use crate::{
    Bodies, ForceFunction, Header, Joint, Plane, PlaneContact, Segment, SegmentContact, Vehicle,
};

/// The input model of one case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Cards {
    pub header: Header,
    /// Card B.1: title and counts.
    pub subject: Option<SubjectCard>,
    /// The articulated bodies the B.3 joints divide the segments into, the
    /// human subject among them (FORMAT.md §1.2 addition). Derived.
    pub bodies: Bodies,
    pub segments: Vec<Segment>,
    pub joints: Vec<Joint>,
    pub joint_springs: Vec<JointSpring>,
    pub joint_viscous: Vec<JointViscous>,
    pub convergence_inputs: Vec<ConvergenceInput>,
    /// Slip-joint unlock conditions.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub slip_joints: Vec<SlipJointUnlock>,
    pub vehicles: Vec<Vehicle>,
    /// Segment numbers of the vehicles and of the ground (NVEH, NGRND). Derived.
    pub vehicle_segments: VehicleSegments,
    pub contact_counts: Option<ContactCounts>,
    pub planes: Vec<Plane>,
    pub ellipsoids: Vec<AdditionalEllipsoid>,
    pub symmetry: Option<Symmetry>,
    pub spring_dampers: Vec<SpringDamper>,
    /// Applied force/torque functions (D.9).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub applied_forces: Vec<AppliedForce>,
    pub functions: Vec<ForceFunction>,
    pub plane_contacts: Vec<PlaneContact>,
    pub segment_contacts: Vec<SegmentContact>,
    pub harness: Option<Harness>,
    pub initial_conditions: InitialConditions,
    pub time_history_requests: Vec<TimeHistoryRequest>,
    /// The function number that ended the E cards (one above MAX_FUNC = 98;
    /// the decks use 999). Deck only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub functions_end: Option<i64>,
    /// F.4.a: one count per joint (its meaning is not in FORMAT.md; every
    /// corpus deck gives zeros). Deck only.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub f4_counts: Vec<i64>,
    /// Cards kept as they were given: sections without a layout here (D.3
    /// belts, D.4 air bags, D.6 constraints, Euler-joint extras, the H.10
    /// reference card, H.12…), in deck order, each after the card group it
    /// followed.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub extra: Vec<ExtraCard>,
}

/// A card kept verbatim: its label, the group it follows, its values as
/// tokens and its lines as given.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExtraCard {
    pub card: String,
    /// The card group it was read after (`D.2`, `H.10`), where a writer puts it back.
    pub after: String,
    pub lines: Vec<String>,
    /// True when read from a fixed-format deck (its lines keep their columns).
    pub fixed: bool,
    pub span: crate::Span,
}

impl Cards {
    /// A model with the header and nothing else (a reader fills the rest,
    /// then calls [`Cards::derive`]).
    pub fn new(header: Header) -> Self {
        Cards {
            header,
            subject: None,
            bodies: Bodies::default(),
            segments: Vec::new(),
            joints: Vec::new(),
            joint_springs: Vec::new(),
            joint_viscous: Vec::new(),
            convergence_inputs: Vec::new(),
            slip_joints: Vec::new(),
            vehicles: Vec::new(),
            vehicle_segments: VehicleSegments::default(),
            contact_counts: None,
            planes: Vec::new(),
            ellipsoids: Vec::new(),
            symmetry: None,
            spring_dampers: Vec::new(),
            applied_forces: Vec::new(),
            functions: Vec::new(),
            plane_contacts: Vec::new(),
            segment_contacts: Vec::new(),
            harness: None,
            initial_conditions: InitialConditions::default(),
            time_history_requests: Vec::new(),
            functions_end: None,
            f4_counts: Vec::new(),
            extra: Vec::new(),
        }
    }

    /// Compute what is derived from the cards: the bodies and the vehicle
    /// segment numbers.
    pub fn derive(&mut self) {
        self.bodies =
            crate::bodies::articulate(&self.header, &self.segments, &self.joints, &self.vehicles);
        self.vehicle_segments = crate::c::vehicle_segments(&self.segments, &self.vehicles);
    }

    pub fn function(&self, number: i64) -> Option<&ForceFunction> {
        // A later definition replaces an earlier one (INPUT_FUNCTIONS).
        self.functions.iter().rev().find(|f| f.number == number)
    }

    pub fn plane(&self, number: i64) -> Option<&Plane> {
        self.planes.iter().find(|p| p.number == number)
    }

    pub fn segment(&self, index: i64) -> Option<&Segment> {
        self.segments.iter().find(|s| s.index == index)
    }

    pub fn joint(&self, index: i64) -> Option<&Joint> {
        self.joints.iter().find(|j| j.index == index)
    }

    /// Name of segment `index`: a body segment's symbol, `VEH`, `VEH1`… for
    /// vehicle segments, `GRND` for the ground.
    pub fn card_segment_name(&self, index: i64) -> Option<String> {
        if let Some(s) = self.segment(index) {
            return Some(s.symbol.clone());
        }
        if let Some(v) = self.vehicle_segments.vehicle_at(index) {
            return Some(v.name.clone());
        }
        (index == self.vehicle_segments.ground).then(|| "GRND".to_string())
    }

    /// The sum of all printed segment weights, in force units (every body:
    /// see [`Cards::bodies`] for the subject's own weight).
    pub fn total_weight(&self) -> f64 {
        self.segments
            .iter()
            .map(|s| s.weight)
            .filter(|w| w.is_finite())
            .sum()
    }

    /// Every segment, vehicle and the ground placed at t = 0.
    pub fn initial_frames(&self) -> crate::frames::InitialFrames {
        crate::frames::initial_frames(
            &self.segments,
            &self.joints,
            &self.vehicles,
            &self.vehicle_segments,
            &self.initial_conditions,
        )
    }
}
