//! # atb-dynamics: re-run simplified occupant dynamics
//!
//! Independent of the reader: it takes plain numbers and [`law::Curve`]s
//! (the `atb-checks` adapter builds them from a parsed case).
//!
//! - [`closed_form`]: the appendix's bound F₂₃ ≤ (1/3 − m₃/M)|Δv|√(3kM) +
//!   (1 − m₃/M)·M·g·μ and the general joint force.
//! - [`model::RodModel`]: N masses against backrest contacts, rigid or
//!   spring-coupled, driven by a [`pulse::Pulse`] or a closing speed; RK4.
//! - [`law::ContactLaw`]: linear, or ATB's law with saturation, rate terms
//!   and R/G hysteresis.
//! - [`sweep`]: stiffness × Δv grids, iso-shear contours, amplification.
//! - [`reconstruct`]: a printed contact force recomputed from its printed
//!   deflection, rated with [`iso18571`].
//!
//! ```
//! use atb_dynamics::{closed_form, law::ContactLaw, model::RodModel, pulse::Pulse};
//! let (k, dv, m) = (100.0, 150.0, [0.2, 0.05, 0.2]); // lb/in, in/s, lb·s²/in
//! let rod = RodModel { masses: m.to_vec(), laws: vec![ContactLaw::linear(k); 3], mu: 0.0, g: 386.088,
//!     pulse: Pulse::None, closing_speed: dv, coupling: None, t_end: 0.2, step: None };
//! let r = rod.run();
//! let exact = closed_form::peak_total_force(dv, k, 0.45, 3);
//! assert!((r.peak_total_contact_force - exact).abs() < 1e-6 * exact);
//! ```

pub mod closed_form;
pub mod injury;
pub mod iso18571;
pub mod law;
pub mod model;
pub mod pulse;
pub mod reconstruct;
pub mod sweep;
