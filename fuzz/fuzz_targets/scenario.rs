//! libFuzzer target: any bytes as a scenario file are refused in one line naming a key, or
//! flown (at most 20 000 steps) with finite outputs and the same digest twice.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    if let Err(broken) = edla::robustness::check_scenario_text(&text, 20_000) {
        panic!("{broken}");
    }
});
