//! Every corpus deck reads with zero unparsed cards.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use std::path::PathBuf;

use atb_testkit::corpus;

/// Every deck of the corpus (`.LIN`, `.ain`), found by walking the folder.
fn decks() -> Vec<PathBuf> {
    atb_testkit::corpus_files(&["lin", "ain"])
}

/// What the `.aou` shows outside the echo, for a regenerated deck.
fn extras(f: &atb_aou::AouFile) -> atb_deck::echo::EchoExtras {
    atb_deck::echo::EchoExtras {
        points: f.time_history_points(),
        postprocessor: f.postprocessor_controls(),
    }
}

#[test]
fn every_deck_reads_completely() {
    let all = decks();
    if corpus().is_some() {
        assert_eq!(all.len(), 9, "eight .LIN and sled.ain: {all:?}");
    }
    for p in all {
        let d = atb_deck::read_path(&p).unwrap_or_else(|e| panic!("{e}"));
        assert!(d.unparsed.is_empty(), "{}: {:#?}", p.display(), d.unparsed);
        let nseg = d.subject.as_ref().unwrap().segment_count as usize;
        assert_eq!(d.segments.len(), nseg, "{}", p.display());
        eprintln!("{}: {} segments, {} planes, {} functions, {} contacts, {} records, {} extra, warnings {:?}", p.display(), d.segments.len(), d.planes.len(), d.functions.len(), d.plane_contacts.len(), d.records.len(), d.extra.len(), d.warnings.iter().map(|w| w.to_string()).collect::<Vec<_>>());
    }
}

/// Every corpus `.aou` with the deck of the same stem beside it.
fn pairs() -> Vec<(PathBuf, PathBuf)> {
    let mut out = Vec::new();
    for d in decks() {
        let dir = d.parent().unwrap();
        let stem = d.file_stem().unwrap().to_string_lossy().into_owned();
        for e in std::fs::read_dir(dir).unwrap().flatten() {
            let p = e.path();
            let s = p.file_stem().unwrap().to_string_lossy().into_owned();
            let aou = p.extension().is_some_and(|x| x.eq_ignore_ascii_case("aou"));
            // sled.ain's output is sledout.aou.
            if aou && (s == stem || s == format!("{stem}out")) {
                out.push((p, d.clone()));
            }
        }
    }
    out
}

#[test]
fn every_deck_matches_its_echo() {
    let all = pairs();
    if corpus().is_some() {
        assert_eq!(all.len(), 5, "{all:?}");
    }
    for (aou, deck) in all {
        let f = atb_aou::read_path(&aou).unwrap();
        let d = atb_deck::read_path(&deck).unwrap();
        let c = atb_deck::compare::deck_vs_echo(&d.cards, &f.cards);
        eprintln!(
            "{}: {} compared, {} skipped",
            deck.display(),
            c.compared,
            c.skipped.len()
        );
        for s in &c.skipped {
            eprintln!("   skip {} {}: {}", s.card, s.field, s.reason);
        }
        for x in &c.differences {
            eprintln!(
                "   DIFF {} {}: deck {} echo {} (line {} / {})",
                x.card, x.field, x.deck, x.echo, x.deck_span.line, x.echo_span.line
            );
        }
        assert!(c.differences.is_empty(), "{}", deck.display());
        assert!(
            c.compared > 500,
            "{}: only {} values compared",
            deck.display(),
            c.compared
        );
    }
}

/// `atb-audit deck`'s library half on every corpus case: the deck written
/// from the echo reads back to the echo, and against the real deck every
/// value that differs is the echo's print precision or a listed default.
#[test]
fn regenerated_decks_reproduce_the_real_ones() {
    use atb_deck::echo::{explain, regenerate, Why};
    let all = pairs();
    let mut seen_precision = 0;
    for (aou, deck) in &all {
        let f = atb_aou::read_path(aou).unwrap();
        let real = atb_deck::read_path(deck).unwrap();
        let r = regenerate(&f.cards, &extras(&f), real.format, &real.name).unwrap();
        assert!(
            r.read_back.differences.is_empty(),
            "{}: {:#?}",
            aou.display(),
            r.read_back.differences
        );
        let cmp = atb_deck::compare::regenerated_vs_deck(&real.cards, &r.cards);
        let why = explain(&cmp.differences, &r.defaults);
        eprintln!(
            "{}: {} values, {} differ",
            deck.display(),
            cmp.compared,
            cmp.differences.len()
        );
        for (d, w) in cmp.differences.iter().zip(&why) {
            eprintln!(
                "  {} {}: real {} regenerated {} — {w:?}",
                d.card, d.field, d.deck, d.echo
            );
            assert_ne!(
                *w,
                Why::Unexplained,
                "{}: {} {}",
                deck.display(),
                d.card,
                d.field
            );
            seen_precision += usize::from(*w == Why::EchoPrecision);
        }
        // Every card of the real deck is there again, in the same order —
        // but a B.2.b of zero angles that the real deck asked for with
        // LPMI = 1 (the echo cannot tell; LPMI is a listed default).
        let labels = |d: &atb_deck::Deck| {
            d.records
                .iter()
                .map(|r| r.card.clone())
                .filter(|c| c != "B.2.b")
                .collect::<Vec<_>>()
        };
        let b2b = |d: &atb_deck::Deck| d.records.iter().filter(|r| r.card == "B.2.b").count();
        let back = atb_deck::read(r.text.as_bytes(), &real.name).unwrap();
        // … and but an H.12 card, whose layout is undocumented: the side
        // report says it was not written.
        let mut real_labels = labels(&real);
        if r.defaults
            .iter()
            .any(|d| d.card == "H.12" && d.written == "not written")
        {
            real_labels.retain(|c| !c.starts_with("H.12"));
        }
        assert_eq!(labels(&back), real_labels, "{}", deck.display());
        let lpmi = cmp.differences.iter().filter(|d| d.field == "LPMI").count();
        assert_eq!(b2b(&real) - b2b(&back), lpmi, "{}", deck.display());
    }
    if corpus().is_some() {
        assert_eq!(all.len(), 5);
        assert!(seen_precision > 500, "{seen_precision}");
    }
}

#[test]
fn regenerated_values_keep_the_echo_digits() {
    let Some(root) = corpus() else { return };
    let f = atb_aou::read_path(root.join("2657/2657_4.aou")).unwrap();
    let real = atb_deck::read_path(root.join("2657/2657_4.LIN")).unwrap();
    let r = atb_deck::echo::regenerate(&f.cards, &extras(&f), real.format, "2657_4.LIN").unwrap();
    let cmp = atb_deck::compare::regenerated_vs_deck(&real.cards, &r.cards);
    // LT's weight: 29.92467 in the deck, printed 29.925 (F10.3), written 29.925.
    let lt = cmp
        .differences
        .iter()
        .find(|d| d.card == "B.2 segment 1 LT" && d.field == "weight")
        .unwrap();
    assert_eq!(
        (lt.deck.as_str(), lt.echo.as_str(), lt.tolerance),
        ("29.92467", "29.925", 5e-4)
    );
    assert_eq!(lt.deck_span.line, 8);
    let line8 = r.text.lines().find(|l| l.starts_with("\"LT")).unwrap();
    assert!(line8.contains(" 29.925 "), "{line8}");
    // The side report lists NFBOD, written 0.
    assert!(r
        .defaults
        .iter()
        .any(|d| d.card == "B.1" && d.field == "NFBOD" && d.written == "0"));
    let sled = atb_aou::read_path(root.join("sled/sledout.aou")).unwrap();
    let real = atb_deck::read_path(root.join("sled/sled.ain")).unwrap();
    let r = atb_deck::echo::regenerate(
        &sled.cards,
        &extras(&sled),
        atb_deck::DeckFormat::Ain,
        "sled.ain",
    )
    .unwrap();
    let cmp = atb_deck::compare::regenerated_vs_deck(&real.cards, &r.cards);
    let hmin = cmp.differences.iter().find(|d| d.field == "HMIN").unwrap();
    assert_eq!(
        (hmin.deck.as_str(), hmin.echo.as_str()),
        ("0.0000625", "0.000063")
    );
}
