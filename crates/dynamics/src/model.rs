//! The rigid-rod model of the paper's appendix, and a spring-coupled variant.
//!
//! N lumped masses (top to bottom: m₁ upper torso, head and arms; m₂ centre
//! torso; m₃ lower torso and legs, for N = 3) move along the vehicle's x axis.
//! Each is pressed into its own backrest contact by the vehicle pulse; seat
//! friction μ·M·g acts on the lowest. C is the deflection into the backrest,
//! measured in the vehicle frame: C″ = a_vehicle − a_occupant.
//!
//! - Rigid (default): one common acceleration, all masses at the same C;
//!   the force at joint J (between masses J and J+1) follows from the
//!   appendix, F_J = Σ_{below} F_i + F_friction − M_below·a.
//! - Coupled: each mass has its own C; joints are springs and dampers
//!   (stiffness, damping) between neighbours, to show what rigidity assumes.
//!
//! Integration: classical fixed-step RK4, the step chosen from the stiffest
//! contact and the smallest mass (1/400 of the shortest period), hysteresis
//! updated once per step as ATB's UPDATE does.

use serde::Serialize;

use crate::law::{ContactLaw, Hysteresis};
use crate::pulse::Pulse;

#[derive(Clone)]
pub struct RodModel {
    /// Masses, top to bottom, in mass units of the caller (weight / G).
    pub masses: Vec<f64>,
    /// One backrest contact law per mass.
    pub laws: Vec<ContactLaw>,
    /// Seat friction coefficient on the lowest mass.
    pub mu: f64,
    /// Gravitational acceleration (same units as the pulse).
    pub g: f64,
    pub pulse: Pulse,
    /// Initial deflection rate (the appendix's closing speed Δv), with C(0) = 0.
    pub closing_speed: f64,
    /// `None`: rigid. `Some`: (stiffness, damping) of each joint (N − 1).
    pub coupling: Option<Vec<(f64, f64)>>,
    pub t_end: f64,
    /// Fixed step; `None` chooses it from the stiffness and masses.
    pub step: Option<f64>,
}

#[derive(Debug, Clone, Serialize)]
pub struct JointPeak {
    /// Joint J joins mass J to mass J+1 (1-based).
    pub joint: usize,
    /// Largest |force| (signed value at that time).
    pub value: f64,
    pub time: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct RodResult {
    pub time: Vec<f64>,
    /// Per mass.
    pub deflection: Vec<Vec<f64>>,
    /// Deflection rate, per mass.
    pub rate: Vec<Vec<f64>>,
    pub contact_force: Vec<Vec<f64>>,
    pub total_contact_force: Vec<f64>,
    /// Per joint.
    pub joint_force: Vec<Vec<f64>>,
    pub peak_total_contact_force: f64,
    pub c_max: f64,
    pub time_of_peak: f64,
    pub peak_joint_forces: Vec<JointPeak>,
    /// The integration step used.
    pub step: f64,
}

/// The largest value of a sampled signal, refined by the parabola through
/// the samples around it (the peak between two steps).
#[derive(Debug, Clone, Copy, Default)]
struct PeakTracker {
    best: f64,
    best_t: f64,
    y: [f64; 3],
    t: [f64; 3],
    n: usize,
}

impl PeakTracker {
    fn push(&mut self, t: f64, v: f64) {
        self.y = [self.y[1], self.y[2], v];
        self.t = [self.t[1], self.t[2], t];
        self.n += 1;
        if self.n == 1 || v > self.best {
            self.best = v;
            self.best_t = t;
        }
        if self.n >= 3 {
            let [y0, y1, y2] = self.y;
            let den = y0 - 2.0 * y1 + y2;
            if y1 >= y0 && y1 >= y2 && den < 0.0 {
                let vertex = y1 - (y0 - y2) * (y0 - y2) / (8.0 * den);
                let off = (y0 - y2) / (2.0 * den);
                if vertex > self.best {
                    self.best = vertex;
                    self.best_t = self.t[1] + off * (self.t[2] - self.t[1]);
                }
            }
        }
    }
}

/// Sliding speed over which the seat friction changes sign (length/time):
/// a regularised Coulomb law, μ·M·g·tanh(Ċ/V0).
pub const FRICTION_V0: f64 = 1.0;

fn friction(mu: f64, weight: f64, rate: f64) -> f64 {
    if mu == 0.0 {
        return 0.0;
    }
    mu * weight * (rate / FRICTION_V0).tanh()
}

impl RodModel {
    fn n(&self) -> usize {
        self.masses.len()
    }

    fn total_mass(&self) -> f64 {
        self.masses.iter().sum()
    }

    /// 1/400 of the shortest natural period, and at most 1/2000 of the run.
    pub fn chosen_step(&self) -> f64 {
        if let Some(h) = self.step {
            return h;
        }
        let cmax_guess = 5.0;
        let m_min = self
            .masses
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min)
            .max(1e-12);
        let k_contact: f64 = match &self.coupling {
            None => {
                self.laws
                    .iter()
                    .map(|l| l.max_stiffness(cmax_guess))
                    .sum::<f64>()
                    / self.total_mass().max(1e-12)
                    * m_min
            }
            Some(_) => self
                .laws
                .iter()
                .map(|l| l.max_stiffness(cmax_guess))
                .fold(0.0, f64::max),
        };
        let k_joint = self
            .coupling
            .as_ref()
            .map(|c| c.iter().map(|(k, _)| *k).fold(0.0, f64::max) * 2.0)
            .unwrap_or(0.0);
        let omega = ((k_contact + k_joint) / m_min).sqrt().max(1e-9);
        let period = 2.0 * std::f64::consts::PI / omega;
        // The regularised friction acts like a damper μ·M·g/V0 on the lowest
        // mass (the whole body when rigid): resolve its time constant too.
        let m_fric = if self.coupling.is_some() {
            self.masses.last().copied().unwrap_or(1.0)
        } else {
            self.total_mass()
        };
        let tau = if self.mu > 0.0 {
            m_fric * FRICTION_V0 / (self.mu * self.total_mass() * self.g)
        } else {
            f64::INFINITY
        };
        (period / 400.0).min(tau / 20.0).min(self.t_end / 2000.0)
    }

    /// Accelerations of the state (C, Ċ per degree of freedom).
    fn deriv(&self, t: f64, c: &[f64], v: &[f64], h: &[Hysteresis]) -> Vec<f64> {
        let n = self.n();
        let av = self.pulse.acceleration(t);
        let m = self.total_mass();
        match &self.coupling {
            None => {
                let (cc, vv) = (
                    c.first().copied().unwrap_or(0.0),
                    v.first().copied().unwrap_or(0.0),
                );
                let sum: f64 = self
                    .laws
                    .iter()
                    .zip(h)
                    .map(|(l, hs)| l.force(hs, cc, vv))
                    .sum();
                let ff = friction(self.mu, m * self.g, vv);
                vec![av - (sum + ff) / m]
            }
            Some(joints) => {
                let mut a = vec![0.0; n];
                for i in 0..n {
                    let ci = c.get(i).copied().unwrap_or(0.0);
                    let vi = v.get(i).copied().unwrap_or(0.0);
                    let mut force = self
                        .laws
                        .get(i)
                        .zip(h.get(i))
                        .map(|(l, hs)| l.force(hs, ci, vi))
                        .unwrap_or(0.0);
                    if i + 1 == n {
                        force += friction(self.mu, m * self.g, vi);
                    }
                    // Joint below (i, i+1) pulls i by k(C_i − C_{i+1}) + c(...);
                    // joint above (i−1, i) acts with the opposite sign.
                    if let (Some((k, d)), Some(cn), Some(vn)) =
                        (joints.get(i), c.get(i + 1), v.get(i + 1))
                    {
                        force += k * (ci - cn) + d * (vi - vn);
                    }
                    if i > 0 {
                        if let (Some((k, d)), Some(cp), Some(vp)) =
                            (joints.get(i - 1), c.get(i - 1), v.get(i - 1))
                        {
                            force -= k * (cp - ci) + d * (vp - vi);
                        }
                    }
                    let mi = self.masses.get(i).copied().unwrap_or(1.0);
                    if let Some(slot) = a.get_mut(i) {
                        *slot = av - force / mi;
                    }
                }
                a
            }
        }
    }

    /// Contact forces, total, and joint forces at a state.
    fn forces(&self, c: &[f64], v: &[f64], h: &[Hysteresis]) -> (Vec<f64>, f64, Vec<f64>) {
        let n = self.n();
        let m = self.total_mass();
        match &self.coupling {
            None => {
                let (cc, vv) = (
                    c.first().copied().unwrap_or(0.0),
                    v.first().copied().unwrap_or(0.0),
                );
                let fs: Vec<f64> = self
                    .laws
                    .iter()
                    .zip(h)
                    .map(|(l, hs)| l.force(hs, cc, vv))
                    .collect();
                let sum: f64 = fs.iter().sum();
                let ff = friction(self.mu, m * self.g, vv);
                let a = (sum + ff) / m;
                // F_J = Σ_{i > J} F_i + F_friction − M_below·a
                let joints = (1..n)
                    .map(|j| {
                        let below_f: f64 = fs.iter().skip(j).sum();
                        let below_m: f64 = self.masses.iter().skip(j).sum();
                        below_f + ff - below_m * a
                    })
                    .collect();
                (fs, sum, joints)
            }
            Some(joints) => {
                let fs: Vec<f64> = (0..n)
                    .map(|i| {
                        self.laws
                            .get(i)
                            .zip(h.get(i))
                            .map(|(l, hs)| {
                                l.force(
                                    hs,
                                    c.get(i).copied().unwrap_or(0.0),
                                    v.get(i).copied().unwrap_or(0.0),
                                )
                            })
                            .unwrap_or(0.0)
                    })
                    .collect();
                let sum = fs.iter().sum();
                let js = joints
                    .iter()
                    .enumerate()
                    .map(|(j, (k, d))| {
                        let (c0, c1) = (
                            c.get(j).copied().unwrap_or(0.0),
                            c.get(j + 1).copied().unwrap_or(0.0),
                        );
                        let (v0, v1) = (
                            v.get(j).copied().unwrap_or(0.0),
                            v.get(j + 1).copied().unwrap_or(0.0),
                        );
                        k * (c0 - c1) + d * (v0 - v1)
                    })
                    .collect();
                (fs, sum, js)
            }
        }
    }

    fn rk4(
        &self,
        t: f64,
        h: f64,
        c: &[f64],
        v: &[f64],
        hyst: &[Hysteresis],
    ) -> (Vec<f64>, Vec<f64>) {
        let k1a = self.deriv(t, c, v, hyst);
        let c2: Vec<f64> = c.iter().zip(v).map(|(x, d)| x + 0.5 * h * d).collect();
        let v2: Vec<f64> = v.iter().zip(&k1a).map(|(x, d)| x + 0.5 * h * d).collect();
        let k2a = self.deriv(t + 0.5 * h, &c2, &v2, hyst);
        let c3: Vec<f64> = c.iter().zip(&v2).map(|(x, d)| x + 0.5 * h * d).collect();
        let v3: Vec<f64> = v.iter().zip(&k2a).map(|(x, d)| x + 0.5 * h * d).collect();
        let k3a = self.deriv(t + 0.5 * h, &c3, &v3, hyst);
        let v4: Vec<f64> = v.iter().zip(&k3a).map(|(x, d)| x + h * d).collect();
        let c4: Vec<f64> = c.iter().zip(&v3).map(|(x, d)| x + h * d).collect();
        let k4a = self.deriv(t + h, &c4, &v4, hyst);
        let mut nc = c.to_vec();
        let mut nv = v.to_vec();
        for i in 0..c.len() {
            let g = |a: &[f64]| a.get(i).copied().unwrap_or(0.0);
            if let (Some(cs), Some(vs)) = (nc.get_mut(i), nv.get_mut(i)) {
                *cs += h / 6.0 * (g(v) + 2.0 * g(&v2) + 2.0 * g(&v3) + g(&v4));
                *vs += h / 6.0 * (g(&k1a) + 2.0 * g(&k2a) + 2.0 * g(&k3a) + g(&k4a));
            }
        }
        (nc, nv)
    }

    pub fn run(&self) -> RodResult {
        let n = self.n();
        let dof = if self.coupling.is_some() { n } else { 1 };
        let h = self.chosen_step();
        let steps = ((self.t_end / h).ceil() as usize).max(1);
        let every = (steps / 2000).max(1);
        let mut c = vec![0.0; dof];
        let mut v = vec![self.closing_speed; dof];
        let mut hyst = vec![Hysteresis::default(); n];
        let mut out = RodResult {
            time: Vec::new(),
            deflection: vec![Vec::new(); n],
            rate: vec![Vec::new(); n],
            contact_force: vec![Vec::new(); n],
            total_contact_force: Vec::new(),
            joint_force: vec![Vec::new(); n.saturating_sub(1)],
            peak_total_contact_force: 0.0,
            c_max: 0.0,
            time_of_peak: 0.0,
            peak_joint_forces: (1..n)
                .map(|j| JointPeak {
                    joint: j,
                    value: 0.0,
                    time: 0.0,
                })
                .collect(),
            step: h,
        };
        let mut t = 0.0;
        let mut peak_sum = PeakTracker::default();
        let mut peak_c = PeakTracker::default();
        let mut peak_j =
            vec![(PeakTracker::default(), PeakTracker::default()); n.saturating_sub(1)];
        for s in 0..=steps {
            // Hysteresis update at the step start (ATB's UPDATE).
            for i in 0..n {
                let ci = if dof == 1 { c.first() } else { c.get(i) }
                    .copied()
                    .unwrap_or(0.0);
                if let (Some(l), Some(hs)) = (self.laws.get(i), hyst.get_mut(i)) {
                    l.update(hs, ci);
                }
            }
            let (fs, sum, js) = self.forces(&c, &v, &hyst);
            let cm = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            peak_c.push(t, cm);
            peak_sum.push(t, sum);
            for (p, f) in peak_j.iter_mut().zip(&js) {
                p.0.push(t, *f);
                p.1.push(t, -*f);
            }
            if s % every == 0 || s == steps {
                out.time.push(t);
                for i in 0..n {
                    let ci = if dof == 1 { c.first() } else { c.get(i) }
                        .copied()
                        .unwrap_or(0.0);
                    if let Some(d) = out.deflection.get_mut(i) {
                        d.push(ci);
                    }
                    let vi = if dof == 1 { v.first() } else { v.get(i) }
                        .copied()
                        .unwrap_or(0.0);
                    if let Some(d) = out.rate.get_mut(i) {
                        d.push(vi);
                    }
                    if let (Some(col), Some(f)) = (out.contact_force.get_mut(i), fs.get(i)) {
                        col.push(*f);
                    }
                }
                out.total_contact_force.push(sum);
                for (col, f) in out.joint_force.iter_mut().zip(&js) {
                    col.push(*f);
                }
            }
            if s == steps {
                break;
            }
            // RK4 on (c, v); a step in which a deflection changes sign (a
            // contact starts or ends: the force law has a kink there) is redone
            // in 50 sub-steps.
            let (nc, nv) = self.rk4(t, h, &c, &v, &hyst);
            let crosses = c.iter().zip(&nc).any(|(a, b)| (*a > 0.0) != (*b > 0.0));
            if crosses {
                let sub = h / 50.0;
                for k in 0..50 {
                    let (a, b) = self.rk4(t + k as f64 * sub, sub, &c, &v, &hyst);
                    c = a;
                    v = b;
                }
            } else {
                c = nc;
                v = nv;
            }
            t += h;
        }

        out.c_max = peak_c.best.max(0.0);
        out.peak_total_contact_force = peak_sum.best.max(0.0);
        out.time_of_peak = peak_sum.best_t;
        for (p, (pos, neg)) in out.peak_joint_forces.iter_mut().zip(&peak_j) {
            if pos.best >= neg.best {
                p.value = pos.best;
                p.time = pos.best_t;
            } else {
                p.value = -neg.best;
                p.time = neg.best_t;
            }
        }
        out
    }
}
