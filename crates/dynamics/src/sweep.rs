//! A stiffness × Δv sweep of the rigid-rod model: the table of peak joint
//! shear (the layout of the paper's Table 1), iso-shear contours by marching
//! squares (the `contour` crate), and the amplification factor of a
//! reference stiffness over each stiffness (the paper's Figure 18).

use serde::Serialize;

use crate::law::ContactLaw;
use crate::model::RodModel;
use crate::pulse::Pulse;

/// How each grid point is driven.
#[derive(Debug, Clone)]
pub enum Drive {
    /// The appendix's idealisation: springs met at closing speed Δv.
    ClosingSpeed,
    /// A synthetic half-sine pulse of Δv over `duration`.
    HalfSine { duration: f64 },
}

#[derive(Debug, Clone)]
pub struct SweepSpec {
    /// Masses top to bottom (weight / G).
    pub masses: Vec<f64>,
    pub mu: f64,
    pub g: f64,
    /// Stiffnesses (force/length) and Δv values (length/time).
    pub ks: Vec<f64>,
    pub dvs: Vec<f64>,
    pub drive: Drive,
    /// Which joint's peak is the "shear" (1-based; default the lowest).
    pub joint: usize,
    pub levels: Vec<f64>,
    pub reference_k: f64,
    pub t_end: f64,
}

impl SweepSpec {
    /// The paper's grid: k ∈ {50, 75, 100, 150, 200, 250, 500, 1000} lb/in,
    /// Δv ∈ {2, 4, 6, 8, 10} mph (in in/s), closing-speed drive, no friction,
    /// shear at the lowest joint, contours at 50/100/200/300 lb, reference
    /// 1000 lb/in. Units: in, lb, s (masses in lb·s²/in).
    pub fn paper_grid(masses: Vec<f64>, g: f64) -> Self {
        SweepSpec {
            masses,
            mu: 0.0,
            g,
            ks: vec![50.0, 75.0, 100.0, 150.0, 200.0, 250.0, 500.0, 1000.0],
            dvs: [2.0, 4.0, 6.0, 8.0, 10.0]
                .iter()
                .map(|m| m * 17.6)
                .collect(),
            drive: Drive::ClosingSpeed,
            joint: 2,
            levels: vec![50.0, 100.0, 200.0, 300.0],
            reference_k: 1000.0,
            t_end: 0.3,
        }
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct SweepCell {
    pub k: f64,
    pub dv: f64,
    pub peak_shear: f64,
    pub peak_total_contact_force: f64,
    pub c_max: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct ContourLine {
    pub level: f64,
    /// Polylines of (dv, k) points.
    pub lines: Vec<Vec<[f64; 2]>>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Amplification {
    pub k: f64,
    pub dv: f64,
    /// peak shear at the reference stiffness / peak shear at k.
    pub factor: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct SweepResult {
    pub table: Vec<SweepCell>,
    pub contours: Vec<ContourLine>,
    pub amplification: Vec<Amplification>,
    pub reference_k: f64,
}

pub fn run_point(spec: &SweepSpec, k: f64, dv: f64) -> SweepCell {
    let n = spec.masses.len();
    let (pulse, closing) = match spec.drive {
        Drive::ClosingSpeed => (Pulse::None, dv),
        Drive::HalfSine { duration } => (Pulse::HalfSine { dv, duration }, 0.0),
    };
    let m = RodModel {
        masses: spec.masses.clone(),
        laws: vec![ContactLaw::linear(k); n],
        mu: spec.mu,
        g: spec.g,
        pulse,
        closing_speed: closing,
        coupling: None,
        t_end: spec.t_end,
        step: None,
    };
    let r = m.run();
    let j = spec.joint.clamp(1, n.saturating_sub(1).max(1));
    let peak = r
        .peak_joint_forces
        .get(j - 1)
        .map(|p| p.value.abs())
        .unwrap_or(0.0);
    SweepCell {
        k,
        dv,
        peak_shear: peak,
        peak_total_contact_force: r.peak_total_contact_force,
        c_max: r.c_max,
    }
}

pub fn sweep(spec: &SweepSpec) -> SweepResult {
    let mut table = Vec::new();
    for &k in &spec.ks {
        for &dv in &spec.dvs {
            table.push(run_point(spec, k, dv));
        }
    }
    let at = |k: f64, dv: f64| {
        table
            .iter()
            .find(|c| c.k == k && c.dv == dv)
            .map(|c| c.peak_shear)
    };
    let reference: Vec<SweepCell> = if spec.ks.contains(&spec.reference_k) {
        Vec::new()
    } else {
        spec.dvs
            .iter()
            .map(|dv| run_point(spec, spec.reference_k, *dv))
            .collect()
    };
    let ref_at = |dv: f64| {
        at(spec.reference_k, dv)
            .or_else(|| reference.iter().find(|c| c.dv == dv).map(|c| c.peak_shear))
    };
    let mut amplification = Vec::new();
    for &k in &spec.ks {
        for &dv in &spec.dvs {
            if let (Some(r), Some(s)) = (ref_at(dv), at(k, dv)) {
                amplification.push(Amplification {
                    k,
                    dv,
                    factor: if s > 0.0 { r / s } else { f64::NAN },
                });
            }
        }
    }
    let contours = contours(&spec.dvs, &spec.ks, &table, &spec.levels);
    SweepResult {
        table,
        contours,
        amplification,
        reference_k: spec.reference_k,
    }
}

/// Iso-lines of peak shear over the (Δv, k) grid. Marching squares runs in
/// index space (the grid need not be uniform); points map back to (Δv, k) by
/// linear interpolation along each axis.
pub fn contours(dvs: &[f64], ks: &[f64], table: &[SweepCell], levels: &[f64]) -> Vec<ContourLine> {
    let (nx, ny) = (dvs.len(), ks.len());
    if nx < 2 || ny < 2 {
        return levels
            .iter()
            .map(|l| ContourLine {
                level: *l,
                lines: vec![],
            })
            .collect();
    }
    let mut values = Vec::with_capacity(nx * ny);
    for k in ks {
        for dv in dvs {
            values.push(
                table
                    .iter()
                    .find(|c| c.k == *k && c.dv == *dv)
                    .map(|c| c.peak_shear)
                    .unwrap_or(0.0),
            );
        }
    }
    let axis = |a: &[f64], x: f64| -> f64 {
        // `x` is a grid index (the builder's coordinate less 0.5):
        // interpolate between the grid values it falls between.
        let x = x.clamp(0.0, (a.len() - 1) as f64);
        let i = (x.floor() as usize).min(a.len() - 2);
        let f = x - i as f64;
        let (p, q) = (
            a.get(i).copied().unwrap_or(0.0),
            a.get(i + 1).copied().unwrap_or(0.0),
        );
        p + (q - p) * f
    };
    // Smoothed: crossings interpolated between grid values, which the
    // builder places at cell centres (value i at coordinate i + 0.5).
    let builder = contour::ContourBuilder::new(nx, ny, true);
    let lines = builder.lines(&values, levels).unwrap_or_default();
    lines
        .into_iter()
        .map(|l| {
            let level = l.threshold();
            let polylines = l
                .geometry()
                .0
                .iter()
                .flat_map(|ls| {
                    let pts: Vec<(f64, f64)> = ls.0.iter().map(|c| (c.x, c.y)).collect();
                    interior_runs(&pts, nx as f64, ny as f64)
                })
                .map(|run| {
                    run.iter()
                        .map(|(x, y)| [axis(dvs, *x - 0.5), axis(ks, *y - 0.5)])
                        .collect()
                })
                .collect();
            ContourLine {
                level,
                lines: polylines,
            }
        })
        .collect()
}

/// The parts of a marching-squares ring that are iso-lines. The builder
/// pads the grid so that every ring closes: where the field is above the
/// level at the grid's edge, the ring runs through the padding (outside the
/// cell centres 0.5 … n − 0.5), and those stretches are not lines of equal
/// value. `nx`, `ny` are the grid's dimensions.
fn interior_runs(pts: &[(f64, f64)], nx: f64, ny: f64) -> Vec<Vec<(f64, f64)>> {
    let eps = 1e-9;
    let inside = |p: &(f64, f64)| {
        p.0 >= 0.5 - eps && p.0 <= nx - 0.5 + eps && p.1 >= 0.5 - eps && p.1 <= ny - 0.5 + eps
    };
    let mut out = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    for p in pts {
        if inside(p) {
            if cur.last() != Some(p) {
                cur.push(*p);
            }
        } else if !cur.is_empty() {
            if cur.len() > 1 {
                out.push(std::mem::take(&mut cur));
            }
            cur.clear();
        }
    }
    if cur.len() > 1 {
        out.push(cur);
    }
    out
}
