//! ISO/TS 18571 objective rating of a computed curve C against a reference
//! T, implemented from the standard's published definitions (summarised in
//! `../shared/metrics/ISO18571.md`): corridor Z, phase E_P, magnitude E_M
//! (dynamic time warping) and slope E_S; R = 0.4·Z + 0.2·(E_P + E_M + E_S).
//! Both curves on one uniform time base; the caller resamples.

use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Rating {
    pub corridor: f64,
    pub phase: f64,
    pub magnitude: f64,
    pub slope: f64,
    pub overall: f64,
    /// `poor`, `fair`, `good`, `excellent`.
    pub grade: &'static str,
    /// Phase shift in samples (positive: C lags T).
    pub shift: i64,
}

pub fn grade(r: f64) -> &'static str {
    if r <= 0.58 {
        "poor"
    } else if r <= 0.80 {
        "fair"
    } else if r <= 0.94 {
        "good"
    } else {
        "excellent"
    }
}

fn corridor(c: &[f64], t: &[f64]) -> f64 {
    let n = t.len().min(c.len());
    if n == 0 {
        return 0.0;
    }
    let tn = t.iter().map(|x| x.abs()).fold(0.0, f64::max);
    if tn == 0.0 {
        return c
            .iter()
            .zip(t)
            .filter(|(a, b)| (*a - *b).abs() == 0.0)
            .count() as f64
            / n as f64;
    }
    let (di, d_o) = (0.05 * tn, 0.5 * tn);
    c.iter()
        .zip(t)
        .map(|(a, b)| {
            let d = (a - b).abs();
            if d < di {
                1.0
            } else if d > d_o {
                0.0
            } else {
                ((d_o - d) / (d_o - di)).powi(2)
            }
        })
        .sum::<f64>()
        / n as f64
}

fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    if n < 2 {
        return f64::NEG_INFINITY;
    }
    let ma = a.iter().take(n).sum::<f64>() / n as f64;
    let mb = b.iter().take(n).sum::<f64>() / n as f64;
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b).take(n) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    if saa == 0.0 || sbb == 0.0 {
        return if saa == sbb { 1.0 } else { 0.0 };
    }
    sab / (saa * sbb).sqrt()
}

/// Shift C by m samples (positive: compare C[i+m] with T[i]).
fn shifted<'a>(c: &'a [f64], t: &'a [f64], m: i64) -> (&'a [f64], &'a [f64]) {
    let n = c.len().min(t.len());
    let k = m.unsigned_abs() as usize;
    if k >= n {
        return (&[], &[]);
    }
    if m >= 0 {
        (c.get(k..n).unwrap_or(&[]), t.get(..n - k).unwrap_or(&[]))
    } else {
        (c.get(..n - k).unwrap_or(&[]), t.get(k..n).unwrap_or(&[]))
    }
}

fn dtw(c: &[f64], t: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let n = c.len().min(t.len());
    if n == 0 {
        return (vec![], vec![]);
    }
    let w = ((0.1 * n as f64).ceil() as usize).saturating_sub(1);
    let inf = f64::INFINITY;
    let mut d = vec![inf; n * n];
    let idx = |i: usize, j: usize| i * n + j;
    for i in 0..n {
        let lo = i.saturating_sub(w);
        let hi = (i + w).min(n - 1);
        for j in lo..=hi {
            let cost =
                (c.get(i).copied().unwrap_or(0.0) - t.get(j).copied().unwrap_or(0.0)).powi(2);
            let prev = if i == 0 && j == 0 {
                0.0
            } else {
                let a = if i > 0 {
                    d.get(idx(i - 1, j)).copied().unwrap_or(inf)
                } else {
                    inf
                };
                let b = if j > 0 {
                    d.get(idx(i, j - 1)).copied().unwrap_or(inf)
                } else {
                    inf
                };
                let cc = if i > 0 && j > 0 {
                    d.get(idx(i - 1, j - 1)).copied().unwrap_or(inf)
                } else {
                    inf
                };
                a.min(b).min(cc)
            };
            if let Some(slot) = d.get_mut(idx(i, j)) {
                *slot = cost + prev;
            }
        }
    }
    let (mut i, mut j) = (n - 1, n - 1);
    let mut cw = vec![c.get(i).copied().unwrap_or(0.0)];
    let mut tw = vec![t.get(j).copied().unwrap_or(0.0)];
    while i > 0 || j > 0 {
        let at = |a: usize, b: usize| d.get(idx(a, b)).copied().unwrap_or(inf);
        let cand = [
            (
                if i > 0 && j > 0 {
                    at(i - 1, j - 1)
                } else {
                    inf
                },
                0,
            ),
            (if i > 0 { at(i - 1, j) } else { inf }, 1),
            (if j > 0 { at(i, j - 1) } else { inf }, 2),
        ];
        let best = cand
            .iter()
            .copied()
            .fold((inf, 0), |b, x| if x.0 < b.0 { x } else { b });
        match best.1 {
            0 => {
                i -= 1;
                j -= 1;
            }
            1 => i -= 1,
            _ => j -= 1,
        }
        cw.push(c.get(i).copied().unwrap_or(0.0));
        tw.push(t.get(j).copied().unwrap_or(0.0));
    }
    cw.reverse();
    tw.reverse();
    (cw, tw)
}

fn smoothed_derivative(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    if n < 2 {
        return vec![0.0; n];
    }
    let d: Vec<f64> = (0..n)
        .map(|i| {
            let g = |k: usize| x.get(k).copied().unwrap_or(0.0);
            if i == 0 {
                g(1) - g(0)
            } else if i == n - 1 {
                g(n - 1) - g(n - 2)
            } else {
                (g(i + 1) - g(i - 1)) / 2.0
            }
        })
        .collect();
    (0..n)
        .map(|i| {
            let half = 4.min(i).min(n - 1 - i);
            let window = d.get(i - half..=i + half).unwrap_or(&[]);
            window.iter().sum::<f64>() / window.len().max(1) as f64
        })
        .collect()
}

/// Rate C against T (same length, uniform sampling).
pub fn rate(c: &[f64], t: &[f64]) -> Rating {
    let n = c.len().min(t.len());
    let (c, t) = (c.get(..n).unwrap_or(&[]), t.get(..n).unwrap_or(&[]));
    let z = corridor(c, t);
    let max_shift = (0.2 * n as f64).floor() as i64;
    let mut best = (f64::NEG_INFINITY, 0i64);
    for m in 0..=max_shift {
        for s in if m == 0 { vec![0] } else { vec![m, -m] } {
            let (a, b) = shifted(c, t, s);
            let r = pearson(a, b);
            if r > best.0 + 1e-12 {
                best = (r, s);
            }
        }
    }
    let lim = 0.2 * n as f64;
    let k = best.1.unsigned_abs() as f64;
    let ep = if best.1 == 0 {
        1.0
    } else if k >= lim {
        0.0
    } else {
        (lim - k) / lim
    };
    let (cs, ts) = shifted(c, t, best.1);
    let (cw, tw) = dtw(cs, ts);
    let denom: f64 = tw.iter().map(|x| x.abs()).sum();
    let emag = if denom == 0.0 {
        if cw.iter().all(|x| *x == 0.0) {
            0.0
        } else {
            1.0
        }
    } else {
        cw.iter().zip(&tw).map(|(a, b)| (a - b).abs()).sum::<f64>() / denom
    };
    let em = if emag <= 0.0 {
        1.0
    } else if emag >= 0.5 {
        0.0
    } else {
        (0.5 - emag) / 0.5
    };
    let dc = smoothed_derivative(cs);
    let dt = smoothed_derivative(ts);
    let sd: f64 = dt.iter().map(|x| x.abs()).sum();
    let eslope = if sd == 0.0 {
        if dc.iter().all(|x| *x == 0.0) {
            0.0
        } else {
            2.0
        }
    } else {
        dc.iter().zip(&dt).map(|(a, b)| (a - b).abs()).sum::<f64>() / sd
    };
    let es = if eslope <= 0.0 {
        1.0
    } else if eslope >= 2.0 {
        0.0
    } else {
        (2.0 - eslope) / 2.0
    };
    let overall = 0.4 * z + 0.2 * ep + 0.2 * em + 0.2 * es;
    Rating {
        corridor: z,
        phase: ep,
        magnitude: em,
        slope: es,
        overall,
        grade: grade(overall),
        shift: best.1,
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    fn curve(n: usize) -> Vec<f64> {
        (0..n)
            .map(|i| (i as f64 / n as f64 * std::f64::consts::PI).sin().powi(2) * 100.0)
            .collect()
    }

    #[test]
    fn identical_curves_rate_one() {
        let t = curve(200);
        let r = rate(&t, &t);
        assert_eq!(
            (r.corridor, r.phase, r.magnitude, r.slope, r.overall),
            (1.0, 1.0, 1.0, 1.0, 1.0)
        );
        assert_eq!(r.grade, "excellent");
    }

    #[test]
    fn shifted_curve_phase_score() {
        let n = 200;
        let t = curve(n + 10);
        let c: Vec<f64> = t.clone();
        let tt: Vec<f64> = t.iter().skip(5).take(n).copied().collect();
        let cc: Vec<f64> = c.iter().take(n).copied().collect();
        let r = rate(&cc, &tt);
        assert_eq!(r.shift.abs(), 5);
        assert!((r.phase - (0.2 * n as f64 - 5.0) / (0.2 * n as f64)).abs() < 1e-12);
    }

    #[test]
    fn ten_percent_larger() {
        // On a plateau warping cannot help: ε_mag = 0.1 exactly, E_M = 0.8,
        // and every sample sits at d = 0.1·T_norm in the corridor.
        let t = vec![100.0; 200];
        let c: Vec<f64> = t.iter().map(|x| 1.1 * x).collect();
        let r = rate(&c, &t);
        assert!((r.magnitude - 0.8).abs() < 1e-9, "{r:?}");
        assert!(
            (r.corridor - ((0.5f64 - 0.1) / 0.45).powi(2)).abs() < 1e-9,
            "{r:?}"
        );
        // On a smooth pulse, the corridor score lies between those of
        // d = 0.05 and d = 0.1 of T_norm; dynamic time warping absorbs part of
        // a pure scale error (ε_mag = 0.0238 for this sin², the same value an
        // independent Python DTW gives).
        let t = curve(200);
        let c: Vec<f64> = t.iter().map(|x| 1.1 * x).collect();
        let r = rate(&c, &t);
        assert!(
            r.corridor <= 1.0 && r.corridor >= ((0.5f64 - 0.1) / 0.45).powi(2),
            "{r:?}"
        );
        assert!(
            (r.magnitude - (0.5 - 0.023795523) / 0.5).abs() < 1e-6,
            "{r:?}"
        );
    }
}
