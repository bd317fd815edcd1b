//! The `edla` binary: see `edla --help`.

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    let cli = edla::cli::Cli::parse();
    match edla::cli::run(cli) {
        Ok(out) => {
            print!("{out}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {}", e.line());
            ExitCode::from(2)
        }
    }
}
