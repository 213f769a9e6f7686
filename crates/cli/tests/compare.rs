//! `atb-audit compare`: inputs matched by meaning with both spans; outputs
//! channel by channel; a restart recognised.

mod support;
use support::*;

/// 2657_4.aou (and its companions) copied, with line `n` (1-based) edited.
fn edited_2657(dir: &std::path::Path, edits: &[(usize, &str, &str)]) -> std::path::PathBuf {
    let c = corpus().unwrap();
    for e in std::fs::read_dir(c.join("2657")).unwrap().flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        if name.starts_with("2657_4.t") {
            std::fs::copy(e.path(), dir.join(&name)).unwrap();
        }
    }
    let bytes = std::fs::read(c.join("2657/2657_4.aou")).unwrap();
    let text = String::from_utf8_lossy(&bytes).into_owned();
    let mut lines: Vec<String> = text.split('\n').map(str::to_string).collect();
    for (n, from, to) in edits {
        assert!(lines[n - 1].contains(from), "line {n}: {}", lines[n - 1]);
        lines[n - 1] = lines[n - 1].replacen(from, to, 1);
    }
    let p = dir.join("2657_4.aou");
    std::fs::write(&p, lines.join("\n")).unwrap();
    p
}

#[test]
fn compare_lists_exactly_the_two_edits_with_both_spans() {
    let Some(c) = corpus() else { return };
    let d = tmp("atb-compare", "2657");
    // Function 4's second ordinate (25 → 30) and plane 1's second point (y 120 → 121).
    let b = edited_2657(
        &d,
        &[
            (1428, "        25.0000", "        30.0000"),
            (1357, "    120.0000", "    121.0000"),
        ],
    );
    let a = c.join("2657/2657_4.aou");
    let (code, out, err) = run(&[
        "compare",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(code, 1, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let inputs = v["inputs"].as_array().unwrap();
    assert_eq!(inputs.len(), 2, "{inputs:#?}");
    let f = inputs.iter().find(|x| x["card"] == "E function 4").unwrap();
    assert_eq!(
        (
            f["field"].as_str().unwrap(),
            f["a"].as_str().unwrap(),
            f["b"].as_str().unwrap()
        ),
        ("part 1 F(2)", "25", "30")
    );
    assert_eq!(f["a_at"], "page 34, line 1428");
    assert_eq!(f["b_at"], "page 34, line 1428");
    let p = inputs.iter().find(|x| x["card"] == "D.2 plane 1").unwrap();
    assert_eq!(
        (
            p["field"].as_str().unwrap(),
            p["a"].as_str().unwrap(),
            p["b"].as_str().unwrap()
        ),
        ("P2 y", "120", "121")
    );
    assert_eq!(p["a_at"], "page 32, line 1357");
    assert!(v["restart"].is_null());
    // Both print the same twelve companions: every channel compared, none different.
    let ch = v["channels"].as_array().unwrap();
    assert!(ch.len() > 50, "{}", ch.len());
    assert!(ch
        .iter()
        .all(|x| x["a_peak"] == x["b_peak"] && x["iso18571"].as_f64().is_none_or(|r| r > 0.999)));
    let shear = ch
        .iter()
        .find(|x| x["channel"] == "P on CT in LT: Force X")
        .unwrap();
    assert_eq!(shear["a_peak"], 106.7);
    assert_eq!(shear["a_time_ms"], 506.0);
    assert!(shear["a_at"]
        .as_str()
        .unwrap()
        .starts_with("2657_4.t27, line "));
    // The text and HTML forms.
    let (_, text, _) = run(&["compare", a.to_str().unwrap(), b.to_str().unwrap()]);
    assert!(
        text.contains(
            "* D.2 plane 1 P2 y: A 120 | B 121   [A: page 32, line 1357] [B: page 32, line 1357]"
        ),
        "{text}"
    );
    let html = d.join("compare.html");
    let (code, _, err) = run(&[
        "compare",
        a.to_str().unwrap(),
        b.to_str().unwrap(),
        "--format",
        "html",
        "-o",
        html.to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{err}");
    let page = std::fs::read_to_string(&html).unwrap();
    assert!(page.contains("<h2>Inputs</h2>") && page.contains("E function 4"));
    // A run against itself: nothing differs, exit 0.
    let (code, out, _) = run(&["compare", a.to_str().unwrap(), a.to_str().unwrap()]);
    assert_eq!(code, 0, "{out}");
}

#[test]
fn compare_of_an_output_with_its_edited_regenerated_deck_lists_the_edits() {
    let Some(c) = corpus() else { return };
    let d = tmp("atb-compare", "sled");
    let sled = c.join("sled/sledout.aou");
    let deck = d.join("sled.LIN");
    let (code, _, err) = run(&["deck", sled.to_str().unwrap(), "-o", deck.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    // Edit the deck: LT's weight and the seat-back contacts' F1.
    let text = std::fs::read_to_string(&deck).unwrap();
    let lt = text
        .lines()
        .find(|l| l.starts_with("\"LT "))
        .unwrap()
        .to_string();
    let lt2 = lt.replacen("34.772", "40", 1);
    let f1 = "2    16    1    1    13    -20    -21    0    14    1    0    CARD F.1.b";
    assert!(text.contains(f1), "{text}");
    let edited = text.replacen(&lt, &lt2, 1).replacen(
        f1,
        "2    16    1    1    3    -20    -21    0    14    1    0    CARD F.1.b",
        1,
    );
    std::fs::write(&deck, edited).unwrap();
    let (code, out, err) = run(&[
        "compare",
        sled.to_str().unwrap(),
        deck.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(code, 1, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        v["mode"],
        "an output against a deck: within the echo's print precision"
    );
    let inputs = v["inputs"].as_array().unwrap();
    let labels: Vec<String> = inputs
        .iter()
        .map(|x| {
            format!(
                "{} {}: {} → {}",
                x["card"].as_str().unwrap(),
                x["field"].as_str().unwrap(),
                x["a"].as_str().unwrap(),
                x["b"].as_str().unwrap()
            )
        })
        .collect();
    assert_eq!(
        labels,
        [
            "B.2 segment 1 LT weight: 34.772 → 40",
            "F.1.b plane 2 vs segment 1 function slot 1: 13 → 3"
        ],
        "{labels:#?}"
    );
    assert!(inputs[0]["b_at"]
        .as_str()
        .unwrap()
        .starts_with("sled.LIN, line "));
}

#[test]
fn compare_recognises_a_restart_and_what_else_changed() {
    let Some(c) = corpus() else { return };
    let start = c.join("2638/2638_Start_135_.LIN");
    let restart = c.join("2638/2638_135_Restart_2a.aou");
    let (code, out, err) = run(&[
        "compare",
        start.to_str().unwrap(),
        restart.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(code, 1, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(
        v["restart"]
            .as_str()
            .unwrap()
            .contains("2638_135_Restart_2a.aou is a restart (its file name"),
        "{}",
        v["restart"]
    );
    let inputs = v["inputs"].as_array().unwrap();
    let expected = |card: &str| {
        inputs
            .iter()
            .filter(|x| x["card"].as_str().unwrap().starts_with(card))
            .all(|x| x["expected_of_restart"] == true)
    };
    assert!(expected("G.2") && expected("G.3") && expected("C vehicle"));
    // What a restart does not explain: joint types, knee springs, the
    // spring-dampers' stiffness, two plane contacts dropped.
    let model: Vec<&str> = inputs
        .iter()
        .filter(|x| x["expected_of_restart"] == false)
        .map(|x| x["card"].as_str().unwrap())
        .collect();
    assert!(
        model.iter().any(|m| m.starts_with("B.3 joint 1 P")),
        "{model:?}"
    );
    assert!(
        model.iter().any(|m| m.starts_with("D.8 spring-damper 1")),
        "{model:?}"
    );
    assert_eq!(
        model
            .iter()
            .filter(|m| m.starts_with("F.1.b plane 13"))
            .count(),
        2,
        "{model:?}"
    );
}
