//! `atb-audit`: audit ATB output files from the command line.
//!
//! Exit codes: 0 success, 1 a check failed (commands that check), 2 the input
//! could not be read or the command could not run (one-line reason on stderr).

use std::io::Write;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

mod check;
mod dump;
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
    /// Read a .aou file and print its model: a readable summary or the full JSON.
    Dump {
        file: std::path::PathBuf,
        #[arg(long, value_enum, default_value = "text")]
        format: DumpFormat,
    },
    /// Audit a .aou file: a checklist of findings with evidence. Exit 1 when a check fails.
    Check {
        file: std::path::PathBuf,
        /// The Δv the case claims, with its unit: 8.5mph, 12kph, 3.8m/s, 150in/s.
        #[arg(long)]
        claimed_dv: Option<String>,
        /// TOML file overriding thresholds (see docs/checks.md).
        #[arg(long)]
        config: Option<std::path::PathBuf>,
        #[arg(long, value_enum, default_value = "text")]
        format: check::CheckFormat,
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
            file,
            claimed_dv,
            config,
            format,
        } => check::run(
            &file,
            claimed_dv.as_deref(),
            config.as_deref(),
            format,
            &mut out,
        ),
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
