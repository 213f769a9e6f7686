//! The report's figures: SVG (plotters) and the CSV of every plotted series.
//! Each figure has units on both axes, a title and a caption saying what to
//! look for.

use atb_aou::{
    AouFile, ForceFunction, FunctionKind, FunctionPart, SeriesItem, SeriesKind, VehicleKind,
};
use atb_checks::checks::contact_combined_law::law;
use atb_checks::checks::contact_stiffness::breaks;
use atb_checks::fingerprint::{best_match, library, LibPart, Match};
use plotters::prelude::*;

use crate::analysis::Analysis;

pub mod grid;
mod initial;

/// One figure: SVG text and the data behind it.
pub struct Figure {
    /// File stem, e.g. `pulse`, `f1-13`.
    pub id: String,
    /// Which report section shows it (a checklist item id).
    pub section: String,
    pub title: String,
    pub caption: String,
    pub svg: String,
    pub csv: String,
}

type DrawResult = Result<(), Box<dyn std::error::Error>>;

const W: u32 = 760;
const H: u32 = 440;
const FONT: &str = "sans-serif";
const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

type Chart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// The common chart: optional title, axes with their descriptions (units).
fn chart<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, plotters::coord::Shift>,
    title: Option<&str>,
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
    x_desc: &str,
    y_desc: &str,
) -> Result<Chart<'a, 'b>, Box<dyn std::error::Error>> {
    let mut b = ChartBuilder::on(area);
    if let Some(t) = title {
        b.caption(t, (FONT, 18));
    }
    let mut c = b
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x, y)?;
    c.configure_mesh().x_desc(x_desc).y_desc(y_desc).draw()?;
    Ok(c)
}

fn svg(
    w: u32,
    h: u32,
    draw: impl FnOnce(DrawingArea<SVGBackend<'_>, plotters::coord::Shift>) -> DrawResult,
) -> String {
    let mut s = String::new();
    {
        let root = SVGBackend::with_string(&mut s, (w, h)).into_drawing_area();
        let _ = root.fill(&WHITE);
        if let Err(e) = draw(root.clone()) {
            let _ = root.draw(&Text::new(
                format!("figure could not be drawn: {e}"),
                (20, 20),
                (FONT, 14),
            ));
        }
        let _ = root.present();
    }
    s
}

/// A padded, non-degenerate range around values.
fn span(vals: impl IntoIterator<Item = f64>) -> std::ops::Range<f64> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals.into_iter().filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !lo.is_finite() {
        return 0.0..1.0;
    }
    if (hi - lo).abs() < 1e-12 {
        return (lo - 1.0)..(hi + 1.0);
    }
    let pad = (hi - lo) * 0.05;
    (lo - pad)..(hi + pad)
}

fn csv_row(v: &[f64]) -> String {
    v.iter()
        .map(|x| {
            if x.is_finite() {
                format!("{x}")
            } else {
                String::new()
            }
        })
        .collect::<Vec<_>>()
        .join(",")
}

fn csv_header(cols: &[String]) -> String {
    cols.iter()
        .map(|c| {
            if c.contains([',', '"']) {
                format!("\"{}\"", c.replace('"', "\"\""))
            } else {
                c.clone()
            }
        })
        .collect::<Vec<_>>()
        .join(",")
}

/// The corner of the plot a legend covers the fewest points in (a box of
/// 45 % of the width and 30 % of the height).
fn emptiest_corner(
    pts: &[(f64, f64)],
    x: std::ops::Range<f64>,
    y: std::ops::Range<f64>,
) -> SeriesLabelPosition {
    let (w, h) = (x.end - x.start, y.end - y.start);
    let count = |left: bool, top: bool| {
        pts.iter()
            .filter(|(px, py)| {
                let fx = (px - x.start) / w;
                let fy = (py - y.start) / h;
                (if left { fx < 0.45 } else { fx > 0.55 })
                    && (if top { fy > 0.7 } else { fy < 0.3 })
            })
            .count()
    };
    [
        (SeriesLabelPosition::UpperRight, count(false, true)),
        (SeriesLabelPosition::UpperLeft, count(true, true)),
        (SeriesLabelPosition::LowerRight, count(false, false)),
        (SeriesLabelPosition::LowerLeft, count(true, false)),
    ]
    .into_iter()
    .min_by_key(|c| c.1)
    .map(|c| c.0)
    .unwrap_or(SeriesLabelPosition::UpperRight)
}

/// The legend box every figure uses.
fn legend<'a, 'b: 'a>(c: &mut Chart<'a, 'b>, pos: SeriesLabelPosition) -> DrawResult {
    c.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .position(pos)
        .draw()?;
    Ok(())
}

/// Part 1's tabulated points, for marking them on a curve.
fn tabulated(func: &ForceFunction) -> Vec<(f64, f64)> {
    match func.parts.first() {
        Some(FunctionPart::Table { points, .. }) => points.iter().map(|p| (p[0], p[1])).collect(),
        _ => vec![],
    }
}

/// A two-column CSV of a curve.
fn points_csv(header: String, pts: &[(f64, f64)]) -> String {
    let mut csv = header + "\n";
    for p in pts {
        csv += &csv_row(&[p.0, p.1]);
        csv.push('\n');
    }
    csv
}

fn units(f: &AouFile) -> (String, String, String) {
    let u = &f.header.units;
    (u.length.clone(), u.mass.clone(), u.time.clone())
}

pub fn all(a: &Analysis) -> Vec<Figure> {
    let mut v = Vec::new();
    v.extend(pulse(a));
    v.extend(initial::figures(a));
    v.extend(force_deflection(a));
    v.extend(rate_functions(a));
    v.extend(combined_law(a));
    v.extend(time_history_figures(a));
    v.extend(fingerprints(a));
    v.extend(sweep_figures(a));
    v.extend(convergence(a));
    v.extend(head_resultant(a));
    if let Some(g) = &a.rerun.grid {
        v.extend(grid::figures(g));
    }
    v
}

fn pulse(a: &Analysis) -> Vec<Figure> {
    let f = &a.file;
    let (l, _, t) = units(f);
    let mut out = Vec::new();
    for (vi, v) in f.vehicles.iter().enumerate() {
        let (time, acc, vel): (Vec<f64>, Vec<f64>, Vec<f64>) = match v.kind {
            VehicleKind::Table => (
                v.pulse.iter().map(|r| r.time_ms).collect(),
                v.pulse.iter().map(|r| r.acc_g).collect(),
                v.pulse.iter().map(|r| r.velocity).collect(),
            ),
            VehicleKind::Spline | VehicleKind::SixDof => (
                v.linear_history.iter().map(|r| r.time_ms).collect(),
                v.linear_history.iter().map(|r| r.acceleration[0]).collect(),
                v.linear_history.iter().map(|r| r.velocity[0]).collect(),
            ),
            VehicleKind::HalfSine => continue,
        };
        if time.len() < 2 {
            continue;
        }
        // Our trapezoid integral of the printed G values, next to ATB's velocity.
        let g = f.header.g;
        let ts = atb_checks::units::time_s(&t).unwrap_or(1.0);
        let mut integ = vec![vel.first().copied().unwrap_or(0.0)];
        for k in 1..time.len() {
            let dt = (time[k] - time[k - 1]) / 1000.0 / ts;
            let prev = integ.last().copied().unwrap_or(0.0);
            integ.push(prev - g * 0.5 * (acc[k] + acc[k - 1]) * dt);
        }
        let dv = integ.last().copied().unwrap_or(0.0) - integ.first().copied().unwrap_or(0.0);
        let mph = dv
            * 0.0254
            * atb_checks::units::MPH_PER_M_S
            * atb_checks::units::length_m(&l)
                .map(|m| m / 0.0254)
                .unwrap_or(1.0);
        let vel_u = format!("{l}/{t}");
        let s = svg(W, H + 160, |root| {
            let (top, bottom) = root.split_vertically(280);
            let mut c = chart(
                &top,
                Some(&format!("Vehicle pulse: {}", v.title)),
                span(time.iter().copied()),
                span(acc.iter().copied()),
                "time (ms)",
                "deceleration (G)",
            )?;
            c.draw_series(LineSeries::new(
                time.iter().copied().zip(acc.iter().copied()),
                colour(0).stroke_width(2),
            ))?;
            c.draw_series(
                time.iter()
                    .copied()
                    .zip(acc.iter().copied())
                    .map(|p| Circle::new(p, 3, colour(0).filled())),
            )?;
            let mut c2 = chart(
                &bottom,
                None,
                span(time.iter().copied()),
                span(vel.iter().copied().chain(integ.iter().copied())),
                "time (ms)",
                &format!("velocity ({vel_u})"),
            )?;
            c2.draw_series(LineSeries::new(
                time.iter().copied().zip(vel.iter().copied()),
                colour(1).stroke_width(2),
            ))?
            .label("ATB's printed velocity")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour(1)));
            c2.draw_series(LineSeries::new(
                time.iter().copied().zip(integ.iter().copied()),
                colour(2).stroke_width(1),
            ))?
            .label(format!(
                "trapezoid integral: Δv = {:.2} {vel_u} ({:.2} mph)",
                dv.abs(),
                mph.abs()
            ))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour(2)));
            if let Some(last) = integ.last() {
                c2.draw_series(LineSeries::new(
                    vec![(time[0], *last), (*time.last().unwrap_or(&0.0), *last)],
                    BLACK.mix(0.4),
                ))?;
            }
            legend(&mut c2, SeriesLabelPosition::UpperRight)?;
            Ok(())
        });
        let mut csv = csv_header(&[
            "time (ms)".into(),
            "deceleration (G)".into(),
            format!("ATB velocity ({vel_u})"),
            format!("trapezoid velocity ({vel_u})"),
        ]) + "\n";
        for (((t, a), v), i) in time.iter().zip(&acc).zip(&vel).zip(&integ) {
            csv += &csv_row(&[*t, *a, *v, *i]);
            csv.push('\n');
        }
        out.push(Figure {
            id: format!("pulse-{}", vi + 1),
            section: "pulse.delta_v".into(),
            title: format!("Vehicle pulse and integrated velocity ({})", v.title),
            caption: format!(
                "Top: the tabulated deceleration (G, positive = deceleration along the vehicle's x). Bottom: ATB's printed velocity and our trapezoid integral of the same table; the horizontal line marks the final velocity. |Δv| = {:.2} {vel_u} = {:.2} mph. The two velocity curves must coincide; the Δv must be the case's.",
                dv.abs(),
                mph.abs()
            ),
            svg: s,
            csv,
        });
    }
    out
}

/// Functions used in a given slot role by any contact.
fn used(f: &AouFile, slot: usize, negative: Option<bool>) -> Vec<i64> {
    let mut v: Vec<i64> = f
        .plane_contacts
        .iter()
        .map(|c| c.functions)
        .chain(f.segment_contacts.iter().map(|c| c.functions))
        .filter_map(|fs| fs.get(slot).copied())
        .filter(|n| *n != 0 && negative.is_none_or(|neg| (*n < 0) == neg))
        .map(|n| n.abs())
        .collect();
    v.sort();
    v.dedup();
    v
}

fn curve_points(func: &ForceFunction, lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let mut xs: Vec<f64> = (0..=300)
        .map(|i| lo + (hi - lo) * i as f64 / 300.0)
        .collect();
    xs.extend(
        func.breakpoints()
            .into_iter()
            .filter(|x| *x >= lo && *x <= hi),
    );
    xs.sort_by(f64::total_cmp);
    xs.into_iter().map(|x| (x, func.eval(x))).collect()
}

fn force_deflection(a: &Analysis) -> Vec<Figure> {
    let f = &a.file;
    let (l, force, _) = units(f);
    let mut out = Vec::new();
    for n in used(f, 0, None) {
        let Some(func) = f.function(n) else { continue };
        if func.kind() == FunctionKind::Constant {
            continue;
        }
        let end = func.range_end();
        let hi = (end * 1.25).max(1e-6);
        let pts = curve_points(func, 0.0_f64.min(func.d0()), hi);
        let tab = tabulated(func);
        let extrap_from = match func.parts.first() {
            Some(FunctionPart::Table { points, .. }) => {
                breaks(points, a.checklist.thresholds.slope_jump_factor)
                    .first()
                    .map(|b| b.at)
            }
            _ => None,
        };
        let s = svg(W, H, |root| {
            let yr = span(pts.iter().map(|p| p.1).chain(std::iter::once(0.0)));
            let mut c = chart(
                &root,
                Some(&format!("F1: function {} {}", func.number, func.title)),
                span(pts.iter().map(|p| p.0)),
                yr.clone(),
                &format!("deflection C ({l})"),
                &format!("force ({force})"),
            )?;
            if let Some(x0) = extrap_from {
                c.draw_series(std::iter::once(Rectangle::new(
                    [(x0, yr.start), (end.min(hi), yr.end)],
                    RGBColor(255, 160, 160).mix(0.25).filled(),
                )))?
                .label(format!(
                    "beyond the first slope break at {x0} {l} (extrapolated?)"
                ))
                .legend(|(x, y)| {
                    Rectangle::new(
                        [(x, y - 5), (x + 20, y + 5)],
                        RGBColor(255, 160, 160).mix(0.5).filled(),
                    )
                });
            }
            if end < hi {
                c.draw_series(std::iter::once(Rectangle::new(
                    [(end, yr.start), (hi, yr.end)],
                    RGBColor(160, 160, 160).mix(0.25).filled(),
                )))?
                .label(format!(
                    "beyond |D1| = {end} {l}: ATB holds the force (saturation)"
                ))
                .legend(|(x, y)| {
                    Rectangle::new(
                        [(x, y - 5), (x + 20, y + 5)],
                        RGBColor(160, 160, 160).mix(0.5).filled(),
                    )
                });
            }
            c.draw_series(LineSeries::new(pts.clone(), colour(0).stroke_width(2)))?
                .label("F1(C) as ATB evaluates it")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour(0)));
            c.draw_series(tab.iter().map(|p| Circle::new(*p, 4, colour(1).filled())))?
                .label("tabulated points")
                .legend(|(x, y)| Circle::new((x + 10, y), 4, colour(1).filled()));
            legend(&mut c, SeriesLabelPosition::UpperLeft)?;
            Ok(())
        });
        let csv = points_csv(
            csv_header(&[format!("deflection ({l})"), format!("F{n} ({force})")]),
            &pts,
        );
        out.push(Figure {
            id: format!("f1-{n}"),
            section: "contact.stiffness".into(),
            title: format!("Force–deflection function {n} {}", func.title),
            caption: format!(
                "F1 as ATB evaluates it (tabulated points marked). Shaded red: beyond the first point where the table's slope or spacing jumps — usually where measurement ends and extrapolation begins. Shaded grey: beyond |D1| = {end} {l}, where ATB holds the force constant. The slope is the stiffness: compare it with what a seat can do (~50–300 {force}/{l})."
            ),
            svg: s,
            csv,
        });
    }
    out
}

fn rate_functions(a: &Analysis) -> Vec<Figure> {
    let f = &a.file;
    let (l, _, t) = units(f);
    let mut out = Vec::new();
    let mut ns = used(f, 2, Some(true));
    ns.extend(used(f, 3, Some(true)));
    ns.sort();
    ns.dedup();
    for n in ns {
        let Some(func) = f.function(n) else { continue };
        let lo = func.d0().min(0.0);
        let hi = func
            .range_end()
            .max(func.breakpoints().last().copied().unwrap_or(1.0))
            * 1.1;
        let pts = curve_points(func, lo, hi);
        let tab = tabulated(func);
        let s = svg(W, H, |root| {
            let mut c = chart(
                &root,
                Some(&format!("Rate function {} {}", func.number, func.title)),
                span(pts.iter().map(|p| p.0)),
                span(pts.iter().map(|p| p.1).chain(std::iter::once(0.0))),
                &format!("deflection rate Ċ ({l}/{t})"),
                "factor (dimensionless)",
            )?;
            c.draw_series(LineSeries::new(pts.clone(), colour(0).stroke_width(2)))?;
            c.draw_series(tab.iter().map(|p| Circle::new(*p, 4, colour(1).filled())))?;
            Ok(())
        });
        let csv = points_csv(
            csv_header(&[format!("rate ({l}/{t})"), format!("F{n}")]),
            &pts,
        );
        out.push(Figure {
            id: format!("rate-{n}"),
            section: "function.rate_factor_shape".into(),
            title: format!("Rate function {n} {}", func.title),
            caption: "A rate factor multiplies F2(C) (slot 3) or adds to the force (slot 4). A factor that is 0 at zero rate and 0 again at high rate, with its peak at a few in/s, hides the rate term from both limits while every impact passes through the peak.".into(),
            svg: s,
            csv,
        });
    }
    out
}

fn combined_law(a: &Analysis) -> Vec<Figure> {
    let f = &a.file;
    let (l, force, t) = units(f);
    let mut seen: Vec<[i64; 4]> = Vec::new();
    let mut out = Vec::new();
    for c in f
        .plane_contacts
        .iter()
        .map(|c| c.functions)
        .chain(f.segment_contacts.iter().map(|c| c.functions))
    {
        let key = [c[0], c[1], c[2], c[3]];
        if seen.contains(&key) {
            continue;
        }
        let Some(lw) = law(f, &c) else { continue };
        seen.push(key);
        let rates = [0.0, 1.0, 5.0, 20.0, 50.0, 100.0, 200.0];
        let end = lw.f1.range_end().min(3.0).max(0.5);
        let cs: Vec<f64> = (0..=200).map(|i| end * i as f64 / 200.0).collect();
        let series: Vec<Vec<(f64, f64)>> = rates
            .iter()
            .map(|r| cs.iter().map(|x| (*x, lw.force(*x, *r))).collect())
            .collect();
        let s = svg(W, H, |root| {
            let mut ch = chart(
                &root,
                Some(&format!(
                    "Combined law F1 + F2·F3 + F4: functions {:?}",
                    key
                )),
                0.0..end,
                span(
                    series
                        .iter()
                        .flatten()
                        .map(|p| p.1)
                        .chain(std::iter::once(0.0)),
                ),
                &format!("deflection C ({l})"),
                &format!("normal force ({force})"),
            )?;
            for (i, (r, pts)) in rates.iter().zip(&series).enumerate() {
                ch.draw_series(LineSeries::new(pts.clone(), colour(i).stroke_width(2)))?
                    .label(format!("Ċ = {r} {l}/{t}"))
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour(i)));
            }
            legend(&mut ch, SeriesLabelPosition::UpperLeft)?;
            Ok(())
        });
        let mut header = vec![format!("deflection ({l})")];
        header.extend(rates.iter().map(|r| format!("F at {r} {l}/{t} ({force})")));
        let mut csv = csv_header(&header) + "\n";
        for (k, x) in cs.iter().enumerate() {
            let mut row = vec![*x];
            row.extend(
                series
                    .iter()
                    .map(|s| s.get(k).map(|p| p.1).unwrap_or(f64::NAN)),
            );
            csv += &csv_row(&row);
            csv.push('\n');
        }
        out.push(Figure {
            id: format!("combined-{}", key.iter().map(|n| n.to_string()).collect::<Vec<_>>().join("_")),
            section: "contact.combined_law".into(),
            title: format!("Combined contact law, functions {key:?}"),
            caption: "The normal force ATB applies, F1(min(C, DMAX)) + F2(C)·F3(Ċ) + F4(Ċ), against deflection for several deflection rates. If the curves at a few in/s lie far above the zero-rate curve, the contact is much stiffer in an impact than F1 suggests.".into(),
            svg: s,
            csv,
        });
    }
    out
}

fn time_history_figures(a: &Analysis) -> Vec<Figure> {
    let f = &a.file;
    let (l, force, t) = units(f);
    let mut out = Vec::new();
    for r in &a.reconstructions {
        let id = format!("u{}-{}", r.unit, r.item + 1);
        let rates = &r.result.rate;
        let pts: Vec<(f64, f64)> = r
            .deflection
            .iter()
            .copied()
            .zip(rates.iter().copied())
            .filter(|(c, _)| *c > 0.0)
            .collect();
        let s1 = svg(W, H, |root| {
            let mut c = chart(
                &root,
                Some(&format!("Deflection rate vs deflection: {}", r.label)),
                span(pts.iter().map(|p| p.0)),
                span(pts.iter().map(|p| p.1)),
                &format!("deflection C ({l})"),
                &format!("rate Ċ ({l}/{t}), finite difference"),
            )?;
            c.draw_series(LineSeries::new(pts.clone(), colour(0)))?;
            c.draw_series(pts.iter().map(|p| Circle::new(*p, 2, colour(0).filled())))?;
            Ok(())
        });
        let mut csv1 = csv_header(&[
            "time (ms)".into(),
            format!("deflection ({l})"),
            format!("rate ({l}/{t})"),
        ]) + "\n";
        for k in 0..r.time_ms.len() {
            csv1 += &csv_row(&[
                r.time_ms[k],
                r.deflection[k],
                rates.get(k).copied().unwrap_or(f64::NAN),
            ]);
            csv1.push('\n');
        }
        out.push(Figure {
            id: format!("rate-vs-deflection-{id}"),
            section: "reconstruct.contact_force".into(),
            title: format!("Deflection rate vs deflection, {}", r.label),
            caption: "The printed deflection and its backward-difference rate (ATB's own rate uses the unprinted last sub-step). The rates the contact actually sees tell which part of a rate function matters.".into(),
            svg: s1,
            csv: csv1,
        });
        let tm = &r.time_ms;
        let s2 = svg(W, H, |root| {
            let mut c = chart(
                &root,
                Some(&format!(
                    "Reconstructed vs printed normal force: {}",
                    r.label
                )),
                span(tm.iter().copied()),
                span(
                    r.printed
                        .iter()
                        .copied()
                        .chain(r.result.upper.iter().copied())
                        .chain(std::iter::once(0.0)),
                ),
                "time (ms)",
                &format!("normal force ({force})"),
            )?;
            c.draw_series(
                tm.iter()
                    .zip(r.result.lower.iter().zip(&r.result.upper))
                    .map(|(x, (lo, hi))| {
                        PathElement::new(vec![(*x, *lo), (*x, *hi)], RGBColor(180, 180, 180))
                    }),
            )?
            .label("band allowed by the deflection's rounding")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RGBColor(180, 180, 180)));
            c.draw_series(LineSeries::new(
                tm.iter().copied().zip(r.printed.iter().copied()),
                colour(0).stroke_width(2),
            ))?
            .label("printed by ATB")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour(0)));
            c.draw_series(LineSeries::new(
                tm.iter()
                    .copied()
                    .zip(r.result.reconstructed.iter().copied()),
                colour(1).stroke_width(1),
            ))?
            .label("recomputed from the printed deflection")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour(1)));
            legend(&mut c, SeriesLabelPosition::UpperRight)?;
            Ok(())
        });
        let mut csv2 = csv_header(&[
            "time (ms)".into(),
            format!("printed normal force ({force})"),
            format!("reconstructed ({force})"),
            format!("band low ({force})"),
            format!("band high ({force})"),
        ]) + "\n";
        let g = |v: &[f64], k: usize| v.get(k).copied().unwrap_or(f64::NAN);
        for (k, t) in tm.iter().enumerate() {
            csv2 += &csv_row(&[
                *t,
                g(&r.printed, k),
                g(&r.result.reconstructed, k),
                g(&r.result.lower, k),
                g(&r.result.upper, k),
            ]);
            csv2.push('\n');
        }
        out.push(Figure {
            id: format!("reconstruction-{id}"),
            section: "reconstruct.contact_force".into(),
            title: format!("Reconstructed vs printed contact force, {}", r.label),
            caption: format!(
                "ATB's printed normal force and the force the case's functions give for the printed deflection (hysteresis carried along). Grey: the range of forces the deflection's 0.001 rounding allows. RMS error {:.2} {force} ({:.1} % of peak); beyond the rounding band {:.2} {force}; {}.",
                r.result.rms_error,
                r.result.rms_fraction * 100.0,
                r.result.rms_error_beyond_rounding,
                match &r.result.rating {
                    Some(x) => format!(
                        "ISO/TS 18571 {:.3} ({}) over the {} samples where either force is non-zero",
                        x.overall, x.grade, r.result.samples_compared
                    ),
                    None => "no sample to rate".to_string(),
                }
            ),
            svg: s2,
            csv: csv2,
        });
    }
    for s in f
        .time_histories
        .iter()
        .filter(|s| s.kind == SeriesKind::JointForce)
    {
        let label = match s.items.first() {
            Some(SeriesItem::JointForce {
                name,
                on,
                reference,
                ..
            }) => format!("{name} on {on} in {reference} reference"),
            _ => s.title.clone(),
        };
        let cols: Vec<(String, Vec<f64>)> = ["Force X", "Force Y", "Force Z"]
            .iter()
            .filter_map(|n| s.series(0, n).map(|v| (n.to_string(), v.to_vec())))
            .collect();
        let unit = s
            .columns
            .first()
            .map(|c| c.unit.clone())
            .unwrap_or_default();
        let svgs = svg(W, H, |root| {
            let mut c = chart(
                &root,
                Some(&format!("Joint force: {label}")),
                span(s.time_ms.iter().copied()),
                span(cols.iter().flat_map(|c| c.1.iter().copied())),
                "time (ms)",
                &format!("joint force ({unit})"),
            )?;
            for (i, (n, v)) in cols.iter().enumerate() {
                c.draw_series(LineSeries::new(
                    s.time_ms.iter().copied().zip(v.iter().copied()),
                    colour(i).stroke_width(2),
                ))?
                .label(n.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour(i)));
            }
            legend(&mut c, SeriesLabelPosition::UpperRight)?;
            Ok(())
        });
        let mut header = vec!["time (ms)".to_string()];
        header.extend(cols.iter().map(|(n, _)| format!("{n} ({unit})")));
        let mut csv = csv_header(&header) + "\n";
        for k in 0..s.time_ms.len() {
            let mut row = vec![s.time_ms[k]];
            row.extend(cols.iter().map(|c| c.1.get(k).copied().unwrap_or(f64::NAN)));
            csv += &csv_row(&row);
            csv.push('\n');
        }
        out.push(Figure {
            id: format!("joint-force-u{}", s.unit),
            section: "joint.lumbar_shear".into(),
            title: format!("Joint force vs time, {label}"),
            caption: "The H.9 joint force (ATB prints it ×100; shown in lb). X is the anterior–posterior (shear) component in the reference segment's axes: the number compared with lumbar tolerance data.".into(),
            svg: svgs,
            csv,
        });
    }
    out
}

fn fingerprints(a: &Analysis) -> Vec<Figure> {
    let f = &a.file;
    let lib = library();
    let mut out = Vec::new();
    for func in &f.functions {
        let Some((m, twin)) = best_match(func, &lib) else {
            continue;
        };
        if matches!(m, Match::SameTablePoints) {
            continue; // only identical and scaled twins are overlaid
        }
        let lo = func.d0().min(0.0);
        let hi = func.range_end().max(1.0) * 1.1;
        let case_pts = curve_points(func, lo, hi);
        let twin_pts: Vec<(f64, f64)> = match twin.parts.first() {
            Some(LibPart::Table { points }) => points.iter().map(|p| (p[0], p[1])).collect(),
            Some(LibPart::Polynomial { coefficients }) => (0..=100)
                .map(|i| lo + (hi - lo) * i as f64 / 100.0)
                .map(|x| {
                    let xe = x.clamp(twin.d[0], twin.d[1].abs());
                    (
                        x,
                        coefficients.iter().rev().fold(0.0, |acc, c| acc * xe + c),
                    )
                })
                .collect(),
            _ => continue,
        };
        let s = svg(W, H, |root| {
            let mut c = chart(
                &root,
                Some(&format!(
                    "Function {} vs ATB example function {}",
                    func.number, twin.number
                )),
                span(case_pts.iter().map(|p| p.0)),
                span(case_pts.iter().chain(&twin_pts).map(|p| p.1)),
                "argument (deflection or rate, file units)",
                "function value (file units)",
            )?;
            c.draw_series(LineSeries::new(
                twin_pts.clone(),
                colour(1).stroke_width(4).filled(),
            ))?
            .label(format!("example function {} {}", twin.number, twin.title))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour(1)));
            c.draw_series(LineSeries::new(case_pts.clone(), colour(0).stroke_width(2)))?
                .label(format!("case function {} {}", func.number, func.title))
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour(0)));
            legend(&mut c, SeriesLabelPosition::UpperRight)?;
            Ok(())
        });
        let mut csv = "argument,case function,example function\n".to_string();
        for p in &case_pts {
            let tw = twin_pts
                .iter()
                .min_by(|a, b| (a.0 - p.0).abs().total_cmp(&(b.0 - p.0).abs()))
                .map(|q| q.1)
                .unwrap_or(f64::NAN);
            csv += &csv_row(&[p.0, p.1, tw]);
            csv.push('\n');
        }
        let what = match m {
            Match::Identical => "identical to".to_string(),
            Match::Scaled(k) => format!("{k:.4}× "),
            Match::SameTablePoints => "on the same points as".to_string(),
        };
        out.push(Figure {
            id: format!("fingerprint-{}", func.number),
            section: "function.example_fingerprint".into(),
            title: format!("Case function {} and its ATB-example twin", func.number),
            caption: format!("The case's function {} (thin) over function {} of the {} (thick): the case function is {what} the example's. Functions copied from an example deck describe the example's fixture, not the case's seat.", func.number, twin.number, twin.example),
            svg: s,
            csv,
        });
    }
    out
}

fn sweep_figures(a: &Analysis) -> Vec<Figure> {
    let Some(cs) = &a.sweep else { return vec![] };
    let sw = &cs.sweep;
    let mut ks: Vec<f64> = sw.table.iter().map(|c| c.k).collect();
    ks.sort_by(f64::total_cmp);
    ks.dedup();
    let mut dvs: Vec<f64> = sw.table.iter().map(|c| c.dv).collect();
    dvs.sort_by(f64::total_cmp);
    dvs.dedup();
    let mph = |v: f64| v * 0.0254 * atb_checks::units::MPH_PER_M_S;
    let mut out = Vec::new();
    let s1 = svg(W, H, |root| {
        let mut c = chart(
            &root,
            Some("Rod model: peak lumbar shear vs Δv"),
            span(dvs.iter().map(|v| mph(*v))),
            span(
                sw.table
                    .iter()
                    .map(|c| c.peak_shear)
                    .chain(std::iter::once(0.0)),
            ),
            "Δv (mph)",
            "peak shear at the lower joint (lb)",
        )?;
        for (i, k) in ks.iter().enumerate() {
            let pts: Vec<(f64, f64)> = sw
                .table
                .iter()
                .filter(|c| c.k == *k)
                .map(|c| (mph(c.dv), c.peak_shear))
                .collect();
            c.draw_series(LineSeries::new(pts.clone(), colour(i).stroke_width(2)))?
                .label(format!("k = {k} lb/in"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour(i)));
            c.draw_series(pts.iter().map(|p| Circle::new(*p, 3, colour(i).filled())))?;
        }
        legend(&mut c, SeriesLabelPosition::UpperLeft)?;
        Ok(())
    });
    let mut csv1 =
        "k (lb/in),dv (mph),peak shear (lb),peak total contact force (lb),c max (in)\n".to_string();
    for c in &sw.table {
        csv1 += &csv_row(&[
            c.k,
            mph(c.dv),
            c.peak_shear,
            c.peak_total_contact_force,
            c.c_max,
        ]);
        csv1.push('\n');
    }
    let w = cs.weights;
    out.push(Figure {
        id: "rod-shear-vs-dv".into(),
        section: "rod_model".into(),
        title: "Rod model: peak shear vs Δv for several backrest stiffnesses".into(),
        caption: format!("Rigid three-mass rod (weights {:.1}, {:.1}, {:.1} lb from the case's segments) meeting linear backrest springs at closing speed Δv, no friction: the appendix's idealisation. Shear grows linearly with Δv and like √k.", w[0], w[1], w[2]),
        svg: s1,
        csv: csv1,
    });
    let s2 = svg(W, H, |root| {
        let mut c = chart(
            &root,
            Some("Iso-shear contours (lb)"),
            span(dvs.iter().map(|v| mph(*v))),
            span(ks.iter().copied()),
            "Δv (mph)",
            "backrest stiffness k (lb/in)",
        )?;
        for (i, line) in sw.contours.iter().enumerate() {
            for (j, pl) in line.lines.iter().enumerate() {
                let s = c.draw_series(LineSeries::new(
                    pl.iter().map(|p| (mph(p[0]), p[1])),
                    colour(i).stroke_width(2),
                ))?;
                if j == 0 {
                    s.label(format!("{} lb", line.level)).legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], colour(i))
                    });
                }
            }
        }
        legend(&mut c, SeriesLabelPosition::UpperRight)?;
        Ok(())
    });
    let mut csv2 = "level (lb),polyline,dv (mph),k (lb/in)\n".to_string();
    for line in &sw.contours {
        for (j, pl) in line.lines.iter().enumerate() {
            for p in pl {
                csv2 += &format!("{},{},{},{}\n", line.level, j, mph(p[0]), p[1]);
            }
        }
    }
    out.push(Figure {
        id: "rod-iso-shear".into(),
        section: "rod_model".into(),
        title: "Iso-shear contours over stiffness and Δv".into(),
        caption: "Lines of equal peak shear (marching squares over the sweep grid). Where the lines are steep in k, the modelled stiffness decides the result as much as the crash severity.".into(),
        svg: s2,
        csv: csv2,
    });
    let s3 = svg(W, H, |root| {
        let mut c = chart(
            &root,
            Some(&format!(
                "Amplification of shear: {} lb/in over k",
                sw.reference_k
            )),
            span(dvs.iter().map(|v| mph(*v))),
            span(
                sw.amplification
                    .iter()
                    .map(|a| a.factor)
                    .chain(cs.predicted.iter().map(|p| p.1))
                    .chain(std::iter::once(1.0)),
            ),
            "Δv (mph)",
            "amplification factor (dimensionless)",
        )?;
        for (i, k) in ks.iter().enumerate().filter(|(_, k)| **k != sw.reference_k) {
            let pts: Vec<(f64, f64)> = sw
                .amplification
                .iter()
                .filter(|a| a.k == *k)
                .map(|a| (mph(a.dv), a.factor))
                .collect();
            c.draw_series(LineSeries::new(pts, colour(i).stroke_width(1)))?
                .label(format!("k = {k} lb/in"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour(i)));
        }
        if let (Some(m), Some(s)) = (cs.modeled_k, cs.measured_k) {
            let pts: Vec<(f64, f64)> = cs.predicted.iter().map(|p| (mph(p.0), p.1)).collect();
            c.draw_series(LineSeries::new(pts.clone(), BLACK.stroke_width(3)))?
                .label(format!(
                    "this case: modelled {m:.0} over measured {s:.0} lb/in"
                ))
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
            c.draw_series(pts.iter().map(|p| Circle::new(*p, 4, BLACK.filled())))?;
        }
        legend(&mut c, SeriesLabelPosition::UpperRight)?;
        Ok(())
    });
    let mut csv3 = "k (lb/in),dv (mph),amplification\n".to_string();
    for am in &sw.amplification {
        csv3 += &csv_row(&[am.k, mph(am.dv), am.factor]);
        csv3.push('\n');
    }
    for p in &cs.predicted {
        csv3 += &format!("case modelled/measured,{},{}\n", mph(p.0), p.1);
    }
    out.push(Figure {
        id: "rod-amplification".into(),
        section: "rod_model".into(),
        title: "Amplification factor of the shear".into(),
        caption: "How much larger the peak shear is with the reference stiffness than with each k (without friction √(k_ref/k)); the thick line is this case: the stiffness it models (the combined law's effective stiffness) over the stiffness its F1 table measured.".into(),
        svg: s3,
        csv: csv3,
    });
    out
}

/// The head's resultant acceleration with the HIC windows shaded.
fn head_resultant(a: &Analysis) -> Vec<Figure> {
    use atb_checks::checks::injury_hic::head_series;
    use atb_dynamics::injury::hic;
    let f = &a.file;
    let Some(h) = head_series(f) else {
        return vec![];
    };
    let ms: Vec<f64> = h.time_s.iter().map(|t| t * 1000.0).collect();
    let pts: Vec<(f64, f64)> = ms
        .iter()
        .copied()
        .zip(h.resultant.iter().copied())
        .collect();
    let h15 = hic(&h.time_s, h.resultant, 0.015);
    let h36 = hic(&h.time_s, h.resultant, 0.036);
    let atb = f.injury.iter().find_map(|r| r.hic());
    let ymax = h.resultant.iter().copied().fold(0.0, f64::max) * 1.1 + 1e-9;
    let s = svg(W, H, |root| {
        let mut c = chart(
            &root,
            Some(&format!("Head resultant acceleration: {}", h.label)),
            span(ms.iter().copied()),
            0.0..ymax,
            "time (ms)",
            "resultant acceleration (G)",
        )?;
        for (k, (name, w)) in [("HIC36", &h36), ("HIC15", &h15)].iter().enumerate() {
            if let Some(w) = w {
                let col = colour(k + 2);
                c.draw_series(std::iter::once(Rectangle::new(
                    [(w.t1 * 1000.0, 0.0), (w.t2 * 1000.0, ymax)],
                    col.mix(0.18).filled(),
                )))?
                .label(format!(
                    "{name} {} over {}–{} ms",
                    atb_checks::checklist::fmt_num(w.value),
                    w.t1 * 1000.0,
                    w.t2 * 1000.0
                ))
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 20, y + 5)], col.mix(0.4).filled())
                });
            }
        }
        if let Some(p) = atb {
            for x in [p.start_ms, p.end_ms] {
                c.draw_series(DashedLineSeries::new(
                    vec![(x, 0.0), (x, ymax)],
                    5,
                    4,
                    BLACK.stroke_width(1),
                ))?;
            }
            c.draw_series(std::iter::once(PathElement::new(
                vec![(p.start_ms, 0.0), (p.start_ms, 0.0)],
                BLACK,
            )))?
            .label(format!(
                "ATB's HIC {} window {}–{} ms (dashed)",
                p.value, p.start_ms, p.end_ms
            ))
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 6, y), (x + 10, y), (x + 16, y)], BLACK)
            });
        }
        c.draw_series(LineSeries::new(pts.clone(), colour(0).stroke_width(2)))?
            .label("printed resultant (linear between samples)")
            .legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour(0).stroke_width(2))
            });
        c.draw_series(pts.iter().map(|p| Circle::new(*p, 2, colour(0).filled())))?;
        let x = span(ms.iter().copied());
        legend(&mut c, emptiest_corner(&pts, x, 0.0..ymax))?;
        Ok(())
    });
    let csv = points_csv("time (ms),resultant (G)".into(), &pts);
    vec![Figure {
        id: "head-resultant".into(),
        section: "injury.hic".into(),
        title: format!("Head resultant acceleration ({}) with the HIC windows", h.chosen),
        caption: "The printed resultant at the HIC point, each printed sample a dot; the shaded bands are the windows of HIC15 and HIC36 computed from these samples by the trapezoid rule, the dashed lines ATB's own window where its postprocessor printed one. Samples at the print interval miss what happens between them: a HIC from them is a lower bound.".into(),
        svg: s,
        csv,
    }]
}

fn convergence(a: &Analysis) -> Vec<Figure> {
    let f = &a.file;
    let cf = &f.diagnostics.convergence_failures;
    if cf.is_empty() {
        return vec![];
    }
    let mut segs: Vec<String> = cf.iter().map(|c| c.segment.clone()).collect();
    segs.sort();
    segs.dedup();
    let t = &f.header.units.time;
    let s = svg(W, H, |root| {
        let mut c = chart(
            &root,
            Some("Integrator convergence failures over time"),
            span(cf.iter().map(|c| c.time_s).chain(std::iter::once(0.0))),
            -0.5..(segs.len() as f64 - 0.5),
            &format!("time ({t})"),
            "segment (index in legend)",
        )?;
        for (i, sname) in segs.iter().enumerate() {
            let pts: Vec<(f64, f64)> = cf
                .iter()
                .filter(|c| c.segment == *sname)
                .map(|c| (c.time_s, i as f64))
                .collect();
            c.draw_series(pts.iter().map(|p| Circle::new(*p, 4, colour(i).filled())))?
                .label(format!("{i}: {sname}"))
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, colour(i).filled()));
        }
        legend(&mut c, SeriesLabelPosition::UpperRight)?;
        Ok(())
    });
    let mut csv = csv_header(&[
        format!("time ({t})"),
        "segment".into(),
        "quantity".into(),
        format!("step H ({t})"),
        "line".into(),
    ]) + "\n";
    for c in cf {
        csv += &format!(
            "{},{},{},{},{}\n",
            c.time_s, c.segment, c.quantity, c.step, c.span.line
        );
    }
    vec![Figure {
        id: "convergence".into(),
        section: "integration.convergence".into(),
        title: "Convergence failures over time".into(),
        caption: "Each dot is a step the integrator did not accept and continued anyway. Clusters during the impact, or on the segments whose forces matter, weaken those results.".into(),
        svg: s,
        csv,
    }]
}
