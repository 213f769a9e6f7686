//! `atb-audit`: audit ATB output files from the command line.
//!
//! Exit codes: 0 success, 1 a check failed (commands that check), 2 the input
//! could not be read or the command could not run (one-line reason on stderr).

use std::io::Write;
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

mod dump;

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
    };
    let _ = out.flush();
    match result {
        Ok(code) => ExitCode::from(code),
        Err(Fatal(msg)) => {
            let one_line = msg.replace('\n', " ");
            eprintln!("atb-audit: {one_line}");
            ExitCode::from(2)
        }
    }
}
