//! # atb-model: the input model of an ATB V.3 case
//!
//! One set of types for what an ATB deck says, whichever source it was read
//! from: the card echo at the head of an `.aou` (crate `atb-aou`) or the input
//! deck itself (`.LIN` or `.ain`, crate `atb-deck`). Neither reader owns them,
//! so a deck and its echo compare field by field, and a writer can turn the
//! model back into a deck.
//!
//! One module per card group, as in ATB's own input routines:
//! [`a`] (units, integration), [`b`] (segments, joints), [`c`] (vehicle
//! motion), [`d`] (planes, ellipsoids, spring-dampers), [`e`] (functions, with
//! [`ForceFunction::eval`] following routine EVALFD), [`f`] (contacts), [`g`]
//! (initial conditions and time-history requests). Derived from the cards:
//! [`bodies`] (the articulated bodies of the B.3 joint tree, and which is the
//! human subject) and [`frames`] (where every segment, vehicle and plane is at
//! t = 0, with nalgebra).
//!
//! Every value keeps the [`Span`] it was read from.
//!
//! ```
//! use atb_model::{ForceFunction, FunctionPart, Span};
//! let f = ForceFunction {
//!     number: 13,
//!     title: "STIFF SURFACES".into(),
//!     nti: 0,
//!     d: [0.0, -4.0, 0.0, 0.0, 1.0],
//!     parts: vec![FunctionPart::Table {
//!         points: vec![[0.0, 0.0], [0.1, 5.0], [3.0, 4000.0]],
//!         spans: vec![],
//!         span: Span::default(),
//!     }],
//!     span: Span::default(),
//!     d_span: Span::default(),
//! };
//! assert_eq!(f.eval(0.1), 5.0);
//! assert_eq!(f.eval(9.0), 4000.0); // held at the last ordinate
//! ```

pub mod a;
pub mod b;
pub mod bodies;
pub mod c;
mod cards;
pub mod d;
pub mod e;
pub mod f;
pub mod frames;
pub mod g;
mod span;
pub mod xref;

pub use a::{Header, Units};
pub use b::{Joint, JointAxes, Segment, SubjectCard};
pub use bodies::{ArticulatedBody, Bodies, BodyKind};
pub use c::{PulseRow, Vehicle, VehicleKind, VehicleSegments};
pub use cards::{Cards, ExtraCard};
pub use d::Plane;
pub use e::{ForceFunction, FunctionKind, FunctionPart};
pub use f::{slot_roles, PlaneContact, SegmentContact, SlotRole};
pub use span::{NotPrinted, Span, Warning};
