//! The model at t = 0 in side, front and top views: every segment's contact
//! ellipsoid as its exact projected outline, the joints, and every contact
//! plane placed in the frame it lives in (vehicle, ground or segment), with
//! its normal. The scale is the same on both axes, so a foot that meets a
//! floor line meets it on the page.

use atb_aou::frames::{
    place_ellipsoid, place_plane, projected_ellipse, PlacedEllipsoid, PlacedPlane,
};
use nalgebra::{Point3, Vector2, Vector3};
use plotters::prelude::*;

use super::{colour, csv_header, csv_row, svg, Figure, FONT, W};
use crate::analysis::Analysis;

/// A view: the screen's right and up directions in the inertial frame (ATB's
/// z points down, so "up" is −z).
struct View {
    id: &'static str,
    name: &'static str,
    right: Vector3<f64>,
    up: Vector3<f64>,
    right_label: &'static str,
    up_label: &'static str,
}

fn views() -> [View; 3] {
    [
        View {
            id: "side",
            name: "side view (from +y)",
            right: Vector3::x(),
            up: -Vector3::z(),
            right_label: "x",
            up_label: "−z (up)",
        },
        View {
            id: "front",
            name: "front view (from −x)",
            right: Vector3::y(),
            up: -Vector3::z(),
            right_label: "y",
            up_label: "−z (up)",
        },
        View {
            id: "top",
            name: "top view (from above)",
            right: Vector3::x(),
            up: -Vector3::y(),
            right_label: "x",
            up_label: "−y",
        },
    ]
}

/// Clip a convex polygon to the rectangle (Sutherland–Hodgman).
fn clip(poly: &[(f64, f64)], x: (f64, f64), y: (f64, f64)) -> Vec<(f64, f64)> {
    type Edge = (usize, f64, bool); // coordinate 0/1, bound, keep >= bound
    let edges: [Edge; 4] = [
        (0, x.0, true),
        (0, x.1, false),
        (1, y.0, true),
        (1, y.1, false),
    ];
    let mut out = poly.to_vec();
    for (axis, bound, ge) in edges {
        let inside = |p: &(f64, f64)| {
            let v = if axis == 0 { p.0 } else { p.1 };
            if ge {
                v >= bound
            } else {
                v <= bound
            }
        };
        let input = std::mem::take(&mut out);
        let n = input.len();
        for i in 0..n {
            let (Some(cur), Some(prev)) = (input.get(i), input.get((i + n - 1) % n)) else {
                continue;
            };
            let cut = |a: &(f64, f64), b: &(f64, f64)| {
                let (va, vb) = if axis == 0 { (a.0, b.0) } else { (a.1, b.1) };
                let t = if vb != va {
                    (bound - va) / (vb - va)
                } else {
                    0.0
                };
                (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
            };
            match (inside(cur), inside(prev)) {
                (true, true) => out.push(*cur),
                (true, false) => {
                    out.push(cut(prev, cur));
                    out.push(*cur);
                }
                (false, true) => out.push(cut(prev, cur)),
                (false, false) => {}
            }
        }
    }
    out
}

struct Scene {
    ellipsoids: Vec<(i64, String, PlacedEllipsoid)>,
    joints: Vec<(String, Point3<f64>)>,
    planes: Vec<(i64, String, PlacedPlane)>,
}

fn scene(a: &Analysis) -> Scene {
    let f = &a.file;
    let frames = f.initial_frames();
    let ellipsoids = f
        .segments
        .iter()
        .filter(|s| s.semiaxes.iter().all(|x| x.is_finite() && *x > 0.0))
        .filter_map(|s| place_ellipsoid(s, &frames).map(|e| (s.index, s.symbol.clone(), e)))
        .collect();
    let joints = f
        .joints
        .iter()
        .filter(|j| j.parent > 0)
        .filter_map(|j| {
            let fr = frames.get(j.parent)?;
            Some((j.symbol.clone(), fr.to_inertial(j.location_parent)))
        })
        .collect();
    let mut planes: Vec<(i64, String, PlacedPlane)> = Vec::new();
    for c in &f.plane_contacts {
        if planes
            .iter()
            .any(|(n, _, p)| *n == c.plane && p.frame_segment == c.attached_segment)
        {
            continue;
        }
        if let Some(p) = f.plane(c.plane) {
            if let Some(pl) = place_plane(p, c.attached_segment, &frames) {
                planes.push((p.number, p.name.clone(), pl));
            }
        }
    }
    Scene {
        ellipsoids,
        joints,
        planes,
    }
}

fn outline(e: &PlacedEllipsoid, v: &View) -> Vec<(f64, f64)> {
    let ((cx, cy), [a, b]) = projected_ellipse(e, v.right, v.up);
    (0..=48)
        .map(|k| {
            let t = std::f64::consts::TAU * k as f64 / 48.0;
            let p: Vector2<f64> = a * t.cos() + b * t.sin();
            (cx + p.x, cy + p.y)
        })
        .collect()
}

pub(super) fn figures(a: &Analysis) -> Vec<Figure> {
    let f = &a.file;
    let s = scene(a);
    if s.ellipsoids.is_empty() {
        return Vec::new();
    }
    let l = f.header.units.length.clone();
    let mut out = Vec::new();
    for v in views() {
        let proj = |p: &Point3<f64>| (p.coords.dot(&v.right), p.coords.dot(&v.up));
        let outlines: Vec<Vec<(f64, f64)>> = s
            .ellipsoids
            .iter()
            .map(|(_, _, e)| outline(e, &v))
            .collect();
        // The view frames the bodies (and a margin), not the often huge planes.
        let pts = outlines.iter().flatten();
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for (x, y) in pts {
            x0 = x0.min(*x);
            x1 = x1.max(*x);
            y0 = y0.min(*y);
            y1 = y1.max(*y);
        }
        let m = 0.15 * (x1 - x0).max(y1 - y0) + 2.0;
        let (mut x0, mut x1, mut y0, mut y1) = (x0 - m, x1 + m, y0 - m, y1 + m);
        // Equal scale: widen the narrower extent to the drawing's aspect.
        let (pw, ph) = (f64::from(W) - 90.0, 600.0 - 60.0);
        let (dw, dh) = (x1 - x0, y1 - y0);
        if dw / dh < pw / ph {
            let extra = (dh * pw / ph - dw) / 2.0;
            x0 -= extra;
            x1 += extra;
        } else {
            let extra = (dw * ph / pw - dh) / 2.0;
            y0 -= extra;
            y1 += extra;
        }
        let svg_text = svg(W, 600, |root| {
            let mut c = ChartBuilder::on(&root)
                .caption(format!("The model at t = 0, {}", v.name), (FONT, 18))
                .margin(10)
                .x_label_area_size(30)
                .y_label_area_size(50)
                .build_cartesian_2d(x0..x1, y0..y1)?;
            c.configure_mesh()
                .x_desc(format!("{} ({l})", v.right_label))
                .y_desc(format!("{} ({l})", v.up_label))
                .draw()?;
            for (i, (n, name, p)) in s.planes.iter().enumerate() {
                let [p1, p2, p3, p4] = p.corners;
                let poly: Vec<(f64, f64)> = [p1, p2, p4, p3].iter().map(proj).collect();
                let clipped = clip(&poly, (x0, x1), (y0, y1));
                if clipped.is_empty() {
                    continue;
                }
                let mut closed = clipped.clone();
                if let Some(first) = clipped.first() {
                    closed.push(*first);
                }
                let col = colour(i);
                c.draw_series(std::iter::once(Polygon::new(
                    clipped.clone(),
                    col.mix(0.08),
                )))?;
                c.draw_series(LineSeries::new(closed, col.stroke_width(2)))?
                    .label(format!("plane {n} {name}"))
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], col));
                let k = clipped.len() as f64;
                let (cx, cy) = clipped
                    .iter()
                    .fold((0.0, 0.0), |s, p| (s.0 + p.0 / k, s.1 + p.1 / k));
                let nx = p.normal.dot(&v.right);
                let ny = p.normal.dot(&v.up);
                let len = 0.06 * (x1 - x0);
                if nx.abs() + ny.abs() > 1e-6 {
                    c.draw_series(LineSeries::new(
                        vec![(cx, cy), (cx + len * nx, cy + len * ny)],
                        col.stroke_width(1),
                    ))?;
                    c.draw_series(std::iter::once(Circle::new(
                        (cx + len * nx, cy + len * ny),
                        3,
                        col.filled(),
                    )))?;
                }
                c.draw_series(std::iter::once(Text::new(
                    format!("{n}"),
                    (cx, cy),
                    (FONT, 12).into_font().color(&col),
                )))?;
            }
            for ((_, sym, _), o) in s.ellipsoids.iter().zip(&outlines) {
                c.draw_series(LineSeries::new(o.clone(), BLACK.stroke_width(1)))?;
                let k = o.len() as f64;
                let (cx, cy) = o
                    .iter()
                    .fold((0.0, 0.0), |s, p| (s.0 + p.0 / k, s.1 + p.1 / k));
                c.draw_series(std::iter::once(Text::new(
                    sym.trim().to_string(),
                    (cx, cy),
                    (FONT, 10),
                )))?;
            }
            c.draw_series(
                s.joints
                    .iter()
                    .map(|(_, p)| Circle::new(proj(p), 2, RGBColor(200, 0, 0).filled())),
            )?;
            if !s.planes.is_empty() {
                c.configure_series_labels()
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .position(SeriesLabelPosition::UpperRight)
                    .draw()?;
            }
            Ok(())
        });
        out.push(Figure {
            id: format!("initial-{}", v.id),
            section: "geometry.initial_contact".into(),
            title: format!("The model at t = 0, {}", v.name),
            caption: format!(
                "Every segment's contact ellipsoid (B.2 semi-axes and centre) placed by the G-card initial positions and orientations, drawn as its exact projected outline; red dots: joints; every contact plane in the frame of the segment its F.1 card attaches it to (vehicle at its initial position, ground, or body segment), with its normal (line and dot). Same scale on both axes ({l}). Look for segments inside surfaces, feet that miss the floor and normals pointing away."
            ),
            svg: svg_text,
            csv: csv(a, &s),
        });
    }
    out
}

fn csv(a: &Analysis, s: &Scene) -> String {
    let l = &a.file.header.units.length;
    let mut out = csv_header(&[
        "kind".into(),
        "number".into(),
        "name".into(),
        format!("x ({l})"),
        format!("y ({l})"),
        format!("z ({l})"),
    ]) + "\n";
    for (n, sym, e) in &s.ellipsoids {
        out += &format!(
            "ellipsoid centre,{n},{},{}\n",
            csv_header(std::slice::from_ref(sym)),
            csv_row(&[e.center.x, e.center.y, e.center.z])
        );
    }
    for (sym, p) in &s.joints {
        out += &format!(
            "joint,,{},{}\n",
            csv_header(std::slice::from_ref(sym)),
            csv_row(&[p.x, p.y, p.z])
        );
    }
    for (n, name, p) in &s.planes {
        for (k, c) in p.corners.iter().enumerate() {
            out += &format!(
                "plane corner {},{n},{},{}\n",
                k + 1,
                csv_header(std::slice::from_ref(name)),
                csv_row(&[c.x, c.y, c.z])
            );
        }
    }
    out
}
