//! Reconstruction of a printed contact force from the printed deflection
//! history: does ATB's output follow from its inputs?
//!
//! At each printed sample the rate is the backward difference of the printed
//! deflection (ATB's own rate uses the last integrator sub-step, which is
//! not printed — FORMAT.md §3.5 — so F2·F3 can only be approximated), the
//! hysteresis state is carried along the history, and the force is ATB's law.
//!
//! The printed deflection is rounded (F9.3: ±0.0005 in) while unloading and
//! reloading can be thousands of lb/in stiff, so one rounding step moves the
//! force by several pounds. We treat that interval explicitly: besides the
//! force at the printed deflection we carry the histories shifted by ± half a
//! print unit and evaluate each sample at ± half a unit, and report the error
//! beyond that band as well as the raw error.

use serde::Serialize;

use crate::iso18571::{self, Rating};
use crate::law::{ContactLaw, Hysteresis};

#[derive(Debug, Clone, Serialize)]
pub struct Reconstruction {
    pub reconstructed: Vec<f64>,
    /// Band of forces consistent with the printed deflection's rounding.
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
    /// Backward-difference rate used at each sample.
    pub rate: Vec<f64>,
    /// Samples on the loading branch (a new maximum deflection).
    pub loading: Vec<bool>,
    pub peak_printed: f64,
    /// RMS and maximum of |reconstructed − printed| over the samples where
    /// either is non-zero; `rms_fraction` = rms / peak printed.
    pub rms_error: f64,
    pub max_error: f64,
    pub rms_fraction: f64,
    /// The same, counting only the distance outside the rounding band.
    pub rms_error_beyond_rounding: f64,
    pub max_error_beyond_rounding: f64,
    pub rms_fraction_beyond_rounding: f64,
    /// Largest error on the loading branch.
    pub max_error_loading: f64,
    /// A second estimate that lets the deflection peak between printed
    /// samples where the printed force requires it (unprinted sub-steps):
    /// its force, RMS error (fraction of peak) and how many peaks it inferred.
    pub with_inferred_peaks: Vec<f64>,
    pub rms_fraction_inferred_peaks: f64,
    pub inferred_peaks: usize,
    /// Largest error on the loading branch of the inferred-peaks estimate.
    pub max_error_loading_inferred: f64,
    pub samples_compared: usize,
    /// ISO/TS 18571 over the compared samples; `None` when there are none
    /// (a contact that never closed has nothing to rate).
    pub rating: Option<Rating>,
    /// The same over every printed row, open rows included (for reference).
    pub rating_all_rows: Rating,
}

/// Inputs the history needs to infer unprinted peaks: the printed force and
/// the tolerance beyond which a sample calls for one.
struct Infer<'a> {
    printed: &'a [f64],
    tolerance: f64,
    step: f64,
    count: usize,
}

fn history(
    law: &ContactLaw,
    time: &[f64],
    defl: &[f64],
    shift: f64,
    mut infer: Option<&mut Infer<'_>>,
) -> (Vec<f64>, Vec<f64>, Vec<bool>, Vec<Hysteresis>) {
    let mut h = Hysteresis::default();
    let mut out = Vec::with_capacity(defl.len());
    let mut rates = Vec::with_capacity(defl.len());
    let mut loading = Vec::with_capacity(defl.len());
    let mut states = Vec::with_capacity(defl.len());
    let mut prev_c = 0.0;
    let mut prev_t = None;
    for (k, (&t, &c0)) in time.iter().zip(defl).enumerate() {
        let c = if c0 > 0.0 { c0 + shift } else { c0 };
        let rate = match prev_t {
            Some(pt) if t > pt && k > 0 => (c.max(0.0) - prev_c) / (t - pt),
            _ => 0.0,
        };
        let was_loading = c > h.dref;
        let mut inferred_here = false;
        if c > 0.0 {
            law.update(&mut h, c);
        }
        if let (Some(inf), true) = (infer.as_deref_mut(), c > 0.0) {
            // The deflection can peak between two printed samples (the
            // integrator takes several sub-steps per print); a printed force
            // below what the state gives asks for such a peak. Try peaks above
            // the printed deflection and keep the one that explains the print.
            let p = inf.printed.get(k).copied().unwrap_or(0.0);
            let strict = law.force(&h, c, rate);
            if (strict - p).abs() > inf.tolerance && p < strict {
                let mut best = (strict - p).abs();
                let mut best_h = None;
                for j in 1..=80 {
                    let peak = c.max(h.dref) + j as f64 * inf.step;
                    let mut trial = h.clone();
                    law.update(&mut trial, peak);
                    law.update(&mut trial, c);
                    let e = (law.force(&trial, c, rate) - p).abs();
                    if e < best {
                        best = e;
                        best_h = Some(trial);
                    }
                }
                if let Some(bh) = best_h {
                    if best < (strict - p).abs() / 2.0 {
                        h = bh;
                        inf.count += 1;
                        inferred_here = true;
                    }
                }
            }
        }
        out.push(law.force(&h, c, rate));
        rates.push(rate);
        loading.push(c > 0.0 && was_loading && !inferred_here);
        states.push(h.clone());
        // A contact not touching resets its previous deflection to 0.
        prev_c = c.max(0.0);
        prev_t = Some(t);
    }
    (out, rates, loading, states)
}

/// Reconstruct `printed` (force) from `deflection` at `time` (UNITT) with
/// `law`; `resolution` is the printed deflection's unit in the last place.
pub fn reconstruct(
    law: &ContactLaw,
    time: &[f64],
    deflection: &[f64],
    printed: &[f64],
    resolution: f64,
) -> Reconstruction {
    let n = time.len().min(deflection.len()).min(printed.len());
    let (time, deflection, printed) = (
        time.get(..n).unwrap_or(&[]),
        deflection.get(..n).unwrap_or(&[]),
        printed.get(..n).unwrap_or(&[]),
    );
    let half = resolution / 2.0;
    let (mid, rate, loading, states) = history(law, time, deflection, 0.0, None);
    let (lo_h, _, _, lo_states) = history(law, time, deflection, -half, None);
    let (hi_h, _, _, hi_states) = history(law, time, deflection, half, None);
    let mut inf = Infer {
        printed,
        tolerance: 1.0,
        step: half,
        count: 0,
    };
    let (inferred, _, inferred_loading, _) = history(law, time, deflection, 0.0, Some(&mut inf));
    let max_error_loading_inferred = (0..n)
        .filter(|k| inferred_loading.get(*k).copied().unwrap_or(false))
        .map(|k| {
            (inferred.get(k).copied().unwrap_or(0.0) - printed.get(k).copied().unwrap_or(0.0)).abs()
        })
        .fold(0.0, f64::max);
    let mut lower = Vec::with_capacity(n);
    let mut upper = Vec::with_capacity(n);
    for k in 0..n {
        let c = deflection.get(k).copied().unwrap_or(0.0);
        let r = rate.get(k).copied().unwrap_or(0.0);
        let mut vals = vec![
            mid.get(k).copied().unwrap_or(0.0),
            lo_h.get(k).copied().unwrap_or(0.0),
            hi_h.get(k).copied().unwrap_or(0.0),
        ];
        if c > 0.0 {
            for st in [states.get(k), lo_states.get(k), hi_states.get(k)]
                .into_iter()
                .flatten()
            {
                for dc in [-half, half] {
                    vals.push(law.force(st, c + dc, r));
                }
            }
        }
        lower.push(vals.iter().copied().fold(f64::INFINITY, f64::min));
        upper.push(vals.iter().copied().fold(f64::NEG_INFINITY, f64::max));
    }
    let peak_printed = printed.iter().map(|x| x.abs()).fold(0.0, f64::max);
    let mut se = 0.0;
    let mut me = 0.0f64;
    let mut sb = 0.0;
    let mut mb = 0.0f64;
    let mut ml = 0.0f64;
    let mut count = 0usize;
    for k in 0..n {
        let (p, r) = (
            printed.get(k).copied().unwrap_or(0.0),
            mid.get(k).copied().unwrap_or(0.0),
        );
        if p == 0.0 && r == 0.0 {
            continue;
        }
        count += 1;
        let e = (r - p).abs();
        se += e * e;
        me = me.max(e);
        // Force printed F9.2: ±0.005 as well.
        let (lo, hi) = (
            lower.get(k).copied().unwrap_or(r) - 0.005,
            upper.get(k).copied().unwrap_or(r) + 0.005,
        );
        let b = if p < lo {
            lo - p
        } else if p > hi {
            p - hi
        } else {
            0.0
        };
        sb += b * b;
        mb = mb.max(b);
        if loading.get(k).copied().unwrap_or(false) {
            ml = ml.max(e);
        }
    }
    let mut si = 0.0;
    let mut ci = 0usize;
    for k in 0..n {
        let (p, r) = (
            printed.get(k).copied().unwrap_or(0.0),
            inferred.get(k).copied().unwrap_or(0.0),
        );
        if p == 0.0 && r == 0.0 && mid.get(k).copied().unwrap_or(0.0) == 0.0 {
            continue;
        }
        ci += 1;
        si += (r - p) * (r - p);
    }
    let rmsi = if ci > 0 { (si / ci as f64).sqrt() } else { 0.0 };
    let rms = if count > 0 {
        (se / count as f64).sqrt()
    } else {
        0.0
    };
    let rmsb = if count > 0 {
        (sb / count as f64).sqrt()
    } else {
        0.0
    };
    let frac = |x: f64| {
        if peak_printed > 0.0 {
            x / peak_printed
        } else {
            0.0
        }
    };
    // The rating over the samples it compares (either force non-zero): the
    // rows where the contact is open carry no information about the law and
    // would inflate the agreement.
    let (rc, rp): (Vec<f64>, Vec<f64>) = (0..n)
        .filter_map(|k| {
            let (p, r) = (printed.get(k).copied()?, mid.get(k).copied()?);
            (p != 0.0 || r != 0.0).then_some((r, p))
        })
        .unzip();
    let rating = if count > 0 {
        Some(iso18571::rate(&rc, &rp))
    } else {
        None
    };
    Reconstruction {
        rating,
        rating_all_rows: iso18571::rate(&mid, printed),
        reconstructed: mid,
        lower,
        upper,
        rate,
        loading,
        peak_printed,
        rms_error: rms,
        max_error: me,
        rms_fraction: frac(rms),
        rms_error_beyond_rounding: rmsb,
        max_error_beyond_rounding: mb,
        rms_fraction_beyond_rounding: frac(rmsb),
        max_error_loading: ml,
        with_inferred_peaks: inferred,
        rms_fraction_inferred_peaks: frac(rmsi),
        inferred_peaks: inf.count,
        max_error_loading_inferred,
        samples_compared: count,
    }
}
