//! `deck.echo_matches` on the corpus: every case against its own deck, and
//! copies of a deck with one value changed.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

mod support;

use atb_checks::{Options, Status, Value};

fn audit_with(aou: &std::path::Path, deck: atb_deck::Deck) -> (atb_aou::AouFile, atb_checks::Item) {
    let mut file = atb_aou::read_path(aou).unwrap();
    let attached = atb_checks::attach_deck(&mut file, deck);
    let opts = Options {
        deck: Some(attached),
        ..Options::default()
    };
    let list = atb_checks::audit(&file, &opts);
    let item = list.item("deck.echo_matches").unwrap().clone();
    (file, item)
}

#[test]
fn every_corpus_case_matches_its_own_deck() {
    let mut n = 0;
    for aou in support::corpus_aou() {
        let Some(deck) = atb_deck::beside(&aou) else {
            panic!("{}: no deck beside it", aou.display());
        };
        let (_, item) = audit_with(&aou, atb_deck::read_path(&deck).unwrap());
        assert_eq!(
            item.status,
            Status::Pass,
            "{}: {}",
            aou.display(),
            item.summary
        );
        let compared = item
            .evidence
            .iter()
            .find(|e| e.label == "values compared")
            .unwrap();
        assert!(
            matches!(compared.value, Value::Number(x) if x > 1000.0),
            "{}: {:?}",
            aou.display(),
            compared
        );
        n += 1;
    }
    if support::corpus().is_some() {
        // 2496_2, 2589_10, the 2638 restart, 2657_4, the sled.
        assert_eq!(n, 5);
    }
}

/// 2657_4.LIN with line `line` (1-based) edited by `edit`.
fn edited(deck: &str, line: usize, from: &str, to: &str) -> atb_deck::Deck {
    let text = std::fs::read_to_string(deck).unwrap();
    let mut lines: Vec<String> = text.split('\n').map(str::to_string).collect();
    assert!(
        lines[line - 1].contains(from),
        "line {line}: {}",
        lines[line - 1]
    );
    lines[line - 1] = lines[line - 1].replacen(from, to, 1);
    atb_deck::read(lines.join("\n").as_bytes(), "2657_4.LIN").unwrap()
}

#[test]
fn one_changed_value_fails_citing_both_lines() {
    let Some(root) = support::corpus() else {
        return;
    };
    let aou = root.join("2657/2657_4.aou");
    let deck = root.join("2657/2657_4.LIN");
    let deck = deck.to_str().unwrap();
    // (deck line, old text, new text, the field named, the echo's value, the echo line)
    let cases = [
        // LT's weight on the first B.2.a card.
        (8, "29.92467", "31.5", "segment 1 LT weight", "29.925"),
        // Function 4 (F1K BODY-BODY): its second table ordinate, 25 lb at 0.25 in.
        (
            141,
            "    25    ",
            "    30    ",
            "function 4 part 1 F(2)",
            "25",
        ),
        // Plane 1's second point, y.
        (120, "0    120    0", "0    121    0", "plane 1", "120"),
    ];
    for (line, from, to, field, echo_value) in cases {
        let (file, item) = audit_with(&aou, edited(deck, line, from, to));
        assert_eq!(item.status, Status::Fail, "line {line}: {}", item.summary);
        let fails: Vec<_> = item
            .findings
            .iter()
            .filter(|f| f.status == Status::Fail)
            .collect();
        assert_eq!(fails.len(), 1, "line {line}: {fails:#?}");
        let f = fails[0];
        assert!(f.subject.contains(field), "{}", f.subject);
        let d = f.evidence.iter().find(|e| e.label == "deck value").unwrap();
        let e = f
            .evidence
            .iter()
            .find(|e| e.label == "echoed value")
            .unwrap();
        assert_eq!(file.cite(d.span), format!("2657_4.LIN, line {line}"));
        assert!(e.span.file.is_none() && e.span.page > 0, "{:?}", e.span);
        assert!(
            e.value.to_string().starts_with(echo_value),
            "{} vs {echo_value}",
            e.value
        );
        assert!(
            item.summary.contains("did not come from this deck"),
            "{}",
            item.summary
        );
    }
}

#[test]
fn without_a_deck_the_check_does_not_apply() {
    let file = atb_aou::read_path(support::fixture("rear-impact-demo.aou")).unwrap();
    let list = atb_checks::audit(&file, &Options::default());
    assert_eq!(
        list.item("deck.echo_matches").unwrap().status,
        Status::NotApplicable
    );
}
