//! `function.example_fingerprint`: functions in the case that are copies of
//! functions shipped with ATB's example decks — identical at print
//! precision, scaled by one factor (a 900 lb/in polynomial where the example
//! has 1 000), or on the same table abscissas with other values.
//!
//! Why: the example deck models a thinly cushioned sled seat, not any real
//! vehicle's seat; a case that reuses its F2/F3 pair inherits its rate
//! behaviour without anyone having measured it (the paper's Figures 12–13).

use super::fname;
use crate::checklist::fmt_num;
use crate::fingerprint::{best_match, library, Match};
use crate::{Ctx, Evidence, Finding, Item, Status};

pub fn check(ctx: &Ctx<'_>) -> Item {
    let mut item = Item::new(
        "function.example_fingerprint",
        "Functions copied from ATB's example decks",
        "ATB is distributed with example decks whose force functions describe the example's own \
         test fixture. A case function that equals one of them (or is one of them times a factor) was \
         almost certainly copied, not measured; the reviewer should ask for the measurement behind it.",
    );
    let lib = library();
    let f = ctx.file;
    for g in &f.functions {
        let Some((m, l)) = best_match(g, &lib) else {
            continue;
        };
        let (what, status) = match m {
            Match::Identical => ("identical to".to_string(), Status::Warn),
            Match::Scaled(k) => (
                format!("{}× (one scale factor on every value of)", fmt_num(k)),
                Status::Warn,
            ),
            Match::SameTablePoints => (
                "on the same table points as, with other values than,".to_string(),
                Status::Info,
            ),
        };
        let users = super::function_users(f, g.number);
        let status = if users.is_empty() {
            Status::Info
        } else {
            status
        };
        let mut ev = vec![
            Evidence::text("case function", fname(g), g.span),
            Evidence::text(
                "example function",
                format!("function {} {:?} of the {}", l.number, l.title, l.example),
                g.span,
            ),
            Evidence::text(
                "match",
                match m {
                    Match::Identical => "identical",
                    Match::Scaled(_) => "scaled",
                    Match::SameTablePoints => "same table points",
                },
                g.span,
            ),
        ];
        if let Match::Scaled(k) = m {
            ev.push(Evidence::num("scale factor", k, "", g.d_span));
        }
        for u in users.iter().take(5) {
            ev.push(Evidence::text("used by", u.label.as_str(), u.span));
        }
        if users.is_empty() {
            ev.push(Evidence::text("used by", "no card of this run", g.span));
        }
        let summary = format!(
            "{} is {what} function {} {:?} of the {} ({})",
            fname(g),
            l.number,
            l.title,
            l.example,
            super::users_text(&users)
        );
        item.add(Finding {
            subject: fname(g),
            status,
            summary,
            evidence: ev,
        });
    }
    item.summarise("no function matches the example library");
    if item.findings.is_empty() {
        item.status = Status::Pass;
    }
    item
}
