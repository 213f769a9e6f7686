//! Running the decks of a grid with the user's own ATB executable.
//!
//! ATB asks five questions on its console (FORMAT.md §7.1a): the terms of
//! use (`y`), the working directory (empty: the current one), the deck type
//! (`l` list-directed, `a` fixed format), the deck name and the output name
//! (both without extension). Each deck runs in its own directory, with those
//! answers on standard input, its console kept in `atb-console.txt`, and a
//! time limit; `atb-run.json` records how it ended. A normal end is the
//! Fortran `STOP 1` — exit status 1 — with an elapsed-CPU page in the
//! `.aou`; [`crate::grid::ingest`] checks the page.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::manifest::{Manifest, Run};
use crate::RerunError;

/// How one run ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunOutcome {
    /// The process's exit status (none when killed).
    pub exit_code: Option<i32>,
    pub timed_out: bool,
    pub seconds: f64,
}

impl RunOutcome {
    pub const FILE: &'static str = "atb-run.json";

    pub fn read(run_dir: &Path) -> Option<RunOutcome> {
        let text = std::fs::read_to_string(run_dir.join(Self::FILE)).ok()?;
        serde_json::from_str(&text).ok()
    }

    /// `status 1 (ATB's normal STOP 1)`, `status 2`, `no status (killed)`.
    pub fn exit_text(&self) -> String {
        match self.exit_code {
            Some(1) => "status 1 (ATB's normal STOP 1)".into(),
            Some(c) => format!("status {c}"),
            None => "no status (killed)".into(),
        }
    }
}

/// The user's ATB and how to run it.
#[derive(Debug, Clone)]
pub struct RunSpec {
    pub atb: PathBuf,
    pub timeout: Duration,
    /// Runs at a time (0: one per core).
    pub jobs: usize,
}

/// ATB's five answers for a deck `stem.lin` (or `.ain`) in the current
/// directory.
pub fn answers(m: &Manifest) -> String {
    let kind = match m.format {
        atb_deck::DeckFormat::Lin => "l",
        atb_deck::DeckFormat::Ain => "a",
    };
    format!("y\n\n{kind}\n{}\n{}\n", m.stem, m.stem)
}

/// The shell lines a user runs by hand for one deck.
pub fn command_line(m: &Manifest, run: &Run, atb: &str) -> String {
    let a = answers(m).replace('\n', "\\n");
    format!("(cd {} && printf '{a}' | {atb})", run.dir)
}

/// Run every deck of the grid in `dir` (those without an output unless
/// `again`), `jobs` at a time; `done` is called after each.
pub fn run_all(
    dir: &Path,
    m: &Manifest,
    spec: &RunSpec,
    again: bool,
    done: &(dyn Fn(&Run, &Result<RunOutcome, RerunError>) + Sync),
) -> Vec<(String, Result<RunOutcome, RerunError>)> {
    let todo: Vec<&Run> = m
        .runs
        .iter()
        .filter(|r| again || !dir.join(m.output(r)).exists())
        .collect();
    let work = || {
        todo.par_iter()
            .map(|r| {
                let res = run_one(&spec.atb, &dir.join(&r.dir), &answers(m), spec.timeout);
                done(r, &res);
                (r.name.clone(), res)
            })
            .collect()
    };
    match rayon::ThreadPoolBuilder::new()
        .num_threads(spec.jobs)
        .build()
    {
        Ok(pool) => pool.install(work),
        Err(_) => work(),
    }
}

fn run_one(
    atb: &Path,
    run_dir: &Path,
    answers: &str,
    timeout: Duration,
) -> Result<RunOutcome, RerunError> {
    let console = run_dir.join("atb-console.txt");
    let log = std::fs::File::create(&console).map_err(|e| RerunError::io(&console, e))?;
    let err = log.try_clone().map_err(|e| RerunError::io(&console, e))?;
    let start = Instant::now();
    let mut child = Command::new(atb)
        .current_dir(run_dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::from(log))
        .stderr(Stdio::from(err))
        .spawn()
        .map_err(|e| RerunError::io(atb, format!("cannot start ATB: {e}")))?;
    if let Some(mut stdin) = child.stdin.take() {
        // A program that exits before reading its answers closes the pipe:
        // that is its exit status's story, not an error here.
        let _ = stdin.write_all(answers.as_bytes());
    }
    let (exit_code, timed_out) = loop {
        match child.try_wait() {
            Ok(Some(status)) => break (status.code(), false),
            Ok(None) if start.elapsed() >= timeout => {
                let _ = child.kill();
                let _ = child.wait();
                break (None, true);
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(20)),
            Err(e) => return Err(RerunError::io(atb, e)),
        }
    };
    let outcome = RunOutcome {
        exit_code,
        timed_out,
        seconds: start.elapsed().as_secs_f64(),
    };
    let p = run_dir.join(RunOutcome::FILE);
    let json = serde_json::to_string_pretty(&outcome).map_err(|e| RerunError::io(&p, e))?;
    std::fs::write(&p, json).map_err(|e| RerunError::io(&p, e))?;
    Ok(outcome)
}
