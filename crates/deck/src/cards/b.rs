//! Cards B (routines INPUT_BCARDS, INPUT_JOINTS): the model's counts and
//! title (B.1), one segment card each (B.2, and B.2.b with its principal
//! axes when LPMI = 1), two joint cards each (B.3), the joints' spring
//! (B.4) and viscous (B.5) characteristics, and each segment's integration
//! convergence tests (B.6).

use atb_model::b::{ConvergenceInput, JointSpring, JointViscous, SpringCoefficients, SubjectCard};
use atb_model::{Cards, Joint, JointAxes, Segment};

use super::{at, f3, i, r, rs, s, span0, take_by_label, write_extra, Result};
use crate::sink::Sink;
use crate::source::Source;

const B2: &str = "A4, 2X, 10F6.0, I4";
const B2B: &str = "12X, 3F6.0";
const B3A: &str = "A4, 2X, 2I4, 6F6.0, I4, 2F6.0";
const B3B: &str = "14X, 9F6.0, 6I2";
/// B.4: flexural then torsional linear, quadratic, cubic coefficient,
/// energy dissipation and stop (the layout of the sled deck).
const B4: &str = "2(4F6.0, F12.0)";
/// B.5: the seven viscous and lock values (the sled deck leaves columns
/// 31–48 blank between the fifth and the sixth).
const B5: &str = "5F6.0, 18X, 2F6.0";
const B6: &str = "12F6.0";

pub fn read(src: &mut dyn Source, cards: &mut Cards) -> Result<()> {
    src.skip_comments();
    let b1 = src.read("B.1", "2I6, 8X, A20, I5", 4)?;
    let nseg = at(&b1, 0).i().max(0) as usize;
    let njnt = at(&b1, 1).i().max(0) as usize;
    cards.subject = Some(SubjectCard {
        title: at(&b1, 2).s().trim().to_string(),
        segment_count: at(&b1, 0).i(),
        joint_count: at(&b1, 1).i(),
        nfbod: at(&b1, 3).i(),
        span: span0(&b1),
    });
    for k in 0..nseg {
        let v = src.read("B.2.a", B2, 12)?;
        let lpmi = at(&v, 11).i();
        let axes = if lpmi == 1 {
            f3(&src.read("B.2.b", B2B, 3)?, 0)
        } else {
            [0.0; 3]
        };
        let phi = f3(&v, 2);
        let bd = [f3(&v, 5), f3(&v, 8)];
        cards.segments.push(Segment {
            index: k as i64 + 1,
            symbol: at(&v, 0).s().trim().to_string(),
            weight: at(&v, 1).f(),
            moments: phi,
            semiaxes: bd[0],
            center: bd[1],
            principal_axes_deg: axes,
            not_printed: Vec::new(),
            lpmi,
            span: span0(&v),
        });
    }
    src.skip_comments();
    for k in 0..njnt {
        let a = src.read("B.3.a", B3A, 12)?;
        let b = src.read("B.3.b", B3B, 15)?;
        let ids = |o: usize| [at(&b, 9 + o).i(), at(&b, 10 + o).i(), at(&b, 11 + o).i()];
        let some = |x: [i64; 3]| (x != [0; 3]).then_some(x);
        cards.joints.push(Joint {
            index: k as i64 + 1,
            symbol: at(&a, 0).s().trim().to_string(),
            parent: at(&a, 1).i(),
            child: k as i64 + 2,
            pin: at(&a, 2).i(),
            location_parent: f3(&a, 3),
            location_child: f3(&a, 6),
            axes_parent: JointAxes {
                ids: some(ids(0)),
                angles_deg: f3(&b, 0),
            },
            axes_child: JointAxes {
                ids: some(ids(3)),
                angles_deg: f3(&b, 3),
            },
            ieuler: at(&a, 9).i(),
            unlock: [at(&a, 10).f(), at(&a, 11).f()],
            euler_axes_deg: f3(&b, 6),
            span: span0(&a),
        });
    }
    let symbol = |cards: &Cards, j: usize| {
        cards
            .joints
            .get(j)
            .map(|x| x.symbol.clone())
            .unwrap_or_default()
    };
    for j in 0..njnt {
        let v = src.read("B.4.a", B4, 10)?;
        let c = |o: usize| SpringCoefficients {
            coefficients: f3(&v, o),
            energy_dissipation: at(&v, o + 3).f(),
            stop_deg: at(&v, o + 4).f(),
        };
        cards.joint_springs.push(JointSpring {
            joint: j as i64 + 1,
            symbol: symbol(cards, j),
            flexural: c(0),
            torsional: c(5),
            span: span0(&v),
        });
        // Euler joints carry more cards (B.4.b), read by their labels.
        take_by_label(src, "B.4.b", &format!("B.4 joint {}", j + 1), cards)?;
    }
    for j in 0..njnt {
        let v = src.read("B.5.a", B5, 7)?;
        cards.joint_viscous.push(JointViscous {
            joint: j as i64 + 1,
            symbol: symbol(cards, j),
            viscous: at(&v, 0).f(),
            coulomb_friction: at(&v, 1).f(),
            full_friction_velocity: at(&v, 2).f(),
            max_locked_torque: at(&v, 3).f(),
            min_unlocked_torque: at(&v, 4).f(),
            min_unlocked_velocity: at(&v, 5).f(),
            impulse_restitution: at(&v, 6).f(),
            span: span0(&v),
        });
        let after = format!("B.5 joint {}", j + 1);
        take_by_label(src, "B.5.b", &after, cards)?;
        take_by_label(src, "B.5.c", &after, cards)?;
    }
    src.skip_comments();
    for k in 0..nseg {
        let v = src.read("B.6", B6, 12)?;
        cards.convergence_inputs.push(ConvergenceInput {
            segment: k as i64 + 1,
            symbol: cards
                .segments
                .get(k)
                .map(|x| x.symbol.clone())
                .unwrap_or_default(),
            values: [f3(&v, 0), f3(&v, 3), f3(&v, 6), f3(&v, 9)],
            span: span0(&v),
        });
    }
    Ok(())
}

pub fn write(sink: &mut dyn Sink, cards: &Cards) {
    let b1 = cards.subject.clone().unwrap_or(SubjectCard {
        title: String::new(),
        segment_count: cards.segments.len() as i64,
        joint_count: cards.joints.len() as i64,
        nfbod: 0,
        span: Default::default(),
    });
    sink.write(
        "B.1",
        "2I6, 8X, A20, I5",
        &[
            i(cards.segments.len() as i64),
            i(cards.joints.len() as i64),
            s(&b1.title),
            i(b1.nfbod),
        ],
    );
    for g in &cards.segments {
        let lpmi = if g.lpmi == 1 || g.principal_axes_deg.iter().any(|a| *a != 0.0) {
            1
        } else {
            0
        };
        let mut v = vec![s(&format!("{:<4}", g.symbol)), r(g.weight)];
        v.extend(rs(&g.moments));
        v.extend(rs(&g.semiaxes));
        v.extend(rs(&g.center));
        v.push(i(lpmi));
        sink.write("B.2.a", B2, &v);
        if lpmi == 1 {
            sink.write("B.2.b", B2B, &rs(&g.principal_axes_deg));
        }
    }
    for j in &cards.joints {
        let mut a = vec![s(&format!("{:<4}", j.symbol)), i(j.parent), i(j.pin)];
        a.extend(rs(&j.location_parent));
        a.extend(rs(&j.location_child));
        a.push(i(j.ieuler));
        a.extend(rs(&j.unlock));
        sink.write("B.3.a", B3A, &a);
        let mut b = rs(&j.axes_parent.angles_deg);
        b.extend(rs(&j.axes_child.angles_deg));
        b.extend(rs(&j.euler_axes_deg));
        for ids in [j.axes_parent.ids, j.axes_child.ids] {
            b.extend(ids.unwrap_or([0; 3]).iter().map(|x| i(*x)));
        }
        sink.write("B.3.b", B3B, &b);
    }
    for k in &cards.joint_springs {
        let mut v = Vec::new();
        for c in [&k.flexural, &k.torsional] {
            v.extend(rs(&c.coefficients));
            v.push(r(c.energy_dissipation));
            v.push(r(c.stop_deg));
        }
        sink.write("B.4.a", B4, &v);
        write_extra(sink, cards, &format!("B.4 joint {}", k.joint));
    }
    for k in &cards.joint_viscous {
        sink.write(
            "B.5.a",
            B5,
            &rs(&[
                k.viscous,
                k.coulomb_friction,
                k.full_friction_velocity,
                k.max_locked_torque,
                k.min_unlocked_torque,
                k.min_unlocked_velocity,
                k.impulse_restitution,
            ]),
        );
        write_extra(sink, cards, &format!("B.5 joint {}", k.joint));
    }
    for c in &cards.convergence_inputs {
        let v: Vec<f64> = c.values.iter().flatten().copied().collect();
        sink.write("B.6", B6, &rs(&v));
    }
}
