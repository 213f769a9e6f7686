//! Figures of a counterfactual grid run with ATB: peak lumbar shear against
//! Δv for each stiffness, the iso-shear contours, and the amplification of
//! the stiffest column over each — ATB's results solid, the rod model's
//! prediction for the same points dashed, failed and unconverged runs
//! marked.

use atb_rerun::grid::{GridResult, RunStatus};
use plotters::prelude::*;

use super::{chart, colour, csv_header, csv_row, legend, span, svg, Figure, H, W};

pub fn figures(g: &GridResult) -> Vec<Figure> {
    vec![shear_vs_dv(g), iso_shear(g), amplification(g)]
}

fn shear_vs_dv(g: &GridResult) -> Figure {
    let s = svg(W, H, |root| {
        let ys = g
            .runs
            .iter()
            .flat_map(|r| [r.peak_shear_lb, r.rod_shear_lb])
            .flatten()
            .chain(std::iter::once(0.0));
        let mut c = chart(
            &root,
            Some("ATB re-runs: peak lumbar shear vs Δv"),
            span(g.dvs.iter().copied()),
            span(ys),
            "Δv (mph)",
            "peak lumbar A-P shear (lb)",
        )?;
        for (i, k) in g.ks.iter().enumerate() {
            let col = colour(i);
            let runs: Vec<_> = g.runs.iter().filter(|r| r.k_lb_in == Some(*k)).collect();
            let atb: Vec<(f64, f64)> = runs
                .iter()
                .filter(|r| r.status != RunStatus::Failed)
                .filter_map(|r| Some((r.dv_mph?, r.peak_shear_lb?)))
                .collect();
            c.draw_series(LineSeries::new(atb.clone(), col.stroke_width(2)))?
                .label(format!("ATB, k = {k} lb/in"))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2))
                });
            for r in &runs {
                let (Some(dv), Some(v)) = (r.dv_mph, r.peak_shear_lb) else {
                    continue;
                };
                match r.status {
                    RunStatus::Completed => {
                        c.draw_series(std::iter::once(Circle::new((dv, v), 4, col.filled())))?;
                    }
                    RunStatus::NotConverged => {
                        c.draw_series(std::iter::once(Circle::new(
                            (dv, v),
                            5,
                            col.stroke_width(2),
                        )))?;
                    }
                    _ => {}
                }
            }
            let rod: Vec<(f64, f64)> = runs
                .iter()
                .filter_map(|r| Some((r.dv_mph?, r.rod_shear_lb?)))
                .collect();
            c.draw_series(DashedLineSeries::new(rod, 6, 4, col.stroke_width(1)))?;
        }
        // Failed runs: a cross on the Δv axis.
        let failed: Vec<(f64, f64)> = g
            .runs
            .iter()
            .filter(|r| matches!(r.status, RunStatus::Failed | RunStatus::NotRun))
            .filter_map(|r| Some((r.dv_mph?, r.peak_shear_lb.unwrap_or(0.0))))
            .collect();
        if !failed.is_empty() {
            c.draw_series(
                failed
                    .iter()
                    .map(|p| Cross::new(*p, 6, RED.stroke_width(2))),
            )?
            .label("failed or not run")
            .legend(|(x, y)| Cross::new((x + 10, y), 5, RED.stroke_width(2)));
        }
        c.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, 0.0), (0.0, 0.0)],
            BLACK,
        )))?
        .label("dashed: rod model at the same point")
        .legend(|(x, y)| {
            PathElement::new(vec![(x, y), (x + 6, y), (x + 10, y), (x + 16, y)], BLACK)
        });
        legend(&mut c, SeriesLabelPosition::UpperLeft)?;
        Ok(())
    });
    let mut csv = csv_header(&[
        "k (lb/in)".into(),
        "dv (mph)".into(),
        "status".into(),
        "ATB peak shear (lb)".into(),
        "rod peak shear (lb)".into(),
        "time of ATB peak (ms)".into(),
    ]) + "\n";
    for r in &g.runs {
        csv += &format!(
            "{},{},{},{}\n",
            csv_row(&[r.k_lb_in.unwrap_or(f64::NAN), r.dv_mph.unwrap_or(f64::NAN)]),
            r.status.label(),
            csv_row(&[
                r.peak_shear_lb.unwrap_or(f64::NAN),
                r.rod_shear_lb.unwrap_or(f64::NAN)
            ]),
            csv_row(&[r.time_ms.unwrap_or(f64::NAN)])
        );
    }
    Figure {
        id: "grid-shear-vs-dv".into(),
        section: "rerun".into(),
        title: "ATB re-runs: peak lumbar shear vs Δv for each backrest stiffness".into(),
        caption: "Each solid line is one backrest stiffness run in ATB from the regenerated deck (filled dots: completed; open dots: the integrator reported convergence failures); the dashed line of the same colour is the rod model's prediction at the same points; red crosses are runs that failed or have no output. Where solid and dashed part, the rod model's idealisation (rigid torso meeting linear springs at closing speed) does not describe this case.".into(),
        svg: s,
        csv,
    }
}

fn iso_shear(g: &GridResult) -> Figure {
    let s = svg(W, H, |root| {
        let mut c = chart(
            &root,
            Some("Iso-shear contours (lb): ATB solid, rod dashed"),
            span(g.dvs.iter().copied()),
            span(g.ks.iter().copied()),
            "Δv (mph)",
            "backrest stiffness k (lb/in)",
        )?;
        for (i, level) in g.levels.iter().enumerate() {
            let col = colour(i);
            let mut labelled = false;
            for line in g.contours_atb.iter().filter(|l| l.level == *level) {
                for pl in &line.lines {
                    let s = c.draw_series(LineSeries::new(
                        pl.iter().map(|p| (p[0], p[1])),
                        col.stroke_width(2),
                    ))?;
                    if !labelled {
                        s.label(format!("{level} lb")).legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2))
                        });
                        labelled = true;
                    }
                }
            }
            for line in g.contours_rod.iter().filter(|l| l.level == *level) {
                for pl in &line.lines {
                    let s = c.draw_series(DashedLineSeries::new(
                        pl.iter().map(|p| (p[0], p[1])),
                        6,
                        4,
                        col.stroke_width(1),
                    ))?;
                    if !labelled {
                        s.label(format!("{level} lb (rod only)"))
                            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col));
                        labelled = true;
                    }
                }
            }
        }
        if let Some(why) = &g.contours_atb_absent {
            root.draw(&Text::new(
                format!("ATB contours not drawn: {why}"),
                (80, 40),
                ("sans-serif", 12).into_font().color(&RED),
            ))?;
        }
        legend(&mut c, SeriesLabelPosition::UpperRight)?;
        Ok(())
    });
    let mut csv = "source,level (lb),polyline,dv (mph),k (lb/in)\n".to_string();
    for (name, lines) in [("ATB", &g.contours_atb), ("rod", &g.contours_rod)] {
        for line in lines {
            for (j, pl) in line.lines.iter().enumerate() {
                for p in pl {
                    csv += &format!("{name},{},{j},{}\n", line.level, csv_row(&[p[0], p[1]]));
                }
            }
        }
    }
    Figure {
        id: "grid-iso-shear".into(),
        section: "rerun".into(),
        title: "Iso-shear contours over stiffness and Δv, from ATB and from the rod model".into(),
        caption: "Lines of equal peak lumbar shear over the grid (marching squares between grid points): solid from the ATB re-runs, dashed from the rod model. ATB's lines are drawn only when every grid point has a usable result.".into(),
        svg: s,
        csv,
    }
}

fn amplification(g: &GridResult) -> Figure {
    let kr = g.reference_k.unwrap_or(f64::NAN);
    let s = svg(W, H, |root| {
        let ys = g
            .amplification
            .iter()
            .flat_map(|a| [a.atb, a.rod])
            .flatten()
            .chain(std::iter::once(1.0));
        let mut c = chart(
            &root,
            Some(&format!("Amplification of the shear: {kr} lb/in over k")),
            span(g.dvs.iter().copied()),
            span(ys),
            "Δv (mph)",
            "amplification factor (dimensionless)",
        )?;
        for (i, k) in g.ks.iter().enumerate().filter(|(_, k)| **k != kr) {
            let col = colour(i);
            let pts = |rod: bool| -> Vec<(f64, f64)> {
                g.amplification
                    .iter()
                    .filter(|a| a.k_lb_in == *k)
                    .filter_map(|a| Some((a.dv_mph, if rod { a.rod? } else { a.atb? })))
                    .collect()
            };
            let atb = pts(false);
            c.draw_series(LineSeries::new(atb.clone(), col.stroke_width(2)))?
                .label(format!("ATB: {kr} over {k} lb/in"))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], col.stroke_width(2))
                });
            c.draw_series(atb.iter().map(|p| Circle::new(*p, 3, col.filled())))?;
            c.draw_series(DashedLineSeries::new(pts(true), 6, 4, col.stroke_width(1)))?;
        }
        legend(&mut c, SeriesLabelPosition::UpperRight)?;
        Ok(())
    });
    let mut csv = "k (lb/in),dv (mph),ATB amplification,rod amplification\n".to_string();
    for a in &g.amplification {
        csv += &csv_row(&[
            a.k_lb_in,
            a.dv_mph,
            a.atb.unwrap_or(f64::NAN),
            a.rod.unwrap_or(f64::NAN),
        ]);
        csv.push('\n');
    }
    Figure {
        id: "grid-amplification".into(),
        section: "rerun".into(),
        title: "Amplification of the shear by the stiffest backrest, from ATB and from the rod model".into(),
        caption: format!("How many times larger the peak lumbar shear is with {kr} lb/in than with each stiffness, at each Δv: solid from the ATB re-runs, dashed from the rod model (which grows like √k). The rod model overstates the amplification where its dashed line lies above ATB's."),
        svg: s,
        csv,
    }
}
