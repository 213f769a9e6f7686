//! Contact laws: a linear spring, or ATB's own law (FORMAT.md §3): F1
//! saturated at its range end, F2(C)·F3(Ċ) + F4(Ċ) for negative slots, and
//! the loading/unloading hysteresis of positive R and G slots.

use std::sync::Arc;

/// A function of one argument as ATB evaluates it. `atb-checks` implements it
/// for the reader's `ForceFunction`; tests implement it for closures.
pub trait Curve: Send + Sync {
    fn value(&self, x: f64) -> f64;
    fn slope(&self, x: f64) -> f64;
    /// ∫ from `d0()` to x.
    fn integral(&self, x: f64) -> f64;
    /// Where ATB saturates a force–deflection function (DMAX).
    fn range_end(&self) -> f64;
    fn d0(&self) -> f64 {
        0.0
    }
}

/// `k·x` on [0, ∞): a linear spring as a curve.
#[derive(Debug, Clone, Copy)]
pub struct LinearCurve(pub f64);

impl Curve for LinearCurve {
    fn value(&self, x: f64) -> f64 {
        self.0 * x
    }
    fn slope(&self, _x: f64) -> f64 {
        self.0
    }
    fn integral(&self, x: f64) -> f64 {
        0.5 * self.0 * x * x
    }
    fn range_end(&self) -> f64 {
        f64::INFINITY
    }
}

/// A constant curve (R or G factors are often constants).
#[derive(Debug, Clone, Copy)]
pub struct ConstCurve(pub f64);

impl Curve for ConstCurve {
    fn value(&self, _x: f64) -> f64 {
        self.0
    }
    fn slope(&self, _x: f64) -> f64 {
        0.0
    }
    fn integral(&self, x: f64) -> f64 {
        self.0 * x
    }
    fn range_end(&self) -> f64 {
        0.0
    }
}

pub type CurveRef = Arc<dyn Curve>;

/// ATB's contact law for one contact.
#[derive(Clone)]
pub struct AtbLaw {
    pub f1: CurveRef,
    /// Slot 2 > 0: inertial spike (added while loading; not modelled beyond that).
    pub spike: Option<CurveRef>,
    /// Slot 3 > 0 and slot 4 > 0: R and G factors of the maximum deflection.
    pub r: Option<CurveRef>,
    pub g: Option<CurveRef>,
    /// Slots 2–4 < 0: F2(C), F3(Ċ), F4(Ċ).
    pub f2: Option<CurveRef>,
    pub f3: Option<CurveRef>,
    pub f4: Option<CurveRef>,
}

/// A contact law: `k·C`, or ATB's.
#[derive(Clone)]
pub enum ContactLaw {
    Linear { k: f64 },
    Atb(AtbLaw),
}

impl ContactLaw {
    pub fn linear(k: f64) -> Self {
        ContactLaw::Linear { k }
    }

    /// Largest tangent stiffness the law can show (for the step size).
    pub fn max_stiffness(&self, c_max: f64) -> f64 {
        match self {
            ContactLaw::Linear { k } => k.abs(),
            ContactLaw::Atb(l) => {
                let end = l.f1.range_end().min(c_max.max(1e-9) * 2.0).max(1e-6);
                let mut k = 0.0f64;
                for i in 0..=200 {
                    let x = end * i as f64 / 200.0;
                    k = k.max(l.f1.slope(x).abs());
                    if let Some(f2) = &l.f2 {
                        k = k.max(f2.slope(x).abs());
                    }
                }
                // Unloading with a small R is steep: bound it by the loading
                // energy over a G-compressed interval.
                if l.r.is_some() {
                    k *= 20.0;
                }
                k
            }
        }
    }
}

/// Hysteresis state of one contact (TAB words of the contact's working
/// block: DREF, DCUBIC, DG, the unloading quadratic and reloading cubic).
#[derive(Debug, Clone, Default)]
pub struct Hysteresis {
    pub dref: f64,
    pub dcubic: f64,
    pub dg: f64,
    pub a1: f64,
    pub a2: f64,
    /// Reloading cubic c0 + c1·X + c2·X² + c3·X³ in X = C − DC0.
    pub cubic: [f64; 4],
    pub dc0: f64,
    /// Unloading curve in use (R ≠ 1 reached).
    pub active: bool,
    /// The spike is dropped for good once past its range.
    pub spike_dropped: bool,
}

impl AtbLaw {
    fn quad(h: &Hysteresis, c: f64) -> (f64, f64) {
        let x = c - h.dg;
        (h.a1 * x + h.a2 * x * x, h.a1 + 2.0 * h.a2 * x)
    }

    fn saturated_f1(&self, c: f64) -> f64 {
        self.f1.value(c.min(self.f1.range_end()))
    }

    /// UPDATE_FRC_DEF_CURVE at the start of a step with deflection `c`.
    pub fn update(&self, h: &mut Hysteresis, c: f64) {
        if let Some(sp) = &self.spike {
            if c >= sp.range_end() {
                h.spike_dropped = true;
            }
        }
        let has_hyst = self.r.is_some() || self.g.is_some();
        if !has_hyst {
            return;
        }
        if c > h.dref {
            // Loading past DREF: a new unloading quadratic from this maximum.
            // (Between DCUBIC and DREF the contact reloads on the cubic and
            // nothing changes.)
            let r = self.r.as_ref().map(|f| f.value(c)).unwrap_or(1.0);
            let g = self.g.as_ref().map(|f| f.value(c)).unwrap_or(0.0);
            if (r - 1.0).abs() < 1e-12 {
                h.active = false;
                h.dref = 0.0;
                h.dcubic = 0.0;
                h.dg = 0.0;
                return;
            }
            let d0 = self.f1.d0();
            h.dg = d0 + g * (c - d0);
            let y2 = self.saturated_f1(c);
            let area = self.f1.integral(c.min(self.f1.range_end()))
                + (c - c.min(self.f1.range_end())).max(0.0) * y2;
            h.dref = c;
            h.dcubic = c;
            let dx = c - h.dg;
            if dx > 0.0 {
                let mut a1 = (2.0 / dx) * (3.0 * r * area / dx - y2);
                if a1 < 0.0 {
                    a1 = 0.0;
                }
                let mut a2 = (y2 / dx - a1) / dx;
                if a2 < 0.0 {
                    a1 = y2 / dx;
                    a2 = 0.0;
                }
                h.a1 = a1;
                h.a2 = a2;
                h.active = true;
            }
        } else if h.active && c < h.dcubic {
            // Unloading went below DCUBIC: build the reloading cubic from
            // (max(C, DG), quadratic) to (DREF, base curve).
            let xa = c.max(h.dg);
            let (ya, sa) = Self::quad(h, xa);
            let xb = h.dref;
            let yb = self.saturated_f1(xb);
            let sb = if xb < self.f1.range_end() {
                self.f1.slope(xb)
            } else {
                0.0
            };
            let w = xb - xa;
            h.dcubic = xa;
            h.dc0 = xa;
            if w <= 0.0 {
                h.cubic = [ya, 0.0, 0.0, 0.0];
                return;
            }
            let c2 = (3.0 * (yb - ya) / w - 2.0 * sa - sb) / w;
            let c3 = (sa + sb - 2.0 * (yb - ya) / w) / (w * w);
            let cub = [ya, sa, c2, c3];
            let dips = (0..=20).any(|i| {
                let x = w * i as f64 / 20.0;
                cub[0] + x * (cub[1] + x * (cub[2] + x * cub[3])) < 0.0
            });
            h.cubic = if dips {
                [ya, (yb - ya) / w, 0.0, 0.0]
            } else {
                cub
            };
        }
    }

    /// FRCDFL (mode 1) plus FUNC_RATE_DEP: the normal force at deflection `c`
    /// and rate `rate`, given the hysteresis state at the step start.
    pub fn force(&self, h: &Hysteresis, c: f64, rate: f64) -> f64 {
        if c <= 0.0 {
            return 0.0;
        }
        let rate_terms = {
            let f23 = match (&self.f2, &self.f3) {
                (Some(f2), Some(f3)) => f2.value(c) * f3.value(rate),
                _ => 0.0,
            };
            f23 + self.f4.as_ref().map(|f| f.value(rate)).unwrap_or(0.0)
        };
        let dmax = self.f1.range_end();
        let elastic = if c >= dmax {
            self.f1.value(dmax)
        } else if !h.active || c >= h.dref {
            let spike = match (&self.spike, h.spike_dropped) {
                (Some(s), false) => s.value(c),
                _ => 0.0,
            };
            self.f1.value(c) + spike
        } else if c <= h.dg {
            0.0
        } else if c <= h.dcubic || h.dcubic >= h.dref {
            Self::quad(h, c).0
        } else {
            let x = c - h.dc0;
            let k = h.cubic;
            k[0] + x * (k[1] + x * (k[2] + x * k[3]))
        };
        elastic + rate_terms
    }
}

impl ContactLaw {
    pub fn update(&self, h: &mut Hysteresis, c: f64) {
        if let ContactLaw::Atb(l) = self {
            l.update(h, c);
        }
    }

    pub fn force(&self, h: &Hysteresis, c: f64, rate: f64) -> f64 {
        match self {
            ContactLaw::Linear { k } => {
                if c > 0.0 {
                    k * c
                } else {
                    0.0
                }
            }
            ContactLaw::Atb(l) => l.force(h, c, rate),
        }
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    fn floor_law() -> AtbLaw {
        // 2657's floor: F1 = 1000·C (range 5), R = 0.06, G = 0.9.
        AtbLaw {
            f1: Arc::new(LinearCurve(1000.0)),
            spike: None,
            r: Some(Arc::new(ConstCurve(0.06))),
            g: Some(Arc::new(ConstCurve(0.9))),
            f2: None,
            f3: None,
            f4: None,
        }
    }

    #[test]
    fn loading_then_unloading_energy_is_r_times_loading() {
        let l = floor_law();
        let mut h = Hysteresis::default();
        l.update(&mut h, 0.1);
        assert!((l.force(&h, 0.1, 0.0) - 100.0).abs() < 1e-9);
        // Unloading: the quadratic from DG = 0.09 to 0.1 holds R × the loading
        // energy when attainable; here R·AREA = 0.3 < Y2·DX/3, so A1 clips to 0
        // and the pure quadratic (energy 1/3) is used, as DEF_NEW_QUADRATIC does.
        assert!((h.dg - 0.09).abs() < 1e-12);
        let n = 10000;
        let e: f64 = (0..n)
            .map(|i| 0.09 + 0.01 * (i as f64 + 0.5) / n as f64)
            .map(|c| l.force(&h, c, 0.0) * 0.01 / n as f64)
            .sum();
        assert!(
            (e - 100.0 * 0.01 / 3.0).abs() < 1e-6,
            "unloading energy {e}"
        );
        assert_eq!(h.a1, 0.0);
        assert!((l.force(&h, 0.0999, 0.0)) < 100.0);
        assert_eq!(l.force(&h, 0.085, 0.0), 0.0, "below DG: no force");
        // Reloading from 0.095 goes back to the base curve at DREF.
        l.update(&mut h, 0.095);
        let at_ref = l.force(&h, 0.0999999, 0.0);
        assert!((at_ref - 100.0).abs() < 0.01, "{at_ref}");
    }

    #[test]
    fn unloading_energy_is_r_times_loading_when_attainable() {
        let mut l = floor_law();
        // Attainable when 2(1 − G)/3 ≤ R ≤ 1 − G for a linear F1.
        l.r = Some(Arc::new(ConstCurve(0.4)));
        l.g = Some(Arc::new(ConstCurve(0.5)));
        let mut h = Hysteresis::default();
        l.update(&mut h, 0.1);
        let n = 20000;
        let (a, b) = (h.dg, 0.1);
        let e: f64 = (0..n)
            .map(|i| a + (b - a) * (i as f64 + 0.5) / n as f64)
            .map(|c| l.force(&h, c, 0.0) * (b - a) / n as f64)
            .sum();
        assert!((e - 0.4 * 5.0).abs() < 1e-6, "{e}");
    }

    #[test]
    fn linear_law() {
        let l = ContactLaw::linear(100.0);
        let h = Hysteresis::default();
        assert_eq!(l.force(&h, 0.5, 10.0), 50.0);
        assert_eq!(l.force(&h, -0.5, 10.0), 0.0);
    }
}
