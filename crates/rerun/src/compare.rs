//! Two runs compared: their inputs by meaning, their outputs channel by
//! channel.
//!
//! A side is an `.aou` (its echo and its time histories) or an input deck.
//! Inputs are matched by what they are — segments and joints by index,
//! planes and functions by number, contacts by their plane or segment pair
//! ([`atb_deck::compare::cards`]) — so a function added in the middle does
//! not shift every later one. Two outputs or two decks differ wherever a
//! value differs; a deck against an output is compared within the echo's
//! print precision ([`atb_deck::compare::deck_vs_echo`]). Outputs: the peak
//! of every time-history channel both runs print, and the ISO/TS 18571
//! rating of the second against the first on their common time span.
//!
//! A restart (a run that starts from an earlier run's final state; its
//! title, description or a vehicle says so) is recognised: its new initial
//! conditions, run length and restart vehicle are expected differences and
//! are marked as such, so that what else changed stands out.

use std::path::Path;

use atb_aou::{AouFile, Span, TimeSeries};
use atb_checks::checklist::fmt_num;
use atb_deck::compare::Difference;
use atb_model::Cards;
use serde::Serialize;

use crate::RerunError;

/// One side of a comparison.
pub enum Side {
    Output(Box<AouFile>),
    Deck(Box<atb_deck::Deck>),
}

pub struct Run {
    /// The file name, as the user gave it.
    pub name: String,
    pub side: Side,
}

impl Run {
    /// Read an `.aou` (with its companions) or a deck (`.LIN`, `.ain`, or a
    /// file that opens like a `.LIN`).
    pub fn load(path: &Path) -> Result<Run, RerunError> {
        let name = path.display().to_string();
        let ext = path
            .extension()
            .map(|x| x.to_string_lossy().to_ascii_lowercase())
            .unwrap_or_default();
        let deck_like = match ext.as_str() {
            "lin" | "ain" => true,
            "aou" => false,
            _ => std::fs::read(path)
                .is_ok_and(|b| atb_deck::detect(&b, "") == Ok(atb_deck::DeckFormat::Lin)),
        };
        let side = if deck_like {
            Side::Deck(Box::new(atb_deck::read_path(path)?))
        } else {
            Side::Output(Box::new(
                atb_aou::read_path(path).map_err(|e| RerunError::Case(e.to_string()))?,
            ))
        };
        Ok(Run { name, side })
    }

    pub fn cards(&self) -> &Cards {
        match &self.side {
            Side::Output(f) => &f.cards,
            Side::Deck(d) => &d.cards,
        }
    }

    pub fn output(&self) -> Option<&AouFile> {
        match &self.side {
            Side::Output(f) => Some(f),
            Side::Deck(_) => None,
        }
    }

    /// `page 5, line 186` in an output, `2657_4.LIN, line 8 (card B.2.a)`
    /// in a deck.
    pub fn cite(&self, span: Span) -> String {
        if span.line == 0 {
            return String::new();
        }
        match &self.side {
            Side::Output(f) => f.cite(span),
            Side::Deck(d) => d.cite(span.line),
        }
    }

    /// What says this run is a restart, by rule: 0 its file name, 1 its
    /// description, 2 a vehicle titled as a restart that starts moving (the
    /// earlier run's final velocity). `None` where rule `rule` is silent.
    pub fn restart_by(&self, rule: usize) -> Option<String> {
        let c = self.cards();
        let says = |s: &str| s.to_ascii_uppercase().contains("RESTART");
        match rule {
            0 => {
                let file = Path::new(&self.name)
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_default();
                says(&file).then(|| format!("its file name {file:?}"))
            }
            1 => c
                .header
                .description
                .iter()
                .find(|d| says(d))
                .map(|d| format!("its description {:?}", d.trim())),
            _ => c
                .vehicles
                .iter()
                .find(|v| {
                    let moving = v.params.vips != 0.0
                        || v.spline.as_ref().is_some_and(|sp| {
                            sp.initial_velocity
                                .iter()
                                .chain(&sp.initial_angular_velocity_deg)
                                .any(|x| *x != 0.0)
                        });
                    says(&v.title) && moving
                })
                .map(|v| format!("its vehicle {:?} starts moving", v.title.trim())),
        }
    }
}

/// Which of two runs is the restart of the other, and why: the first rule
/// that names exactly one of them.
pub fn restart_of(a: &Run, b: &Run) -> Option<String> {
    (0..3).find_map(|rule| match (a.restart_by(rule), b.restart_by(rule)) {
        (Some(why), None) => Some(format!("{} is a restart ({why})", a.name)),
        (None, Some(why)) => Some(format!("{} is a restart ({why})", b.name)),
        _ => None,
    })
}

/// One input value that differs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct InputDifference {
    pub card: String,
    pub field: String,
    pub a: String,
    pub b: String,
    /// Where each value stands (empty when one side lacks the card).
    pub a_at: String,
    pub b_at: String,
    pub a_span: Span,
    pub b_span: Span,
    /// A restart changes these by construction (initial conditions, run
    /// length, its restart vehicle).
    pub expected_of_restart: bool,
}

/// One channel both outputs print.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Channel {
    /// `unit 27 "P    Joint Forces & Torques on CT   in LT   Reference"`.
    pub series: String,
    /// `P on CT in LT: Force X`.
    pub channel: String,
    pub unit: String,
    pub a_peak: f64,
    pub a_time_ms: f64,
    pub a_at: String,
    pub b_peak: f64,
    pub b_time_ms: f64,
    pub b_at: String,
    /// B's peak over A's, minus 1.
    pub change: f64,
    /// ISO/TS 18571 of B against A on their common span (None when it has
    /// fewer than 3 common samples or A is zero throughout).
    pub iso18571: Option<f64>,
    pub grade: Option<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct RunComparison {
    pub a: String,
    pub b: String,
    /// How the inputs were compared.
    pub mode: String,
    /// `B is a restart (its vehicle "Restart Velocity")`.
    pub restart: Option<String>,
    pub inputs: Vec<InputDifference>,
    pub compared: usize,
    pub not_compared: Vec<String>,
    pub channels: Vec<Channel>,
    /// Channels only one side prints.
    pub only_a: Vec<String>,
    pub only_b: Vec<String>,
}

impl RunComparison {
    /// Input differences a restart does not explain.
    pub fn model_changes(&self) -> impl Iterator<Item = &InputDifference> {
        self.inputs.iter().filter(|d| !d.expected_of_restart)
    }
}

/// Cards a restart changes by construction.
fn restart_card(card: &str, field: &str) -> bool {
    card.starts_with("G.") || card.starts_with("C") || (card == "A.4" && field == "NSTEPS")
}

pub fn compare(a: &Run, b: &Run) -> RunComparison {
    let (mode, diffs, compared, skipped, swap) = match (&a.side, &b.side) {
        (Side::Deck(d), Side::Output(f)) => {
            let c = atb_deck::compare::deck_vs_echo(&d.cards, &f.cards);
            (
                "a deck against an output: within the echo's print precision",
                c.differences,
                c.compared,
                c.skipped,
                false,
            )
        }
        (Side::Output(f), Side::Deck(d)) => {
            let c = atb_deck::compare::deck_vs_echo(&d.cards, &f.cards);
            (
                "an output against a deck: within the echo's print precision",
                c.differences,
                c.compared,
                c.skipped,
                true,
            )
        }
        _ => {
            let c = atb_deck::compare::cards(a.cards(), b.cards());
            (
                "two runs of the same kind: every value that differs",
                c.differences,
                c.compared,
                c.skipped,
                false,
            )
        }
    };
    let restart = restart_of(a, b);
    let inputs = diffs
        .iter()
        .map(|d: &Difference| {
            let (av, bv, asp, bsp) = if swap {
                (d.echo.clone(), d.deck.clone(), d.echo_span, d.deck_span)
            } else {
                (d.deck.clone(), d.echo.clone(), d.deck_span, d.echo_span)
            };
            InputDifference {
                card: d.card.clone(),
                field: d.field.clone(),
                a: av,
                b: bv,
                a_at: a.cite(asp),
                b_at: b.cite(bsp),
                a_span: asp,
                b_span: bsp,
                expected_of_restart: restart.is_some() && restart_card(&d.card, &d.field),
            }
        })
        .collect();
    let not_compared = skipped
        .iter()
        .map(|s| format!("{} {}: {}", s.card, s.field, s.reason))
        .collect();
    let (channels, only_a, only_b) = match (a.output(), b.output()) {
        (Some(fa), Some(fb)) => channels(fa, fb),
        _ => (Vec::new(), Vec::new(), Vec::new()),
    };
    RunComparison {
        a: a.name.clone(),
        b: b.name.clone(),
        mode: mode.to_string(),
        restart,
        inputs,
        compared,
        not_compared,
        channels,
        only_a,
        only_b,
    }
}

fn series_key(s: &TimeSeries) -> String {
    format!(
        "{:?} {}",
        s.kind,
        s.title.split_whitespace().collect::<Vec<_>>().join(" ")
    )
}

/// `(item label, column name)` of each column.
fn column_keys(s: &TimeSeries) -> Vec<(String, String)> {
    s.columns
        .iter()
        .map(|c| {
            let item = c
                .item
                .and_then(|i| s.items.get(i))
                .map(|i| i.label())
                .unwrap_or_default();
            (item, c.name.clone())
        })
        .collect()
}

fn peak(v: &[f64]) -> Option<(usize, f64)> {
    v.iter()
        .enumerate()
        .max_by(|x, y| x.1.abs().total_cmp(&y.1.abs()))
        .map(|(k, x)| (k, *x))
}

/// Linear interpolation of `(t, v)` at `x` (None outside).
fn at(t: &[f64], v: &[f64], x: f64) -> Option<f64> {
    let i = t.iter().position(|ti| *ti >= x - 1e-9)?;
    let (t1, v1) = (*t.get(i)?, *v.get(i)?);
    if (t1 - x).abs() < 1e-9 || i == 0 {
        return ((t1 - x).abs() < 1e-9).then_some(v1);
    }
    let (t0, v0) = (*t.get(i - 1)?, *v.get(i - 1)?);
    Some(v0 + (v1 - v0) * (x - t0) / (t1 - t0))
}

fn channels(fa: &AouFile, fb: &AouFile) -> (Vec<Channel>, Vec<String>, Vec<String>) {
    let mut out = Vec::new();
    let mut only_a = Vec::new();
    let mut matched_b: Vec<(u32, usize)> = Vec::new();
    for sa in &fa.time_histories {
        let key = series_key(sa);
        let Some(sb) = fb.time_histories.iter().find(|s| series_key(s) == key) else {
            only_a.push(format!("unit {} {:?}", sa.unit, sa.title.trim()));
            continue;
        };
        let (ka, kb) = (column_keys(sa), column_keys(sb));
        for (ca, k) in ka.iter().enumerate() {
            let Some(cb) = kb.iter().position(|x| x == k) else {
                only_a.push(format!("unit {} {}: {}", sa.unit, k.0, k.1));
                continue;
            };
            matched_b.push((sb.unit, cb));
            let (Some(va), Some(vb)) = (sa.values.get(ca), sb.values.get(cb)) else {
                continue;
            };
            let (Some((ia, pa)), Some((ib, pb))) = (peak(va), peak(vb)) else {
                continue;
            };
            // B on A's times within both spans.
            let (ta, tb) = (&sa.time_ms, &sb.time_ms);
            let lo = ta
                .first()
                .copied()
                .unwrap_or(0.0)
                .max(tb.first().copied().unwrap_or(0.0));
            let hi = ta
                .last()
                .copied()
                .unwrap_or(0.0)
                .min(tb.last().copied().unwrap_or(0.0));
            let (mut ref_v, mut cmp_v) = (Vec::new(), Vec::new());
            for (t, x) in ta.iter().zip(va) {
                if *t >= lo - 1e-9 && *t <= hi + 1e-9 {
                    if let Some(y) = at(tb, vb, *t) {
                        ref_v.push(*x);
                        cmp_v.push(y);
                    }
                }
            }
            let rating = (ref_v.len() >= 3 && ref_v.iter().any(|x| *x != 0.0))
                .then(|| atb_dynamics::iso18571::rate(&cmp_v, &ref_v));
            let unit = sa
                .columns
                .get(ca)
                .map(|c| c.unit.clone())
                .unwrap_or_default();
            out.push(Channel {
                series: format!("unit {} {:?}", sa.unit, sa.title.trim()),
                channel: format!("{}: {}", k.0, k.1),
                unit,
                a_peak: pa,
                a_time_ms: ta.get(ia).copied().unwrap_or(f64::NAN),
                a_at: sa.rows.get(ia).map(|s| fa.cite(*s)).unwrap_or_default(),
                b_peak: pb,
                b_time_ms: tb.get(ib).copied().unwrap_or(f64::NAN),
                b_at: sb.rows.get(ib).map(|s| fb.cite(*s)).unwrap_or_default(),
                change: if pa != 0.0 {
                    pb.abs() / pa.abs() - 1.0
                } else {
                    f64::NAN
                },
                iso18571: rating.map(|r| r.overall),
                grade: rating.map(|r| r.grade.to_string()),
            });
        }
    }
    let mut only_b = Vec::new();
    for sb in &fb.time_histories {
        for (cb, k) in column_keys(sb).iter().enumerate() {
            if !matched_b.contains(&(sb.unit, cb)) {
                only_b.push(format!("unit {} {}: {}", sb.unit, k.0, k.1));
            }
        }
    }
    (out, only_a, only_b)
}

/// The comparison as text.
pub fn text(c: &RunComparison) -> String {
    let mut s = format!("A  {}\nB  {}\ninputs compared as {}\n", c.a, c.b, c.mode);
    if let Some(r) = &c.restart {
        s += &format!("{r}: its initial conditions, run length and restart vehicle differ by construction (marked ~)\n");
    }
    let n = c.model_changes().count();
    s += &format!(
        "\n{} input difference(s) of {} values compared ({} not explained by a restart)\n",
        c.inputs.len(),
        c.compared,
        n
    );
    for d in &c.inputs {
        s += &format!(
            "{} {} {}: A {} | B {}   [A: {}] [B: {}]\n",
            if d.expected_of_restart { "~" } else { "*" },
            d.card,
            d.field,
            d.a,
            d.b,
            if d.a_at.is_empty() { "—" } else { &d.a_at },
            if d.b_at.is_empty() { "—" } else { &d.b_at }
        );
    }
    if !c.channels.is_empty() || !c.only_a.is_empty() || !c.only_b.is_empty() {
        s += &format!("\n{} channel(s) both print\n", c.channels.len());
        for ch in &c.channels {
            s += &format!(
                "  {} {}: peak A {} {} at {} ms, B {} at {} ms ({}){}\n",
                ch.series,
                ch.channel,
                fmt_num(ch.a_peak),
                ch.unit,
                fmt_num(ch.a_time_ms),
                fmt_num(ch.b_peak),
                fmt_num(ch.b_time_ms),
                if ch.change.is_finite() {
                    atb_checks::checklist::fmt_pct(ch.change * 100.0)
                } else {
                    "—".into()
                },
                ch.iso18571
                    .map(|r| format!(
                        "; ISO/TS 18571 {r:.3} ({})",
                        ch.grade.clone().unwrap_or_default()
                    ))
                    .unwrap_or_default()
            );
        }
        for x in &c.only_a {
            s += &format!("  only in A: {x}\n");
        }
        for x in &c.only_b {
            s += &format!("  only in B: {x}\n");
        }
    }
    s
}
