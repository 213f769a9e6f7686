//! From an echo to a deck: the cards an `.aou` echoes, made writable, and
//! the list of everything the echo does not show, with the value written in
//! its place. Nothing is invented silently: each default is one
//! [`Defaulted`] entry of the side report.
//!
//! What the echo cannot give, and what we write:
//!
//! - NFBOD (B.1), LPMI (B.2: 1 when the principal axes are non-zero),
//!   IEULER, the unlock limits and the third axis set of B.3 (the unlock
//!   limits from a printed slip-joint table), the F.4.a counts: 0.
//! - Moments of inertia printed as asterisks: 10 000 (the smallest value that
//!   overflows the echo's F9.4 field) — the deck's value is needed.
//! - G.2/G.3 velocities that ATB set from a vehicle (G.1 I3 = 0, or a body
//!   with IREF2 ≠ 0): 0, since ATB ignores the card's value.
//! - IYPR printed as 1 2 3 and the ground: 0 0 0 and 0, ATB's blanks.
//! - H.1–H.3 points: from the time-history headings when the series are
//!   there, else 0; NODPR 0.
//! - An even NATAB's repeated last row is dropped (ATB added it).

use atb_model::{Cards, Span};
use serde::Serialize;

/// One value the echo does not show, written as a default.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct Defaulted {
    pub card: String,
    pub field: String,
    pub written: String,
    pub reason: String,
    pub span: Span,
}

/// Points of H.1–H.3 items known from elsewhere (the time-history headings):
/// (card, item index, point).
pub type KnownPoints = Vec<(String, usize, [f64; 3])>;

/// What the `.aou` shows outside the cards' echo that a deck needs.
#[derive(Debug, Clone, Default)]
pub struct EchoExtras {
    /// H.1–H.3 points from the time-history headings
    /// (`AouFile::time_history_points`).
    pub points: KnownPoints,
    /// The echo's "Postprocessor Control Parameters" line (the H.12 card),
    /// with its place (`AouFile::postprocessor_controls`).
    pub postprocessor: Option<(String, Span)>,
}

/// The echo's cards made writable as a deck, and the side report.
pub fn writable(echo: &Cards, extras: &EchoExtras) -> (Cards, Vec<Defaulted>) {
    let points = &extras.points;
    let mut c = echo.clone();
    let mut notes = Vec::new();
    let mut note = |card: &str, field: &str, written: String, reason: &str, span: Span| {
        notes.push(Defaulted {
            card: card.into(),
            field: field.into(),
            written,
            reason: reason.into(),
            span,
        })
    };
    if let Some(s) = &c.subject {
        note(
            "B.1",
            "NFBOD",
            "0".into(),
            "not printed by the echo",
            s.span,
        );
    }
    for g in &mut c.segments {
        for np in &g.not_printed {
            let slot = match np.field.as_str() {
                "moments[0]" => g.moments.get_mut(0),
                "moments[1]" => g.moments.get_mut(1),
                "moments[2]" => g.moments.get_mut(2),
                _ => None,
            };
            if let Some(v) = slot {
                *v = 10000.0;
            }
            note(
                &format!("B.2 segment {}", g.index),
                &np.field,
                "10000".into(),
                "printed as asterisks (10 000 or more): take the value from the deck",
                np.span,
            );
        }
        g.lpmi = i64::from(g.principal_axes_deg.iter().any(|a| *a != 0.0));
    }
    note(
        "B.2",
        "LPMI",
        "1 where the principal axes are non-zero, else 0".into(),
        "the echo prints the axes, not LPMI",
        Span::default(),
    );
    for j in &mut c.joints {
        if let Some(s) = echo.slip_joints.iter().find(|s| s.joint == j.index) {
            j.unlock = [
                s.values.first().copied().unwrap_or(0.0),
                s.values.get(1).copied().unwrap_or(0.0),
            ];
        }
    }
    // B.4–B.6 are printed by every ATB run; a listing without them (cut,
    // or hand-made) still needs the cards for a deck.
    let span = c.subject.as_ref().map(|s| s.span).unwrap_or_default();
    if c.joint_springs.len() < c.joints.len() {
        let from = c.joint_springs.len();
        for j in c.joints.iter().skip(from) {
            let zero = atb_model::b::SpringCoefficients {
                coefficients: [0.0; 3],
                energy_dissipation: 0.0,
                stop_deg: 0.0,
            };
            c.joint_springs.push(atb_model::b::JointSpring {
                joint: j.index,
                symbol: j.symbol.clone(),
                flexural: zero.clone(),
                torsional: zero,
                span: Span::default(),
            });
        }
        note(
            "B.4",
            "joint springs",
            format!("0 for joints {}–{}", from + 1, c.joints.len()),
            "the echo prints no B.4 table for them: take them from the original deck",
            span,
        );
    }
    if c.joint_viscous.len() < c.joints.len() {
        let from = c.joint_viscous.len();
        for j in c.joints.iter().skip(from) {
            c.joint_viscous.push(atb_model::b::JointViscous {
                joint: j.index,
                symbol: j.symbol.clone(),
                viscous: 0.0,
                coulomb_friction: 0.0,
                full_friction_velocity: 0.0,
                max_locked_torque: 0.0,
                min_unlocked_torque: 0.0,
                min_unlocked_velocity: 0.0,
                impulse_restitution: 0.0,
                span: Span::default(),
            });
        }
        note(
            "B.5",
            "joint viscous and friction values",
            format!("0 for joints {}–{}", from + 1, c.joints.len()),
            "the echo prints no B.5 table for them: take them from the original deck",
            span,
        );
    }
    if c.convergence_inputs.len() < c.segments.len() {
        let from = c.convergence_inputs.len();
        for g in c.segments.iter().skip(from) {
            c.convergence_inputs.push(atb_model::b::ConvergenceInput {
                segment: g.index,
                symbol: g.symbol.clone(),
                values: [[0.0; 3]; 4],
                span: Span::default(),
            });
        }
        note(
            "B.6",
            "integration convergence tests",
            format!("0 for segments {}–{}", from + 1, c.segments.len()),
            "the echo prints no B.6 table for them: take them from the original deck",
            span,
        );
    }
    note(
        "B.3",
        "IEULER, unlock limits, third axis set",
        "0 (unlock limits from the slip-joint table where printed)".into(),
        "not printed by the echo",
        Span::default(),
    );
    note(
        "F.4.a",
        "counts",
        "0 for every joint".into(),
        "the echo does not print the F.4 cards",
        Span::default(),
    );
    for v in &mut c.vehicles {
        let n = v.params.natab.max(0) as usize;
        if v.pulse.len() > n {
            v.pulse.truncate(n);
        }
        // Option 3: the C.4 table is the printed histories' accelerations.
        if v.kind == atb_model::VehicleKind::SixDof && v.spline.is_none() {
            let points = v
                .linear_history
                .iter()
                .zip(&v.angular_history)
                .map(|(l, a)| atb_model::c::SplinePoint {
                    time: l.time_ms / 1000.0,
                    linear_decel_g: l.acceleration,
                    angular_acc_deg: a.acceleration,
                    span: l.span,
                })
                .collect();
            let vmeg = v
                .angular_history
                .first()
                .map(|a| a.velocity)
                .unwrap_or_default();
            v.spline = Some(atb_model::c::SplineInput {
                ltype: 0,
                lfit: 0,
                npts: 0,
                vmeg,
                initial_position: [0.0; 3],
                initial_angles_deg: [0.0; 3],
                initial_velocity: [0.0; 3],
                initial_angular_velocity_deg: [0.0; 3],
                points,
                span: v.params.span,
            });
        }
    }
    let ground = c.vehicle_segments.ground;
    let i3 = c.initial_conditions.i3;
    let refs = crate::cards::g::reference_segments(&c);
    let own = |iref2: i64| matches!(i3, Some(1)) || (matches!(i3, Some(2)) && iref2 == 0);
    let mut body_iref2 = std::collections::BTreeMap::new();
    for p in &mut c.initial_conditions.positions {
        if !refs.contains(&p.segment) {
            continue;
        }
        body_iref2.insert(p.segment, p.iref2);
        if !own(p.iref2) && p.velocity.iter().any(|x| *x != 0.0) {
            p.velocity = [0.0; 3];
            note(
                &format!("G.2 segment {}", p.segment),
                "velocity",
                "0 0 0".into(),
                "the echo prints the velocity ATB set from a vehicle; the card's value is ignored",
                p.span,
            );
        }
    }
    c.initial_conditions
        .positions
        .retain(|p| refs.contains(&p.segment));
    for r in &mut c.initial_conditions.rotations {
        let iref2 = body_iref2
            .range(..=r.segment)
            .next_back()
            .map(|(_, v)| *v)
            .unwrap_or(0);
        if !own(iref2) && r.angular_velocity_deg.iter().any(|x| *x != 0.0) {
            r.angular_velocity_deg = [0.0; 3];
            note(
                &format!("G.3.a segment {}", r.segment),
                "angular velocity",
                "0 0 0".into(),
                "set by ATB from a vehicle; the card's value is ignored",
                r.span,
            );
        }
        if r.iypr.get(..3) == Some(&[1, 2, 3]) {
            for x in r.iypr.iter_mut().take(3) {
                *x = 0;
            }
        }
        if r.iypr.get(3) == Some(&ground) {
            if let Some(x) = r.iypr.get_mut(3) {
                *x = 0;
            }
        }
    }
    note(
        "G.3.a",
        "IYPR",
        "0 0 0 for the printed 1 2 3, 0 for the printed ground segment".into(),
        "ATB prints its defaults for blank fields",
        Span::default(),
    );
    for req in &mut c.time_history_requests {
        if !matches!(req.card.as_str(), "H.1" | "H.2" | "H.3") {
            continue;
        }
        req.points = (0..req.items.len())
            .map(|k| {
                points
                    .iter()
                    .find(|(card, j, _)| *card == req.card && *j == k)
                    .map(|p| p.2)
                    .unwrap_or([0.0; 3])
            })
            .collect();
        req.flags = vec![0; req.items.len()];
        let known = points.iter().filter(|p| p.0 == req.card).count();
        if known < req.items.len() {
            note(
                &req.card,
                "points",
                "0 0 0".into(),
                "the echo's summary does not print the points and no time history names them",
                req.span,
            );
        }
        note(
            &req.card,
            "NODPR",
            "0".into(),
            "not printed by the echo",
            req.span,
        );
    }
    if c.functions_end.is_none() {
        c.functions_end = Some(999);
    }
    if let Some((text, span)) = &extras.postprocessor {
        if !c.extra.iter().any(|e| e.card.starts_with("H.12")) {
            note(
                "H.12",
                "postprocessor controls (HIC/HSI point, CSI point, body)",
                "not written".into(),
                &format!("the echo prints them ({text}) but the H.12 card layout is not documented (FORMAT.md); add the card from the original deck"),
                *span,
            );
        }
    }
    (c, notes)
}

/// Why a regenerated deck differs from the real one in one value.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", content = "detail", rename_all = "snake_case")]
pub enum Why {
    /// Within half a unit of the echo's last printed decimal: the echo
    /// printed fewer digits than the deck has.
    EchoPrecision,
    /// The echo does not show the value; the side report names the default.
    Default(String),
    /// Neither: the regenerated deck is wrong here.
    Unexplained,
}

/// Each difference of [`crate::compare::regenerated_vs_deck`] with its
/// reason, from the echo's precision and the side report of [`writable`].
pub fn explain(diffs: &[crate::compare::Difference], defaults: &[Defaulted]) -> Vec<Why> {
    diffs
        .iter()
        .map(|d| {
            let (a, b) = (d.deck.parse::<f64>(), d.echo.parse::<f64>());
            if let (Ok(a), Ok(b)) = (a, b) {
                if d.tolerance > 0.0 && (a - b).abs() <= d.tolerance * (1.0 + 1e-6) + 1e-12 {
                    return Why::EchoPrecision;
                }
            }
            let field = d.field.to_ascii_lowercase();
            let hit = defaults.iter().find(|x| {
                let group = x.card.split_whitespace().next().unwrap_or("");
                let same_card = d.card == x.card
                    || d.card.starts_with(&format!("{} ", x.card))
                    || d.card.starts_with(group) && x.card == group;
                let words: Vec<String> = x
                    .field
                    .to_ascii_lowercase()
                    .split([',', ' '])
                    .filter(|w| w.len() > 2 && *w != "and")
                    // `points` names the field `item 2 point y`.
                    .map(|w| w.strip_suffix('s').unwrap_or(w).to_string())
                    .collect();
                same_card && words.iter().any(|w| field.contains(w.as_str()))
            });
            match hit {
                Some(x) => Why::Default(format!(
                    "{} {}: written {} ({})",
                    x.card, x.field, x.written, x.reason
                )),
                None => Why::Unexplained,
            }
        })
        .collect()
}

/// A deck written from an echo, the side report of its defaults, and the
/// proof that it reads back to the echo.
#[derive(Debug, Clone)]
pub struct Regenerated {
    pub text: String,
    pub cards: Cards,
    pub defaults: Vec<Defaulted>,
    /// The written deck read back and compared with the echo (it must show
    /// no difference).
    pub read_back: crate::compare::Comparison,
}

/// Write `echo`'s cards as a deck in `format` ([`writable`], then
/// [`crate::write`]) and read the text back to compare it with the echo.
pub fn regenerate(
    echo: &Cards,
    extras: &EchoExtras,
    format: crate::DeckFormat,
    name: &str,
) -> Result<Regenerated, crate::DeckError> {
    let (cards, defaults) = writable(echo, extras);
    let text = crate::write(&cards, format);
    let back = crate::read(text.as_bytes(), name)?;
    let read_back = crate::compare::deck_vs_echo(&back.cards, echo);
    Ok(Regenerated {
        text,
        cards: back.cards,
        defaults,
        read_back,
    })
}
