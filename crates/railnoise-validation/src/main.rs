//! `railnoise-validation`: regenerates docs/validation.md, its figures and docs/wheel-modes.md.
//!
//! Refuses to write anything when a claim fails without a declared disagreement.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;

/// Regenerate the comparison with Wu & Thompson (2002) and the wheel-modes page.
#[derive(Debug, Parser)]
#[command(name = "railnoise-validation", version, about)]
struct Cli {
    /// Directory for validation.md, validation/*.svg and wheel-modes.md.
    #[arg(long, default_value = "docs")]
    out: PathBuf,
}

fn run(cli: &Cli) -> anyhow::Result<()> {
    let report = railnoise_validation::generate()?;
    report.check()?;
    for path in report.write(&cli.out)? {
        println!("wrote {}", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(&Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error:#}");
            ExitCode::FAILURE
        }
    }
}
