//! Cross-references after reading: every F card names planes, segments and
//! functions that exist, counts agree with the D.1 and B.1 echo, echoed
//! titles agree with the definitions. A mismatch is a warning with its span,
//! never a failure: the user must see the file as ATB printed it.

use crate::cursor::Warning;
use crate::file::AouFile;
use crate::text::Span;

pub(crate) fn resolve(file: &mut AouFile) {
    let mut w: Vec<Warning> = atb_model::xref::cross_check(&file.cards);
    let mut warn = |span: Span, message: String| w.push(Warning { message, span });
    let vsegs = file.vehicle_segments.clone();
    // The printed paths name every vehicle segment: they must be ours.
    for p in &file.vehicle_paths {
        if vsegs.vehicle_at(p.vehicle_segment).is_none() {
            warn(
                p.span,
                format!(
                    "Vehicle Paths to Ground lists vehicle segment {}, which the C cards do not number so",
                    p.vehicle_segment
                ),
            );
        }
    }
    // Convergence failures name segments by symbol; resolve unique ones.
    for f in &mut file.diagnostics.convergence_failures {
        let mut m = file.cards.segments.iter().filter(|s| s.symbol == f.segment);
        if let (Some(s), None) = (m.next(), m.next()) {
            f.segment_index = Some(s.index);
        }
    }
    if file.cpu.is_none() {
        let last = file.unparsed.last().map(|u| u.span).unwrap_or_default();
        warn(
            last,
            "no `Elapsed CPU Time` page: the run did not finish or the file is cut short".into(),
        );
    }
    file.diagnostics
        .warnings
        .extend(w.iter().map(|x| x.to_string()));
    file.diagnostics.warning_details.extend(w);
}

/// Link series items to the model: a plane-contact column group to its F.1
/// card, an H.9 series to its joint. Mismatches are warnings. Only series
/// from index `from` on are linked (companions are attached later).
pub(crate) fn link_series(file: &mut AouFile, from: usize) {
    use crate::th::SeriesItem;
    let mut w: Vec<Warning> = Vec::new();
    let planes = file.planes.clone();
    let contacts = file.plane_contacts.clone();
    let joints = file.joints.clone();
    let segments = file.segments.clone();
    let requests = file.time_history_requests.clone();
    let spring_dampers: Vec<Span> = file.spring_dampers.iter().map(|d| d.span).collect();
    let segment_contacts: Vec<Span> = file
        .segment_contacts
        .iter()
        .filter(|c| c.output == 1)
        .map(|c| c.span)
        .collect();
    let harness = file.harness.as_ref().map(|h| h.span);
    for s in file.time_histories.iter_mut().skip(from) {
        use crate::th::{Request, SeriesKind as K};
        let h_card = match s.kind {
            K::PointAcceleration => Some("H.1"),
            K::PointVelocity => Some("H.2"),
            K::PointDisplacement => Some("H.3"),
            K::AngularAcceleration => Some("H.4"),
            K::AngularVelocity => Some("H.5"),
            K::AngularDisplacement => Some("H.6"),
            K::JointParameters => Some("H.7"),
            K::JointForce => Some("H.9"),
            K::BodyProperties | K::BodyInertia => Some("H.10"),
            _ => None,
        };
        s.requested_by = match s.kind {
            K::SpringDamper => spring_dampers
                .iter()
                .map(|span| Request {
                    card: "D.8".into(),
                    span: *span,
                })
                .collect(),
            K::SegmentContact => segment_contacts
                .iter()
                .map(|span| Request {
                    card: "F.3".into(),
                    span: *span,
                })
                .collect(),
            K::HarnessBelt => harness
                .iter()
                .map(|span| Request {
                    card: "F.8".into(),
                    span: *span,
                })
                .collect(),
            _ => requests
                .iter()
                .filter(|r| Some(r.card.as_str()) == h_card && r.count > 0)
                .map(|r| Request {
                    card: r.card.clone(),
                    span: r.span,
                })
                .collect(),
        };
        for item in &mut s.items {
            match item {
                SeriesItem::PlaneContact {
                    panel,
                    panel_name,
                    segment,
                    segment_name,
                    ellipsoid,
                    contact,
                    ..
                } => {
                    *contact = contacts.iter().position(|c| {
                        c.plane == *panel
                            && c.contact_segment == *segment
                            && c.ellipsoid.abs() == ellipsoid.abs()
                    });
                    if contacts.is_empty() {
                        continue;
                    }
                    if let Some(c) = contact.and_then(|k| contacts.get(k)) {
                        if !s.requested_by.iter().any(|r| r.span == c.span) {
                            s.requested_by.push(crate::th::Request {
                                card: "F.1".into(),
                                span: c.span,
                            });
                        }
                    }
                    match contact {
                        None => w.push(Warning {
                            message: format!(
                                "unit {}: contact panel {panel} vs segment {segment} ellipsoid {ellipsoid} has no F.1 card",
                                s.unit
                            ),
                            span: s.source.span,
                        }),
                        Some(_) => {
                            if let Some(p) = planes.iter().find(|p| p.number == *panel) {
                                if p.name.trim_end() != panel_name.trim_end() {
                                    w.push(Warning {
                                        message: format!(
                                            "unit {}: panel {panel} is named {panel_name:?} here and {:?} on card D.2",
                                            s.unit, p.name
                                        ),
                                        span: s.source.span,
                                    });
                                }
                            }
                            if let Some(g) = segments.iter().find(|g| g.index == *segment) {
                                if g.symbol != *segment_name {
                                    w.push(Warning {
                                        message: format!(
                                            "unit {}: segment {segment} is named {segment_name:?} here and {:?} on card B.2",
                                            s.unit, g.symbol
                                        ),
                                        span: s.source.span,
                                    });
                                }
                            }
                        }
                    }
                }
                SeriesItem::JointForce {
                    name, on, joint, ..
                } => {
                    let m: Vec<_> = joints
                        .iter()
                        .filter(|j| j.symbol == *name)
                        .filter(|j| {
                            segments
                                .iter()
                                .any(|g| g.index == j.child && g.symbol == *on)
                        })
                        .collect();
                    match m.as_slice() {
                        [j] => *joint = Some(j.index),
                        [] if !joints.is_empty() => w.push(Warning {
                            message: format!("unit {}: no joint {name:?} acting on segment {on:?} in the B.3 echo", s.unit),
                            span: s.source.span,
                        }),
                        _ => {}
                    }
                }
                _ => {}
            }
        }
    }
    file.diagnostics
        .warnings
        .extend(w.iter().map(|x| x.to_string()));
    file.diagnostics.warning_details.extend(w);
}
