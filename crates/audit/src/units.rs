//! The file's units (card A.3) and the few conversions made at the edge:
//! Δv in mph and km/h, thresholds stated in lb/in and in/s.

use atb_aou::Units;

pub use atb_model::a::{force_n, length_m, time_s};

/// Factors from the file's units to lb/in (stiffness) and in/s (rate).
#[derive(Debug, Clone, Copy)]
pub struct Conv {
    /// lb/in per (file force / file length).
    pub stiffness_to_lb_in: f64,
    /// in/s per (file length / file time).
    pub velocity_to_in_s: f64,
    /// m/s per (file length / file time).
    pub velocity_to_m_s: f64,
    /// in per file length.
    pub length_to_in: f64,
    /// true when all units were recognised.
    pub known: bool,
}

impl Conv {
    pub fn new(u: &Units) -> Self {
        let l = length_m(&u.length);
        let t = time_s(&u.time);
        let f = force_n(&u.mass);
        let (lm, ts, fnn) = (
            l.unwrap_or(0.0254),
            t.unwrap_or(1.0),
            f.unwrap_or(4.448_221_615_260_5),
        );
        let lb = 4.448_221_615_260_5;
        Conv {
            stiffness_to_lb_in: (fnn / lm) / (lb / 0.0254),
            velocity_to_in_s: (lm / ts) / 0.0254,
            velocity_to_m_s: lm / ts,
            length_to_in: lm / 0.0254,
            known: l.is_some() && t.is_some() && f.is_some(),
        }
    }
}

pub const MPH_PER_M_S: f64 = 3600.0 / 1609.344;
pub const KMH_PER_M_S: f64 = 3.6;

/// A speed with its unit, e.g. `8.5mph`, `12 km/h`, `12kph`, `150in/s`, `3.8m/s`.
pub fn parse_speed_m_s(s: &str) -> Result<f64, String> {
    let t = s.trim();
    let split = t
        .find(|c: char| {
            !(c.is_ascii_digit() || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E')
        })
        .unwrap_or(t.len());
    let (num, unit) = t.split_at(split);
    let v: f64 = num
        .trim()
        .parse()
        .map_err(|_| format!("{s:?}: expected a number with a unit, e.g. 8.5mph"))?;
    let f = match unit.trim().to_ascii_lowercase().replace(' ', "").as_str() {
        "mph" => 1.0 / MPH_PER_M_S,
        "km/h" | "kph" | "kmh" => 1.0 / KMH_PER_M_S,
        "m/s" | "mps" => 1.0,
        "in/s" | "ips" | "in/sec" => 0.0254,
        "ft/s" | "fps" => 0.3048,
        other => {
            return Err(format!(
                "{s:?}: unknown speed unit {other:?} (use mph, km/h, kph, m/s, in/s, ft/s)"
            ))
        }
    };
    Ok(v * f)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn speeds() {
        assert!((parse_speed_m_s("8.5mph").unwrap() - 3.79984).abs() < 1e-4);
        assert!((parse_speed_m_s("12 kph").unwrap() - 3.33333).abs() < 1e-4);
        assert!((parse_speed_m_s("150in/s").unwrap() - 3.81).abs() < 1e-9);
        assert!(parse_speed_m_s("8.5 furlongs").is_err());
        assert!(parse_speed_m_s("mph").is_err());
    }

    #[test]
    fn sled_units() {
        let u = Units {
            length: "IN.".into(),
            mass: "LB.".into(),
            time: "SEC.".into(),
        };
        let c = Conv::new(&u);
        assert!(c.known);
        assert!((c.stiffness_to_lb_in - 1.0).abs() < 1e-12);
        assert!((c.velocity_to_in_s - 1.0).abs() < 1e-12);
        assert!((308.8704 * c.velocity_to_m_s * MPH_PER_M_S - 17.5494).abs() < 1e-3);
    }
}
