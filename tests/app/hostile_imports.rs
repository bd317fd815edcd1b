//! Hostile files imported into the app (issue 12) are refused with a message naming the file,
//! or bounded, and the app keeps the scenario it had: a 10 MB file, deeply nested TOML, a
//! table of a million rows, bytes that are not text, and a file whose run would take long.

use edla::app::import::text_of;
use edla::app::state::APP_MAX_STEPS;
use edla::app::{AppState, NoFiles};
use edla::sim::preset;
use edla::sim::trajectory::StopReason;

/// The FIRE II preset's text with `extra` appended.
fn fire_ii_with(extra: &str) -> String {
    format!("{}\n{extra}", preset("fire-ii").expect("preset").toml)
}

/// Imports `bytes` as the app does (the byte checks, then the parse) and returns the message.
fn import(st: &mut AppState, name: &str, bytes: Vec<u8>) -> Result<(), String> {
    let text = text_of(name, bytes)?;
    st.load_toml(name, &text)
}

#[test]
fn hostile_files_are_refused_and_the_scenario_stays() {
    let mut st = AppState::new("stardust");
    let before = st.current.digest();
    let deep_array = format!("x = {}{}", "[".repeat(100_000), "]".repeat(100_000));
    let deep_tables = format!("x = {}1{}", "{ y = ".repeat(50_000), " }".repeat(50_000));
    let million_rows = fire_ii_with(&format!(
        "[stop.extra]\nrows = [{}]",
        (0..1_000_000)
            .map(|i| format!("[{i}.0, 1.3]"))
            .collect::<Vec<_>>()
            .join(",")
    ));
    let ten_mb = fire_ii_with(&"#".repeat(10 << 20));
    let table_rows = preset("fire-ii").expect("preset").toml.replace(
        "drag_coefficient = 1.357",
        &format!(
            "drag_mach_table = [{}]",
            (0..20_000)
                .map(|i| format!("[{}, 1.3]", f64::from(i) * 1e-3))
                .collect::<Vec<_>>()
                .join(",")
        ),
    );
    for (name, bytes, says) in [
        (
            "ten-mb.toml",
            ten_mb.into_bytes(),
            "too large for a scenario file",
        ),
        (
            "million-rows.toml",
            million_rows.into_bytes(),
            "too large for a scenario file",
        ),
        (
            "deep-array.toml",
            deep_array.into_bytes(),
            "max recursion depth",
        ),
        (
            "deep-tables.toml",
            deep_tables.into_bytes(),
            "max recursion depth",
        ),
        (
            "mach-rows.toml",
            table_rows.into_bytes(),
            "vehicle.drag_mach_table: 20000 rows is too many",
        ),
        (
            "binary.toml",
            vec![0x89, b'P', b'N', b'G', 0xff],
            "not UTF-8",
        ),
    ] {
        let e = import(&mut st, name, bytes).expect_err(name);
        assert!(e.starts_with(name) && e.contains(says), "{name}: {e}");
        assert!(!e.contains('\n'), "{name}: {e}");
        assert_eq!(st.current.digest(), before, "{name} changed the scenario");
    }
}

#[test]
fn a_run_that_would_take_long_is_bounded_with_a_notice() {
    let mut st = AppState::new("fire-ii");
    // RK4 at 1 µs for 1000 s: 10⁹ steps on the command line (its max_steps allows 10⁸).
    let slow = preset("fire-ii")
        .expect("preset")
        .toml
        .replace(
            "[stop]",
            "[integrator]\nmethod = \"rk4\"\nstep_s = 1e-6\n[stop]\nmax_steps = 100000000\ntime_s = 1000.0",
        )
        .replace("altitude_km = 10.0", "");
    import(&mut st, "slow.toml", slow.into_bytes()).expect("a valid file");
    assert_eq!(st.current.stop_reason, StopReason::StepLimit);
    assert_eq!(st.current.steps, APP_MAX_STEPS);
    let notice = st.run_notice.as_deref().expect("a notice");
    assert!(
        notice.contains("100000 steps") && notice.contains("100000000"),
        "{notice}"
    );
    // A preset flown next has no such notice.
    st.load_preset("fire-ii");
    assert_eq!(st.run_notice, None);
}

/// A file dropped on the native window, read from disk as the window's own handle reads it.
#[derive(Debug)]
struct DiskFile(std::path::PathBuf);

impl egui::DroppedFile for DiskFile {
    fn path(&self) -> &std::path::Path {
        &self.0
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

/// Through the UI (egui_kittest): a file over 1 MiB dropped on the window is refused by its
/// size on disk and the status line says so; a slow file then flies with its notice shown.
#[test]
fn files_dropped_on_the_window_show_their_message() {
    use egui_kittest::kittest::Queryable;
    let dir = std::env::temp_dir().join(format!("edla-drop-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch folder");
    let big = dir.join("big.toml");
    std::fs::write(&big, fire_ii_with(&"#".repeat(2 << 20))).expect("write");
    let slow = dir.join("slow.toml");
    let slow_text = preset("fire-ii").expect("preset").toml.replace(
        "altitude_km = 10.0",
        "altitude_km = 10.0\nmax_steps = 100000000\n[integrator]\nmethod = \"rk4\"\nstep_s = 1e-6",
    );
    std::fs::write(&slow, slow_text).expect("write");
    struct S {
        st: AppState,
        us: edla::app::UiState,
    }
    let mut h = egui_kittest::Harness::builder()
        .with_size([1280.0, 800.0])
        .build_ui_state(
            |ui, s: &mut S| edla::app::app_ui(ui, &mut s.st, &mut s.us, &mut NoFiles, 0.0),
            S {
                st: AppState::new("fire-ii"),
                us: edla::app::UiState::default(),
            },
        );
    h.run();
    let drop_file = |h: &mut egui_kittest::Harness<'_, S>, path: &std::path::Path| {
        h.input_mut()
            .dropped_files
            .push(std::sync::Arc::new(DiskFile(path.to_path_buf())));
        h.run();
    };
    drop_file(&mut h, &big);
    assert!(
        h.query_by_label_contains("is too large for a scenario file: allowed [0, 1048576]")
            .is_some(),
        "the status line names the limit"
    );
    drop_file(&mut h, &slow);
    assert!(
        h.query_by_label_contains("stopped at the app's limit of 100000 steps")
            .is_some()
    );
    assert_eq!(h.state().st.current.steps, APP_MAX_STEPS);
}
