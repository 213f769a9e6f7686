//! `deck.echo_matches`: the output came from the input deck it was delivered
//! with. Every card value the deck gives is compared with the value the
//! `.aou` echoes for it, within the echo's print precision (half a unit in
//! the last decimal ATB prints the field with) and by the rules ATB applies
//! between reading a card and echoing it (`atb_deck::compare`).
//!
//! Why: experts receive a deck with the output, and every later argument —
//! "the backrest was this stiff", "re-run it with that" — assumes that this
//! output is what this deck produces. One value that differs (a weight, a
//! function ordinate, a plane corner) means it is not: the deck was edited
//! after the run, or belongs to another run. That is a fail, each difference
//! cited at its deck line and its echo line.

use atb_deck::compare::{deck_vs_echo, Difference};

use crate::{Ctx, Evidence, Finding, Item, Status};

pub fn check(ctx: &Ctx<'_>) -> Item {
    let mut item = Item::new(
        "deck.echo_matches",
        "The output came from the input deck given with it",
        "Every later argument about the run assumes this output is what this deck produces. Each value \
         of the deck is compared with the echo of the same card within the echo's print precision (half \
         a unit in its last printed decimal) and ATB's rules between reading and echoing (G = 0 echoed as \
         |gravity|, computed G-card velocities, blank Euler orders). One difference is a fail: the deck \
         was changed after the run or belongs to another run.",
    );
    if let (None, Some(why)) = (ctx.deck, ctx.deck_unreadable) {
        item.status = Status::Warn;
        item.summary = format!("the deck beside the file could not be read, so the output was not compared with it: {why}");
        return item;
    }
    let Some(attached) = ctx.deck else {
        item.summary = "no input deck: none beside the file with its stem (.LIN, .ain), none given with --deck".into();
        return item;
    };
    let deck = &attached.deck;
    let k = attached.companion;
    let cmp = deck_vs_echo(&deck.cards, &ctx.file.cards);
    item.evidence.push(Evidence::num(
        "values compared",
        cmp.compared as f64,
        "",
        first_span(deck).in_file(k),
    ));
    for d in &cmp.differences {
        item.add(difference(d, k));
    }
    if !deck.unparsed.is_empty() {
        let (line, text) = deck.unparsed.first().cloned().unwrap_or_default();
        item.add(Finding {
            subject: format!("{} lines of the deck not read", deck.unparsed.len()),
            status: Status::Warn,
            summary: format!(
                "{} non-blank line(s) after the last card the reader knows were not compared, the first: {:?}",
                deck.unparsed.len(),
                text.trim()
            ),
            evidence: vec![Evidence::text("first unread line", text.trim(), span_at(line).in_file(k))],
        });
    }
    let n = cmp.differences.len();
    let skipped = skipped_text(&cmp.skipped);
    item.summary = if n == 0 {
        if item.findings.is_empty() {
            item.status = Status::Pass;
        }
        format!(
            "{}: all {} values agree with the echo within its print precision{skipped}",
            deck.name, cmp.compared
        )
    } else {
        let first: Vec<String> = cmp.differences.iter().take(3).map(short).collect();
        format!(
            "{}: {n} of {} values differ from the echo, so this output did not come from this deck: {}{}",
            deck.name,
            cmp.compared,
            first.join("; "),
            if n > 3 { format!("; and {} more", n - 3) } else { String::new() }
        )
    };
    if !cmp.skipped.is_empty() {
        item.findings.push(Finding {
            subject: "not compared".into(),
            status: Status::Info,
            summary: cmp
                .skipped
                .iter()
                .map(|s| format!("{} {}: {}", s.card, s.field, s.reason))
                .collect::<Vec<_>>()
                .join("; "),
            evidence: vec![],
        });
    }
    item
}

fn difference(d: &Difference, k: u16) -> Finding {
    let tol = if d.tolerance > 0.0 {
        format!(
            " (the echo's precision allows ±{})",
            crate::checklist::fmt_num(d.tolerance)
        )
    } else {
        String::new()
    };
    Finding {
        subject: format!("{} {}", d.card, d.field),
        status: Status::Fail,
        summary: format!("the deck gives {}, the echo {}{tol}", d.deck, d.echo),
        evidence: vec![
            Evidence::text("deck value", d.deck.as_str(), d.deck_span.in_file(k)),
            Evidence::text("echoed value", d.echo.as_str(), d.echo_span),
        ],
    }
}

fn short(d: &Difference) -> String {
    format!("{} {} deck {} vs echo {}", d.card, d.field, d.deck, d.echo)
}

/// `; 20 values not compared (15 H points: the echo does not print them, …)`.
fn skipped_text(s: &[atb_deck::compare::Skipped]) -> String {
    if s.is_empty() {
        return String::new();
    }
    let mut reasons: Vec<(String, usize)> = Vec::new();
    for x in s {
        match reasons.iter_mut().find(|(r, _)| *r == x.reason) {
            Some((_, n)) => *n += 1,
            None => reasons.push((x.reason.clone(), 1)),
        }
    }
    let list: Vec<String> = reasons.iter().map(|(r, n)| format!("{n} × {r}")).collect();
    format!("; {} not compared ({})", s.len(), list.join("; "))
}

fn first_span(deck: &atb_deck::Deck) -> atb_aou::Span {
    deck.records
        .first()
        .map(|r| span_at(r.line))
        .unwrap_or_default()
}

fn span_at(line: u32) -> atb_aou::Span {
    atb_aou::Span {
        line,
        ..Default::default()
    }
}
