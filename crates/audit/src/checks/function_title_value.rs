//! `function.title_value`: function titles that state a value (`C=900`,
//! `F=0.0`, `= 1`, `CF=.25`, `CREST=.25`, `MU=`) checked against the
//! function itself — its constant, its polynomial's A1, or D3 for CREST.
//! ATB ignores titles; a reader of the deck does not. A title that
//! contradicts the value (`F_UNITY = 1` printed as constant 0; `CREST=.25`
//! with D3 = 0, so no restitution impulse) misleads every reviewer.

use atb_aou::FunctionPart;

use super::fname;
use crate::checklist::fmt_num;
use crate::{Ctx, Evidence, Finding, Item, Status};

/// `(key, value)` pairs of `KEY = number` in a title; the key may be empty.
pub fn title_values(title: &str) -> Vec<(String, f64)> {
    let mut out = Vec::new();
    for (i, _) in title.match_indices('=') {
        let before = title.get(..i).unwrap_or("").trim_end();
        let key: String = before
            .chars()
            .rev()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect::<Vec<_>>()
            .into_iter()
            .rev()
            .collect();
        let after = title.get(i + 1..).unwrap_or("").trim_start();
        let num: String = after
            .chars()
            .take_while(|c| c.is_ascii_digit() || *c == '.' || *c == '-' || *c == '+')
            .collect();
        let num = num.trim_end_matches('.');
        let parsed = if num.starts_with('.') {
            format!("0{num}").parse::<f64>()
        } else {
            num.parse::<f64>()
        };
        if let Ok(v) = parsed {
            out.push((key.to_ascii_uppercase(), v));
        }
    }
    out
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-6 + 1e-3 * b.abs()
}

pub fn check(ctx: &Ctx<'_>) -> Item {
    let mut item = Item::new(
        "function.title_value",
        "Titles that state a value",
        "A function's title is only a label to ATB, but reviewers read it. When a title states a \
         value (C=900, MU=0.3, CREST=.25, = 1), the function should have it; when it does not, the \
         deck says one thing and computes another.",
    );
    for g in &ctx.file.functions {
        let claims = title_values(&g.title);
        if claims.is_empty() {
            continue;
        }
        let mut ev = vec![Evidence::text("title", g.title.as_str(), g.span)];
        let mut bad = Vec::new();
        let mut compared = 0;
        for (key, v) in claims {
            let (actual, what, span) = if key == "CREST" {
                (
                    Some(g.d[3]),
                    "D3 (CREST, the restitution coefficient)",
                    g.d_span,
                )
            } else {
                match g.parts.first() {
                    Some(FunctionPart::Constant { value, span }) => {
                        (Some(*value), "the constant", *span)
                    }
                    Some(FunctionPart::Polynomial { coefficients, span }) => {
                        (Some(coefficients[1]), "A1 of the polynomial", *span)
                    }
                    _ => (None, "a table (not compared)", g.d_span),
                }
            };
            ev.push(Evidence::num(
                format!(
                    "title states {}",
                    if key.is_empty() {
                        "=".to_string()
                    } else {
                        format!("{key}=")
                    }
                ),
                v,
                "",
                g.span,
            ));
            if let Some(a) = actual {
                compared += 1;
                ev.push(Evidence::num(what, a, "", span));
                if !close(a, v) {
                    bad.push(format!(
                        "the title says {}{} but {what} is {}",
                        if key.is_empty() {
                            String::new()
                        } else {
                            format!("{key}=")
                        },
                        fmt_num(v),
                        fmt_num(a)
                    ));
                }
            }
        }
        if compared == 0 {
            continue;
        }
        let users = super::function_users(ctx.file, g.number);
        for u in users.iter().take(5) {
            ev.push(Evidence::text("used by", u.label.as_str(), u.span));
        }
        let status = if bad.is_empty() {
            Status::Pass
        } else if users.is_empty() {
            // A contradiction on a function the run never evaluates misleads
            // only the reader of the deck: say so, do not warn.
            Status::Info
        } else {
            Status::Warn
        };
        let summary = if bad.is_empty() {
            format!(
                "{}: title agrees with the values ({})",
                fname(g),
                super::users_text(&users)
            )
        } else if users.is_empty() {
            format!(
                "{}: {}; not used by this run (no contact, belt or applied-force card names function {})",
                fname(g),
                bad.join("; "),
                g.number
            )
        } else {
            format!(
                "{}: {} ({})",
                fname(g),
                bad.join("; "),
                super::users_text(&users)
            )
        };
        item.add(Finding {
            subject: fname(g),
            status,
            summary,
            evidence: ev,
        });
    }
    item.summary = if item.findings.is_empty() {
        "no title states a value that can be compared".into()
    } else {
        let bad: Vec<String> = item
            .findings
            .iter()
            .filter(|f| f.status != Status::Pass)
            .map(|f| f.summary.clone())
            .collect();
        let agree = item
            .findings
            .iter()
            .filter(|f| f.status == Status::Pass)
            .count();
        let warned = item.findings.iter().any(|f| f.status == Status::Warn);
        if bad.is_empty() {
            format!("{} titles state values; all agree", item.findings.len())
        } else if !warned {
            format!(
                "{agree} title(s) of functions the run uses agree with their values; {}",
                bad.join("; ")
            )
        } else {
            bad.join("; ")
        }
    };
    item
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn parses_titles() {
        assert_eq!(
            title_values("DAMPING COEFF. C=900"),
            vec![("C".to_string(), 900.0)]
        );
        assert_eq!(
            title_values("F_UNITY = 1"),
            vec![("F_UNITY".to_string(), 1.0)]
        );
        assert_eq!(
            title_values("CF=.25,CREST=.25"),
            vec![("CF".to_string(), 0.25), ("CREST".to_string(), 0.25)]
        );
        assert_eq!(
            title_values("CONSTANT, F=0.0"),
            vec![("F".to_string(), 0.0)]
        );
        assert!(title_values("STIFF SURFACES").is_empty());
    }
}
