//! Whether an echo came from a deck: every card value of the deck against
//! the value the `.aou` echoes for it, within the echo's print precision
//! (half a unit in the last decimal each field is printed with), and by the
//! rules ATB applies between reading and echoing (G = 0 becomes |gravity|,
//! NPRT(36) is forced to 1, blank IYPR becomes 1 2 3 and the ground, the
//! G-card velocities the velocity rule overrides are computed, not echoed).
//!
//! The same comparison lists what a deck regenerated from an echo changed
//! against the real deck, so its reasons name the echo's precision and the
//! defaults.

use atb_model::{Cards, ForceFunction, FunctionPart, Span};
use serde::Serialize;

/// One value that differs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Difference {
    /// `B.2.a segment 1 LT`
    pub card: String,
    /// `weight`
    pub field: String,
    pub deck: String,
    pub echo: String,
    /// Half a unit in the echo's last printed decimal (0 for exact fields).
    pub tolerance: f64,
    pub deck_span: Span,
    pub echo_span: Span,
}

/// A value left out of the comparison, and why.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Skipped {
    pub card: String,
    pub field: String,
    pub reason: String,
}

/// The result: every difference, how many values agreed, what was skipped.
#[derive(Debug, Clone, PartialEq, Serialize, Default)]
pub struct Comparison {
    pub differences: Vec<Difference>,
    pub compared: usize,
    pub skipped: Vec<Skipped>,
}

struct Cmp {
    out: Comparison,
    /// Two decks (the second regenerated from an echo): every value that
    /// differs at all is listed, with the echo's precision as its
    /// tolerance, and ATB's blank-field rules apply to both sides.
    decks: bool,
}

fn num_text(x: f64) -> String {
    if x.is_nan() {
        "not printed".into()
    } else {
        format!("{x}")
    }
}

impl Cmp {
    fn num(&mut self, card: &str, field: &str, d: f64, e: f64, tol: f64, ds: Span, es: Span) {
        if e.is_nan() {
            self.skip(
                card,
                field,
                "not printed by the echo (overflowed its field)",
            );
            return;
        }
        if d.is_nan() {
            self.skip(card, field, "not given by the deck");
            return;
        }
        self.out.compared += 1;
        // Half a unit in the last printed place, and the float noise of
        // both sides.
        let noise = 1e-9 * d.abs().max(e.abs()) + 1e-12;
        let allowed = if self.decks { noise } else { tol + noise };
        if (d - e).abs() > allowed {
            self.out.differences.push(Difference {
                card: card.into(),
                field: field.into(),
                deck: num_text(d),
                echo: num_text(e),
                tolerance: tol,
                deck_span: ds,
                echo_span: es,
            });
        }
    }

    /// Two integer lists value by value (as far as both go); `field(k)`
    /// names value k (0-based).
    fn ints(
        &mut self,
        card: &str,
        field: impl Fn(usize) -> String,
        d: &[i64],
        e: &[i64],
        ds: Span,
        es: Span,
    ) {
        for (k, (x, y)) in d.iter().zip(e).enumerate() {
            self.int(card, &field(k), *x, *y, ds, es);
        }
    }

    fn int(&mut self, card: &str, field: &str, d: i64, e: i64, ds: Span, es: Span) {
        self.out.compared += 1;
        if d != e {
            self.out.differences.push(Difference {
                card: card.into(),
                field: field.into(),
                deck: d.to_string(),
                echo: e.to_string(),
                tolerance: 0.0,
                deck_span: ds,
                echo_span: es,
            });
        }
    }

    fn text(&mut self, card: &str, field: &str, d: &str, e: &str, ds: Span, es: Span) {
        self.out.compared += 1;
        if d.trim() != e.trim() {
            self.out.differences.push(Difference {
                card: card.into(),
                field: field.into(),
                deck: d.trim().into(),
                echo: e.trim().into(),
                tolerance: 0.0,
                deck_span: ds,
                echo_span: es,
            });
        }
    }

    fn v3(
        &mut self,
        card: &str,
        field: &str,
        d: [f64; 3],
        e: [f64; 3],
        tol: f64,
        ds: Span,
        es: Span,
    ) {
        for ((axis, x), y) in ["x", "y", "z"].iter().zip(d).zip(e) {
            self.num(card, &format!("{field} {axis}"), x, y, tol, ds, es);
        }
    }

    fn skip(&mut self, card: &str, field: &str, reason: &str) {
        self.out.skipped.push(Skipped {
            card: card.into(),
            field: field.into(),
            reason: reason.into(),
        });
    }

    /// An item one side has and the other has not.
    fn presence(&mut self, card: &str, in_deck: bool, span: Span) {
        self.out.compared += 1;
        let (d, e) = if in_deck {
            ("present", "absent")
        } else {
            ("absent", "present")
        };
        self.out.differences.push(Difference {
            card: card.into(),
            field: "card".into(),
            deck: d.into(),
            echo: e.into(),
            tolerance: 0.0,
            deck_span: if in_deck { span } else { Span::default() },
            echo_span: if in_deck { Span::default() } else { span },
        });
    }

    /// Match two lists by `key`; items only one side has are differences.
    fn pairs<'a, T, K: PartialEq>(
        &mut self,
        a: &'a [T],
        b: &'a [T],
        key: impl Fn(&T) -> K,
        name: impl Fn(&T) -> (String, Span),
    ) -> Vec<(&'a T, &'a T)> {
        let mut both = Vec::new();
        for p in pair_by(a, b, key) {
            match p {
                Pair::Both(x, y) => both.push((x, y)),
                Pair::OnlyA(x) => {
                    let (card, span) = name(x);
                    self.presence(&card, true, span);
                }
                Pair::OnlyB(y) => {
                    let (card, span) = name(y);
                    self.presence(&card, false, span);
                }
            }
        }
        both
    }

    fn count(&mut self, card: &str, d: usize, e: usize, ds: Span, es: Span) -> bool {
        self.int(card, "count", d as i64, e as i64, ds, es);
        d == e
    }
}

/// Items of two lists matched by a key (the n-th occurrence of a key with
/// the n-th), in the first list's order, then what only the second has.
enum Pair<'a, T> {
    Both(&'a T, &'a T),
    OnlyA(&'a T),
    OnlyB(&'a T),
}

fn pair_by<'a, T, K: PartialEq>(a: &'a [T], b: &'a [T], key: impl Fn(&T) -> K) -> Vec<Pair<'a, T>> {
    let keyed = |xs: &'a [T]| -> Vec<(K, usize, &'a T)> {
        let mut out: Vec<(K, usize, &'a T)> = Vec::new();
        for x in xs {
            let k = key(x);
            let n = out.iter().filter(|(j, _, _)| *j == k).count();
            out.push((k, n, x));
        }
        out
    };
    let (ka, kb) = (keyed(a), keyed(b));
    let mut used = vec![false; kb.len()];
    let mut out = Vec::new();
    for (k, n, x) in &ka {
        match kb.iter().position(|(j, m, _)| j == k && m == n) {
            Some(i) => {
                if let (Some(u), Some((_, _, y))) = (used.get_mut(i), kb.get(i)) {
                    *u = true;
                    out.push(Pair::Both(*x, *y));
                }
            }
            None => out.push(Pair::OnlyA(*x)),
        }
    }
    for ((_, _, y), u) in kb.iter().zip(&used) {
        if !u {
            out.push(Pair::OnlyB(*y));
        }
    }
    out
}

const F3: f64 = 5e-4;
const F2: f64 = 5e-3;
const F4: f64 = 5e-5;
const F5: f64 = 5e-6;
const F6: f64 = 5e-7;

/// Compare a deck's cards with an echo's.
pub fn deck_vs_echo(deck: &Cards, echo: &Cards) -> Comparison {
    run(
        Cmp {
            out: Comparison::default(),
            decks: false,
        },
        deck,
        echo,
    )
}

/// Compare a deck with one regenerated from its run's echo: every value
/// that differs is listed (a difference within its `tolerance` is the echo's
/// print precision; any other is a default of the side report, see
/// [`crate::echo::explain`]).
pub fn regenerated_vs_deck(deck: &Cards, regenerated: &Cards) -> Comparison {
    run(
        Cmp {
            out: Comparison::default(),
            decks: true,
        },
        deck,
        regenerated,
    )
}

/// Two runs' cards of the same kind (two echoes, or two decks): every
/// value that differs, items matched by meaning (segments and joints by
/// index, planes, ellipsoids and functions by number, contacts by their
/// plane or segment pair), with what only one side has.
pub fn cards(a: &Cards, b: &Cards) -> Comparison {
    run(
        Cmp {
            out: Comparison::default(),
            decks: true,
        },
        a,
        b,
    )
}

fn run(mut c: Cmp, deck: &Cards, echo: &Cards) -> Comparison {
    header(&mut c, deck, echo);
    bcards(&mut c, deck, echo);
    ccards(&mut c, deck, echo);
    dcards(&mut c, deck, echo);
    ecards(&mut c, deck, echo);
    fcards(&mut c, deck, echo);
    gcards(&mut c, deck, echo);
    hcards(&mut c, deck, echo);
    c.out
}

fn header(c: &mut Cmp, d: &Cards, e: &Cards) {
    let (dh, eh) = (&d.header, &e.header);
    c.text("A.1", "date", &dh.date, &eh.date, dh.span, eh.span);
    let lines = dh
        .description
        .iter()
        .zip(&eh.description)
        .zip(dh.description_spans.iter().zip(&eh.description_spans));
    for (k, ((a, b), (sa, sb))) in lines.enumerate() {
        c.text(
            "A.1",
            &format!("description line {}", k + 1),
            a,
            b,
            *sa,
            *sb,
        );
    }
    let (ds, es) = (dh.units_span, eh.units_span);
    c.text("A.3", "UNITL", &dh.units.length, &eh.units.length, ds, es);
    c.text("A.3", "UNITM", &dh.units.mass, &eh.units.mass, ds, es);
    c.text("A.3", "UNITT", &dh.units.time, &eh.units.time, ds, es);
    c.v3("A.3", "gravity", dh.gravity, eh.gravity, F4, ds, es);
    // G = 0 on the card means |gravity| (INPUT_ACARDS).
    let g = |h: &atb_model::Header| {
        if h.g == 0.0 {
            nalgebra_norm(h.gravity)
        } else {
            h.g
        }
    };
    let eg = if c.decks { g(eh) } else { eh.g };
    c.num("A.3", "G", g(dh), eg, F4, ds, es);
    let (ds, es) = (dh.integration_span, eh.integration_span);
    c.int("A.4", "NDINT", dh.ndint, eh.ndint, ds, es);
    c.int("A.4", "NSTEPS", dh.nsteps, eh.nsteps, ds, es);
    for (f, a, b) in [
        ("DT", dh.dt, eh.dt),
        ("H0", dh.h0, eh.h0),
        ("HMAX", dh.hmax, eh.hmax),
        ("HMIN", dh.hmin, eh.hmin),
    ] {
        c.num("A.4", f, a, b, F6, ds, es);
    }
    for k in 0..36 {
        let a = dh.nprt.get(k).copied().unwrap_or(0);
        let b = eh.nprt.get(k).copied().unwrap_or(0);
        // NPRT(36) is forced to 1.
        let (a, b) = if k == 35 {
            (1, if c.decks { 1 } else { b })
        } else {
            (a, b)
        };
        c.int(
            "A.5",
            &format!("NPRT({})", k + 1),
            a,
            b,
            dh.nprt_span,
            eh.nprt_span,
        );
    }
}

fn nalgebra_norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn bcards(c: &mut Cmp, d: &Cards, e: &Cards) {
    if let (Some(a), Some(b)) = (&d.subject, &e.subject) {
        c.text("B.1", "title", &a.title, &b.title, a.span, b.span);
        if c.decks {
            c.int("B.1", "NFBOD", a.nfbod, b.nfbod, a.span, b.span);
        }
    }
    {
        let name = |g: &atb_model::Segment| {
            (
                format!("B.2 segment {} {}", g.index, g.symbol.trim()),
                g.span,
            )
        };
        for (a, b) in c.pairs(&d.segments, &e.segments, |g| g.index, name) {
            let card = format!("B.2 segment {} {}", a.index, a.symbol.trim());
            c.text(&card, "symbol", &a.symbol, &b.symbol, a.span, b.span);
            c.num(&card, "weight", a.weight, b.weight, F3, a.span, b.span);
            c.v3(&card, "moments", a.moments, b.moments, F4, a.span, b.span);
            c.v3(
                &card,
                "semi-axes",
                a.semiaxes,
                b.semiaxes,
                F3,
                a.span,
                b.span,
            );
            c.v3(
                &card,
                "ellipsoid centre",
                a.center,
                b.center,
                F3,
                a.span,
                b.span,
            );
            c.v3(
                &card,
                "principal axes",
                a.principal_axes_deg,
                b.principal_axes_deg,
                F2,
                a.span,
                b.span,
            );
            if c.decks {
                c.int(&card, "LPMI", a.lpmi, b.lpmi, a.span, b.span);
            }
        }
    }
    {
        let name =
            |j: &atb_model::Joint| (format!("B.3 joint {} {}", j.index, j.symbol.trim()), j.span);
        for (a, b) in c.pairs(&d.joints, &e.joints, |j| j.index, name) {
            let card = format!("B.3 joint {} {}", a.index, a.symbol.trim());
            c.text(&card, "symbol", &a.symbol, &b.symbol, a.span, b.span);
            c.int(&card, "JNT", a.parent, b.parent, a.span, b.span);
            c.int(&card, "JTYPE", a.pin, b.pin, a.span, b.span);
            c.v3(
                &card,
                "location in JNT",
                a.location_parent,
                b.location_parent,
                F3,
                a.span,
                b.span,
            );
            c.v3(
                &card,
                "location in J+1",
                a.location_child,
                b.location_child,
                F3,
                a.span,
                b.span,
            );
            c.v3(
                &card,
                "axes in JNT",
                a.axes_parent.angles_deg,
                b.axes_parent.angles_deg,
                F2,
                a.span,
                b.span,
            );
            c.v3(
                &card,
                "axes in J+1",
                a.axes_child.angles_deg,
                b.axes_child.angles_deg,
                F2,
                a.span,
                b.span,
            );
            if let (Some(x), Some(y)) = (a.axes_parent.ids, b.axes_parent.ids) {
                for (u, w) in x.iter().zip(&y) {
                    c.int(&card, "rotation order", *u, *w, a.span, b.span);
                }
            }
            if c.decks {
                c.int(&card, "IEULER", a.ieuler, b.ieuler, a.span, b.span);
                c.num(
                    &card,
                    "unlock limit 1",
                    a.unlock[0],
                    b.unlock[0],
                    F3,
                    a.span,
                    b.span,
                );
                c.num(
                    &card,
                    "unlock limit 2",
                    a.unlock[1],
                    b.unlock[1],
                    F3,
                    a.span,
                    b.span,
                );
                c.v3(
                    &card,
                    "third axis set",
                    a.euler_axes_deg,
                    b.euler_axes_deg,
                    F2,
                    a.span,
                    b.span,
                );
            }
        }
    }
    for (a, b) in d.joint_springs.iter().zip(&e.joint_springs) {
        let card = format!("B.4 joint {} {}", a.joint, a.symbol.trim());
        for (w, x, y) in [
            ("flexural", &a.flexural, &b.flexural),
            ("torsional", &a.torsional, &b.torsional),
        ] {
            c.v3(
                &card,
                &format!("{w} coefficients"),
                x.coefficients,
                y.coefficients,
                F3,
                a.span,
                b.span,
            );
            c.num(
                &card,
                &format!("{w} energy dissipation"),
                x.energy_dissipation,
                y.energy_dissipation,
                F3,
                a.span,
                b.span,
            );
            c.num(
                &card,
                &format!("{w} stop"),
                x.stop_deg,
                y.stop_deg,
                F3,
                a.span,
                b.span,
            );
        }
    }
    for (a, b) in d.joint_viscous.iter().zip(&e.joint_viscous) {
        let card = format!("B.5 joint {} {}", a.joint, a.symbol.trim());
        for (f, x, y, t) in [
            ("viscous coefficient", a.viscous, b.viscous, F3),
            (
                "Coulomb friction",
                a.coulomb_friction,
                b.coulomb_friction,
                F2,
            ),
            (
                "full-friction velocity",
                a.full_friction_velocity,
                b.full_friction_velocity,
                F2,
            ),
            (
                "max locked torque",
                a.max_locked_torque,
                b.max_locked_torque,
                F2,
            ),
            (
                "min unlocked torque",
                a.min_unlocked_torque,
                b.min_unlocked_torque,
                F2,
            ),
            (
                "min unlocked velocity",
                a.min_unlocked_velocity,
                b.min_unlocked_velocity,
                F2,
            ),
            (
                "impulse restitution",
                a.impulse_restitution,
                b.impulse_restitution,
                F3,
            ),
        ] {
            c.num(&card, f, x, y, t, a.span, b.span);
        }
    }
    for (a, b) in d.convergence_inputs.iter().zip(&e.convergence_inputs) {
        let card = format!("B.6 segment {} {}", a.segment, a.symbol.trim());
        for (k, (x, y)) in a.values.iter().zip(&b.values).enumerate() {
            c.v3(
                &card,
                &format!("test {}", k + 1),
                *x,
                *y,
                F3,
                a.span,
                b.span,
            );
        }
    }
}

fn ccards(c: &mut Cmp, d: &Cards, e: &Cards) {
    if !c.count(
        "C vehicle groups",
        d.vehicles.len(),
        e.vehicles.len(),
        Span::default(),
        Span::default(),
    ) {
        return;
    }
    for (k, (a, b)) in d.vehicles.iter().zip(&e.vehicles).enumerate() {
        let card = format!("C vehicle {}", k + 1);
        c.text(&card, "title (C.1)", &a.title, &b.title, a.span, b.span);
        let (p, q) = (&a.params, &b.params);
        let (ds, es) = (p.span, q.span);
        let spline = p.natab < 0;
        for (f, x, y) in [
            ("yaw", p.yaw, q.yaw),
            ("pitch", p.pitch, q.pitch),
            ("roll", p.roll, q.roll),
            ("VIPS", p.vips, q.vips),
            ("VTIME", p.vtime, q.vtime),
        ] {
            c.num(&card, f, x, y, F3, ds, es);
        }
        c.v3(&card, "X0", p.x0, q.x0, F3, ds, es);
        c.int(&card, "NATAB", p.natab, q.natab, ds, es);
        c.num(&card, "AT0", p.at0, q.at0, F5, ds, es);
        c.num(&card, "ADT", p.adt, q.adt, F5, ds, es);
        c.int(&card, "I1", p.i1, q.i1, ds, es);
        c.int(&card, "I3", p.i3, q.i3, ds, es);
        c.int(&card, "MSEG", p.mseg, q.mseg, ds, es);
        if p.natab > 0 {
            let n = p.natab as usize;
            let echoed: Vec<_> = b.pulse.iter().take(n).collect();
            if c.count(
                &format!("{card} C.3 values"),
                a.pulse.len(),
                echoed.len(),
                ds,
                es,
            ) {
                for (k, (x, y)) in a.pulse.iter().zip(echoed).enumerate() {
                    c.num(
                        &card,
                        &format!("C.3 value {}", k + 1),
                        x.acc_g,
                        y.acc_g,
                        F2,
                        x.span,
                        y.span,
                    );
                }
            }
        }
        if spline {
            match (&a.spline, &b.spline) {
                (Some(x), Some(y)) => {
                    let (ds, es) = (x.span, y.span);
                    c.int(&card, "LTYPE", x.ltype, y.ltype, ds, es);
                    c.int(&card, "LFIT", x.lfit, y.lfit, ds, es);
                    c.int(&card, "NPTS", x.npts, y.npts, ds, es);
                    if x.ltype >= 2 {
                        c.v3(
                            &card,
                            "initial position",
                            x.initial_position,
                            y.initial_position,
                            F3,
                            ds,
                            es,
                        );
                        c.v3(
                            &card,
                            "initial angles",
                            x.initial_angles_deg,
                            y.initial_angles_deg,
                            F3,
                            ds,
                            es,
                        );
                    }
                    if x.ltype >= 3 {
                        c.v3(
                            &card,
                            "initial velocity",
                            x.initial_velocity,
                            y.initial_velocity,
                            F2,
                            ds,
                            es,
                        );
                        c.v3(
                            &card,
                            "initial angular velocity",
                            x.initial_angular_velocity_deg,
                            y.initial_angular_velocity_deg,
                            F2,
                            ds,
                            es,
                        );
                    }
                    if c.count(
                        &format!("{card} data points"),
                        x.points.len(),
                        y.points.len(),
                        ds,
                        es,
                    ) {
                        for (k, (u, w)) in x.points.iter().zip(&y.points).enumerate() {
                            c.num(
                                &card,
                                &format!("point {} time", k + 1),
                                u.time,
                                w.time,
                                F5,
                                u.span,
                                w.span,
                            );
                            c.v3(
                                &card,
                                &format!("point {} linear", k + 1),
                                u.linear_decel_g,
                                w.linear_decel_g,
                                F3,
                                u.span,
                                w.span,
                            );
                            c.v3(
                                &card,
                                &format!("point {} angular", k + 1),
                                u.angular_acc_deg,
                                w.angular_acc_deg,
                                F3,
                                u.span,
                                w.span,
                            );
                        }
                    }
                }
                (Some(_), None) => c.skip(
                    &card,
                    "C.2.b/C.4",
                    "the echo prints no spline block for this vehicle",
                ),
                _ => {}
            }
        }
    }
}

fn dcards(c: &mut Cmp, d: &Cards, e: &Cards) {
    if let (Some(a), Some(b)) = (&d.contact_counts, &e.contact_counts) {
        let v = |x: &atb_model::d::ContactCounts| {
            [
                x.npl, x.nblt, x.nbag, x.nelp, x.nq, x.nsd, x.nhrnss, x.nwindf, x.njntfold,
                x.nforce, x.nwater, x.nextcd,
            ]
        };
        let names = [
            "NPL", "NBLT", "NBAG", "NELP", "NQ", "NSD", "NHRNSS", "NWINDF", "NJNTFOLD", "NFORCE",
            "NWATER", "NEXTCD",
        ];
        for ((name, x), y) in names.iter().zip(v(a)).zip(v(b)) {
            c.int("D.1", name, x, y, a.span, b.span);
        }
    }
    {
        let name =
            |p: &atb_model::Plane| (format!("D.2 plane {} {}", p.number, p.name.trim()), p.span);
        for (a, b) in c.pairs(&d.planes, &e.planes, |p| p.number, name) {
            let card = format!("D.2 plane {}", a.number);
            c.int(&card, "number", a.number, b.number, a.span, b.span);
            c.text(&card, "title", &a.name, &b.name, a.span, b.span);
            let points = a
                .points
                .iter()
                .zip(&b.points)
                .zip(a.point_spans.iter().zip(&b.point_spans));
            for (k, ((x, y), (sx, sy))) in points.enumerate() {
                c.v3(&card, &format!("P{}", k + 1), *x, *y, F4, *sx, *sy);
            }
        }
    }
    {
        let name =
            |x: &atb_model::d::AdditionalEllipsoid| (format!("D.5 ellipsoid {}", x.number), x.span);
        for (a, b) in c.pairs(&d.ellipsoids, &e.ellipsoids, |x| x.number, name) {
            let card = format!("D.5 ellipsoid {}", a.number);
            c.int(&card, "number", a.number, b.number, a.span, b.span);
            c.v3(
                &card,
                "semi-axes",
                a.semiaxes,
                b.semiaxes,
                F3,
                a.span,
                b.span,
            );
            c.v3(&card, "offset", a.offset, b.offset, F3, a.span, b.span);
            c.v3(
                &card,
                "rotation",
                a.rotation_deg,
                b.rotation_deg,
                F3,
                a.span,
                b.span,
            );
            c.v3(&card, "powers", a.powers, b.powers, 0.5, a.span, b.span);
        }
    }
    if let (Some(a), Some(b)) = (&d.symmetry, &e.symmetry) {
        if c.count("D.7 NSYM", a.nsym.len(), b.nsym.len(), a.span, b.span) {
            c.ints(
                "D.7",
                |k| format!("NSYM({})", k + 1),
                &a.nsym,
                &b.nsym,
                a.span,
                b.span,
            );
        }
    }
    if c.count(
        "D.8 spring-dampers",
        d.spring_dampers.len(),
        e.spring_dampers.len(),
        Span::default(),
        Span::default(),
    ) {
        for (a, b) in d.spring_dampers.iter().zip(&e.spring_dampers) {
            let card = format!("D.8 spring-damper {}", b.number);
            c.int(&card, "segment M", a.segment_m, b.segment_m, a.span, b.span);
            c.int(&card, "segment N", a.segment_n, b.segment_n, a.span, b.span);
            c.v3(
                &card,
                "point in M",
                a.point_m,
                b.point_m,
                F2,
                a.span,
                b.span,
            );
            c.v3(
                &card,
                "point in N",
                a.point_n,
                b.point_n,
                F2,
                a.span,
                b.span,
            );
            c.num(&card, "D0", a.d0, b.d0, F2, a.span, b.span);
            c.num(&card, "A1", a.spring[0], b.spring[0], F3, a.span, b.span);
            c.num(&card, "A2", a.spring[1], b.spring[1], F3, a.span, b.span);
            c.num(&card, "B1", a.damping[0], b.damping[0], F3, a.span, b.span);
            c.num(&card, "B2", a.damping[1], b.damping[1], F3, a.span, b.span);
        }
    }
    if e.applied_forces.is_empty() && !d.applied_forces.is_empty() {
        c.skip(
            "D.9",
            "applied forces",
            "the echo's applied-force table was not read field by field",
        );
    } else {
        for (a, b) in d.applied_forces.iter().zip(&e.applied_forces) {
            c.int("D.9", "segment", a.segment, b.segment, a.span, b.span);
            c.int("D.9", "function", a.function, b.function, a.span, b.span);
        }
    }
}

fn function_parts(f: &ForceFunction) -> Vec<&FunctionPart> {
    f.parts.iter().collect()
}

fn ecards(c: &mut Cmp, d: &Cards, e: &Cards) {
    let name = |f: &ForceFunction| (format!("E function {} {:?}", f.number, f.title), f.span);
    for (a, b) in c.pairs(&d.functions, &e.functions, |f| f.number, name) {
        let card = format!("E function {}", a.number);
        c.int(&card, "number", a.number, b.number, a.span, b.span);
        // The echo prints the 20-character title.
        let title: String = a.title.chars().take(20).collect();
        c.text(&card, "title", &title, &b.title, a.span, b.span);
        for (k, (x, y)) in a.d.iter().zip(&b.d).enumerate() {
            c.num(&card, &format!("D{k}"), *x, *y, F4, a.d_span, b.d_span);
        }
        let (pa, pb) = (function_parts(a), function_parts(b));
        if !c.count(
            &format!("{card} parts"),
            pa.len(),
            pb.len(),
            a.d_span,
            b.d_span,
        ) {
            continue;
        }
        for (k, (x, y)) in pa.iter().zip(pb).enumerate() {
            match (x, y) {
                (
                    FunctionPart::Constant { value: u, span: su },
                    FunctionPart::Constant { value: w, span: sw },
                ) => c.num(&card, "constant", *u, *w, F6, *su, *sw),
                (
                    FunctionPart::Polynomial {
                        coefficients: u,
                        span: su,
                    },
                    FunctionPart::Polynomial {
                        coefficients: w,
                        span: sw,
                    },
                ) => {
                    for (j, (x, y)) in u.iter().zip(w).enumerate() {
                        c.num(&card, &format!("part {} A{j}", k + 1), *x, *y, F6, *su, *sw);
                    }
                }
                (
                    FunctionPart::Table {
                        points: u,
                        spans: su,
                        span: s0,
                    },
                    FunctionPart::Table {
                        points: w,
                        spans: sw,
                        span: t0,
                    },
                ) => {
                    if c.count(
                        &format!("{card} part {} points", k + 1),
                        u.len(),
                        w.len(),
                        *s0,
                        *t0,
                    ) {
                        for (j, (p, q)) in u.iter().zip(w).enumerate() {
                            let ds = su.get(j).copied().unwrap_or(*s0);
                            let es = sw.get(j).copied().unwrap_or(*t0);
                            c.num(
                                &card,
                                &format!("part {} D({})", k + 1, j + 1),
                                p[0],
                                q[0],
                                F6,
                                ds,
                                es,
                            );
                            c.num(
                                &card,
                                &format!("part {} F({})", k + 1, j + 1),
                                p[1],
                                q[1],
                                F4,
                                ds,
                                es,
                            );
                        }
                    }
                }
                _ => c.int(
                    &card,
                    &format!("part {} kind", k + 1),
                    0,
                    1,
                    a.d_span,
                    b.d_span,
                ),
            }
        }
    }
}

fn fcards(c: &mut Cmp, d: &Cards, e: &Cards) {
    {
        let key = |p: &atb_model::PlaneContact| (p.plane, p.contact_segment, p.ellipsoid.abs());
        let name = |p: &atb_model::PlaneContact| {
            (
                format!(
                    "F.1.b plane {} vs segment {} (ellipsoid {})",
                    p.plane, p.contact_segment, p.ellipsoid
                ),
                p.span,
            )
        };
        for (a, b) in c.pairs(&d.plane_contacts, &e.plane_contacts, key, name) {
            let card = format!("F.1.b plane {} vs segment {}", a.plane, a.contact_segment);
            c.int(&card, "plane", a.plane, b.plane, a.span, b.span);
            c.int(
                &card,
                "plane's segment",
                a.attached_segment,
                b.attached_segment,
                a.span,
                b.span,
            );
            c.int(
                &card,
                "contacting segment",
                a.contact_segment,
                b.contact_segment,
                a.span,
                b.span,
            );
            c.int(&card, "ellipsoid", a.ellipsoid, b.ellipsoid, a.span, b.span);
            c.ints(
                &card,
                |j| format!("function slot {}", j + 1),
                &a.functions,
                &b.functions,
                a.span,
                b.span,
            );
            c.int(&card, "NX", a.option, b.option, a.span, b.span);
            // Any NOUT other than 1 means no time history.
            c.int(
                &card,
                "NOUT",
                i64::from(a.output == 1),
                i64::from(b.output == 1),
                a.span,
                b.span,
            );
        }
    }
    {
        let key = |p: &atb_model::SegmentContact| {
            (
                p.segment,
                p.contact_segment,
                p.ellipsoid.abs(),
                p.other_ellipsoid.abs(),
            )
        };
        let name = |p: &atb_model::SegmentContact| {
            (
                format!(
                    "F.3.b segment {} vs segment {}",
                    p.segment, p.contact_segment
                ),
                p.span,
            )
        };
        for (a, b) in c.pairs(&d.segment_contacts, &e.segment_contacts, key, name) {
            let card = format!(
                "F.3.b segment {} vs segment {}",
                a.segment, a.contact_segment
            );
            c.int(&card, "segment", a.segment, b.segment, a.span, b.span);
            c.int(&card, "ellipsoid", a.ellipsoid, b.ellipsoid, a.span, b.span);
            c.int(
                &card,
                "other segment",
                a.contact_segment,
                b.contact_segment,
                a.span,
                b.span,
            );
            c.int(
                &card,
                "other ellipsoid",
                a.other_ellipsoid,
                b.other_ellipsoid,
                a.span,
                b.span,
            );
            c.ints(
                &card,
                |j| format!("function slot {}", j + 1),
                &a.functions,
                &b.functions,
                a.span,
                b.span,
            );
            c.int(
                &card,
                "NOUT",
                i64::from(a.output == 1),
                i64::from(b.output == 1),
                a.span,
                b.span,
            );
        }
    }
    if c.decks {
        c.ints(
            "F.4.a",
            |k| format!("count for joint {}", k + 1),
            &d.f4_counts,
            &e.f4_counts,
            Span::default(),
            Span::default(),
        );
    } else if !d.f4_counts.is_empty() && e.f4_counts.is_empty() {
        c.skip("F.4.a", "counts", "the echo does not print the F.4 cards");
    }
    if let (Some(a), Some(b)) = (&d.harness, &e.harness) {
        c.count("F.8 belts", a.belts.len(), b.belts.len(), a.span, b.span);
        for (x, y) in a.belts.iter().zip(&b.belts) {
            let card = format!("F.8 harness {} belt {}", x.harness, x.belt);
            c.ints(
                &card,
                |j| format!("function {}", j + 1),
                &x.functions,
                &y.functions,
                x.span,
                y.span,
            );
            c.num(
                &card,
                "reference slack",
                x.reference_slack,
                y.reference_slack,
                F3,
                x.span,
                y.span,
            );
            if c.count(
                &format!("{card} points"),
                x.points.len(),
                y.points.len(),
                x.span,
                y.span,
            ) {
                for (k, (u, w)) in x.points.iter().zip(&y.points).enumerate() {
                    // K KS KE (NT computed by ATB) NPD NDR, functions.
                    for j in [1usize, 2, 4, 5, 6, 7, 8, 9, 10] {
                        c.int(
                            &card,
                            &format!("point {} field {j}", k + 1),
                            u.get(j).copied().unwrap_or(0),
                            w.get(j).copied().unwrap_or(0),
                            x.span,
                            y.span,
                        );
                    }
                }
                for (k, (u, w)) in x.references.iter().zip(&y.references).enumerate() {
                    let g = |v: &Vec<f64>, j: usize| v.get(j).copied().unwrap_or(0.0);
                    c.v3(
                        &card,
                        &format!("point {} base reference", k + 1),
                        [g(u, 1), g(u, 2), g(u, 3)],
                        [g(w, 1), g(w, 2), g(w, 3)],
                        F3,
                        x.span,
                        y.span,
                    );
                    c.v3(
                        &card,
                        &format!("point {} preferred direction", k + 1),
                        [g(u, 10), g(u, 11), g(u, 12)],
                        [g(w, 10), g(w, 11), g(w, 12)],
                        F3,
                        x.span,
                        y.span,
                    );
                }
                c.skip(
                    &card,
                    "offsets",
                    "the echo prints the offset ATB computes, not the card's",
                );
            }
        }
    }
}

/// Whether the G-card velocities of a body are the card's own (I3 = 1, or
/// I3 = 2 with IREF2 = 0) or set by ATB from a vehicle (FORMAT.md §1.8.3).
fn own_velocity(i3: Option<i64>, iref2: i64) -> bool {
    matches!(i3, Some(1)) || (matches!(i3, Some(2)) && iref2 == 0)
}

fn gcards(c: &mut Cmp, d: &Cards, e: &Cards) {
    let (a, b) = (&d.initial_conditions, &e.initial_conditions);
    let (ds, es) = (a.span.unwrap_or_default(), b.span.unwrap_or_default());
    c.int("G.1", "I1", a.i1.unwrap_or(0), b.i1.unwrap_or(0), ds, es);
    c.int("G.1", "I3", a.i3.unwrap_or(0), b.i3.unwrap_or(0), ds, es);
    let ground = e.vehicle_segments.ground;
    let vehicle_body: Vec<i64> = e
        .vehicle_segments
        .vehicles
        .iter()
        .filter(|v| v.body_segment)
        .map(|v| v.segment)
        .collect();
    for p in &a.positions {
        let card = format!("G.2 segment {} {}", p.segment, p.symbol.trim());
        let Some(q) = b.positions.iter().find(|q| q.segment == p.segment) else {
            c.int(&card, "row in the echo", 1, 0, p.span, es);
            continue;
        };
        c.v3(
            &card, "position", p.position, q.position, F5, p.span, q.span,
        );
        if own_velocity(a.i3, p.iref2) && !vehicle_body.contains(&p.segment) {
            c.v3(
                &card, "velocity", p.velocity, q.velocity, F5, p.span, q.span,
            );
        } else {
            c.skip(
                &card,
                "velocity",
                "set by ATB from a vehicle under G.1 I3 (the card's value is ignored)",
            );
        }
        c.int(&card, "IREF2", p.iref2, q.iref2, p.span, q.span);
        c.int(&card, "IREF4", p.iref4, q.iref4, p.span, q.span);
    }
    for r in &a.rotations {
        let card = format!("G.3.a segment {} {}", r.segment, r.symbol.trim());
        let Some(q) = b.rotations.iter().find(|q| q.segment == r.segment) else {
            c.int(&card, "row in the echo", 1, 0, r.span, es);
            continue;
        };
        if !r.projection.is_empty() || vehicle_body.contains(&r.segment) {
            c.skip(
                &card,
                "angles",
                "computed by ATB (G.3.b, or a vehicle's C cards)",
            );
        } else {
            c.v3(
                &card,
                "yaw pitch roll",
                r.angles_deg,
                q.angles_deg,
                F5,
                r.span,
                q.span,
            );
        }
        // The body's velocity rule applies to its reference segment's IREF2.
        let body_ref = a
            .positions
            .iter()
            .filter(|p| p.segment <= r.segment)
            .max_by_key(|p| p.segment)
            .map(|p| p.iref2)
            .unwrap_or(0);
        if own_velocity(a.i3, body_ref) {
            c.v3(
                &card,
                "angular velocity",
                r.angular_velocity_deg,
                q.angular_velocity_deg,
                F5,
                r.span,
                q.span,
            );
        } else {
            c.skip(
                &card,
                "angular velocity",
                "set by ATB from a vehicle under G.1 I3",
            );
        }
        // Blank IYPR(1:3) becomes 1 2 3, IYPR(4) = 0 the ground.
        let rule = |iypr: &[i64]| {
            let mut order: Vec<i64> = iypr.iter().take(3).copied().collect();
            if order.first().copied().unwrap_or(0) == 0 {
                order = vec![1, 2, 3];
            }
            let reference = match iypr.get(3).copied().unwrap_or(0) {
                0 => ground,
                x => x,
            };
            order.push(reference);
            order
        };
        let (x, y) = (
            rule(&r.iypr),
            if c.decks {
                rule(&q.iypr)
            } else {
                q.iypr.clone()
            },
        );
        for k in 0..4 {
            c.int(
                &card,
                &format!("IYPR({})", k + 1),
                x.get(k).copied().unwrap_or(0),
                y.get(k).copied().unwrap_or(0),
                r.span,
                q.span,
            );
        }
    }
}

fn hcards(c: &mut Cmp, d: &Cards, e: &Cards) {
    for a in &d.time_history_requests {
        let card = a.card.clone();
        let echo: Vec<_> = e
            .time_history_requests
            .iter()
            .filter(|r| r.card == a.card)
            .collect();
        let Some(b) = echo.first() else {
            if a.count > 0 {
                c.int(&card, "requests", a.count, 0, a.span, Span::default());
            }
            continue;
        };
        c.int(&card, "KSG", a.count, b.count, a.span, b.span);
        if a.items.len() == b.items.len() {
            c.ints(
                &card,
                |k| format!("item {}", k + 1),
                &a.items,
                &b.items,
                a.span,
                b.span,
            );
        }
        if a.references.len() == b.references.len() {
            c.ints(
                &card,
                |k| format!("reference {}", k + 1),
                &a.references,
                &b.references,
                a.span,
                b.span,
            );
        }
        if c.decks && a.flags.len() == b.flags.len() {
            c.ints(
                &card,
                |k| format!("item {} NODPR", k + 1),
                &a.flags,
                &b.flags,
                a.span,
                b.span,
            );
        }
        if c.decks && a.points.len() == b.points.len() {
            for (k, (x, y)) in a.points.iter().zip(&b.points).enumerate() {
                c.v3(
                    &card,
                    &format!("item {} point", k + 1),
                    *x,
                    *y,
                    F3,
                    a.span,
                    b.span,
                );
            }
        } else if !a.points.is_empty() {
            c.skip(
                &card,
                "points",
                "the echo's summary does not print the points",
            );
        }
    }
}
