//! `function.rate_factor_shape`: a rate function (in an F3 or F4 slot) that
//! is ~0 at zero rate, rises to its maximum at a low rate, and falls back to
//! ~0 at high rates — so the quasi-static and fast limits of the contact law
//! coincide with F1 while every real impact (which passes through low rates)
//! gets the full rate term. ATB's sled example function 21 has this shape (0
//! at 0 in/s, 1 at 5–10 in/s, 0 at 150 in/s); copied into a case, it hides
//! the rate term from anyone who looks only at the two limits.

use atb_aou::ForceFunction;

use super::{fname, span_near, table_points};
use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Finding, Item, Status};

/// (value at 0, max value, first and last rate at the max, value at the
/// range end, range end), over the table points or a fine grid.
pub fn shape(f: &ForceFunction) -> (f64, f64, f64, f64, f64, f64) {
    let end = f
        .range_end()
        .max(f.breakpoints().last().copied().unwrap_or(0.0));
    let xs: Vec<f64> = match table_points(f) {
        Some((pts, _)) => pts.iter().map(|p| p[0]).filter(|x| *x >= 0.0).collect(),
        None => (0..=200).map(|i| end * i as f64 / 200.0).collect(),
    };
    let at0 = f.eval(0.0);
    let max = xs
        .iter()
        .map(|x| f.eval(*x))
        .fold(f64::NEG_INFINITY, f64::max);
    let tol = 1e-9 * max.abs().max(1.0);
    let first = xs
        .iter()
        .copied()
        .find(|x| (f.eval(*x) - max).abs() <= tol)
        .unwrap_or(0.0);
    let last = xs
        .iter()
        .copied()
        .filter(|x| (f.eval(*x) - max).abs() <= tol)
        .fold(first, f64::max);
    (at0, max, first, last, f.eval(end), end)
}

pub fn check(ctx: &Ctx<'_>) -> Item {
    let mut item = Item::new(
        "function.rate_factor_shape",
        "Rate factors that vanish at both limits",
        "A rate factor that is zero at zero rate and again at high rate, with its maximum at a few \
         in/s, makes the contact look like F1 in both limits an engineer is likely to check, while \
         every impact passes through the low rates where the full F2 term acts.",
    );
    let f = ctx.file;
    let t = ctx.t;
    let rate_u = format!("{}/{}", f.header.units.length, f.header.units.time);
    let low = t.rate_shape_low_rate_in_s / ctx.conv.velocity_to_in_s;
    let mut used: Vec<(i64, String)> = Vec::new();
    for c in f
        .plane_contacts
        .iter()
        .map(|c| (c.functions, c.span))
        .chain(f.segment_contacts.iter().map(|c| (c.functions, c.span)))
    {
        for slot in [2usize, 3] {
            let n = c.0.get(slot).copied().unwrap_or(0);
            if n < 0 && !used.iter().any(|(m, _)| *m == -n) {
                used.push((-n, if slot == 2 { "F3".into() } else { "F4".into() }));
            }
        }
    }
    for (n, role) in used {
        let Some(g) = f.function(n) else { continue };
        let (at0, max, first, last, at_end, end) = shape(g);
        let near0 = |v: f64| v.abs() <= t.rate_shape_near_zero * max.abs();
        let fires = max > 0.0 && near0(at0) && first <= low && near0(at_end) && end > last;
        let users = super::function_users(f, n);
        let mut ev = vec![
            Evidence::text("role", role.as_str(), g.span),
            Evidence::num(format!("value at 0 {rate_u}"), at0, "", span_near(g, 0.0)),
            Evidence::num(
                format!(
                    "maximum (from {} to {} {rate_u})",
                    fmt_num(first),
                    fmt_num(last)
                ),
                max,
                "",
                span_near(g, first),
            ),
            Evidence::num(
                format!("value at {} {rate_u} (range end)", fmt_num(end)),
                at_end,
                "",
                span_near(g, end),
            ),
        ];
        for u in users.iter().take(5) {
            ev.push(Evidence::text("used by", u.label.as_str(), u.span));
        }
        let summary = format!(
            "{} ({role}, {}): {} at 0 {rate_u}, {} at {}–{} {rate_u}, {} at {} {rate_u}{}",
            fname(g),
            super::users_text(&users),
            fmt_num(at0),
            fmt_num(max),
            fmt_num(first),
            fmt_num(last),
            fmt_num(at_end),
            fmt_num(end),
            if fires {
                ": the quasi-static and fast limits coincide; the full rate term acts only at low rates"
            } else {
                ""
            }
        );
        item.add(Finding {
            subject: fname(g),
            status: if fires { Status::Warn } else { Status::Pass },
            summary,
            evidence: ev,
        });
    }
    item.summarise("no function is used as a rate factor (F3/F4)");
    item
}
