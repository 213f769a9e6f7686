//! `injury.hic`: the head injury criterion recomputed from the printed head
//! acceleration, and checked against ATB's own postprocessor where the deck
//! asked for it (card H.12).
//!
//! The resultant acceleration (G) of the H.12 point — the H.1 point the
//! postprocessor control page names — or, without an H.12 card, of the first
//! H.1 point on the head: HIC over windows of at most 15 and 36 ms (and over
//! ATB's own window), the Gadd severity index ∫a^2.5 dt, the peak resultant
//! and the 3 ms clip, all by the trapezoid rule over the printed samples.
//! Where ATB printed HIC and HSI: HSI must agree to its print precision; HIC
//! from the printed samples is close to ATB's but not equal (the
//! postprocessor uses the integrator's finer samples), so it warns beyond
//! 5 % and fails beyond 25 % or when the windows do not overlap.
//!
//! Why: in a fall the number argued over is the HIC. A HIC from samples as
//! coarse as the print interval is a lower bound, and ATB's acceleration is
//! an unfiltered model quantity, not a test channel filtered to SAE J211
//! CFC 1000 — the result says both.

use atb_aou::{AouFile, SeriesItem, SeriesKind, Span, TimeSeries};
use atb_dynamics::injury::{clip, gadd, hic, hic_over, peak, Hic};

use crate::checklist::{fmt_num, fmt_pct};
use crate::{Ctx, Evidence, Finding, Item, Status};

const HIC_WARN: f64 = 0.05;
const HIC_FAIL: f64 = 0.25;

/// The head acceleration series the HIC is computed from.
pub struct HeadSeries<'a> {
    pub series: &'a TimeSeries,
    pub item: usize,
    /// `point on -5 H (Accelerometer (1G))`.
    pub label: String,
    /// How it was chosen (`the H.12 point 2`, `the first H.1 point on the head`).
    pub chosen: String,
    pub chosen_span: Span,
    pub time_s: Vec<f64>,
    pub resultant: &'a [f64],
}

impl HeadSeries<'_> {
    pub fn row(&self, k: usize) -> Span {
        self.series
            .rows
            .get(k)
            .copied()
            .unwrap_or(self.series.source.span)
    }
    /// The print interval, ms (the smallest sample spacing).
    pub fn spacing_ms(&self) -> f64 {
        let d = self
            .time_s
            .windows(2)
            .filter_map(|w| Some((w.get(1)? - w.first()?) * 1000.0))
            .fold(f64::INFINITY, f64::min);
        (d * 1e6).round() / 1e6
    }
}

/// Every H.1 point item in unit order (H.1 items run over several units,
/// three to a unit): (series, item index).
fn h1_points(f: &AouFile) -> Vec<(&TimeSeries, usize)> {
    let mut s: Vec<&TimeSeries> = f
        .time_histories
        .iter()
        .filter(|s| s.kind == SeriesKind::PointAcceleration)
        .collect();
    s.sort_by_key(|x| x.unit);
    s.into_iter()
        .flat_map(|x| (0..x.items.len()).map(move |i| (x, i)))
        .collect()
}

/// The H.12 point's series, or the first head point's.
pub fn head_series(f: &AouFile) -> Option<HeadSeries<'_>> {
    let time_s = |s: &TimeSeries| s.time_ms.iter().map(|t| t / 1000.0).collect::<Vec<_>>();
    let points = h1_points(f);
    let controls = f.injury.iter().find_map(|r| r.controls());
    let (series, item, chosen, span) = match controls {
        Some(([p, _, _], span)) if p > 0 => {
            let (s, i) = *points.get(usize::try_from(p - 1).ok()?)?;
            (s, i, format!("the H.12 point {p} (H.1 point {p})"), span)
        }
        _ => {
            let head = |seg: i64| f.segment(seg.abs()).is_some_and(|s| s.symbol.trim() == "H");
            let (s, i) = *points.iter().find(|(s, i)| matches!(s.items.get(*i), Some(SeriesItem::Point { segment, .. }) if head(*segment)))?;
            (
                s,
                i,
                "the first H.1 point on the head H (no H.12 card)".to_string(),
                s.source.span,
            )
        }
    };
    let resultant = series.series(item, "Res")?;
    Some(HeadSeries {
        series,
        item,
        label: series
            .items
            .get(item)
            .map(|x| x.label())
            .unwrap_or_default(),
        chosen,
        chosen_span: span,
        time_s: time_s(series),
        resultant,
    })
}

/// Decimals of the first number after `=` on a printed line.
fn printed_decimals(f: &AouFile, span: Span) -> usize {
    f.injury
        .iter()
        .flat_map(|r| r.lines.iter())
        .find(|(s, _)| *s == span)
        .and_then(|(_, t)| t.split_once('=').map(|x| x.1.to_string()))
        .and_then(|t| {
            t.split_whitespace()
                .next()
                .map(|w| w.split_once('.').map(|x| x.1.len()).unwrap_or(0))
        })
        .unwrap_or(4)
}

fn window_text(h: &Hic) -> String {
    format!("{}–{} ms", fmt_num(h.t1 * 1000.0), fmt_num(h.t2 * 1000.0))
}

pub fn check(ctx: &Ctx<'_>) -> Item {
    let f = ctx.file;
    let mut item = Item::new(
        "injury.hic",
        "Head injury criterion and severity index from the printed head acceleration",
        "HIC = max over windows of at most 15 or 36 ms of (t2 − t1)·(mean a)^2.5, a the head's resultant \
         acceleration in G and t in s; HSI = ∫ a^2.5 dt (Gadd). We compute both from the printed samples \
         by the trapezoid rule; where ATB's postprocessor printed them (card H.12), HSI must agree to print \
         precision and HIC within 5 % (fail beyond 25 % or without overlapping windows), since ATB integrates \
         finer samples than it prints. A HIC from samples this coarse is a lower bound, and ATB's acceleration \
         is an unfiltered model quantity, not a test channel filtered to SAE J211 CFC 1000.",
    );
    let Some(h) = head_series(f) else {
        item.summary = "no head acceleration is printed (an H.1 point on the head, or the H.12 point), so no HIC can be computed".into();
        return item;
    };
    let (t, a) = (&h.time_s, h.resultant);
    let dt = h.spacing_ms();
    let printed = f
        .injury
        .iter()
        .find(|r| r.hic().is_some() || r.hsi().is_some());
    let atb_hic = printed.and_then(|r| r.hic());
    let atb_hsi = printed.and_then(|r| r.hsi());
    let atb_max = printed.and_then(|r| r.max_resultant());
    let source = format!("unit {} {}", h.series.unit, h.label);
    item.evidence.push(Evidence::text(
        "head acceleration",
        format!("{source}: {}", h.chosen),
        h.chosen_span,
    ));
    item.evidence.push(Evidence::num(
        "print interval",
        dt,
        "ms",
        h.series.source.span,
    ));
    let computed = if printed.is_some() {
        ""
    } else {
        " (computed by atb-audit: the deck has no H.12 card)"
    };
    // HIC15, HIC36.
    let h15 = hic(t, a, 0.015);
    let h36 = hic(t, a, 0.036);
    for (name, v) in [("HIC15", &h15), ("HIC36", &h36)] {
        let Some(v) = v else { continue };
        item.add(Finding {
            subject: name.into(),
            status: Status::Info,
            summary: format!(
                "{name} {} over {}, mean {} G{computed}",
                fmt_num(v.value),
                window_text(v),
                fmt_num(v.average)
            ),
            evidence: vec![
                Evidence::num(
                    format!("{name} (trapezoid over the printed samples)"),
                    v.value,
                    "",
                    h.row(v.i1),
                ),
                Evidence::num(
                    format!("{name} window start"),
                    v.t1 * 1000.0,
                    "ms",
                    h.row(v.i1),
                ),
                Evidence::num(
                    format!("{name} window end"),
                    v.t2 * 1000.0,
                    "ms",
                    h.row(v.i2),
                ),
                Evidence::num(
                    format!("{name} mean resultant over the window"),
                    v.average,
                    "G",
                    h.row(v.i1),
                ),
            ],
        });
    }
    let mut lead = Vec::new();
    // Against ATB's HIC.
    if let Some(p) = atb_hic {
        let dur = (p.end_ms - p.start_ms) / 1000.0;
        let ours = if dur <= 0.015 + dt / 1000.0 { h15 } else { h36 };
        let on_window = hic_over(t, a, p.start_ms / 1000.0, p.end_ms / 1000.0);
        let mut ev = vec![
            Evidence::num("HIC printed by ATB's postprocessor", p.value, "", p.span),
            Evidence::num("its window start", p.start_ms, "ms", p.span),
            Evidence::num("its window end", p.end_ms, "ms", p.span),
        ];
        if let Some(w) = on_window {
            ev.push(Evidence::num(
                "HIC over ATB's window from the printed samples",
                w,
                "",
                h.series.source.span,
            ));
        }
        let (status, summary, short) = match ours {
            Some(o) => {
                ev.push(Evidence::num(
                    "HIC from the printed samples",
                    o.value,
                    "",
                    h.row(o.i1),
                ));
                let rel = o.value / p.value - 1.0;
                let overlap = o.t1 * 1000.0 < p.end_ms && o.t2 * 1000.0 > p.start_ms;
                let status = if !overlap || rel.abs() > HIC_FAIL {
                    Status::Fail
                } else if rel.abs() > HIC_WARN {
                    Status::Warn
                } else {
                    Status::Pass
                };
                let short = format!(
                    "HIC {} over {}–{} ms printed, {} over {} from the samples ({:+.2} %{})",
                    fmt_num(p.value),
                    fmt_num(p.start_ms),
                    fmt_num(p.end_ms),
                    fmt_num(o.value),
                    window_text(&o),
                    rel * 100.0,
                    match status {
                        Status::Pass => ", within 5 %",
                        Status::Warn => ", beyond 5 %",
                        _ if !overlap => ", windows apart",
                        _ => ", beyond 25 %",
                    }
                );
                let verdict = match status {
                    Status::Pass => "within 5 %: the printed HIC follows from the printed acceleration".to_string(),
                    Status::Warn => "beyond 5 %: more than the print's sampling explains".to_string(),
                    _ if !overlap => "the windows do not overlap: the printed HIC does not describe this acceleration".to_string(),
                    _ => "beyond 25 %: the printed HIC does not follow from the printed acceleration".to_string(),
                };
                (
                    status,
                    format!(
                        "ATB printed HIC {} over {}–{} ms, the printed {} ms samples give {} over {} ({}): {verdict}",
                        fmt_num(p.value),
                        fmt_num(p.start_ms),
                        fmt_num(p.end_ms),
                        fmt_num(dt),
                        fmt_num(o.value),
                        window_text(&o),
                        format!("{:+.2} %", rel * 100.0)
                    ),
                    short,
                )
            }
            None => (
                Status::Fail,
                "ATB printed a HIC but the printed head acceleration gives none".to_string(),
                "ATB printed a HIC the samples do not give".to_string(),
            ),
        };
        lead.push(short);
        item.add(Finding {
            subject: "HIC against ATB's postprocessor".into(),
            status,
            summary,
            evidence: ev,
        });
    }
    // HSI.
    let hsi = gadd(t, a);
    let mut ev = vec![Evidence::num(
        "HSI ∫a^2.5 dt (trapezoid over the printed samples)",
        hsi,
        "",
        h.series.source.span,
    )];
    let (status, summary) = match atb_hsi {
        Some((v, span)) => {
            ev.push(Evidence::num(
                "HSI printed by ATB's postprocessor",
                v,
                "",
                span,
            ));
            let tol = 0.5 * 10f64.powi(-(printed_decimals(f, span) as i32));
            let d = hsi - v;
            let status = if d.abs() <= tol + 1e-12 {
                Status::Pass
            } else if (d / v).abs() > HIC_FAIL {
                Status::Fail
            } else {
                Status::Warn
            };
            let s = format!(
                "HSI {} from the printed samples, ATB printed {}{}",
                fmt_num(hsi),
                fmt_num(v),
                if status == Status::Pass {
                    " (equal to print precision)".to_string()
                } else {
                    format!(" ({} beyond print precision)", fmt_pct(d / v * 100.0))
                }
            );
            (status, s)
        }
        None => (Status::Info, format!("HSI {}{computed}", fmt_num(hsi))),
    };
    lead.push(summary.clone());
    item.add(Finding {
        subject: "HSI".into(),
        status,
        summary,
        evidence: ev,
    });
    // Peak resultant and the 3 ms clip.
    if let Some((k, pk)) = peak(a) {
        let tk = t.get(k).copied().unwrap_or(f64::NAN) * 1000.0;
        let mut ev = vec![
            Evidence::num("peak resultant", pk, "G", h.row(k)),
            Evidence::num("time of the peak", tk, "ms", h.row(k)),
        ];
        let mut s = format!("peak resultant {} G at {} ms", fmt_num(pk), fmt_num(tk));
        let mut status = Status::Info;
        if let Some((g, tm, span)) = atb_max {
            ev.push(Evidence::num(
                "maximum head resultant printed by ATB",
                g,
                "G",
                span,
            ));
            ev.push(Evidence::num("its time", tm, "ms", span));
            let same = (g - pk).abs() <= 0.0005 + 1e-12;
            s.push_str(&format!(
                "; ATB printed {} G at {} ms{}",
                fmt_num(g),
                fmt_num(tm),
                if same {
                    " (equal to print precision)"
                } else {
                    ""
                }
            ));
            status = if same { Status::Pass } else { Status::Info };
        }
        if let Some(c3) = clip(t, a, 0.003) {
            ev.push(Evidence::num(
                "3 ms clip (the level exceeded for 3 ms in total)",
                c3,
                "G",
                h.series.source.span,
            ));
            s.push_str(&format!("; 3 ms clip {} G", fmt_num(c3)));
        }
        lead.push(s.clone());
        item.add(Finding {
            subject: "peak resultant and 3 ms clip".into(),
            status,
            summary: s,
            evidence: ev,
        });
    }
    item.add(Finding {
        subject: "sampling".into(),
        status: Status::Info,
        summary: format!(
            "from {source}, {} samples {} ms apart (the print interval): a HIC from samples this coarse is a lower bound; ATB's acceleration is unfiltered, not a test channel filtered to SAE J211 CFC 1000",
            a.len(),
            fmt_num(dt)
        ),
        evidence: vec![],
    });
    let hic_text = match (&h15, &h36) {
        (Some(a15), Some(a36)) => format!(
            "HIC15 {} over {}, HIC36 {} over {}",
            fmt_num(a15.value),
            window_text(a15),
            fmt_num(a36.value),
            window_text(a36)
        ),
        _ => "no HIC (no positive acceleration)".into(),
    };
    item.summary = if atb_hic.is_some() || atb_hsi.is_some() {
        format!(
            "from the printed {} ms samples against ATB's postprocessor: {}",
            fmt_num(dt),
            lead.join("; ")
        )
    } else {
        format!(
            "computed by atb-audit from the printed {} ms samples (no H.12 card): {hic_text}; {}",
            fmt_num(dt),
            lead.join("; ")
        )
    };
    item
}
