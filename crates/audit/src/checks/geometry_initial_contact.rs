//! `geometry.initial_contact`: how the run starts — every contact already
//! deflected at t = 0, or open by less than `initial_gap_in` (0.05 in), and
//! whether the subject starts in equilibrium.
//!
//! The first printed row of a contact's time history says it exactly; where
//! nothing is printed we compute ATB's deflection C = √(nᵀMn) − n·(c − P1)
//! from the initial geometry (the plane in its frame, the ellipsoid placed by
//! the G cards). A model that starts with a foot pushed into the floor while
//! the other hangs above it begins with a drop onto one foot: the first
//! milliseconds are a transient of the modeller's making, not of the accident,
//! and a peak inside them is an artefact. The subject is not in equilibrium
//! when a contact that bears load at t = 0 sheds or gains more than half of
//! it by the next printed row, or, without a printed history, when its initial
//! force exceeds twice the subject's weight.

use atb_aou::frames::{place_ellipsoid, place_plane, plane_gap, InitialFrames, PlacedEllipsoid};
use atb_aou::AouFile;

use super::printed_plane_contact;
use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Finding, Item, Status};

/// One contact's state at t = 0.
struct Start {
    label: String,
    segment: i64,
    seg_name: String,
    plane_name: String,
    /// Initial deflection (positive: inside), file length units.
    deflection: f64,
    /// From the printed first row (true) or from the geometry.
    printed: bool,
    /// Force at t = 0 and at the next printed row (time), when printed;
    /// F1(C) when computed.
    force0: Option<f64>,
    next: Option<(f64, f64)>,
    /// First printed time the contact carries force.
    closes_at: Option<f64>,
    evidence: Vec<Evidence>,
}

fn contact_ellipsoid(
    f: &AouFile,
    frames: &InitialFrames,
    seg: i64,
    ell: i64,
) -> Option<PlacedEllipsoid> {
    let s = f.segment(seg)?;
    let nseg = f.segments.len() as i64;
    if ell.abs() > nseg {
        // A D.5 additional ellipsoid: semi-axes and offset in the segment's
        // axes; rotated or hyper-ellipsoids are not modelled here.
        let e = f.ellipsoids.iter().find(|e| e.number == ell.abs())?;
        if e.rotation_deg.iter().any(|a| *a != 0.0)
            || e.powers.iter().any(|p| *p != 0.0 && *p != 2.0)
        {
            return None;
        }
        let mut s2 = s.clone();
        s2.semiaxes = e.semiaxes;
        s2.center = e.offset;
        return place_ellipsoid(&s2, frames);
    }
    if s.semiaxes.iter().any(|a| !a.is_finite() || *a <= 0.0) {
        return None;
    }
    place_ellipsoid(s, frames)
}

pub fn check(ctx: &Ctx<'_>) -> Item {
    let f = ctx.file;
    let u = &f.header.units;
    let len = u.length.as_str();
    let force = u.mass.as_str();
    let mut item = Item::new(
        "geometry.initial_contact",
        "How the run starts: contacts at t = 0",
        "Every contact already deflected at t = 0, or open by less than the threshold, from the first \
         printed row of its time history or, where none is printed, from ATB's deflection formula on \
         the initial geometry. A subject that starts pushed into one surface and clear of another is \
         not in equilibrium: the run begins with a transient the accident did not have.",
    );
    let to_in = u.length_to_in().unwrap_or(1.0);
    let gap = ctx.t.initial_gap_in / to_in;
    let frames = f.initial_frames();
    let mut starts = Vec::new();
    for (k, c) in f.plane_contacts.iter().enumerate() {
        let seg_name = f.segment_name(c.contact_segment).unwrap_or_default();
        let plane_name = f.plane(c.plane).map(|p| p.name.clone()).unwrap_or_default();
        let label = super::plane_contact_label(f, c);
        let mut ev = Vec::new();
        let geometry = f.plane(c.plane).and_then(|p| {
            let pl = place_plane(p, c.attached_segment, &frames)?;
            let e = contact_ellipsoid(f, &frames, c.contact_segment, c.ellipsoid)?;
            plane_gap(&e, &pl)
        });
        // Infinite planes (NX = −1, −2) need no containment.
        let finite = !(c.option == -1 || c.option == -2);
        let geometry = geometry.filter(|g| !finite || g.over_plane);
        if let Some(g) = geometry {
            let span = frames
                .get(c.contact_segment)
                .map(|x| x.position_span)
                .unwrap_or(c.span);
            ev.push(Evidence::num(
                "deflection at t = 0 from the initial geometry, √(nᵀMn) − n·(c − P1)",
                g.deflection,
                len,
                span,
            ));
        }
        let start = match printed_plane_contact(f, k) {
            Some(p) if !p.deflection.is_empty() => {
                let d0 = p.deflection.first().copied().unwrap_or(f64::NAN);
                let f0 = p.normal.first().copied();
                let next = p.normal.get(1).map(|x| (*x, p.time(1)));
                let closes_at = p.normal.iter().position(|x| *x > 0.0).map(|r| p.time(r));
                ev.insert(
                    0,
                    Evidence::num("printed deflection, first row", d0, len, p.row(0)),
                );
                if let Some(f0) = f0 {
                    ev.insert(
                        1,
                        Evidence::num("printed normal force, first row", f0, force, p.row(0)),
                    );
                }
                if let Some((f1, _)) = next {
                    ev.insert(
                        2,
                        Evidence::num("printed normal force, second row", f1, force, p.row(1)),
                    );
                }
                Start {
                    label,
                    segment: c.contact_segment,
                    seg_name,
                    plane_name,
                    deflection: d0,
                    printed: true,
                    force0: f0,
                    next,
                    closes_at,
                    evidence: ev,
                }
            }
            _ => {
                let Some(g) = geometry else { continue };
                let f1 = f
                    .function(c.functions[0])
                    .filter(|_| c.functions[0] > 0 && g.deflection > 0.0)
                    .map(|func| func.eval(g.deflection.min(func.range_end())));
                if let Some(x) = f1 {
                    ev.push(Evidence::num("F1 at that deflection", x, force, c.span));
                }
                Start {
                    label,
                    segment: c.contact_segment,
                    seg_name,
                    plane_name,
                    deflection: g.deflection,
                    printed: false,
                    force0: f1,
                    next: None,
                    closes_at: None,
                    evidence: ev,
                }
            }
        };
        starts.push(start);
    }
    if starts.is_empty() {
        item.summary =
            "no plane contact has a printed first row or an initial geometry to compute it from"
                .into();
        return item;
    }
    let subject = f.bodies.subject();
    let in_subject = |s: i64| subject.is_some_and(|b| b.segments.contains(&s));
    let weight = subject
        .and_then(|b| b.human.as_ref().map(|h| h.weight))
        .unwrap_or(0.0);
    let mut unsteady: Vec<String> = Vec::new();
    for s in starts.iter().filter(|s| s.deflection > -gap) {
        let how = if s.printed {
            "printed"
        } else {
            "from the geometry"
        };
        let mut text = if s.deflection > 0.0 {
            format!(
                "segment {} {} starts {} {len} inside {} ({how})",
                s.segment,
                s.seg_name,
                fmt_num(s.deflection),
                s.plane_name
            )
        } else {
            format!(
                "segment {} {} starts {} {len} from {} ({how})",
                s.segment,
                s.seg_name,
                fmt_num(-s.deflection),
                s.plane_name
            )
        };
        if let Some(f0) = s.force0.filter(|x| *x != 0.0) {
            text.push_str(&format!(" with {} {force}", fmt_num(f0)));
            if let Some((f1, t1)) = s.next {
                text.push_str(&format!(
                    ", then {} {force} at {} ms",
                    fmt_num(f1),
                    fmt_num(t1)
                ));
                if in_subject(s.segment) && (f1 - f0).abs() > 0.5 * f0.abs().max(1e-9) {
                    unsteady.push(format!(
                        "{} {} ({} → {} {force} in {} ms)",
                        s.seg_name,
                        s.plane_name,
                        fmt_num(f0),
                        fmt_num(f1),
                        fmt_num(t1)
                    ));
                }
            } else if in_subject(s.segment) && weight > 0.0 && f0 > 2.0 * weight {
                unsteady.push(format!(
                    "{} {} (F1 = {} {force}, more than twice the subject's {} {force})",
                    s.seg_name,
                    s.plane_name,
                    fmt_num(f0),
                    fmt_num(weight)
                ));
            }
        }
        item.add(Finding {
            subject: s.label.clone(),
            status: Status::Info,
            summary: text,
            evidence: s.evidence.clone(),
        });
    }
    if !unsteady.is_empty() {
        // The subject's other contacts that close soon after: the other foot.
        let loaded: Vec<&Start> = starts
            .iter()
            .filter(|s| {
                in_subject(s.segment) && s.deflection > 0.0 && s.force0.is_some_and(|x| x > 0.0)
            })
            .collect();
        let clear: Vec<&Start> = starts
            .iter()
            .filter(|s| in_subject(s.segment) && s.deflection <= 0.0 && s.closes_at.is_some())
            .filter(|s| !loaded.iter().any(|l| l.segment == s.segment))
            .collect();
        let mut ev = Vec::new();
        for s in loaded.iter().chain(clear.iter()) {
            ev.extend(s.evidence.iter().take(2).cloned().map(|mut e| {
                e.label = format!("{}: {}", s.label, e.label);
                e
            }));
        }
        let clear_text: Vec<String> = clear
            .iter()
            .map(|s| {
                format!(
                    "{} is {} {len} above {} (first force at {} ms)",
                    s.seg_name,
                    fmt_num(-s.deflection),
                    s.plane_name,
                    fmt_num(s.closes_at.unwrap_or(f64::NAN))
                )
            })
            .collect();
        let feet = |v: &[&Start]| {
            !v.is_empty() && v.iter().all(|s| matches!(s.seg_name.trim(), "RF" | "LF"))
        };
        let drop = if loaded.len() == 1 && feet(&loaded) && feet(&clear) {
            " — the run starts with a drop onto one foot"
        } else {
            ""
        };
        let summary = format!(
            "the subject does not start in equilibrium: {}{}{drop}",
            unsteady.join(", "),
            if clear_text.is_empty() {
                String::new()
            } else {
                format!(", while {}", clear_text.join(", "))
            }
        );
        item.add(Finding {
            subject: "equilibrium at t = 0".into(),
            status: Status::Warn,
            summary,
            evidence: ev,
        });
    }
    item.summary = if item.findings.is_empty() {
        item.status = Status::Pass;
        format!(
            "no contact is deflected or within {} {len} at t = 0 ({} contacts placed)",
            fmt_num(gap),
            starts.len()
        )
    } else {
        let worst = item
            .findings
            .iter()
            .rev()
            .find(|x| x.status == Status::Warn)
            .map(|x| x.summary.clone());
        let n = item
            .findings
            .iter()
            .filter(|x| x.status == Status::Info)
            .count();
        match worst {
            Some(w) => w,
            None => {
                if item.status == Status::Info {
                    item.status = Status::Pass;
                }
                format!("{n} contact(s) deflected or nearly closed at t = 0; the subject's loaded contacts hold steady")
            }
        }
    };
    item
}
