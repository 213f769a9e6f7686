//! `contact.combined_law`: for contacts with rate-dependent slots (negative
//! function numbers), the normal force ATB computes,
//! F(C, Ċ) = F1(min(C, DMAX)) + F2(C)·F3(Ċ) + F4(Ċ), evaluated exactly (the
//! reader's EVALFD rules) on a grid of deflections and rates: the quasi-static
//! (Ċ = 0) and fast limits, the peak over rates, and the effective secant
//! stiffness F/C. Fails when the rate terms dominate the static term by 10×
//! or more over the loading range, or when the effective stiffness crosses the
//! surface's fail limit.
//!
//! Why: in the paper's case F1 looked modest, but F2 = 900·C times a rate
//! factor that is already 1 at 5 in/s made the backrest act at ~1 700 lb/in in
//! every real impact. Only evaluating the whole law shows it.

use atb_aou::ForceFunction;

use super::{contacts, fname, span_near};
use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Finding, Item, Status};

/// The three rate-dependent functions of a contact (any may be absent).
pub struct Law<'a> {
    pub f1: &'a ForceFunction,
    pub f2: Option<&'a ForceFunction>,
    pub f3: Option<&'a ForceFunction>,
    pub f4: Option<&'a ForceFunction>,
}

impl Law<'_> {
    /// F1 saturated at its range end (FRCDFL: C ≥ DMAX gives FDMAX).
    pub fn static_part(&self, c: f64) -> f64 {
        if c <= 0.0 {
            return 0.0;
        }
        self.f1.eval(c.min(self.f1.range_end()))
    }

    /// F2(C)·F3(Ċ) + F4(Ċ). F2·F3 needs both slots; a lone one contributes
    /// nothing here (ATB's handling of that case is not confirmed).
    pub fn rate_part(&self, c: f64, rate: f64) -> f64 {
        if c <= 0.0 {
            return 0.0;
        }
        let f23 = match (self.f2, self.f3) {
            (Some(f2), Some(f3)) => f2.eval(c) * f3.eval(rate),
            _ => 0.0,
        };
        f23 + self.f4.map(|f| f.eval(rate)).unwrap_or(0.0)
    }

    pub fn force(&self, c: f64, rate: f64) -> f64 {
        self.static_part(c) + self.rate_part(c, rate)
    }
}

pub fn law<'a>(file: &'a atb_aou::AouFile, functions: &[i64; 5]) -> Option<Law<'a>> {
    let [n1, n2, n3, n4, _] = *functions;
    if n1 <= 0 || !(n2 < 0 || n3 < 0 || n4 < 0) {
        return None;
    }
    Some(Law {
        f1: file.function(n1)?,
        f2: (n2 < 0).then(|| file.function(-n2)).flatten(),
        f3: (n3 < 0).then(|| file.function(-n3)).flatten(),
        f4: (n4 < 0).then(|| file.function(-n4)).flatten(),
    })
}

pub fn check(ctx: &Ctx<'_>) -> Item {
    let mut item = Item::new(
        "contact.combined_law",
        "Rate-dependent contact law F1 + F2·F3 + F4",
        "With negative function numbers in slots 2–4 ATB adds F2(C)·F3(Ċ) + F4(Ċ) to the elastic \
         force F1(C), and drops hysteresis. A reviewer who plots only F1 sees a soft surface; the force \
         ATB applies in a real impact is the combined law at the deflection rates the impact produces. \
         We evaluate it exactly, at rates from 0 to 200 in/s, and report the stiffness it amounts to.",
    );
    let f = ctx.file;
    let t = ctx.t;
    let c = ctx.conv;
    let u = &f.header.units;
    let (len_u, force_u) = (&u.length, &u.mass);
    let rate_u = format!("{}/{}", u.length, u.time);
    let stiff_u = format!("{force_u}/{len_u}");
    let rates: Vec<f64> = t
        .rates_in_s
        .iter()
        .map(|r| r / c.velocity_to_in_s)
        .collect();
    let fast = rates.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    for v in contacts(ctx) {
        let Some(law) = law(f, &v.functions) else {
            continue;
        };
        let mut ev = vec![Evidence::text("F1", fname(law.f1), law.f1.span)];
        for (name, g) in [("F2(C)", law.f2), ("F3(Ċ)", law.f3), ("F4(Ċ)", law.f4)] {
            if let Some(g) = g {
                ev.push(Evidence::text(name, fname(g), g.span));
            }
        }
        let end = law
            .f1
            .range_end()
            .max(law.f2.map(|g| g.range_end()).unwrap_or(0.0));
        let range = match v.reached {
            Some((r, _)) if r > 0.0 => r.min(end),
            _ => (t.stiffness_default_range_in / c.length_to_in).min(end),
        };
        // Deflections where values are reported.
        let mut cs: Vec<f64> = t
            .secant_deflections_in
            .iter()
            .map(|x| x / c.length_to_in)
            .filter(|x| *x <= end)
            .collect();
        cs.dedup();
        let mut secant_max = (0.0f64, 0.0f64, 0.0f64); // (k, C, rate)
        for &cc in &cs {
            ev.push(Evidence::num(
                format!("F1({})", fmt_num(cc)),
                law.static_part(cc),
                force_u.as_str(),
                span_near(law.f1, cc),
            ));
            if let Some(f2) = law.f2 {
                ev.push(Evidence::num(
                    format!("F2({})", fmt_num(cc)),
                    f2.eval(cc),
                    force_u.as_str(),
                    span_near(f2, cc),
                ));
            }
            for &r in &rates {
                let fv = law.force(cc, r);
                ev.push(Evidence::num(
                    format!("F({} {len_u}, {} {rate_u})", fmt_num(cc), fmt_num(r)),
                    fv,
                    force_u.as_str(),
                    v.span,
                ));
                let k = fv / cc;
                if cc <= range + 1e-12 && k > secant_max.0 {
                    secant_max = (k, cc, r);
                }
            }
            let (kb, rb) = rates
                .iter()
                .map(|r| (law.force(cc, *r) / cc, *r))
                .fold((0.0, 0.0), |b, x| if x.0 > b.0 { x } else { b });
            ev.push(Evidence::num(
                format!(
                    "effective secant stiffness at {} (peak over rates, at {} {rate_u})",
                    fmt_num(cc),
                    fmt_num(rb)
                ),
                kb,
                &stiff_u,
                v.span,
            ));
        }
        if let Some(f3) = law.f3 {
            for &r in &rates {
                ev.push(Evidence::num(
                    format!("F3({} {rate_u})", fmt_num(r)),
                    f3.eval(r),
                    "",
                    span_near(f3, r),
                ));
            }
        }
        // Dominance of the rate terms over the static term, on a grid.
        let mut dom = (0.0f64, 0.0f64, 0.0f64); // (ratio, C, rate)
        for i in 1..=40 {
            let cc = range * i as f64 / 40.0;
            let s = law.static_part(cc);
            if s <= 0.0 {
                continue;
            }
            for &r in &rates {
                let ratio = law.rate_part(cc, r) / s;
                if ratio > dom.0 {
                    dom = (ratio, cc, r);
                }
            }
        }
        ev.push(Evidence::num(
            format!(
                "largest (F2·F3 + F4)/F1 on (0, {}] (at C = {}, Ċ = {})",
                fmt_num(range),
                fmt_num(dom.1),
                fmt_num(dom.2)
            ),
            dom.0,
            "",
            v.span,
        ));
        let qs_end = law.force(range, 0.0);
        let fast_end = law.force(range, fast);
        let peak_end = rates
            .iter()
            .map(|r| law.force(range, *r))
            .fold(0.0, f64::max);
        ev.push(Evidence::num(
            format!("quasi-static F({}, 0)", fmt_num(range)),
            qs_end,
            force_u.as_str(),
            v.span,
        ));
        ev.push(Evidence::num(
            format!("fast F({}, {})", fmt_num(range), fmt_num(fast)),
            fast_end,
            force_u.as_str(),
            v.span,
        ));
        ev.push(Evidence::num(
            format!("peak over rates F({}, Ċ)", fmt_num(range)),
            peak_end,
            force_u.as_str(),
            v.span,
        ));
        let k_lb = secant_max.0 * c.stiffness_to_lb_in;
        let checked = t.checked_surfaces.contains(&v.surface);
        let mut status = Status::Pass;
        let mut why = Vec::new();
        if dom.0 >= t.rate_dominance_factor {
            status = Status::Fail;
            why.push(format!(
                "the rate terms reach {}× the static force (C = {} {len_u}, Ċ = {} {rate_u})",
                fmt_num(dom.0),
                fmt_num(dom.1),
                fmt_num(dom.2)
            ));
        }
        if checked && k_lb > t.stiffness_fail_lb_in {
            status = Status::Fail;
        } else if checked && k_lb > t.stiffness_warn_lb_in {
            status = status.max(Status::Warn);
        }
        if checked {
            why.push(format!(
                "effective secant stiffness up to {} lb/in (C = {} {len_u}, Ċ = {} {rate_u}) on a {} surface",
                fmt_num(k_lb),
                fmt_num(secant_max.1),
                fmt_num(secant_max.2),
                v.surface
            ));
        }
        let summary = format!(
            "at C = {} {len_u}: quasi-static {} {force_u}, peak over rates {} {force_u}, fast ({} {rate_u}) {} {force_u}; {}",
            fmt_num(range),
            fmt_num(qs_end),
            fmt_num(peak_end),
            fmt_num(fast),
            fmt_num(fast_end),
            why.join("; ")
        );
        item.add(Finding {
            subject: v.label.clone(),
            status,
            summary,
            evidence: ev,
        });
    }
    item.summary = if item.findings.is_empty() {
        "no contact uses the rate-dependent law (no negative function numbers in slots 2–4)".into()
    } else {
        let list = |st: Status| -> Vec<&str> {
            item.findings
                .iter()
                .filter(|f| f.status == st)
                .map(|f| f.subject.as_str())
                .collect()
        };
        let (fail, warn) = (list(Status::Fail), list(Status::Warn));
        let mut s = format!(
            "{} contacts use the rate-dependent law",
            item.findings.len()
        );
        if !fail.is_empty() {
            s += &format!("; {} fail: {}", fail.len(), fail.join("; "));
        }
        if !warn.is_empty() {
            s += &format!("; {} warn: {}", warn.len(), warn.join("; "));
        }
        if fail.is_empty() && warn.is_empty() {
            s += "; none fails";
        }
        s
    };
    item
}
