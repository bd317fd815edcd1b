//! Running the `edla` binary from integration tests.

use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs the built `edla` binary with `args`.
pub fn edla(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_edla"))
        .args(args)
        .output()
        .unwrap()
}

/// A path `name` in a per-process scratch folder `edla-TAG-PID` under the temp dir.
pub fn tmp(tag: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("edla-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}
