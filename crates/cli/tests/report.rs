//! `atb-audit report`: issue 6 acceptance — every corpus file and the demo,
//! self-containment, figures, evidence links, XSS, well-formedness,
//! atomicity, batch mode, and a headless-browser rendering.

mod support;
use support::*;

use std::path::Path;
use std::process::Command;

fn report(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_atb-audit"))
        .arg("report")
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

/// Every `src=`/`href=` points inside the page (or is inline data).
fn assert_self_contained(html: &str) {
    for attr in ["src=\"", "href=\""] {
        for (i, _) in html.match_indices(attr) {
            let v = &html[i + attr.len()..];
            assert!(
                v.starts_with('#') || v.starts_with("data:"),
                "external reference: {}",
                &v[..v.len().min(60)]
            );
        }
    }
    assert!(!html.contains("<script"), "no scripts");
    // The inline SVGs' namespace is a name, not a request.
    let rest = html.replace("xmlns=\"http://www.w3.org/2000/svg\"", "");
    assert!(
        !rest.contains("http://") && !rest.contains("https://"),
        "no URLs"
    );
}

/// Parse the page back as XML (HTML void elements closed first): proves the
/// markup is well formed and every text is escaped.
fn assert_well_formed(html: &str) {
    let x = html
        .replace("<meta charset=\"utf-8\">", "<meta charset=\"utf-8\"/>")
        .replace("<br>", "<br/>")
        .replace(" open>", " open=\"open\">");
    let mut r = quick_xml::Reader::from_str(&x);
    r.config_mut().check_end_names = true;
    let mut depth = 0i64;
    loop {
        match r.read_event() {
            Ok(quick_xml::events::Event::Start(_)) => depth += 1,
            Ok(quick_xml::events::Event::End(_)) => depth -= 1,
            Ok(quick_xml::events::Event::Eof) => break,
            Ok(_) => {}
            Err(e) => panic!("not well formed at {}: {e}", r.buffer_position()),
        }
    }
    assert_eq!(depth, 0);
}

fn check_report(dir: &Path, figures: &[&str]) -> String {
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert_self_contained(&html);
    assert_well_formed(&html);
    for f in ["report.md", "checklist.json", "checklist.md"] {
        assert!(dir.join(f).is_file(), "{f}");
    }
    let list: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("checklist.json")).unwrap()).unwrap();
    for item in list["items"].as_array().unwrap() {
        let id = item["id"].as_str().unwrap();
        assert!(html.contains(&format!("id=\"{id}\"")), "section for {id}");
        for e in item["evidence"].as_array().unwrap() {
            let line = e["span"]["line"].as_u64().unwrap();
            // A value from a companion .tNN file cites that file's line.
            let anchor = match e["span"]["file"].as_u64() {
                Some(k) => format!("src-c{k}-L{line}"),
                None => format!("src-L{line}"),
            };
            assert!(
                html.contains(&format!("href=\"#{anchor}\"")),
                "{id}: link to {anchor}"
            );
            assert!(
                html.contains(&format!("id=\"{anchor}\"")),
                "{id}: cited line {anchor} reproduced"
            );
        }
    }
    for f in figures {
        assert!(
            dir.join("figures").join(format!("{f}.svg")).is_file(),
            "figure {f}"
        );
        assert!(
            dir.join("data").join(format!("{f}.csv")).is_file(),
            "data {f}"
        );
        assert!(
            html.contains(&format!("id=\"fig-{f}\"")),
            "figure {f} inline"
        );
    }
    let md = std::fs::read_to_string(dir.join("checklist.md")).unwrap();
    assert!(md.contains("**Reviewer notes:**") && md.contains("**Initials:**"));
    html
}

#[test]
fn demo_report() {
    let d = support::tmp("atb-report-test", "demo");
    let out = d.join("demo-audit");
    let (code, stdout, err) = report(&[
        &demo(),
        "-o",
        out.to_str().unwrap(),
        "--claimed-dv",
        "8.5mph",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(stdout.contains("2 fail"), "{stdout}");
    let html = check_report(
        &out,
        &[
            "pulse-1",
            "initial-side",
            "initial-front",
            "initial-top",
            "f1-1",
            "f1-2",
            "rate-21",
            "combined-1_-20_-21_0",
            "rate-vs-deflection-u22-2",
            "reconstruction-u22-2",
            "joint-force-u21",
            "fingerprint-20",
            "fingerprint-21",
            "rod-shear-vs-dv",
            "rod-iso-shear",
            "rod-amplification",
            "convergence",
        ],
    );
    let list: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("checklist.json")).unwrap()).unwrap();
    let status = |id: &str| {
        list["items"]
            .as_array()
            .unwrap()
            .iter()
            .find(|i| i["id"] == id)
            .unwrap()["status"]
            .as_str()
            .unwrap()
            .to_string()
    };
    assert_eq!(status("contact.combined_law"), "fail");
    assert_eq!(status("contact.stiffness"), "fail");
    assert_eq!(status("function.rate_factor_shape"), "warn");
    assert_eq!(status("function.example_fingerprint"), "warn");
    assert_eq!(status("pulse.delta_v"), "pass");
    assert!(
        html.contains("8.57 mph"),
        "Δv 8.57 mph (ATB's rule) in the page"
    );
    assert!(
        html.contains("vehicle deceleration table"),
        "crash delivery in the summary"
    );
    let amp = std::fs::read_to_string(out.join("figures/rod-amplification.svg")).unwrap();
    assert!(
        amp.contains("this case: modelled 1480 over measured 50 lb/in"),
        "amplification figure shows modelled vs measured"
    );
    // Running again without --force refuses and leaves the report intact.
    let (code, _, err) = report(&[&demo(), "-o", out.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("--force"), "{err}");
    assert!(out.join("index.html").is_file());
    let (code, _, _) = report(&[&demo(), "-o", out.to_str().unwrap(), "--force"]);
    assert_eq!(code, 0);
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn every_corpus_file_reports() {
    let Some(c) = corpus() else { return };
    let d = support::tmp("atb-report-test", "corpus");
    let views = ["initial-side", "initial-front", "initial-top"];
    let expected = |rel: &str| -> Vec<&'static str> {
        match rel {
            "sled/sledout.aou" => vec![
                "pulse-1",
                "f1-13",
                "rate-21",
                "combined-13_-20_-21_0",
                "joint-force-u28",
                "fingerprint-13",
                "fingerprint-20",
                "fingerprint-21",
                "rod-amplification",
            ],
            "2657/2657_4.aou" => vec![
                "pulse-1",
                "f1-7",
                "f1-4",
                "reconstruction-u31-1",
                "reconstruction-u31-2",
                "rate-vs-deflection-u31-1",
                "joint-force-u27",
                "convergence",
            ],
            "2496/2496_2.aou" => vec!["pulse-1", "convergence"],
            _ => vec!["pulse-1"],
        }
    };
    // Every .aou of the corpus, walked.
    let mut rels = Vec::new();
    for e in std::fs::read_dir(&c).unwrap().flatten() {
        if e.path().is_dir() {
            for g in std::fs::read_dir(e.path()).unwrap().flatten() {
                let p = g.path();
                if p.extension().is_some_and(|x| x == "aou") {
                    rels.push(p.strip_prefix(&c).unwrap().to_string_lossy().into_owned());
                }
            }
        }
    }
    rels.sort();
    assert!(rels.len() >= 5, "{rels:?}");
    for rel in rels {
        let rel = rel.as_str();
        let mut figs = expected(rel);
        figs.extend(views);
        let out = d.join(rel.replace('/', "_"));
        let (code, _, err) = report(&[c.join(rel).to_str().unwrap(), "-o", out.to_str().unwrap()]);
        assert_eq!(code, 0, "{rel}: {err}");
        let html = check_report(&out, &figs);
        // The rod model is drawn only for a seated occupant against a seat
        // back (the sled); elsewhere the page says why it is absent.
        let rod = out.join("figures/rod-shear-vs-dv.svg").is_file();
        assert_eq!(rod, rel.starts_with("sled"), "{rel}: rod figures");
        if !rod {
            assert!(
                html.contains("Not drawn for this case: "),
                "{rel}: reason for no rod model"
            );
        }
        if rel.starts_with("2657") {
            assert!(
                html.contains("Cited lines of 2657_4.t31"),
                "companion lines reproduced"
            );
            assert!(
                html.contains("2657_4.t31, line 13"),
                "a printed force cited in its own file"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn plane_names_are_escaped() {
    let d = support::tmp("atb-report-test", "xss");
    let text = std::fs::read_to_string(repo().join("fixtures/minimal.aou")).unwrap();
    // The name field is 20 characters wide; the script tag fills it.
    let evil = text
        .replacen("BACK PANEL          ", "<script>alert(1)</sc", 1)
        .replace(" BACK PANEL          ", " <script>alert(1)</sc");
    let p = d.join("evil.aou");
    std::fs::write(&p, evil).unwrap();
    let out = d.join("evil-audit");
    let (code, _, err) = report(&[p.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(!html.contains("<script>alert(1)"), "raw script in the page");
    assert!(
        html.contains("&lt;script&gt;alert(1)"),
        "escaped name shown"
    );
    assert_self_contained(&html);
    assert_well_formed(&html);
    for entry in std::fs::read_dir(out.join("figures")).unwrap() {
        let svg = std::fs::read_to_string(entry.unwrap().path()).unwrap();
        assert!(!svg.contains("<script"), "figure escapes names");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn truncated_file_fails_run_completed_or_exits_2_and_never_leaves_a_partial_dir() {
    let Some(c) = corpus() else { return };
    let d = support::tmp("atb-report-test", "trunc");
    let bytes = std::fs::read(c.join("2657/2657_4.aou")).unwrap();
    for (k, cut) in [bytes.len() * 9 / 10, bytes.len() / 3]
        .into_iter()
        .enumerate()
    {
        let p = d.join(format!("cut{k}.aou"));
        std::fs::write(&p, &bytes[..cut]).unwrap();
        let out = d.join(format!("cut{k}-audit"));
        let (code, _, err) = report(&[p.to_str().unwrap(), "-o", out.to_str().unwrap()]);
        if code == 0 {
            let list: serde_json::Value =
                serde_json::from_slice(&std::fs::read(out.join("checklist.json")).unwrap())
                    .unwrap();
            let rc = list["items"]
                .as_array()
                .unwrap()
                .iter()
                .find(|i| i["id"] == "run.completed")
                .unwrap();
            assert_eq!(rc["status"], "fail");
        } else {
            assert_eq!(code, 2, "{err}");
            assert_eq!(err.trim_end().lines().count(), 1);
            assert!(!out.exists(), "no partial report");
        }
        let leftovers: Vec<_> = std::fs::read_dir(&d)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().contains(".tmp-"))
            .collect();
        assert!(leftovers.is_empty(), "temporary directory left behind");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn batch_report_with_a_bad_file() {
    let d = support::tmp("atb-report-test", "batch");
    let inputs = d.join("in");
    std::fs::create_dir_all(&inputs).unwrap();
    std::fs::copy(repo().join("fixtures/minimal.aou"), inputs.join("a.aou")).unwrap();
    std::fs::copy(
        repo().join("fixtures/rear-impact-demo.aou"),
        inputs.join("b.aou"),
    )
    .unwrap();
    std::fs::write(inputs.join("c.aou"), b"not an ATB file\n").unwrap();
    let out = d.join("out");
    let (code, stdout, err) = report(&[inputs.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(stdout.contains("c.aou: not audited"), "{stdout}");
    let idx = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(idx.contains("a-audit/index.html") && idx.contains("b-audit/index.html"));
    assert!(idx.contains("not audited"));
    assert!(out.join("b-audit/index.html").is_file());
    let _ = std::fs::remove_dir_all(&d);
}

/// Render the demo report in headless Chromium and check the picture is not
/// blank. CI installs Chromium (`.ci/run`); without it the test says so.
#[test]
fn demo_renders_in_a_browser() {
    let chromium = ["chromium", "chromium-browser"].into_iter().find(|c| {
        Command::new(c)
            .arg("--version")
            .output()
            .is_ok_and(|o| o.status.success())
    });
    let Some(chromium) = chromium else {
        eprintln!(
            "NOTICE: chromium not installed; browser rendering test skipped (.ci/run installs it)"
        );
        return;
    };
    let d = support::tmp("atb-report-test", "browser");
    let out = d.join("demo-audit");
    let (code, _, err) = report(&[&demo(), "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    let png = d.join("demo.png");
    let status = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--window-size=1200,1600",
        ])
        .arg(format!("--user-data-dir={}", d.join("profile").display()))
        .arg(format!("--screenshot={}", png.display()))
        .arg(format!("file://{}", out.join("index.html").display()))
        .output()
        .unwrap();
    assert!(
        png.is_file(),
        "no screenshot: {}",
        String::from_utf8_lossy(&status.stderr)
    );
    let decoder = png::Decoder::new(std::fs::File::open(&png).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let px = &buf[..info.buffer_size()];
    let n = px.len() as f64;
    let mean = px.iter().map(|b| *b as f64).sum::<f64>() / n;
    let var = px.iter().map(|b| (*b as f64 - mean).powi(2)).sum::<f64>() / n;
    assert!(var > 100.0, "screenshot looks blank (variance {var})");
    let _ = std::fs::remove_dir_all(&d);
}

/// Text taken from the file is inert in the Markdown files, as in the HTML:
/// a doctored demo whose plane name, function title and run description hold
/// HTML and Markdown gives Markdown in which none of it acts as markup.
#[test]
fn markdown_escapes_file_text() {
    let d = support::tmp("atb-report-test", "md-escape");
    let text = std::fs::read_to_string(demo()).unwrap();
    // Each replacement keeps the 20-character field width.
    let evil = text
        .replace("SEAT BACK           ", "<svg onload=alert(3)")
        .replace("BACKREST GAUGE DATA ", "*bold*|`c`|<b>x</b> ")
        .replace("WRITTEN BY ATB-AUDIT", "<svg onload=alert(3)");
    assert!(evil.matches("<svg onload=alert(3)").count() > 5);
    let p = d.join("doctored.aou");
    std::fs::write(&p, evil).unwrap();
    let out = d.join("audit");
    let (code, _, err) = report(&[p.to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    for f in ["report.md", "checklist.md"] {
        let md = std::fs::read_to_string(out.join(f)).unwrap();
        for raw in ["<svg", "<b>", "*bold*", "`c`", "|`", "`|", "=alert(3)"] {
            assert!(!md.contains(raw), "{f}: raw {raw:?} acts as markup");
        }
        assert!(
            md.contains("&lt;svg onload\\=alert\\(3\\)"),
            "{f}: the plane name, escaped"
        );
        assert!(
            md.contains("\\*bold\\*\\|\\`c\\`\\|&lt;b&gt;x&lt;/b&gt;"),
            "{f}: the function title, escaped"
        );
    }
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(!html.contains("<svg onload"), "raw svg in the page");
    assert!(html.contains("&lt;svg onload=alert(3)"));
    assert_well_formed(&html);
    let _ = std::fs::remove_dir_all(&d);
}

/// The synthetic cases of kinds the corpus lacks report without the rod
/// model, saying why, and with the t = 0 views.
#[test]
fn other_case_kinds_report() {
    let d = support::tmp("atb-report-test", "kinds");
    for name in ["struck-by-segment-car.aou", "pedestrian-moving-vehicle.aou"] {
        let out = d.join(name);
        let p = repo().join("fixtures").join(name);
        let (code, _, err) = report(&[p.to_str().unwrap(), "-o", out.to_str().unwrap()]);
        assert_eq!(code, 0, "{name}: {err}");
        let html = check_report(&out, &["initial-side", "initial-front", "initial-top"]);
        assert!(
            !out.join("figures/rod-shear-vs-dv.svg").exists(),
            "{name}: no rod model"
        );
        assert!(html.contains("Not drawn for this case: "), "{name}");
        assert!(html.contains("crash delivery"), "{name}");
    }
    let _ = std::fs::remove_dir_all(&d);
}
