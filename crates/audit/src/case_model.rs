//! The adapter from a parsed case to the dynamics crate's plain inputs:
//! ATB functions as curves, a contact's slots as a contact law, the body's
//! segments as the rod model's three masses, the seat-back contacts.

use std::sync::Arc;

use atb_aou::{AouFile, ForceFunction};
use atb_dynamics::law::{AtbLaw, ContactLaw, Curve, CurveRef};

/// An E-card function as the dynamics crate sees it (EVALFD rules).
pub struct FnCurve(pub ForceFunction);

impl Curve for FnCurve {
    fn value(&self, x: f64) -> f64 {
        self.0.eval(x)
    }
    fn slope(&self, x: f64) -> f64 {
        self.0.slope(x)
    }
    fn integral(&self, x: f64) -> f64 {
        self.0.integral(x)
    }
    fn range_end(&self) -> f64 {
        self.0.range_end()
    }
    fn d0(&self) -> f64 {
        self.0.d0()
    }
}

fn curve(file: &AouFile, n: i64) -> Option<CurveRef> {
    file.function(n.abs())
        .map(|f| Arc::new(FnCurve(f.clone())) as CurveRef)
}

/// ATB's law for a contact's five function numbers (slot 5, friction, is not
/// part of the normal force).
pub fn contact_law(file: &AouFile, functions: &[i64; 5]) -> Option<ContactLaw> {
    let [n1, n2, n3, n4, _] = *functions;
    if n1 <= 0 {
        return None;
    }
    let pick = |n: i64, positive: bool| {
        if (n > 0) == positive && n != 0 {
            curve(file, n)
        } else {
            None
        }
    };
    Some(ContactLaw::Atb(AtbLaw {
        f1: curve(file, n1)?,
        spike: pick(n2, true),
        r: pick(n3, true),
        g: pick(n4, true),
        f2: pick(n2, false),
        f3: pick(n3, false),
        f4: pick(n4, false),
    }))
}

/// Which of the three rod masses a segment symbol belongs to: 0 upper torso,
/// neck, head and arms; 1 centre torso; 2 lower torso and legs.
pub fn rod_mass_of(symbol: &str) -> Option<usize> {
    match symbol {
        "UT" | "N" | "H" | "RUA" | "RLA" | "LUA" | "LLA" | "RHD" | "LHD" => Some(0),
        "CT" => Some(1),
        "LT" | "RUL" | "RLL" | "RF" | "LUL" | "LLL" | "LF" | "P" => Some(2),
        _ => None,
    }
}

/// The three rod weights (force units) of the first occupant: each symbol's
/// first segment only, so a second occupant or a bag is not counted.
pub fn mass_split(file: &AouFile) -> ([f64; 3], Vec<(i64, String, usize)>) {
    let mut w = [0.0; 3];
    let mut seen: Vec<&str> = Vec::new();
    let mut used = Vec::new();
    for s in &file.segments {
        if seen.contains(&s.symbol.as_str()) {
            continue;
        }
        if let Some(k) = rod_mass_of(&s.symbol) {
            seen.push(&s.symbol);
            if let Some(slot) = w.get_mut(k) {
                *slot += s.weight;
            }
            used.push((s.index, s.symbol.clone(), k));
        }
    }
    (w, used)
}

/// Every plane contact whose plane is a seat back (by its title, see
/// [`crate::surface`]): indices into `plane_contacts`.
pub fn seat_back_contacts(file: &AouFile, t: &crate::Thresholds) -> Vec<usize> {
    file.plane_contacts
        .iter()
        .enumerate()
        .filter(|(_, c)| {
            file.plane(c.plane)
                .is_some_and(|p| crate::surface::kind_of(&p.name, t) == "seat_back")
        })
        .map(|(k, _)| k)
        .collect()
}

/// Seat-back plane contacts with their rod mass (by the contacting segment).
pub fn backrest_contacts(file: &AouFile, t: &crate::Thresholds) -> Vec<(usize, usize)> {
    seat_back_contacts(file, t)
        .into_iter()
        .filter_map(|k| file.plane_contacts.get(k).map(|c| (k, c)))
        .filter_map(|(k, c)| {
            file.segment(c.contact_segment)
                .and_then(|s| rod_mass_of(&s.symbol))
                .map(|m| (k, m))
        })
        .collect()
}

/// Whether the paper's rod model describes this case: a human subject,
/// seated (a seat-back plane contacts the subject's torso), loaded by a
/// vehicle pulse. Otherwise the reason it does not, in one sentence.
pub fn rod_model_fit(
    file: &AouFile,
    t: &crate::Thresholds,
    conv: &crate::units::Conv,
) -> Result<(), String> {
    use crate::case_kind::{delivery, DeliveryKind};
    let Some(subject) = file.bodies.subject() else {
        return Err("the model holds no standard 15-segment human, so there is no seated occupant for the rod model".into());
    };
    let on_back: Vec<usize> = backrest_contacts(file, t)
        .into_iter()
        .filter(|(k, _)| {
            file.plane_contacts
                .get(*k)
                .is_some_and(|c| subject.segments.contains(&c.contact_segment))
        })
        .map(|(k, _)| k)
        .collect();
    if on_back.is_empty() {
        return Err(format!(
            "no seat-back plane contacts the subject ({}): the rod model describes a seated occupant pressed into a seat back, which this case does not have",
            subject.name
        ));
    }
    let d = delivery(file, conv);
    match d.kind {
        DeliveryKind::DecelerationTable | DeliveryKind::HalfSine | DeliveryKind::PrescribedMotion => Ok(()),
        other => Err(format!(
            "the crash is delivered as {} ({}), not as a vehicle pulse loading the occupant into the seat back",
            other.label(),
            d.line
        )),
    }
}

/// Backrest stiffnesses of a case, in the file's force/length units.
#[derive(Debug, Clone, Copy, Default)]
pub struct BackrestStiffness {
    /// The largest effective secant stiffness of a seat-back contact's
    /// combined law (peak over the configured rates, within the first
    /// `stiffness_default_range_in`).
    pub modeled: Option<f64>,
    /// The same for F1 alone (the rate terms left out).
    pub f1_only: Option<f64>,
    /// The secant stiffness of F1's measured range (up to the table's first
    /// slope or spacing break).
    pub measured: Option<f64>,
}

pub fn backrest_stiffness(file: &AouFile, t: &crate::Thresholds) -> BackrestStiffness {
    let mut out = BackrestStiffness::default();
    let max = |a: Option<f64>, b: f64| Some(a.map_or(b, |m: f64| m.max(b)));
    for (k, _) in backrest_contacts(file, t) {
        let Some(c) = file.plane_contacts.get(k) else {
            continue;
        };
        let Some(f1) = file.function(c.functions[0]) else {
            continue;
        };
        if let Some((_, km)) =
            crate::checks::contact_stiffness::measured_secant(f1, t.slope_jump_factor)
        {
            out.measured = Some(out.measured.map_or(km, |m: f64| m.min(km)));
        }
        let law = crate::checks::contact_combined_law::law(file, &c.functions);
        let range = t.stiffness_default_range_in;
        let grid = (1..=40).map(|i| range * i as f64 / 40.0);
        let f1_only = grid
            .clone()
            .map(|cc| f1.eval(cc.min(f1.range_end())) / cc)
            .fold(0.0, f64::max);
        let k_eff = grid
            .flat_map(|cc| t.rates_in_s.iter().map(move |r| (cc, *r)))
            .map(|(cc, r)| match &law {
                Some(l) => l.force(cc, r) / cc,
                None => f1.eval(cc.min(f1.range_end())) / cc,
            })
            .fold(0.0, f64::max);
        out.modeled = max(out.modeled, k_eff);
        out.f1_only = max(out.f1_only, f1_only);
    }
    out
}

/// A plane-contact force ATB printed, with what is needed to recompute it.
pub struct PrintedContact {
    /// `panel 2 Floor_2 vs RF`
    pub label: String,
    pub unit: u32,
    /// Item index within the series.
    pub item: usize,
    /// Index into `AouFile::plane_contacts`.
    pub contact: usize,
    pub time_ms: Vec<f64>,
    pub deflection: Vec<f64>,
    pub printed: Vec<f64>,
    /// Span of the series' first page and of each row.
    pub source: atb_aou::Span,
    pub rows: Vec<atb_aou::Span>,
}

/// Every printed plane-contact force linked to its F.1 card, with the
/// reconstruction of it from the printed deflection (FORMAT.md §3, rounding
/// of 0.001 in the deflection's print).
pub fn reconstruct_printed_contacts(
    file: &AouFile,
) -> Vec<(PrintedContact, atb_dynamics::reconstruct::Reconstruction)> {
    use atb_aou::{SeriesItem, SeriesKind};
    let ts = crate::units::time_s(&file.header.units.time).unwrap_or(1.0);
    let mut out = Vec::new();
    for s in file
        .time_histories
        .iter()
        .filter(|s| s.kind == SeriesKind::PlaneContact)
    {
        for (i, it) in s.items.iter().enumerate() {
            let SeriesItem::PlaneContact {
                panel,
                panel_name,
                segment_name,
                contact: Some(k),
                ..
            } = it
            else {
                continue;
            };
            let Some(c) = file.plane_contacts.get(*k) else {
                continue;
            };
            let Some(law) = contact_law(file, &c.functions) else {
                continue;
            };
            let (Some(d), Some(p)) = (s.series(i, "Deflection"), s.series(i, "Normal Force"))
            else {
                continue;
            };
            let time: Vec<f64> = s.time_ms.iter().map(|t| t / 1000.0 / ts).collect();
            let r = atb_dynamics::reconstruct::reconstruct(&law, &time, d, p, 0.001);
            out.push((
                PrintedContact {
                    label: format!("panel {panel} {panel_name} vs {segment_name}"),
                    unit: s.unit,
                    item: i,
                    contact: *k,
                    time_ms: s.time_ms.clone(),
                    deflection: d.to_vec(),
                    printed: p.to_vec(),
                    source: s.source.span,
                    rows: s.rows.clone(),
                },
                r,
            ));
        }
    }
    out
}
