//! One module per check; [`ALL`] is the checklist order. Each module's doc
//! comment says what it detects and why.

use atb_aou::{AouFile, ForceFunction, FunctionPart, SeriesItem, Span};

use crate::{Ctx, Item};

pub mod contact_combined_law;
pub mod contact_stiffness;
pub mod function_example_fingerprint;
pub mod function_rate_factor_shape;
pub mod function_title_value;
pub mod geometry_planes;
pub mod integration_convergence;
pub mod joint_lumbar_shear;
pub mod pulse_delta_v;
pub mod reconstruct_contact_force;
pub mod run_completed;
pub mod subject_summary;

pub type Check = fn(&Ctx<'_>) -> Item;

pub const ALL: [Check; 12] = [
    subject_summary::check,
    pulse_delta_v::check,
    contact_stiffness::check,
    contact_combined_law::check,
    function_rate_factor_shape::check,
    function_example_fingerprint::check,
    function_title_value::check,
    integration_convergence::check,
    run_completed::check,
    geometry_planes::check,
    joint_lumbar_shear::check,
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
    pub f1: Option<&'a ForceFunction>,
}

pub fn contacts<'a>(ctx: &Ctx<'a>) -> Vec<ContactView<'a>> {
    let f = ctx.file;
    let mut out = Vec::new();
    for (k, c) in f.plane_contacts.iter().enumerate() {
        let plane = f.plane(c.plane).map(|p| p.name.clone()).unwrap_or_default();
        out.push(ContactView {
            label: format!(
                "plane {} {} vs segment {} {}",
                c.plane,
                plane,
                c.contact_segment,
                f.segment_name(c.contact_segment).unwrap_or_default()
            ),
            surface: crate::surface::kind_of(&plane, ctx.t),
            functions: c.functions,
            span: c.span,
            reached: reached_deflection(f, k),
            f1: f.function(c.functions[0]).filter(|_| c.functions[0] > 0),
        });
    }
    for c in &f.segment_contacts {
        out.push(ContactView {
            label: format!(
                "segment {} {} vs segment {} {}",
                c.segment,
                f.segment_name(c.segment).unwrap_or_default(),
                c.contact_segment,
                f.segment_name(c.contact_segment).unwrap_or_default()
            ),
            surface: "body".into(),
            functions: c.functions,
            span: c.span,
            reached: None,
            f1: f.function(c.functions[0]).filter(|_| c.functions[0] > 0),
        });
    }
    out
}

/// Largest printed deflection of plane contact `k` in its time history.
fn reached_deflection(f: &AouFile, k: usize) -> Option<(f64, Span)> {
    let mut best: Option<(f64, Span)> = None;
    for s in &f.time_histories {
        for (i, item) in s.items.iter().enumerate() {
            if let SeriesItem::PlaneContact {
                contact: Some(c), ..
            } = item
            {
                if *c == k {
                    if let Some(col) = s.series(i, "Deflection") {
                        for (r, v) in col.iter().enumerate() {
                            if best.is_none_or(|(b, _)| *v > b) {
                                best = Some((*v, s.rows.get(r).copied().unwrap_or(s.source.span)));
                            }
                        }
                    }
                }
            }
        }
    }
    best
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
