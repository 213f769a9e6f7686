//! `reconstruct.contact_force`: for every contact whose force ATB printed,
//! recompute the normal force from the printed deflection history with the
//! case's own functions and ATB's law (hysteresis carried along, rate by
//! finite differences), and compare with the printed force: RMS and largest
//! error, as a fraction of the peak, and the ISO/TS 18571 rating.
//!
//! Why: it answers whether ATB's output follows from its inputs. A printed
//! force that the case's functions cannot produce means the deck that was
//! run is not the deck that was echoed, or that something else acted.

use atb_aou::{SeriesItem, SeriesKind};
use atb_dynamics::reconstruct::reconstruct;

use crate::case_model::contact_law;
use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Finding, Item, Status};

pub fn check(ctx: &Ctx<'_>) -> Item {
    let f = ctx.file;
    let mut item = Item::new(
        "reconstruct.contact_force",
        "Printed contact forces follow from the inputs",
        "From the printed deflection history and the case's functions we recompute the normal \
         force the way ATB does (saturation, rate terms, R/G hysteresis) and lay it over the printed \
         force. The printed deflection is rounded to 0.001 in and ATB's deflection rate is not printed, \
         so we count only the error beyond the band of forces the rounding allows; agreement within print \
         precision passes, within 5 % of the peak warns, beyond fails.",
    );
    let force_u = &f.header.units.mass;
    let ts = crate::units::time_s(&f.header.units.time).unwrap_or(1.0);
    for s in f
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
            let Some(c) = f.plane_contacts.get(*k) else {
                continue;
            };
            let Some(law) = contact_law(f, &c.functions) else {
                continue;
            };
            let (Some(defl), Some(printed)) =
                (s.series(i, "Deflection"), s.series(i, "Normal Force"))
            else {
                continue;
            };
            let time: Vec<f64> = s.time_ms.iter().map(|t| t / 1000.0 / ts).collect();
            let r = reconstruct(&law, &time, defl, printed, 0.001);
            let subject = format!(
                "panel {panel} {panel_name} vs {segment_name} (unit {})",
                s.unit
            );
            let kpeak = printed
                .iter()
                .enumerate()
                .fold(
                    (0, 0.0f64),
                    |b, (j, v)| if v.abs() > b.1 { (j, v.abs()) } else { b },
                )
                .0;
            let span = s.rows.get(kpeak).copied().unwrap_or(s.source.span);
            let ev = vec![
                Evidence::text("F.1 card", format!("functions {:?}", c.functions), c.span),
                Evidence::num(
                    "peak printed normal force",
                    r.peak_printed,
                    force_u.as_str(),
                    span,
                ),
                Evidence::num(
                    "samples compared (either force non-zero)",
                    r.samples_compared as f64,
                    "",
                    s.source.span,
                ),
                Evidence::num(
                    "RMS error at the printed deflection",
                    r.rms_error,
                    force_u.as_str(),
                    s.source.span,
                ),
                Evidence::num(
                    "largest error at the printed deflection",
                    r.max_error,
                    force_u.as_str(),
                    s.source.span,
                ),
                Evidence::num(
                    "RMS error / peak",
                    r.rms_fraction * 100.0,
                    "%",
                    s.source.span,
                ),
                Evidence::num(
                    "RMS error beyond the rounding band",
                    r.rms_error_beyond_rounding,
                    force_u.as_str(),
                    s.source.span,
                ),
                Evidence::num(
                    "largest error beyond the rounding band",
                    r.max_error_beyond_rounding,
                    force_u.as_str(),
                    s.source.span,
                ),
                Evidence::num(
                    "RMS error beyond rounding / peak",
                    r.rms_fraction_beyond_rounding * 100.0,
                    "%",
                    s.source.span,
                ),
                Evidence::num(
                    "largest error on the loading branch",
                    r.max_error_loading,
                    force_u.as_str(),
                    s.source.span,
                ),
                Evidence::num("ISO/TS 18571 rating", r.rating.overall, "", s.source.span),
                Evidence::text("ISO/TS 18571 grade", r.rating.grade, s.source.span),
            ];
            let status = if r.max_error_beyond_rounding <= 0.01 {
                Status::Pass
            } else if r.rms_fraction_beyond_rounding <= 0.05 {
                Status::Warn
            } else {
                Status::Fail
            };
            let summary = format!(
                "RMS error {} {force_u} ({} % of the {} {force_u} peak), {} {force_u} beyond the deflection rounding ({} %); ISO/TS 18571 {} ({})",
                fmt_num(r.rms_error),
                fmt_num(r.rms_fraction * 100.0),
                fmt_num(r.peak_printed),
                fmt_num(r.rms_error_beyond_rounding),
                fmt_num(r.rms_fraction_beyond_rounding * 100.0),
                fmt_num(r.rating.overall),
                r.rating.grade
            );
            item.add(Finding {
                subject,
                status,
                summary,
                evidence: ev,
            });
        }
    }
    item.summary = if item.findings.is_empty() {
        "no plane-contact force was printed (F.1 Output = 1 and the .tNN file or embedded table are needed)".into()
    } else {
        item.findings
            .iter()
            .map(|f| format!("{}: {}", f.subject, f.summary))
            .collect::<Vec<_>>()
            .join("; ")
    };
    item
}
