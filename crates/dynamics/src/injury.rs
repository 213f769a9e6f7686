//! Head injury measures of a resultant acceleration sampled at times `t`
//! (s) in G: the Head Injury Criterion over windows of at most a given
//! length, the Gadd Severity Index, the peak, and the 3 ms clip. The curve
//! is taken as linear between samples (the trapezoid rule), so a HIC from
//! coarse samples is a lower bound of the curve's.
//!
//! ```
//! use atb_dynamics::injury::hic;
//! // A rectangular 50 G pulse of 10 ms, sampled every 0.01 ms.
//! let t: Vec<f64> = (0..=2000).map(|i| i as f64 * 1e-5).collect();
//! let a: Vec<f64> = t.iter().map(|x| if *x <= 0.010 { 50.0 } else { 0.0 }).collect();
//! let h = hic(&t, &a, 0.015).unwrap();
//! assert!((h.value / (50f64.powf(2.5) * 0.010) - 1.0).abs() < 1e-3);
//! ```

use serde::Serialize;

/// A HIC and the window that gives it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Hic {
    pub value: f64,
    /// Window start and end, s, and their sample indices.
    pub t1: f64,
    pub t2: f64,
    pub i1: usize,
    pub i2: usize,
    /// Average acceleration over the window, G.
    pub average: f64,
}

/// ∫ a dt by the trapezoid rule, cumulative: `c[k]` = ∫ from t[0] to t[k].
fn cumulative(t: &[f64], a: &[f64]) -> Vec<f64> {
    let mut c = Vec::with_capacity(t.len());
    let mut s = 0.0;
    c.push(0.0);
    for k in 1..t.len().min(a.len()) {
        let (Some(t0), Some(t1), Some(a0), Some(a1)) =
            (t.get(k - 1), t.get(k), a.get(k - 1), a.get(k))
        else {
            break;
        };
        s += (t1 - t0) * (a0 + a1) / 2.0;
        c.push(s);
    }
    c
}

/// The HIC over windows [t_i, t_j] between samples with t_j − t_i ≤ `max_window`
/// (s): max (t_j − t_i)·(mean a)^2.5. `None` with fewer than two samples.
pub fn hic(t: &[f64], a: &[f64], max_window: f64) -> Option<Hic> {
    let n = t.len().min(a.len());
    if n < 2 {
        return None;
    }
    let c = cumulative(t, a);
    let mut best: Option<Hic> = None;
    for i in 0..n {
        let (Some(ti), Some(ci)) = (t.get(i), c.get(i)) else {
            continue;
        };
        for j in i + 1..n {
            let (Some(tj), Some(cj)) = (t.get(j), c.get(j)) else {
                continue;
            };
            let d = tj - ti;
            if d > max_window + 1e-12 {
                break;
            }
            if d <= 0.0 {
                continue;
            }
            let mean = (cj - ci) / d;
            if mean <= 0.0 {
                continue;
            }
            let v = d * mean.powf(2.5);
            if best.is_none_or(|b| v > b.value) {
                best = Some(Hic {
                    value: v,
                    t1: *ti,
                    t2: *tj,
                    i1: i,
                    i2: j,
                    average: mean,
                });
            }
        }
    }
    best
}

/// The HIC value over one given window [t1, t2] (s), with the curve
/// interpolated at its ends.
pub fn hic_over(t: &[f64], a: &[f64], t1: f64, t2: f64) -> Option<f64> {
    let integral = integral_between(t, a, t1, t2)?;
    let d = t2 - t1;
    (d > 0.0 && integral > 0.0).then(|| d * (integral / d).powf(2.5))
}

fn value_at(t: &[f64], a: &[f64], x: f64) -> Option<f64> {
    let k = t.iter().position(|ti| *ti >= x)?;
    let (tk, ak) = (*t.get(k)?, *a.get(k)?);
    if k == 0 || tk == x {
        return (tk == x || k > 0).then_some(ak);
    }
    let (t0, a0) = (*t.get(k - 1)?, *a.get(k - 1)?);
    Some(a0 + (ak - a0) * (x - t0) / (tk - t0))
}

/// ∫ a dt from `x1` to `x2` (within the samples), trapezoid.
pub fn integral_between(t: &[f64], a: &[f64], x1: f64, x2: f64) -> Option<f64> {
    let (first, last) = (*t.first()?, *t.last()?);
    if x1 < first - 1e-12 || x2 > last + 1e-12 || x2 <= x1 {
        return None;
    }
    let mut pts: Vec<(f64, f64)> = vec![(x1, value_at(t, a, x1)?)];
    pts.extend(
        t.iter()
            .zip(a)
            .filter(|(ti, _)| **ti > x1 && **ti < x2)
            .map(|(ti, ai)| (*ti, *ai)),
    );
    pts.push((x2, value_at(t, a, x2)?));
    Some(
        pts.windows(2)
            .map(|w| match (w.first(), w.get(1)) {
                (Some(p), Some(q)) => (q.0 - p.0) * (p.1 + q.1) / 2.0,
                _ => 0.0,
            })
            .sum(),
    )
}

/// The Gadd Severity Index ∫ a^2.5 dt over the samples (trapezoid on a^2.5).
pub fn gadd(t: &[f64], a: &[f64]) -> f64 {
    let p: Vec<f64> = a.iter().map(|x| x.max(0.0).powf(2.5)).collect();
    cumulative(t, &p).last().copied().unwrap_or(0.0)
}

/// The peak of `a` and its index.
pub fn peak(a: &[f64]) -> Option<(usize, f64)> {
    a.iter()
        .enumerate()
        .max_by(|x, y| x.1.total_cmp(y.1))
        .map(|(k, v)| (k, *v))
}

/// The highest level the curve stays at or above for `duration` (s) in
/// total (the 3 ms clip for 0.003), with the curve linear between samples.
pub fn clip(t: &[f64], a: &[f64], duration: f64) -> Option<f64> {
    let (_, top) = peak(a)?;
    let time_above = |level: f64| -> f64 {
        t.windows(2)
            .zip(a.windows(2))
            .map(|(tw, aw)| {
                let (Some(t0), Some(t1), Some(a0), Some(a1)) =
                    (tw.first(), tw.get(1), aw.first(), aw.get(1))
                else {
                    return 0.0;
                };
                let h = t1 - t0;
                match (*a0 >= level, *a1 >= level) {
                    (true, true) => h,
                    (false, false) => 0.0,
                    (true, false) => h * (a0 - level) / (a0 - a1),
                    (false, true) => h * (a1 - level) / (a1 - a0),
                }
            })
            .sum()
    };
    let total = t.last()? - t.first()?;
    if total < duration {
        return None;
    }
    let (mut lo, mut hi) = (a.iter().copied().fold(f64::INFINITY, f64::min), top);
    for _ in 0..80 {
        let mid = (lo + hi) / 2.0;
        if time_above(mid) >= duration {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    fn rect(width: f64) -> (Vec<f64>, Vec<f64>) {
        let t: Vec<f64> = (0..=4000).map(|i| i as f64 * 1e-5).collect();
        let a = t
            .iter()
            .map(|x| {
                if *x >= 0.002 && *x <= 0.002 + width + 1e-12 {
                    50.0
                } else {
                    0.0
                }
            })
            .collect();
        (t, a)
    }

    #[test]
    fn rectangular_pulses() {
        let (t, a) = rect(0.010);
        let h = hic(&t, &a, 0.015).unwrap();
        assert!((h.value / 176.777 - 1.0).abs() < 1e-3, "{}", h.value);
        let (t, a) = rect(0.020);
        let h = hic(&t, &a, 0.015).unwrap();
        assert!((h.value / 265.165 - 1.0).abs() < 1e-3, "{}", h.value);
        assert!((h.t2 - h.t1 - 0.015).abs() < 1e-9);
        // 3 ms clip of a 20 ms plateau is the plateau.
        assert!((clip(&t, &a, 0.003).unwrap() - 50.0).abs() < 1e-6);
        // Gadd: 50^2.5 · 0.020.
        assert!((gadd(&t, &a) / (50f64.powf(2.5) * 0.020) - 1.0).abs() < 1e-3);
    }

    #[test]
    fn hic_over_a_window_interpolates_its_ends() {
        let t = [0.0, 0.002, 0.004];
        let a = [1.0, 1.0, 1.0];
        assert!((hic_over(&t, &a, 0.0005, 0.0035).unwrap() - 0.003).abs() < 1e-12);
        assert_eq!(hic_over(&t, &a, 0.0, 0.005), None);
    }
}
