//! An imported scenario file's checks before it is parsed: its size (the scenario limit,
//! checked before the bytes are read where the platform tells the size first) and UTF-8.

use crate::sim::scenario::check_scenario_size;

/// Refuses a file of `bytes` over the scenario limit, naming the file and the limit.
pub fn size_ok(name: &str, bytes: u64) -> Result<(), String> {
    check_scenario_size(bytes).map_err(|e| format!("{name}: {e}; not imported"))
}

/// A file's bytes as scenario text: within the size limit and UTF-8.
pub fn text_of(name: &str, bytes: Vec<u8>) -> Result<String, String> {
    size_ok(name, bytes.len() as u64)?;
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "{name}: scenario: not UTF-8 text (byte {}); not imported",
            e.utf8_error().valid_up_to()
        )
    })
}

/// A file dropped on the native window: its size from the file system first, then its text.
#[cfg(not(target_arch = "wasm32"))]
pub fn dropped_text(name: &str, file: &dyn egui::DroppedFile) -> Result<String, String> {
    if let Ok(meta) = std::fs::metadata(file.path()) {
        size_ok(name, meta.len())?;
    }
    text_of(name, file.bytes().map_err(|e| format!("{name}: {e}"))?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::scenario::MAX_SCENARIO_BYTES;

    #[test]
    fn a_file_over_the_limit_or_not_utf8_is_refused_with_its_name() {
        assert!(text_of("a.toml", b"name = \"x\"".to_vec()).is_ok());
        let big = text_of("big.toml", vec![b'#'; MAX_SCENARIO_BYTES + 1]).unwrap_err();
        assert!(
            big.starts_with("big.toml: scenario: 1048577 bytes"),
            "{big}"
        );
        let bin = text_of("bin.toml", vec![b'a', 0xff, 0xfe]).unwrap_err();
        assert!(bin.contains("not UTF-8 text (byte 1)"), "{bin}");
    }
}
