//! Input decks from the command line: `dump case.LIN`, `check --deck`, and
//! `deck` (the deck regenerated from an echo, with its side report).

mod support;
use support::*;

#[test]
fn dump_reads_a_deck_like_an_aou() {
    let Some(c) = corpus() else { return };
    let lin = c.join("2657/2657_4.LIN");
    let (code, out, err) = run(&["dump", lin.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("input deck   list-directed .LIN"), "{out}");
    // Same model lines as `dump case.aou`, cited at deck lines and cards.
    assert!(
        out.contains("model        \"\": 15 segments, 14 joints (2657_4.LIN, line 7 (card B.1))"),
        "{out}"
    );
    assert!(out.contains("unparsed lines 0"), "{out}");
    let (code, out, err) = run(&["dump", lin.to_str().unwrap(), "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["format"], "lin");
    assert_eq!(v["cards"]["segments"][0]["symbol"], "LT");
    assert_eq!(v["cards"]["segments"][0]["weight"], 29.92467);
    assert_eq!(v["cards"]["segments"][0]["span"]["line"], 8);
    let sled = c.join("sled/sled.ain");
    let (code, out, err) = run(&["dump", sled.to_str().unwrap(), "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["format"], "ain");
    assert_eq!(v["cards"]["header"]["nsteps"], 40);
    assert_eq!(v["cards"]["header"]["dt"], 0.002);
}

#[test]
fn check_with_an_edited_deck_fails_and_cites_the_deck_line() {
    let Some(c) = corpus() else { return };
    let d = tmp("atb-deck", "edited");
    let text = std::fs::read_to_string(c.join("2657/2657_4.LIN")).unwrap();
    let edited = text.replacen("29.92467", "31.5", 1);
    let deck = d.join("other.LIN");
    std::fs::write(&deck, edited).unwrap();
    let aou = c.join("2657/2657_4.aou");
    let (code, out, err) = run(&[
        "check",
        aou.to_str().unwrap(),
        "--deck",
        deck.to_str().unwrap(),
        "--format",
        "md",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(out.contains("| fail | `deck.echo_matches` |"), "{out}");
    assert!(out.contains("other.LIN, line 8"), "{out}");
    // The echo's side of the same difference, on its page.
    assert!(
        out.contains("| B.2 segment 1 LT weight: echoed value | 29.925 |  | page 2, line"),
        "{out}"
    );
    // A deck that cannot be read, named with --deck, is an error (exit 2).
    let bad = d.join("bad.LIN");
    std::fs::write(&bad, "\"1/1/26\"    CARD A.1.a\n").unwrap();
    let (code, _, err) = run(&[
        "check",
        aou.to_str().unwrap(),
        "--deck",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("bad.LIN") && err.contains("A."), "{err}");
}

#[test]
fn deck_regenerates_the_input_with_a_side_report() {
    let Some(c) = corpus() else { return };
    let d = tmp("atb-deck", "regen");
    let out_lin = d.join("2657_4.LIN");
    let aou = c.join("2657/2657_4.aou");
    let (code, out, err) = run(&[
        "deck",
        aou.to_str().unwrap(),
        "-o",
        out_lin.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("values the echo does not show are listed in"),
        "{out}"
    );
    let side = std::fs::read_to_string(d.join("2657_4.LIN.defaults.md")).unwrap();
    assert!(
        side.contains("Read back, the deck agrees with the echo in 1680 values (0 differences)."),
        "{side}"
    );
    assert!(
        side.contains("| B.1 | NFBOD | 0 | not printed by the echo |"),
        "{side}"
    );
    // The real deck beside the output: every difference explained.
    assert!(
        side.contains("## Against the real deck 2657_4.LIN"),
        "{side}"
    );
    assert!(side.contains(", 0 unexplained."), "{side}");
    assert!(side.contains("| B.2 segment 1 LT | weight | 29.92467 | 29.925 | echo precision (±0.0005) | 2657_4.LIN, line 8 (card B.2.a) |"), "{side}");
    // It reads back and the echo matches it.
    let (code, out, err) = run(&[
        "check",
        aou.to_str().unwrap(),
        "--deck",
        out_lin.to_str().unwrap(),
    ]);
    assert!(code <= 1, "{err}");
    assert!(
        out.lines()
            .any(|l| l.starts_with("PASS  deck.echo_matches")),
        "{out}"
    );
    // An existing file is kept unless --force.
    let (code, _, err) = run(&[
        "deck",
        aou.to_str().unwrap(),
        "-o",
        out_lin.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("--force"), "{err}");
    // The fixed format, for the sled.
    let ain = d.join("sled.ain");
    let sled = c.join("sled/sledout.aou");
    let (code, _, err) = run(&[
        "deck",
        sled.to_str().unwrap(),
        "--format",
        "ain",
        "-o",
        ain.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&ain).unwrap();
    assert!(text.starts_with("2 SEPT 1988"), "{text}");
    let side = std::fs::read_to_string(d.join("sled.ain.defaults.md")).unwrap();
    assert!(side.contains("| H.12 | postprocessor controls"), "{side}");
}
