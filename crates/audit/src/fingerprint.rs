//! The library of functions shipped in ATB's example decks, and how a case
//! function is compared with them.
//!
//! The library is data (`data/atb_examples.json`), built by our own reading
//! of the ATB sled example output (`sledout.aou`, the echo of `sled.ain`)
//! with [`library_from`]; a test rebuilds it from the shared corpus and
//! compares. Values are kept at the echo's print precision.

use atb_aou::{AouFile, ForceFunction, FunctionPart};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum LibPart {
    Constant { value: f64 },
    Polynomial { coefficients: [f64; 6] },
    Table { points: Vec<[f64; 2]> },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LibraryFunction {
    /// Which example deck, e.g. `ATB sled example (sled.ain)`.
    pub example: String,
    pub number: i64,
    pub title: String,
    pub d: [f64; 5],
    pub parts: Vec<LibPart>,
}

/// The sled example's functions that the library holds.
pub const SLED_FUNCTIONS: [i64; 9] = [3, 13, 20, 21, 22, 24, 25, 26, 31];
pub const SLED_EXAMPLE: &str = "ATB sled example (sled.ain, EXAMPLE 1: BASIC SLED TEST SIMULATION)";

static LIBRARY_JSON: &str = include_str!("../data/atb_examples.json");

/// The built-in library (empty if the embedded data were unreadable, which a
/// test rules out).
pub fn library() -> Vec<LibraryFunction> {
    serde_json::from_str(LIBRARY_JSON).unwrap_or_default()
}

fn r(x: f64, d: i32) -> f64 {
    let p = 10f64.powi(d);
    (x * p).round() / p
}

pub fn lib_part(p: &FunctionPart) -> LibPart {
    match p {
        FunctionPart::Constant { value, .. } => LibPart::Constant {
            value: r(*value, 6),
        },
        FunctionPart::Polynomial { coefficients, .. } => LibPart::Polynomial {
            coefficients: coefficients.map(|c| r(c, 6)),
        },
        FunctionPart::Table { points, .. } => LibPart::Table {
            points: points.iter().map(|p| [r(p[0], 6), r(p[1], 4)]).collect(),
        },
    }
}

pub fn to_library(f: &ForceFunction, example: &str) -> LibraryFunction {
    LibraryFunction {
        example: example.into(),
        number: f.number,
        title: f.title.clone(),
        d: f.d.map(|x| r(x, 4)),
        parts: f.parts.iter().map(lib_part).collect(),
    }
}

/// Build library entries from an example deck's output.
pub fn library_from(file: &AouFile, numbers: &[i64], example: &str) -> Vec<LibraryFunction> {
    numbers
        .iter()
        .filter_map(|n| file.function(*n))
        .map(|f| to_library(f, example))
        .collect()
}

/// How a case function relates to a library function.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Match {
    Identical,
    /// Same shape, one factor on every ordinate (or coefficient).
    Scaled(f64),
    SameTablePoints,
}

fn same(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// Compare two parts at print precision.
fn compare_parts(a: &LibPart, b: &LibPart) -> Option<Match> {
    match (a, b) {
        (LibPart::Polynomial { coefficients: ca }, LibPart::Polynomial { coefficients: cb }) => {
            if ca.iter().zip(cb).all(|(x, y)| same(*x, *y, 1e-6)) {
                return Some(Match::Identical);
            }
            let k = ca
                .iter()
                .zip(cb)
                .find(|(_, y)| **y != 0.0)
                .map(|(x, y)| x / y)?;
            let prop = ca
                .iter()
                .zip(cb)
                .all(|(x, y)| same(*x, k * y, 1e-6 + 1e-6 * x.abs()));
            (prop && k != 0.0).then_some(Match::Scaled(k))
        }
        (LibPart::Table { points: pa }, LibPart::Table { points: pb }) => {
            if pa.len() != pb.len() || !pa.iter().zip(pb).all(|(p, q)| same(p[0], q[0], 1e-6)) {
                return None;
            }
            if pa.iter().zip(pb).all(|(p, q)| same(p[1], q[1], 1e-4)) {
                return Some(Match::Identical);
            }
            let k = pa
                .iter()
                .zip(pb)
                .find(|(_, q)| q[1] != 0.0)
                .map(|(p, q)| p[1] / q[1]);
            if let Some(k) = k {
                // Ordinates rounded to 4 decimals: allow that rounding, scaled.
                let prop = pa
                    .iter()
                    .zip(pb)
                    .all(|(p, q)| same(p[1], k * q[1], 1e-4 + 1e-4 * k.abs() + 1e-6 * p[1].abs()));
                if prop && k != 0.0 {
                    return Some(Match::Scaled(k));
                }
            }
            (pa.len() >= 3).then_some(Match::SameTablePoints)
        }
        _ => None,
    }
}

/// Compare a case function with a library function.
pub fn compare(case: &LibraryFunction, lib: &LibraryFunction) -> Option<Match> {
    if case.parts.len() != lib.parts.len() || case.parts.is_empty() {
        return None;
    }
    if case
        .parts
        .iter()
        .any(|p| matches!(p, LibPart::Constant { .. }))
    {
        return None; // constants are too common to be a fingerprint
    }
    // The range (D0, D1, D2) must agree for identical/scaled.
    let range_same = (0..3).all(|k| same(case.d[k], lib.d[k], 1e-4));
    let mut result: Option<Match> = None;
    for (a, b) in case.parts.iter().zip(&lib.parts) {
        let m = compare_parts(a, b)?;
        result = Some(match (result, m) {
            (None, m) => m,
            (Some(Match::Identical), m) => m,
            (Some(Match::Scaled(k)), Match::Identical) => Match::Scaled(k),
            (Some(Match::Scaled(k)), Match::Scaled(j)) if same(k, j, 1e-6 * k.abs()) => {
                Match::Scaled(k)
            }
            _ => Match::SameTablePoints,
        });
    }
    match result {
        Some(Match::Identical) | Some(Match::Scaled(_)) if !range_same => {
            Some(Match::SameTablePoints).filter(|_| {
                case.parts
                    .iter()
                    .any(|p| matches!(p, LibPart::Table { .. }))
            })
        }
        r => r,
    }
}

/// The best match of a case function in the library.
pub fn best_match(
    case: &ForceFunction,
    lib: &[LibraryFunction],
) -> Option<(Match, LibraryFunction)> {
    let c = to_library(case, "");
    let rank = |m: &Match| match m {
        Match::Identical => 0,
        Match::Scaled(_) => 1,
        Match::SameTablePoints => 2,
    };
    lib.iter()
        .filter_map(|l| compare(&c, l).map(|m| (m, l.clone())))
        .min_by_key(|(m, l)| (rank(m), l.number))
}
