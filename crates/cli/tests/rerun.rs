//! `counterfactual` and `grid` from the command line: decks for a grid,
//! synthetic outputs (fixtures/demo-grid, written by fixtures/tools/make_grid.py
//! in ATB's print layout; not ATB runs) read back as Table 1 with the rod
//! model alongside, and a fake ATB run through `--atb`.

mod support;
use std::path::Path;

use support::*;

fn grid_dir(name: &str) -> std::path::PathBuf {
    let d = tmp("atb-grid", name);
    let (code, out, err) = run(&[
        "counterfactual",
        &demo(),
        "--k",
        "50,200,1000lb/in",
        "--dv",
        "4,8mph",
        "--rate-terms",
        "off",
        "-o",
        d.join("grid").to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("6 deck(s) and manifest.json"), "{out}");
    assert!(
        out.contains("printf 'y\\n\\nl\\nrear-impact-demo\\nrear-impact-demo\\n'"),
        "{out}"
    );
    d.join("grid")
}

fn copy_output(grid: &Path, run: &str, fixture: &str) {
    std::fs::copy(
        repo()
            .join("fixtures/demo-grid")
            .join(fixture)
            .join("rear-impact-demo.aou"),
        grid.join(run).join("rear-impact-demo.aou"),
    )
    .unwrap();
}

const RUNS: [&str; 6] = [
    "k50-dv4",
    "k50-dv8",
    "k200-dv4",
    "k200-dv8",
    "k1000-dv4",
    "k1000-dv8",
];

#[test]
fn counterfactual_decks_read_back_with_dump() {
    let g = grid_dir("dump");
    let deck = g.join("k200-dv8/rear-impact-demo.lin");
    let (code, out, err) = run(&["dump", deck.to_str().unwrap(), "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let f22 = v["cards"]["functions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["number"] == 22)
        .unwrap();
    assert_eq!(f22["title"], "LINEAR K=200 LB/IN");
    assert_eq!(
        f22["parts"][0]["points"][1],
        serde_json::json!([4.0, 800.0])
    );
    for c in v["cards"]["plane_contacts"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["plane"] == 2)
    {
        assert_eq!(c["functions"], serde_json::json!([22, 0, 0, 0, 14]));
    }
    let m: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(g.join("manifest.json")).unwrap()).unwrap();
    let run = m["runs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["name"] == "k200-dv8")
        .unwrap();
    // The pulse scaled to 8 mph from the demo's own Δv (8.5 mph by the
    // trapezoid rule, 8.57 by ATB's quadratic pairs): its peak of −6.14 G scales.
    let scale = run["scale"].as_f64().unwrap();
    assert!((scale - 8.0 / m["severity"]["dv_mph"].as_f64().unwrap()).abs() < 1e-12);
    assert!((scale - 0.9332).abs() < 1e-4, "{scale}");
    let peak = v["cards"]["vehicles"][0]["pulse"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["acc_g"].as_f64().unwrap())
        .fold(0.0, f64::min);
    assert!((peak - (-6.14 * scale)).abs() < 1e-4, "{peak}");
    assert_eq!(run["k_lb_in"], 200.0);
    assert!(run["changes"]
        .as_array()
        .unwrap()
        .iter()
        .any(|c| c["card"] == "C.3" && c["echo"]["line"].as_u64().unwrap() > 0));
    assert!(g.join("run-all.sh").exists());
}

#[test]
fn grid_reads_table1_with_the_rod_model_alongside() {
    let g = grid_dir("ingest");
    for r in RUNS {
        copy_output(&g, r, r);
    }
    let (code, out, err) = run(&["grid", g.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    // Table 1 layout: k rows, Δv columns, ATB's value with the rod's in brackets.
    assert!(out.starts_with("| k (lb/in) | 4 mph | 8 mph |"), "{out}");
    assert!(out.contains("| 1000 | 38.7 (rod "), "{out}");
    // The run with convergence failures is marked.
    assert!(
        out.contains("| 50 | 34.5 (rod ") && out.contains("103.1 † (rod "),
        "{out}"
    );
    assert!(
        out.contains(
            "k50-dv8: did not converge — 2 convergence failure(s), the first at 0.058 s on UT"
        ),
        "{out}"
    );
    let res = g.join("results");
    for f in [
        "table1.md",
        "table1.csv",
        "index.html",
        "grid.json",
        "figures/grid-shear-vs-dv.svg",
        "figures/grid-iso-shear.svg",
        "figures/grid-amplification.svg",
        "figures/grid-amplification.csv",
    ] {
        assert!(res.join(f).exists(), "{f}");
    }
    let csv = std::fs::read_to_string(res.join("table1.csv")).unwrap();
    assert_eq!(csv.lines().count(), 7, "{csv}");
    let row = csv.lines().find(|l| l.starts_with("k1000-dv4,")).unwrap();
    let cols: Vec<&str> = row.split(',').collect();
    assert_eq!(cols[3], "completed");
    assert!((cols[4].parse::<f64>().unwrap() - 38.7).abs() < 1e-9);
    assert!(
        cols[6].parse::<f64>().unwrap() > 0.0,
        "the rod prediction: {row}"
    );
    assert!(
        row.ends_with(",\"k1000-dv4/rear-impact-demo.aou, page 12, line 368\","),
        "{row}"
    );
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(res.join("grid.json")).unwrap()).unwrap();
    assert!(!j["contours_atb"].as_array().unwrap().is_empty());
    assert!(j["contours_atb_absent"].is_null());
    // The rod model's amplification of 1000 over 50 lb/in grows like √20.
    let amp = j["amplification"]
        .as_array()
        .unwrap()
        .iter()
        .find(|a| a["k_lb_in"] == 50.0 && a["dv_mph"] == 8.0)
        .unwrap();
    let rod = amp["rod"].as_f64().unwrap();
    assert!(rod > 3.5 && rod < 4.6, "{rod}");
    let svg = std::fs::read_to_string(res.join("figures/grid-shear-vs-dv.svg")).unwrap();
    assert!(
        svg.contains("ATB, k = 50 lb/in") && svg.contains("dashed: rod model"),
        "figure legend"
    );
}

#[test]
fn grid_marks_failed_and_missing_runs() {
    let g = grid_dir("failed");
    for r in RUNS
        .iter()
        .filter(|r| **r != "k200-dv4" && **r != "k1000-dv8")
    {
        copy_output(&g, r, r);
    }
    copy_output(&g, "k1000-dv8", "failed");
    let (code, out, err) = run(&["grid", g.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("| 200 | not run (rod "), "{out}");
    assert!(out.contains("| failed (rod "), "{out}");
    assert!(out.contains("k1000-dv8: failed — no elapsed-CPU page: the run stopped early; its histories end at 60 ms"), "{out}");
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(g.join("results/grid.json")).unwrap())
            .unwrap();
    assert!(j["contours_atb"].as_array().unwrap().is_empty());
    assert!(j["contours_atb_absent"]
        .as_str()
        .unwrap()
        .starts_with("2 grid point(s)"));
    assert!(!j["contours_rod"].as_array().unwrap().is_empty());
}

#[cfg(unix)]
#[test]
fn counterfactual_runs_a_users_atb_and_reads_the_grid() {
    use std::os::unix::fs::PermissionsExt;
    let d = tmp("atb-grid", "runner");
    // A stand-in for ATB: the five answers on stdin, the deck in the current
    // directory, the output written beside it, STOP 1; one run hangs.
    let fake = d.join("fake-atb.sh");
    std::fs::write(
        &fake,
        "#!/bin/sh\nread terms; read wd; read kind; read deck; read out\n\
         [ \"$terms\" = y ] && [ -z \"$wd\" ] && [ \"$kind\" = l ] || { echo bad answers; exit 3; }\n\
         [ -f \"$deck.lin\" ] || { echo no deck $deck.lin; exit 2; }\n\
         name=$(basename \"$PWD\")\n\
         if [ \"$name\" = k1000-dv8 ]; then exec sleep 20; fi\n\
         echo ' ATB ran' $deck\n\
         cp \"$FIXTURE_GRID/$name/rear-impact-demo.aou\" \"$out.aou\"\nexit 1\n",
    )
    .unwrap();
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    let grid = d.join("grid");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_atb-audit"))
        .args([
            "counterfactual",
            &demo(),
            "--k",
            "50,200,1000lb/in",
            "--dv",
            "4,8mph",
            "--rate-terms",
            "off",
            "-o",
        ])
        .arg(&grid)
        .arg("--atb")
        .arg(&fake)
        .args(["--timeout", "2", "--jobs", "2"])
        .env("FIXTURE_GRID", repo().join("fixtures/demo-grid"))
        .output()
        .unwrap();
    let (stdout, stderr) = (
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr),
    );
    assert_eq!(out.status.code(), Some(0), "{stdout}\n{stderr}");
    assert!(stdout.contains("| 50 | 34.5 (rod "), "{stdout}");
    assert!(
        stdout.contains("k1000-dv8: failed — ATB was stopped after"),
        "{stdout}"
    );
    let console = std::fs::read_to_string(grid.join("k50-dv4/atb-console.txt")).unwrap();
    assert!(console.contains("ATB ran rear-impact-demo"), "{console}");
    let outcome: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(grid.join("k50-dv4/atb-run.json")).unwrap())
            .unwrap();
    assert_eq!(outcome["exit_code"], 1);
    assert_eq!(outcome["timed_out"], false);
    assert!(grid.join("results/table1.md").exists());
}

#[test]
fn report_says_how_to_rerun_and_shows_a_grid() {
    let d = tmp("atb-grid", "report");
    let out_dir = d.join("demo-audit");
    let (code, _, err) = run(&["report", &demo(), "-o", out_dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let html = std::fs::read_to_string(out_dir.join("index.html")).unwrap();
    assert!(html.contains("<h2>Re-run it</h2>"), "section");
    assert!(html.contains("atb-audit counterfactual rear-impact-demo.aou --k 50,100,150,200,250,500,1000lb/in --dv 2,4,6,8,10mph --rate-terms off -o grid --atb /path/to/atb"));
    assert!(html.contains("No grid results given"));
    // With a grid: its table and figures in the report.
    let g = grid_dir("report-grid");
    for r in RUNS {
        copy_output(&g, r, r);
    }
    let (code, _, err) = run(&[
        "report",
        &demo(),
        "-o",
        out_dir.to_str().unwrap(),
        "--force",
        "--grid",
        g.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let html = std::fs::read_to_string(out_dir.join("index.html")).unwrap();
    assert!(html.contains("Results of the grid"));
    assert!(
        html.contains("<td>38.7 (rod "),
        "ATB's k = 1000, 4 mph cell"
    );
    assert!(html.contains("id=\"fig-grid-iso-shear\""));
    assert!(out_dir.join("figures/grid-amplification.svg").exists());
    assert!(out_dir.join("data/grid-amplification.csv").exists());
    let md = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    assert!(md.contains("## Re-run it") && md.contains("### Results of the grid"));
    // A fall with no seat back: no backrest re-run, and the report says why.
    if let Some(c) = corpus() {
        let fall_dir = d.join("fall-audit");
        let (code, _, err) = run(&[
            "report",
            c.join("2657/2657_4.aou").to_str().unwrap(),
            "-o",
            fall_dir.to_str().unwrap(),
        ]);
        assert!(code <= 1, "{err}");
        let html = std::fs::read_to_string(fall_dir.join("index.html")).unwrap();
        let sec = &html[html.find("<h2>Re-run it</h2>").unwrap()..];
        assert!(sec.contains("no plane title names a seat back"));
        assert!(sec.contains("no Δv grid: this case is a fall"));
        assert!(
            !sec[..sec.find("</section>").unwrap()].contains("counterfactual 2657_4.aou"),
            "no command applies"
        );
    }
}
