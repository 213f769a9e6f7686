//! `atb-audit`: audit ATB output files from the command line.
//!
//! Exit codes: 0 success, 1 a check failed (commands that check), 2 the input
//! could not be read or the command could not run (one-line reason on stderr).

use std::io::Write;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

mod check;
mod compare_cmd;
mod deck_cmd;
mod dump;
mod dynamics;
mod input_deck;
mod report;
mod rerun_cmd;
mod series;

#[derive(Parser)]
#[command(
    name = "atb-audit",
    version,
    about = "Audit ATB (Articulated Total Body) V.3 output files"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Clone, Copy, ValueEnum)]
pub enum DumpFormat {
    Text,
    Json,
}

#[derive(Subcommand)]
enum Command {
    /// Read a .aou file or an input deck (.LIN, .ain) and print its model: a readable summary or the full JSON.
    Dump {
        file: std::path::PathBuf,
        #[arg(long, value_enum, default_value = "text")]
        format: DumpFormat,
    },
    /// Audit a .aou file: a checklist of findings with evidence. Exit 1 when a check fails.
    Check {
        /// One or more .aou files (each gets its own checklist).
        #[arg(required = true)]
        files: Vec<std::path::PathBuf>,
        /// The Δv the case claims, with its unit: 8.5mph, 12kph, 3.8m/s, 150in/s.
        #[arg(long)]
        claimed_dv: Option<String>,
        /// TOML file overriding thresholds (see docs/checks.md).
        #[arg(long)]
        config: Option<std::path::PathBuf>,
        /// The input deck the run was made from (default: the .LIN/.ain beside the file with its stem).
        #[arg(long)]
        deck: Option<std::path::PathBuf>,
        /// Files audited at a time (0: one per core).
        #[arg(long, default_value_t = 0)]
        jobs: usize,
        #[arg(long, value_enum, default_value = "text")]
        format: check::CheckFormat,
    },
    /// Write the audit report: index.html, report.md, checklist.json/.md, figures/, data/.
    Report {
        /// A .aou file, or several files / directories for a batch with a summary page.
        #[arg(required = true)]
        inputs: Vec<std::path::PathBuf>,
        /// Output directory (default CASE-audit/, or audit-reports/ for a batch).
        #[arg(short, long)]
        output: Option<std::path::PathBuf>,
        #[arg(long)]
        claimed_dv: Option<String>,
        #[arg(long)]
        config: Option<std::path::PathBuf>,
        /// The input deck the run was made from (default: the .LIN/.ain beside the file with its stem).
        #[arg(long)]
        deck: Option<std::path::PathBuf>,
        /// A counterfactual grid of this case (atb-audit counterfactual … -o DIR), for the "Re-run it" section.
        #[arg(long)]
        grid: Option<std::path::PathBuf>,
        /// Cases audited at a time in a batch (0: one per core).
        #[arg(long, default_value_t = 0)]
        jobs: usize,
        /// Open index.html when done.
        #[arg(long)]
        open: bool,
        /// Replace an existing output directory.
        #[arg(long)]
        force: bool,
    },
    /// Run the rigid-rod model of the paper's appendix once.
    Rod {
        /// Backrest stiffness per mass: 100lb/in, 17.5N/mm.
        #[arg(long)]
        k: String,
        /// Δv: 8mph, 12kph, 3.6m/s, 140in/s.
        #[arg(long)]
        dv: String,
        /// Weights top to bottom: 67lb,6lb,79lb (default: the demo occupant's split).
        #[arg(long)]
        masses: Option<String>,
        /// Seat friction coefficient on the lowest mass.
        #[arg(long, default_value_t = 0.0)]
        mu: f64,
        /// A synthetic pulse, half-sine:100ms or triangle:100ms (default: the appendix's closing speed).
        #[arg(long, conflicts_with = "closing_speed")]
        pulse: Option<String>,
        /// The appendix's idealisation: the springs are met at closing speed Δv (the default).
        #[arg(long)]
        closing_speed: bool,
        /// Spring-coupled joints instead of a rigid rod: STIFFNESS,DAMPING (e.g. 5000lb/in,2).
        #[arg(long)]
        coupled: Option<String>,
        #[arg(long, value_enum, default_value = "text")]
        format: dynamics::OutFormat,
    },
    /// Peak lumbar shear over a stiffness × Δv grid; with FILE, the case's masses and backrest.
    Sweep {
        file: Option<std::path::PathBuf>,
        /// Stiffnesses: 50,100,200lb/in (default 50..1000).
        #[arg(long)]
        k: Option<String>,
        /// Δv values: 2mph,4mph (default 2..10 mph).
        #[arg(long)]
        dv: Option<String>,
        #[arg(long, default_value_t = 0.0)]
        mu: f64,
        #[arg(long)]
        pulse: Option<String>,
        /// The stiffness the engineer measured (default: F1's measured range).
        #[arg(long)]
        measured_k: Option<String>,
        #[arg(long, value_enum, default_value = "text")]
        format: dynamics::OutFormat,
    },
    /// Recompute printed contact forces from the printed deflections and the case's functions.
    Reconstruct {
        file: std::path::PathBuf,
        /// Only this contact: PLANE:SEGMENT.
        #[arg(long)]
        contact: Option<String>,
        #[arg(long, value_enum, default_value = "text")]
        format: dynamics::OutFormat,
    },
    /// Regenerate the input deck from a .aou echo, with a side report of the values the echo does not show.
    Deck {
        file: std::path::PathBuf,
        /// The deck to write (default: to stdout, the side report to stderr); the side report goes to OUTPUT.defaults.md.
        #[arg(short, long)]
        output: Option<std::path::PathBuf>,
        #[arg(long, value_enum, default_value = "lin")]
        format: deck_cmd::FormatArg,
        /// Replace an existing output file.
        #[arg(long)]
        force: bool,
    },
    /// Write counterfactual decks (the paper's re-runs): the backrest law, its rate terms, a stiffness × Δv grid; run them with --atb.
    Counterfactual {
        file: std::path::PathBuf,
        /// One backrest stiffness for the seat-back contacts' F1: 100lb/in, 17.5N/mm.
        #[arg(long)]
        backrest: Option<String>,
        /// `off` sets the seat-back contacts' rate-dependent slots (negative F2, F3, F4) to 0.
        #[arg(long, value_enum)]
        rate_terms: Option<rerun_cmd::OnOff>,
        /// Grid stiffnesses: 50,100,150,200,250,500,1000lb/in.
        #[arg(long)]
        k: Option<String>,
        /// Grid Δv values: 2,4,6,8,10mph.
        #[arg(long)]
        dv: Option<String>,
        /// The paper's Table 1 grid (7 stiffnesses × 5 Δv); --k and --dv override its axes.
        #[arg(long)]
        table1: bool,
        /// The seat-back plane numbers, when the plane titles do not say: 2,3.
        #[arg(long)]
        planes: Option<String>,
        /// The grid directory.
        #[arg(short, long)]
        output: std::path::PathBuf,
        #[arg(long, value_enum, default_value = "lin")]
        format: deck_cmd::FormatArg,
        /// Your ATB executable: run every deck (each in its own directory, in parallel), then read the results.
        #[arg(long)]
        atb: Option<std::path::PathBuf>,
        /// Time limit per ATB run, seconds.
        #[arg(long, default_value_t = 600)]
        timeout: u64,
        /// ATB runs at a time (0: one per core).
        #[arg(long, default_value_t = 0)]
        jobs: usize,
        /// Replace an existing grid (and re-run decks that have an output).
        #[arg(long)]
        force: bool,
    },
    /// Read a counterfactual grid's ATB outputs: Table 1, iso-shear contours, amplification, with the rod model alongside.
    Grid {
        dir: std::path::PathBuf,
        /// Where to write the results (default DIR/results).
        #[arg(short, long)]
        output: Option<std::path::PathBuf>,
        /// Replace an existing output directory.
        #[arg(long)]
        force: bool,
    },
    /// Compare two runs (outputs or decks): inputs by meaning, outputs channel by channel. Exit 1 when they differ.
    Compare {
        a: std::path::PathBuf,
        b: std::path::PathBuf,
        #[arg(long, value_enum, default_value = "text")]
        format: compare_cmd::CompareFormat,
        /// Write to this file instead of stdout.
        #[arg(short, long)]
        output: Option<std::path::PathBuf>,
    },
    /// Print time-history series: a list, or one unit as CSV (one header row naming units).
    Series {
        /// A .aou file (embedded tables and companion .tNN files) or a .tNN file.
        file: std::path::PathBuf,
        /// The time-history unit (21, 22, ...; the NN of .tNN).
        #[arg(long)]
        unit: Option<u32>,
        /// Write CSV instead of a summary.
        #[arg(long)]
        csv: bool,
    },
}

/// A progress bar on stderr for `n` > 1 items, when stderr is a terminal.
pub fn progress(n: usize, what: &str) -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    if n < 2 || !std::io::stderr().is_terminal() {
        return None;
    }
    let b = indicatif::ProgressBar::new(n as u64);
    b.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{{bar:40}} {{pos}}/{{len}} {what} {{msg}}"
        ))
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    Some(b)
}

/// Run `work` on a pool of `jobs` threads (0: rayon's default, one per
/// core, or `RAYON_NUM_THREADS`).
pub fn with_jobs<T: Send>(jobs: usize, work: impl FnOnce() -> T + Send) -> T {
    match rayon::ThreadPoolBuilder::new().num_threads(jobs).build() {
        Ok(pool) => pool.install(work),
        Err(_) => work(),
    }
}

/// A failure that ends the command with exit code 2 and a one-line message.
pub struct Fatal(pub String);

impl<E: std::fmt::Display> From<E> for Fatal {
    fn from(e: E) -> Self {
        Fatal(e.to_string())
    }
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let result = match cli.command {
        Command::Dump { file, format } => dump::run(&file, format, &mut out),
        Command::Check {
            files,
            claimed_dv,
            config,
            deck,
            jobs,
            format,
        } => {
            // Every file audited (in parallel), printed in order; the exit
            // code is the worst (1 if any fails; 2 at the first unreadable).
            if deck.is_some() && files.len() > 1 {
                Err(Fatal("check: --deck names the deck of one file; with several, each file's deck is found beside it".into()))
            } else {
                let bar = progress(files.len(), "files checked");
                let results = with_jobs(jobs, || {
                    use rayon::prelude::*;
                    files
                        .par_iter()
                        .map(|f| {
                            let r = check::audit_one(
                                f,
                                claimed_dv.as_deref(),
                                config.as_deref(),
                                deck.as_deref(),
                            );
                            if let Some(b) = &bar {
                                b.inc(1);
                            }
                            r
                        })
                        .collect::<Vec<_>>()
                });
                if let Some(b) = bar {
                    b.finish_and_clear();
                }
                let mut worst = Ok(0);
                for r in results {
                    match r.and_then(|(list, file)| check::print(&list, &file, format, &mut out)) {
                        Ok(c) => worst = worst.map(|w: u8| w.max(c)),
                        Err(e) => {
                            worst = Err(e);
                            break;
                        }
                    }
                }
                worst
            }
        }
        Command::Report {
            inputs,
            output,
            claimed_dv,
            config,
            deck,
            grid,
            jobs,
            open,
            force,
        } => report::run(
            report::Args {
                inputs: &inputs,
                deck: deck.as_deref(),
                grid: grid.as_deref(),
                jobs,
                output: output.as_deref(),
                claimed_dv: claimed_dv.as_deref(),
                config: config.as_deref(),
                open,
                force,
            },
            &mut out,
        ),
        Command::Rod {
            k,
            dv,
            masses,
            mu,
            pulse,
            closing_speed: _,
            coupled,
            format,
        } => dynamics::rod(
            &k,
            &dv,
            masses.as_deref(),
            mu,
            pulse.as_deref(),
            coupled.as_deref(),
            format,
            &mut out,
        ),
        Command::Sweep {
            file,
            k,
            dv,
            mu,
            pulse,
            measured_k,
            format,
        } => dynamics::sweep_cmd(
            file.as_deref(),
            k.as_deref(),
            dv.as_deref(),
            mu,
            pulse.as_deref(),
            measured_k.as_deref(),
            format,
            &mut out,
        ),
        Command::Reconstruct {
            file,
            contact,
            format,
        } => dynamics::reconstruct_cmd(&file, contact.as_deref(), format, &mut out),
        Command::Deck {
            file,
            output,
            format,
            force,
        } => deck_cmd::run(&file, output.as_deref(), format, force, &mut out),
        Command::Counterfactual {
            file,
            backrest,
            rate_terms,
            k,
            dv,
            table1,
            planes,
            output,
            format,
            atb,
            timeout,
            jobs,
            force,
        } => rerun_cmd::counterfactual(
            rerun_cmd::Args {
                file: &file,
                backrest: backrest.as_deref(),
                rate_terms,
                k: k.as_deref(),
                dv: dv.as_deref(),
                table1,
                planes: planes.as_deref(),
                output: &output,
                format,
                atb: atb.as_deref(),
                timeout_s: timeout,
                jobs,
                force,
            },
            &mut out,
        ),
        Command::Compare {
            a,
            b,
            format,
            output,
        } => compare_cmd::run(&a, &b, format, output.as_deref(), &mut out),
        Command::Grid { dir, output, force } => {
            rerun_cmd::grid(&dir, output.as_deref(), force, &mut out)
        }
        Command::Series { file, unit, csv } => series::run(&file, unit, csv, &mut out),
    };
    let _ = out.flush();
    match result {
        Ok(code) => ExitCode::from(code),
        // A reader that closed the pipe (`| head`) is not an error.
        Err(Fatal(msg)) if msg.contains("Broken pipe") => ExitCode::SUCCESS,
        Err(Fatal(msg)) => {
            let one_line = msg.replace('\n', " ");
            eprintln!("atb-audit: {one_line}");
            ExitCode::from(2)
        }
    }
}
