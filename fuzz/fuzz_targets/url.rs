//! libFuzzer target: any bytes as the page address's query give one-line notices and a run
//! with finite outputs.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let query = String::from_utf8_lossy(data);
    if let Err(broken) = edla::robustness::check_query(&query) {
        panic!("{broken}");
    }
});
