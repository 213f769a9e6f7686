//! # atb-rerun: the paper's method — re-run the case with what it should have had
//!
//! From an `.aou` alone: the input deck regenerated from its echo, changed
//! only where the expert names it ([`counterfactual`]: the backrest law, its
//! rate terms, the crash severity), one deck per point of a stiffness × Δv
//! grid with a [`Manifest`] of every change; the decks run with the user's
//! own ATB ([`runner`]: one directory each, in parallel, bounded in time);
//! and the outputs read back as the paper's Table 1, with the rod model's
//! prediction for the same points ([`grid`]).
//!
//! Principal types: [`counterfactual::Request`], [`Manifest`],
//! [`grid::GridResult`], [`runner::RunOutcome`]; [`write_decks`] writes a
//! grid directory, [`grid::ingest`] reads one.
//!
//! ```
//! let demo = atb_aou::read(include_bytes!("../../../fixtures/rear-impact-demo.aou"))?;
//! let req = atb_rerun::counterfactual::Request { backrest_lb_in: Some(100.0), ..Default::default() };
//! let (base, _) = atb_deck::echo::writable(&demo.cards, &Default::default());
//! let t = atb_checks::Thresholds::default();
//! let points = atb_rerun::counterfactual::points(&demo, &base, &req, &t).map_err(|e| e.to_string())?;
//! // The seat back's contacts (LT, CT, UT) now use one new linear function.
//! assert_eq!(points[0].name, "k100");
//! assert!(points[0].changes.iter().any(|c| c.field == "slot 1 (F1)" && c.new == "22"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod compare;
pub mod counterfactual;
pub mod error;
pub mod grid;
pub mod manifest;
pub mod runner;

use std::path::Path;

use atb_aou::AouFile;
use atb_deck::echo::{writable, EchoExtras};
use atb_deck::DeckFormat;

pub use error::RerunError;
pub use manifest::Manifest;

/// A file stem ATB's dialogue can take: letters, digits, `_` and `-`.
pub fn deck_stem(name: &str) -> String {
    let s: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '-' {
                c
            } else {
                '_'
            }
        })
        .take(40)
        .collect();
    if s.is_empty() {
        "case".into()
    } else {
        s
    }
}

const LBF_N: f64 = 4.448_221_615_260_5;

fn write(path: &Path, text: &str) -> Result<(), RerunError> {
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).map_err(|e| RerunError::io(d, e))?;
    }
    std::fs::write(path, text).map_err(|e| RerunError::io(path, e))
}

/// Write the regenerated original deck, one deck per point of `req`, and
/// the manifest, into `dir` (which must not hold a grid unless `force`).
pub fn write_decks(
    file: &AouFile,
    source: &str,
    req: &counterfactual::Request,
    format: DeckFormat,
    t: &atb_checks::Thresholds,
    dir: &Path,
    force: bool,
) -> Result<Manifest, RerunError> {
    if dir.join(manifest::FILE).exists() && !force {
        return Err(RerunError::Case(format!(
            "{} already holds a grid; use --force to replace it",
            dir.display()
        )));
    }
    let stem = deck_stem(
        Path::new(source)
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default()
            .as_str(),
    );
    let ext = format.extension().to_ascii_lowercase();
    let extras = EchoExtras {
        points: file.time_history_points(),
        postprocessor: file.postprocessor_controls(),
    };
    let (base, defaults) = writable(&file.cards, &extras);
    let points = counterfactual::points(file, &base, req, t)?;
    let original = format!("original/{stem}.{ext}");
    write(&dir.join(&original), &atb_deck::write(&base, format))?;
    let mut runs = Vec::new();
    for p in &points {
        let deck = format!("{}/{stem}.{ext}", p.name);
        let text = atb_deck::write(&p.cards, format);
        // What we write must read back (it is what the user's ATB reads).
        atb_deck::read(text.as_bytes(), &deck)?;
        write(&dir.join(&deck), &text)?;
        runs.push(manifest::Run {
            name: p.name.clone(),
            dir: p.name.clone(),
            deck,
            k_lb_in: p.k_lb_in,
            dv_mph: p.dv_mph,
            scale: p.scale,
            changes: p.changes.clone(),
        });
    }
    let conv = atb_checks::units::Conv::new(&file.header.units);
    let bs = atb_checks::case_model::backrest_stiffness(file, t);
    let lb = |x: Option<f64>| x.map(|v| v * conv.stiffness_to_lb_in);
    let u = &file.header.units;
    let m = Manifest {
        tool: format!("atb-audit {}", env!("CARGO_PKG_VERSION")),
        source: source.to_string(),
        format,
        stem,
        units: [u.length.clone(), u.mass.clone(), u.time.clone()],
        original,
        seat_back_contacts: counterfactual::seat_back(file, &req.planes, t)
            .iter()
            .filter_map(|k| file.plane_contacts.get(*k))
            .map(|c| atb_checks::checks::plane_contact_label(file, c))
            .collect(),
        severity: if req.dvs_mph.is_empty() {
            None
        } else {
            counterfactual::severity(file).ok()
        },
        backrest_lb_in: manifest::CaseBackrest {
            modeled: lb(bs.modeled),
            f1_only: lb(bs.f1_only),
            measured: lb(bs.measured),
        },
        rod_weights_lb: {
            let to_lb = atb_checks::units::force_n(&u.mass).unwrap_or(LBF_N) / LBF_N;
            atb_checks::case_model::mass_split(file)
                .0
                .map(|w| w * to_lb)
        },
        rate_terms_off: req.rate_terms_off,
        defaults,
        runs,
    };
    let json = serde_json::to_string_pretty(&m).map_err(|e| RerunError::Case(e.to_string()))?;
    write(&dir.join(manifest::FILE), &json)?;
    Ok(m)
}
