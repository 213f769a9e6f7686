//! `reconstruct.contact_force`: for every contact whose force ATB printed,
//! recompute the normal force from the printed deflection history with the
//! case's own functions and ATB's law (hysteresis carried along, rate by
//! finite differences), and compare with the printed force: RMS and largest
//! error, as a fraction of the peak, and the ISO/TS 18571 rating.
//!
//! Why: it answers whether ATB's output follows from its inputs. A printed
//! force that the case's functions cannot produce means the deck that was
//! run is not the deck that was echoed, or that something else acted.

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
    let len_u = &f.header.units.length;
    for (pc, r) in crate::case_model::reconstruct_printed_contacts(f) {
        let Some(c) = f.plane_contacts.get(pc.contact) else {
            continue;
        };
        let subject = format!("{} (unit {})", pc.label, pc.unit);
        let src = pc.source;
        if let Some(p) = super::printed_plane_contact(f, pc.contact).filter(|p| p.never_closed()) {
            let (gap, t, span) = p.closest_approach().unwrap_or((f64::NAN, f64::NAN, src));
            item.add(Finding {
                subject,
                status: Status::NotApplicable,
                summary: format!("{}; nothing to reconstruct", p.never_closed_text(len_u)),
                evidence: vec![
                    Evidence::text("F.1 card", format!("functions {:?}", c.functions), c.span),
                    Evidence::num("printed rows", p.deflection.len() as f64, "", src),
                    Evidence::num("rows with a non-zero printed force", 0.0, "", src),
                    Evidence::num("smallest printed clearance", gap, len_u.as_str(), span),
                    Evidence::num("time of the smallest clearance", t, "ms", span),
                ],
            });
            continue;
        }
        let kpeak = pc
            .printed
            .iter()
            .enumerate()
            .fold(
                (0, 0.0f64),
                |b, (j, v)| if v.abs() > b.1 { (j, v.abs()) } else { b },
            )
            .0;
        let span = pc.rows.get(kpeak).copied().unwrap_or(src);
        let n = r.samples_compared;
        let mut ev = vec![
            Evidence::text("F.1 card", format!("functions {:?}", c.functions), c.span),
            Evidence::num(
                "peak printed normal force",
                r.peak_printed,
                force_u.as_str(),
                span,
            ),
            Evidence::num("printed rows", pc.printed.len() as f64, "", src),
            Evidence::num(
                "samples compared (either force non-zero)",
                n as f64,
                "",
                src,
            ),
            Evidence::num(
                "RMS error at the printed deflection",
                r.rms_error,
                force_u.as_str(),
                src,
            ),
            Evidence::num(
                "largest error at the printed deflection",
                r.max_error,
                force_u.as_str(),
                src,
            ),
            Evidence::num("RMS error / peak", r.rms_fraction * 100.0, "%", src),
            Evidence::num(
                "RMS error beyond the rounding band",
                r.rms_error_beyond_rounding,
                force_u.as_str(),
                src,
            ),
            Evidence::num(
                "largest error beyond the rounding band",
                r.max_error_beyond_rounding,
                force_u.as_str(),
                src,
            ),
            Evidence::num(
                "RMS error beyond rounding / peak",
                r.rms_fraction_beyond_rounding * 100.0,
                "%",
                src,
            ),
            Evidence::num(
                "largest error on the loading branch",
                r.max_error_loading,
                force_u.as_str(),
                src,
            ),
        ];
        let Some(rating) = r.rating.as_ref().filter(|_| n > 0) else {
            item.add(Finding {
                subject,
                status: Status::NotApplicable,
                summary: "no sample where either force is non-zero: nothing to compare".into(),
                evidence: ev,
            });
            continue;
        };
        ev.push(Evidence::num(
            format!("ISO/TS 18571 rating over the {n} compared samples"),
            rating.overall,
            "",
            src,
        ));
        ev.push(Evidence::text("ISO/TS 18571 grade", rating.grade, src));
        ev.push(Evidence::num(
            format!(
                "ISO/TS 18571 rating over all {} printed rows (for reference)",
                pc.printed.len()
            ),
            r.rating_all_rows.overall,
            "",
            src,
        ));
        let status = if r.max_error_beyond_rounding <= 0.01 {
            Status::Pass
        } else if r.rms_fraction_beyond_rounding <= 0.05 {
            Status::Warn
        } else {
            Status::Fail
        };
        let summary = format!(
            "RMS error {} {force_u} ({} % of the {} {force_u} peak), {} {force_u} beyond the deflection rounding ({} %); ISO/TS 18571 {} ({}) over {n} samples (of {} rows, either force non-zero)",
            fmt_num(r.rms_error),
            fmt_num(r.rms_fraction * 100.0),
            fmt_num(r.peak_printed),
            fmt_num(r.rms_error_beyond_rounding),
            fmt_num(r.rms_fraction_beyond_rounding * 100.0),
            fmt3(rating.overall),
            rating.grade,
            pc.printed.len()
        );
        item.add(Finding {
            subject,
            status,
            summary,
            evidence: ev,
        });
    }
    let short: Vec<String> = crate::case_model::reconstruct_printed_contacts(f)
        .iter()
        .map(|(pc, r)| match &r.rating {
            Some(x) if r.samples_compared > 0 => format!(
                "{} {:.3} ({}) over {} samples, {} {force_u} beyond rounding",
                pc.label.trim_start_matches("panel "),
                x.overall,
                x.grade,
                r.samples_compared,
                fmt_num(r.rms_error_beyond_rounding)
            ),
            _ => format!("{} never closed", pc.label.trim_start_matches("panel ")),
        })
        .collect();
    item.summary = if item.findings.is_empty() {
        "no plane-contact force was printed (F.1 Output = 1 and the .tNN file or embedded table are needed)".into()
    } else {
        format!("ISO/TS 18571 reconstruction vs print: {}", short.join("; "))
    };
    item
}

/// An ISO/TS 18571 rating to three decimals, as the standard reports it.
fn fmt3(x: f64) -> String {
    format!("{x:.3}")
}
