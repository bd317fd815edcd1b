//! A bounded random-input harness (issue 12) for the three ways input comes in: the scenario
//! parser, the page address's query and the command-line arguments. Each case mutates a seed
//! (a preset's file, a preset's share link, a working command line) with byte edits, splices
//! and hostile tokens, then checks the properties of [`edla::robustness`]: no panic, a refusal
//! in one line naming what is wrong, or a run with finite outputs. A failing input is written
//! to `target/fuzz-findings/` and the test fails naming it.
//!
//! ```sh
//! cargo test --release --test fuzz -- --nocapture                       # 400 cases each (CI)
//! EDLA_FUZZ_SECONDS=600 cargo test --release --test fuzz -- --nocapture # 10 minutes each
//! EDLA_FUZZ_SEED=7 EDLA_FUZZ_CASES=100000 cargo test --release --test fuzz -- --nocapture
//! EDLA_FUZZ_REPLAY=target/fuzz-findings cargo test --release --test fuzz   # the saved failures
//! ```
//!
//! The coverage-guided counterpart is `fuzz/` (cargo-fuzz, libFuzzer): see TESTING.md.

use edla::app::AppState;
use edla::app::url::query_of;
use edla::robustness::{Outcome, check_cli_args, check_query, check_scenario_text};
use edla::sim::scenario::PRESETS;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::{Duration, Instant};

/// SplitMix64: a small, fast, reproducible stream.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }

    fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        &items[self.below(items.len())]
    }
}

/// Tokens that break parsers: structure, quotes, escapes, numbers at the edges of f64 and i64.
const HOSTILE: [&str; 40] = [
    "=",
    "[",
    "]",
    "[[",
    "]]",
    "{",
    "}",
    ",",
    "\"",
    "'",
    "\"\"\"",
    "\\",
    "\\u0000",
    "\n",
    "#",
    ".",
    "nan",
    "-nan",
    "inf",
    "-inf",
    "+inf",
    "1e308",
    "-1e308",
    "1e-320",
    "0",
    "-0",
    "-1",
    "1e999",
    "9223372036854775807",
    "-9223372036854775808",
    "18446744073709551616",
    "true",
    "0x7f",
    "1_000",
    "%",
    "%00",
    "%ff",
    "&",
    "+",
    "\u{feff}",
];

/// One random edit of `s`: a byte changed, a range deleted or repeated, a splice from `other`,
/// or a hostile token inserted (or put in place of a number).
fn mutate_once(s: &mut Vec<u8>, other: &[u8], rng: &mut Rng) {
    let n = s.len();
    let at = rng.below(n + 1);
    match rng.below(7) {
        0 if n > 0 => s[at.min(n - 1)] = rng.next() as u8,
        1 if n > 0 => {
            let end = (at + 1 + rng.below(16)).min(n);
            s.drain(at.min(n - 1)..end);
        }
        2 if n > 0 => {
            let start = at.min(n - 1);
            let end = (start + 1 + rng.below(64)).min(n);
            let piece = s[start..end].to_vec();
            let many = rng.below(8) == 0;
            let times = 1 + rng.below(if many { 2000 } else { 3 });
            for _ in 0..times {
                s.splice(start..start, piece.iter().copied());
            }
        }
        3 if !other.is_empty() => {
            let start = rng.below(other.len());
            let end = (start + 1 + rng.below(200)).min(other.len());
            s.splice(at..at, other[start..end].iter().copied());
        }
        4 => {
            // A number in place: the digits around a random point replaced by a hostile token.
            let is_num = |c: u8| c.is_ascii_digit() || c == b'.' || c == b'e' || c == b'-';
            if let Some(p) = (at..n).find(|&i| s[i].is_ascii_digit()) {
                let mut end = p;
                while end < n && is_num(s[end]) {
                    end += 1;
                }
                let token = rng.pick(&HOSTILE).as_bytes().to_vec();
                s.splice(p..end, token);
            }
        }
        _ => {
            let token = rng.pick(&HOSTILE).as_bytes().to_vec();
            s.splice(at..at, token);
        }
    }
}

/// Words of the command line: subcommands, flags, presets, values at the edges.
const CLI_WORDS: [&str; 34] = [
    "simulate",
    "theory",
    "compare",
    "staging",
    "presets",
    "render",
    "montecarlo",
    "app",
    "--preset",
    "--json",
    "--csv",
    "--png",
    "--models",
    "--glide-vs-ballistic",
    "--lift-to-drag",
    "--dv-km-s",
    "--isp-s",
    "--structural",
    "--payload-kg",
    "--runs",
    "--help",
    "-h",
    "--",
    "fire-ii",
    "apollo-lm",
    "saturn-v",
    "huygens",
    "",
    "-",
    "nan",
    "-1e308",
    "1e308",
    "0,0,0",
    "300,,450",
];

/// Random edits of a NUL-separated command line, argument by argument: one replaced by a
/// word of [`CLI_WORDS`] or a hostile token, edited byte-wise, inserted, removed or repeated.
fn mutate_args(seed: &str, _other: &str, rng: &mut Rng) -> String {
    let mut args: Vec<String> = seed.split('\0').map(str::to_string).collect();
    for _ in 0..1 + rng.below(3) {
        let at = rng.below(args.len());
        match rng.below(6) {
            0 => args[at] = rng.pick(&CLI_WORDS).to_string(),
            1 => args[at] = rng.pick(&HOSTILE).to_string(),
            2 => {
                let mut b = args[at].as_bytes().to_vec();
                mutate_once(&mut b, &[], rng);
                args[at] = String::from_utf8_lossy(&b).into_owned();
            }
            3 => args.insert(at, rng.pick(&CLI_WORDS).to_string()),
            4 if args.len() > 1 => {
                args.remove(at);
            }
            _ => {
                let a = args[at].clone();
                args.insert(at, a);
            }
        }
    }
    args.join("\0")
}

fn mutate(seed: &str, other: &str, rng: &mut Rng) -> String {
    let mut s = seed.as_bytes().to_vec();
    for _ in 0..1 + rng.below(8) {
        mutate_once(&mut s, other.as_bytes(), rng);
    }
    String::from_utf8_lossy(&s).into_owned()
}

/// How long each target runs: `EDLA_FUZZ_SECONDS`, or `EDLA_FUZZ_CASES` cases (400).
struct Budget {
    cases: usize,
    time: Option<Duration>,
    seed: u64,
}

impl Budget {
    fn from_env() -> Self {
        let var = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<u64>().ok());
        Self {
            cases: var("EDLA_FUZZ_CASES").map_or(400, |c| c as usize),
            time: var("EDLA_FUZZ_SECONDS").map(Duration::from_secs),
            seed: var("EDLA_FUZZ_SEED").unwrap_or(1),
        }
    }
}

/// Runs `check` on mutated inputs until the budget is spent; fails naming the saved inputs
/// that panicked or broke a property.
fn fuzz(
    target: &str,
    seeds: &[String],
    mutator: impl Fn(&str, &str, &mut Rng) -> String,
    check: impl Fn(&str) -> Result<Outcome, String>,
) {
    if let Some(dir) = std::env::var_os("EDLA_FUZZ_REPLAY") {
        return replay(target, std::path::Path::new(&dir), &check);
    }
    let budget = Budget::from_env();
    let mut rng = Rng(budget.seed ^ target.len() as u64);
    let start = Instant::now();
    let (mut cases, mut refused, mut slowest) = (0usize, 0usize, (Duration::ZERO, String::new()));
    let mut findings = Vec::new();
    let done = |cases: usize| match budget.time {
        Some(t) => start.elapsed() >= t,
        None => cases >= budget.cases,
    };
    while !done(cases) {
        let (a, b) = (rng.below(seeds.len()), rng.below(seeds.len()));
        let input = mutator(&seeds[a], &seeds[b], &mut rng);
        let t0 = Instant::now();
        let result = catch_unwind(AssertUnwindSafe(|| check(&input)));
        let took = t0.elapsed();
        if took > slowest.0 {
            slowest = (took, input.chars().take(120).collect());
        }
        cases += 1;
        let problem = match result {
            Ok(Ok(Outcome::Refused(_))) => {
                refused += 1;
                None
            }
            Ok(Ok(Outcome::Flown(_))) => None,
            Ok(Err(property)) => Some(property),
            Err(_) => Some("panicked".to_string()),
        };
        if let Some(p) = problem {
            let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fuzz-findings");
            let _ = std::fs::create_dir_all(&dir);
            let file = dir.join(format!("{target}-{}.txt", findings.len()));
            let _ = std::fs::write(&file, &input);
            findings.push(format!("{}: {p}", file.display()));
        }
    }
    eprintln!(
        "fuzz {target}: {cases} cases in {:.1} s ({refused} refused, {} flown), slowest {:.0} ms: \
         {:?}, {} findings",
        start.elapsed().as_secs_f64(),
        cases - refused,
        slowest.0.as_secs_f64() * 1e3,
        slowest.1,
        findings.len()
    );
    assert!(findings.is_empty(), "{target}:\n{}", findings.join("\n"));
}

/// Checks again the saved inputs of `target` in `dir` (`EDLA_FUZZ_REPLAY=target/fuzz-findings`).
fn replay(target: &str, dir: &std::path::Path, check: &impl Fn(&str) -> Result<Outcome, String>) {
    let mut broken = Vec::new();
    let mut n = 0;
    for entry in std::fs::read_dir(dir)
        .expect("a folder of findings")
        .flatten()
    {
        let name = entry.file_name().to_string_lossy().into_owned();
        if !name.starts_with(&format!("{target}-")) {
            continue;
        }
        n += 1;
        let input =
            String::from_utf8_lossy(&std::fs::read(entry.path()).expect("readable")).into_owned();
        match catch_unwind(AssertUnwindSafe(|| check(&input))) {
            Ok(Ok(_)) => {}
            Ok(Err(p)) => broken.push(format!("{name}: {p}")),
            Err(_) => broken.push(format!("{name}: panicked")),
        }
    }
    eprintln!(
        "replay {target}: {n} inputs, {} still failing",
        broken.len()
    );
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}

/// The inputs the fuzzers found (minimised where it helped), kept as regressions: each broke
/// a property before its fix (a NaN heat flux at a held path's top, a null apogee of an escape
/// orbit, an infinite flux from a 1e-320 m nose).
#[test]
fn the_found_scenarios_keep_their_properties() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz_regressions");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir)
        .expect("tests/fuzz_regressions")
        .flatten()
    {
        let text = std::fs::read_to_string(entry.path()).expect("UTF-8 text");
        let outcome = check_scenario_text(&text, 200_000);
        assert!(outcome.is_ok(), "{}: {outcome:?}", entry.path().display());
        n += 1;
    }
    assert!(n >= 3, "{n} regression inputs");
}

#[test]
fn fuzz_the_scenario_parser() {
    let seeds: Vec<String> = PRESETS.iter().map(|p| p.toml.to_string()).collect();
    // A run is capped at 20 000 steps here: the harness is after the parser and the checks.
    fuzz("scenario", &seeds, mutate, |text| {
        check_scenario_text(text, 20_000)
    });
}

#[test]
fn fuzz_the_url_parser() {
    let mut seeds: Vec<String> = ["fire-ii", "apollo-lm", "huygens", "saturn-v", "msl"]
        .iter()
        .map(|id| query_of(&AppState::new(id)))
        .collect();
    seeds.push(
        "preset=stardust&view=all&theme=dark&camera=follow&colour=heat_flux&exaggeration=20\
         &plots=altitude_speed,deceleration,heating&t=300&mc=200&models=1&glide=1&theory=1"
            .into(),
    );
    fuzz("url", &seeds, mutate, check_query);
}

#[test]
fn fuzz_the_command_line() {
    let out = std::env::temp_dir().join(format!("edla-fuzz-cli-{}", std::process::id()));
    std::fs::create_dir_all(&out).expect("scratch folder");
    let seeds: Vec<String> = [
        &[
            "simulate", "--preset", "fire-ii", "--json", "x", "--csv", "y",
        ][..],
        &["theory", "--preset", "soyuz-ballistic", "--json", "x"],
        &["compare", "--preset", "fire-ii", "--models"],
        &[
            "compare",
            "--preset",
            "apollo",
            "--glide-vs-ballistic",
            "--lift-to-drag",
            "0.3",
        ],
        &[
            "staging",
            "--dv-km-s",
            "9.1",
            "--isp-s",
            "290,340,450",
            "--structural",
            "0.08,0.1,0.12",
            "--payload-kg",
            "1000",
        ],
        &["presets"],
        &["simulate", "--preset", "pathfinder"],
    ]
    .iter()
    .map(|args| args.join("\0"))
    .collect();
    fuzz("cli", &seeds, mutate_args, |line| {
        let args: Vec<String> = line.split('\0').map(str::to_string).collect();
        check_cli_args(&args, &out)
    });
}
