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
    for (pc, r) in crate::case_model::reconstruct_printed_contacts(f) {
        let Some(c) = f.plane_contacts.get(pc.contact) else {
            continue;
        };
        let subject = format!("{} (unit {})", pc.label, pc.unit);
        let kpeak = pc
            .printed
            .iter()
            .enumerate()
            .fold(
                (0, 0.0f64),
                |b, (j, v)| if v.abs() > b.1 { (j, v.abs()) } else { b },
            )
            .0;
        let src = pc.source;
        let span = pc.rows.get(kpeak).copied().unwrap_or(src);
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
            Evidence::num("ISO/TS 18571 rating", r.rating.overall, "", src),
            Evidence::text("ISO/TS 18571 grade", r.rating.grade, src),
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
