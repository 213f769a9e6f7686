//! The vehicle pulse driving the model: the case's table (interpolated as
//! ATB's VEHPOS does: 3-point quadratic over pairs of intervals, last value
//! held), or a synthetic half-sine or triangle of given Δv and duration.
//! Values are the vehicle's acceleration pushing the seat into the occupant,
//! in length/time².

#[derive(Debug, Clone)]
pub enum Pulse {
    /// No pulse (the closing-speed idealisation).
    None,
    /// Times (time units, uniformly spaced) and accelerations.
    Table {
        t0: f64,
        dt: f64,
        a: Vec<f64>,
    },
    HalfSine {
        dv: f64,
        duration: f64,
    },
    Triangle {
        dv: f64,
        duration: f64,
    },
}

impl Pulse {
    pub fn acceleration(&self, t: f64) -> f64 {
        match self {
            Pulse::None => 0.0,
            Pulse::HalfSine { dv, duration } => {
                if t < 0.0 || t > *duration || *duration <= 0.0 {
                    0.0
                } else {
                    dv * std::f64::consts::PI / (2.0 * duration)
                        * (std::f64::consts::PI * t / duration).sin()
                }
            }
            Pulse::Triangle { dv, duration } => {
                if t < 0.0 || t > *duration || *duration <= 0.0 {
                    0.0
                } else {
                    let peak = 2.0 * dv / duration;
                    let half = duration / 2.0;
                    if t <= half {
                        peak * t / half
                    } else {
                        peak * (duration - t) / half
                    }
                }
            }
            Pulse::Table { t0, dt, a } => {
                let n = a.len();
                if n == 0 || *dt <= 0.0 {
                    return 0.0;
                }
                let x = (t - t0) / dt;
                if x <= 0.0 {
                    return a.first().copied().unwrap_or(0.0);
                }
                if x >= (n - 1) as f64 {
                    return a.last().copied().unwrap_or(0.0);
                }
                // Pair of intervals [2j, 2j+2] holding x.
                let j = ((x / 2.0).floor() as usize * 2).min(n.saturating_sub(3));
                let (Some(y0), Some(y1), Some(y2)) = (a.get(j), a.get(j + 1), a.get(j + 2)) else {
                    // Fewer than three points: linear.
                    let k = x.floor() as usize;
                    let (p, q) = (
                        a.get(k).copied().unwrap_or(0.0),
                        a.get(k + 1).copied().unwrap_or(0.0),
                    );
                    return p + (q - p) * (x - k as f64);
                };
                let u = x - j as f64; // 0..2
                y0 * (u - 1.0) * (u - 2.0) / 2.0 - y1 * u * (u - 2.0) + y2 * u * (u - 1.0) / 2.0
            }
        }
    }

    /// ∫ a dt over the pulse (Δv), by fine trapezoids.
    pub fn delta_v(&self, t_end: f64) -> f64 {
        let n = 20000;
        let h = t_end / n as f64;
        (0..n)
            .map(|i| {
                0.5 * h * (self.acceleration(i as f64 * h) + self.acceleration((i + 1) as f64 * h))
            })
            .sum()
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn synthetic_pulses_integrate_to_their_dv() {
        for p in [
            Pulse::HalfSine {
                dv: 150.0,
                duration: 0.1,
            },
            Pulse::Triangle {
                dv: 150.0,
                duration: 0.1,
            },
        ] {
            assert!((p.delta_v(0.2) - 150.0).abs() < 1e-3, "{p:?}");
        }
    }

    #[test]
    fn table_is_quadratic_through_pairs() {
        let p = Pulse::Table {
            t0: 0.0,
            dt: 0.01,
            a: vec![0.0, 1.0, 4.0, 9.0, 16.0],
        };
        // a = (t/0.01)^2 exactly reproduced.
        assert!((p.acceleration(0.015) - 2.25).abs() < 1e-12);
        assert!((p.acceleration(0.035) - 12.25).abs() < 1e-12);
        assert_eq!(p.acceleration(1.0), 16.0, "last value held");
    }
}
