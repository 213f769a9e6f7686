//! The appendix's closed forms, in any consistent unit system (mass =
//! weight / G).
//!
//! Three masses against three equal linear springs k, met at closing speed
//! Δv, no friction: ½·M·Δv² = ½·(3k)·C_max², so C_max = |Δv|·√(M/3k) and
//! max ΣF = 3k·C_max = |Δv|·√(3kM). The joint between the centre and lower
//! masses then carries at most
//! F₂₃ ≤ {1/3 − m₃/M}·|Δv|·√(3kM) + (1 − m₃/M)·M·g·μ,
//! and for any number of masses F_J = (f_c − f_M)·ΣF + (1 − f_M)·M·g·μ with
//! f_c the fraction of contact force and f_M of mass below the joint.

/// C_max = |Δv|·√(M/(n·k)) for n equal springs.
pub fn c_max(dv: f64, k: f64, m_body: f64, n: usize) -> f64 {
    dv.abs() * (m_body / (n as f64 * k)).sqrt()
}

/// max ΣF = |Δv|·√(n·k·M).
pub fn peak_total_force(dv: f64, k: f64, m_body: f64, n: usize) -> f64 {
    dv.abs() * (n as f64 * k * m_body).sqrt()
}

/// F_J = (f_c − f_M)·ΣF + (1 − f_M)·M·g·μ.
pub fn joint_force(f_c: f64, f_m: f64, sum_f: f64, m_body: f64, g: f64, mu: f64) -> f64 {
    (f_c - f_m) * sum_f + (1.0 - f_m) * m_body * g * mu
}

/// The appendix bound on F₂₃ for three masses (m₃ the lowest).
pub fn shear_bound(dv: f64, k: f64, m3: f64, m_body: f64, g: f64, mu: f64) -> f64 {
    joint_force(
        1.0 / 3.0,
        m3 / m_body,
        peak_total_force(dv, k, m_body, 3),
        m_body,
        g,
        mu,
    )
}
