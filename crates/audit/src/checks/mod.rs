//! One module per check; [`ALL`] is the checklist order. Each module's doc
//! comment says what it detects and why.

use atb_aou::{AouFile, ForceFunction, FunctionPart, SeriesItem, Span};

use crate::{Ctx, Item};

pub mod contact_combined_law;
pub mod contact_stiffness;
pub mod deck_echo_matches;
pub mod function_example_fingerprint;
pub mod function_rate_factor_shape;
pub mod function_title_value;
pub mod geometry_initial_contact;
pub mod geometry_planes;
pub mod injury_hic;
pub mod integration_convergence;
pub mod integration_step_adequacy;
pub mod joint_lumbar_shear;
pub mod pulse_delta_v;
pub mod reconstruct_contact_force;
pub mod run_completed;
pub mod subject_summary;

pub type Check = fn(&Ctx<'_>) -> Item;

pub const ALL: [Check; 16] = [
    deck_echo_matches::check,
    subject_summary::check,
    pulse_delta_v::check,
    contact_stiffness::check,
    contact_combined_law::check,
    function_rate_factor_shape::check,
    function_example_fingerprint::check,
    function_title_value::check,
    integration_convergence::check,
    integration_step_adequacy::check,
    run_completed::check,
    geometry_planes::check,
    geometry_initial_contact::check,
    joint_lumbar_shear::check,
    injury_hic::check,
    reconstruct_contact_force::check,
];

/// A plane or segment contact, seen the same way by every contact check.
pub struct ContactView<'a> {
    /// `plane 2 BACK PANEL.  13 DEGR vs segment 3 UT`
    pub label: String,
    /// Surface kind (`seat_back`, `rigid`, `body` for segment contacts, ...).
    pub surface: String,
    pub functions: [i64; 5],
    pub span: Span,
    /// Largest deflection the run printed for this contact, with its row.
    pub reached: Option<(f64, Span)>,
    /// The printed history shows the contact never closed: the sentence
    /// saying so, with the closest approach.
    pub never_closed: Option<(String, Span)>,
    pub f1: Option<&'a ForceFunction>,
}

/// `plane 2 BACK PANEL.  13 DEGR vs segment 3 UT`: a plane contact as every
/// finding names it.
pub fn plane_contact_label(f: &AouFile, c: &atb_aou::PlaneContact) -> String {
    format!(
        "plane {} {} vs segment {} {}",
        c.plane,
        f.plane(c.plane).map(|p| p.name.as_str()).unwrap_or(""),
        c.contact_segment,
        f.segment_name(c.contact_segment).unwrap_or_default()
    )
}

/// `segment 4 N vs segment 13 RLA`.
pub fn segment_contact_label(f: &AouFile, c: &atb_aou::SegmentContact) -> String {
    format!(
        "segment {} {} vs segment {} {}",
        c.segment,
        f.segment_name(c.segment).unwrap_or_default(),
        c.contact_segment,
        f.segment_name(c.contact_segment).unwrap_or_default()
    )
}

pub fn contacts<'a>(ctx: &Ctx<'a>) -> Vec<ContactView<'a>> {
    let f = ctx.file;
    let mut out = Vec::new();
    for (k, c) in f.plane_contacts.iter().enumerate() {
        let plane = f.plane(c.plane).map(|p| p.name.clone()).unwrap_or_default();
        out.push(ContactView {
            label: plane_contact_label(f, c),
            surface: crate::surface::kind_of(&plane, ctx.t),
            functions: c.functions,
            span: c.span,
            reached: reached_deflection(f, k),
            never_closed: printed_plane_contact(f, k)
                .filter(|p| p.never_closed())
                .map(|p| {
                    let span = p
                        .closest_approach()
                        .map(|c| c.2)
                        .unwrap_or(p.series.source.span);
                    (p.never_closed_text(&f.header.units.length), span)
                }),
            f1: f.function(c.functions[0]).filter(|_| c.functions[0] > 0),
        });
    }
    for c in &f.segment_contacts {
        out.push(ContactView {
            label: segment_contact_label(f, c),
            surface: "body".into(),
            functions: c.functions,
            span: c.span,
            reached: None,
            never_closed: None,
            f1: f.function(c.functions[0]).filter(|_| c.functions[0] > 0),
        });
    }
    out
}

/// A plane contact's printed time history: the series and the item index
/// of the contact's column group.
pub struct PrintedPlaneContact<'a> {
    pub series: &'a atb_aou::TimeSeries,
    pub item: usize,
    pub deflection: &'a [f64],
    pub normal: &'a [f64],
}

impl PrintedPlaneContact<'_> {
    /// Span of row `r` (the series' first page when out of range).
    pub fn row(&self, r: usize) -> Span {
        self.series
            .rows
            .get(r)
            .copied()
            .unwrap_or(self.series.source.span)
    }
    pub fn time(&self, r: usize) -> f64 {
        self.series.time_ms.get(r).copied().unwrap_or(f64::NAN)
    }
    /// Rows where the printed normal force is non-zero.
    pub fn closed_rows(&self) -> usize {
        self.normal.iter().filter(|x| **x != 0.0).count()
    }

    /// True when the contact never carried force and never penetrated.
    pub fn never_closed(&self) -> bool {
        self.closed_rows() == 0 && self.deflection.iter().all(|d| *d <= 0.0)
    }

    /// The smallest clearance the printed deflection shows (−max deflection),
    /// its time (ms) and row.
    pub fn closest_approach(&self) -> Option<(f64, f64, Span)> {
        // The first row of the largest deflection (ties keep the earliest).
        let (r, d) = self.deflection.iter().enumerate().fold(
            None,
            |best: Option<(usize, &f64)>, (k, d)| match best {
                Some((_, b)) if *d <= *b => best,
                _ => Some((k, d)),
            },
        )?;
        Some((-d, self.time(r), self.row(r)))
    }

    /// `never closed: closest approach 0.42 in at 95 ms` (printed deflection).
    pub fn never_closed_text(&self, unit: &str) -> String {
        match self.closest_approach() {
            Some((gap, t, _)) => format!(
                "never closed: every printed force is 0; closest approach {} {unit} at {} ms (printed deflection)",
                crate::checklist::fmt_num(gap),
                crate::checklist::fmt_num(t)
            ),
            None => "never closed: no printed row".into(),
        }
    }
}

/// The printed history of plane contact `k` (index into `plane_contacts`).
pub fn printed_plane_contact(f: &AouFile, k: usize) -> Option<PrintedPlaneContact<'_>> {
    for s in &f.time_histories {
        for (i, item) in s.items.iter().enumerate() {
            if let SeriesItem::PlaneContact {
                contact: Some(c), ..
            } = item
            {
                if *c == k {
                    if let (Some(d), Some(n)) =
                        (s.series(i, "Deflection"), s.series(i, "Normal Force"))
                    {
                        return Some(PrintedPlaneContact {
                            series: s,
                            item: i,
                            deflection: d,
                            normal: n,
                        });
                    }
                }
            }
        }
    }
    None
}

/// Largest printed deflection of plane contact `k` in its time history.
fn reached_deflection(f: &AouFile, k: usize) -> Option<(f64, Span)> {
    let p = printed_plane_contact(f, k)?;
    let (r, v) = p
        .deflection
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))?;
    Some((*v, p.row(r)))
}

/// A card that names a function.
#[derive(Debug, Clone, PartialEq)]
pub struct FunctionUse {
    /// `F.1 plane 2 BACK PANEL vs segment 3 UT, slot 1 (F1)`
    pub label: String,
    pub span: Span,
}

/// Every card of the run that names function `n`: plane and segment
/// contacts (slots 1–5), harness belts, applied forces. A function no card
/// names is never evaluated by the run.
pub fn function_users(f: &AouFile, n: i64) -> Vec<FunctionUse> {
    const SLOT: [&str; 5] = [
        "F1/force-deflection",
        "spike or F2",
        "R or F3",
        "G or F4",
        "friction",
    ];
    let mut out = Vec::new();
    for c in &f.plane_contacts {
        for (k, m) in c.functions.iter().enumerate() {
            if m.abs() == n && *m != 0 {
                out.push(FunctionUse {
                    label: format!(
                        "F.1 plane {} vs segment {} {}, slot {} ({})",
                        c.plane,
                        c.contact_segment,
                        f.segment_name(c.contact_segment).unwrap_or_default(),
                        k + 1,
                        SLOT.get(k).copied().unwrap_or("")
                    ),
                    span: c.span,
                });
            }
        }
    }
    for c in &f.segment_contacts {
        for (k, m) in c.functions.iter().enumerate() {
            if m.abs() == n && *m != 0 {
                out.push(FunctionUse {
                    label: format!(
                        "F.3 segment {} vs segment {}, slot {} ({})",
                        c.segment,
                        c.contact_segment,
                        k + 1,
                        SLOT.get(k).copied().unwrap_or("")
                    ),
                    span: c.span,
                });
            }
        }
    }
    if let Some(h) = &f.harness {
        for b in &h.belts {
            let in_points = b
                .points
                .iter()
                .any(|row| row.iter().rev().take(5).any(|m| m.abs() == n && *m != 0));
            if b.functions.iter().any(|m| m.abs() == n && *m != 0) || in_points {
                out.push(FunctionUse {
                    label: format!("F.8 harness {} belt {}", b.harness, b.belt),
                    span: b.span,
                });
            }
        }
    }
    for a in f.applied_forces.iter().filter(|a| a.function == n) {
        out.push(FunctionUse {
            label: format!("D.9 applied force on segment {}", a.segment),
            span: a.span,
        });
    }
    out
}

/// `used by F.1 plane 2 … (and 3 more)`, or `not used by this run`.
pub fn users_text(users: &[FunctionUse]) -> String {
    match users {
        [] => "not used by this run".into(),
        [one] => format!("used by {}", one.label),
        [first, rest @ ..] => format!("used by {} and {} more card(s)", first.label, rest.len()),
    }
}

/// `function 13 "STIFF SURFACES"`
pub fn fname(f: &ForceFunction) -> String {
    format!("function {} {:?}", f.number, f.title)
}

/// Table points of part 1 (with spans), if part 1 is a table.
pub fn table_points(f: &ForceFunction) -> Option<(&[[f64; 2]], &[Span])> {
    match f.parts.first() {
        Some(FunctionPart::Table { points, spans, .. }) => Some((points, spans)),
        _ => None,
    }
}

/// Span of the table point nearest `x`, else the function's D line.
pub fn span_near(f: &ForceFunction, x: f64) -> Span {
    if let Some((pts, spans)) = table_points(f) {
        let k = pts
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1[0] - x).abs().total_cmp(&(b.1[0] - x).abs()))
            .map(|(k, _)| k);
        if let Some(s) = k.and_then(|k| spans.get(k)) {
            return *s;
        }
    }
    match f.parts.first() {
        Some(FunctionPart::Polynomial { span, .. }) | Some(FunctionPart::Constant { span, .. }) => {
            *span
        }
        _ => f.d_span,
    }
}
