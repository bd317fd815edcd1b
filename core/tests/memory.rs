//! A run's memory is bounded: the heap a run allocates, counted by a global allocator, stays
//! under 20 MB for every preset and for a run that reaches the 200 000-step limit (issue 12:
//! it took 123 MB when every step was stored). And the thinned record of a long run still
//! gives the peaks and the path of an unthinned one.

// A global allocator is an `unsafe` trait: the one place the workspace allows unsafe code.
#![allow(unsafe_code)]

use edla_core::record::STORED_STEPS_BUDGET;
use edla_core::scenario::{PRESETS, Scenario, preset};
use edla_core::trajectory::StopReason;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The system allocator, counting the bytes live and their high-water mark.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);
/// The tests of this file measure one at a time (the counters are global).
static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let live = LIVE.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(live, Ordering::Relaxed);
        }
        p
    }

    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        unsafe { System.dealloc(p, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::Relaxed);
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The most heap one run may take, in bytes (issue 12: "any run stays under ~20 MB").
const RUN_HEAP_LIMIT_BYTES: usize = 20_000_000;

/// The heap high-water mark (bytes above what was live before) while `f` runs, and its result.
fn peak_heap<T>(f: impl FnOnce() -> T) -> (usize, T) {
    let base = LIVE.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    let out = f();
    (PEAK.load(Ordering::Relaxed) - base, out)
}

/// A circular orbit at 400 km flown by RK4 at a fixed 1 ms step: 200 000 steps are 200 s.
const STEP_LIMIT_ORBIT: &str = r#"
name = "RK4 at 1 ms in low orbit"
planet = "earth"
model = "rotating"
gravity = "inverse-square"
[atmosphere]
kind = "us76"
[start]
altitude_km = 400.0
speed_km_s = 7.21
flight_path_deg = 0.0
heading_deg = 90.0
latitude_deg = 0.0
longitude_deg = 0.0
[vehicle]
mass_kg = 1000.0
reference_area_m2 = 1.0
drag_coefficient = 2.2
[integrator]
method = "rk4"
step_s = 0.001
[stop]
time_s = 100000.0
"#;

#[test]
fn every_preset_and_a_step_limit_run_stay_under_20_mb() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let mut largest = (0, "");
    for p in PRESETS {
        let scenario = p.scenario();
        let (bytes, t) = peak_heap(|| scenario.run());
        assert!(
            t.segments.len() == t.steps,
            "{}: a preset is not thinned",
            p.id
        );
        largest = largest.max((bytes, p.id));
    }
    eprintln!("largest preset heap: {} bytes ({})", largest.0, largest.1);
    assert!(largest.0 < RUN_HEAP_LIMIT_BYTES, "{largest:?}");

    let scenario = Scenario::from_toml(STEP_LIMIT_ORBIT, None).expect("valid");
    let (bytes, t) = peak_heap(|| scenario.run());
    eprintln!(
        "step-limit run: {} steps, {} stored, heap {bytes} bytes",
        t.steps,
        t.segments.len()
    );
    assert_eq!(t.stop_reason, StopReason::StepLimit);
    assert_eq!(t.steps, 200_000);
    assert!(t.segments.len() <= STORED_STEPS_BUDGET);
    assert!(bytes < RUN_HEAP_LIMIT_BYTES, "{bytes} bytes");
}

#[test]
fn a_thinned_record_keeps_the_peaks_and_the_path() {
    let _one = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    // FIRE II by Dormand–Prince at rtol 1e-11 (400 steps), and by RK4 at 2 ms: 76 000 steps,
    // thinned five times.
    let with = |integrator: &str| {
        let toml = preset("fire-ii")
            .expect("preset")
            .toml
            .replace("[stop]", &format!("[integrator]\n{integrator}\n[stop]"));
        Scenario::from_toml(&toml, None).expect("valid").run()
    };
    let reference = with("rtol = 1e-11");
    let thinned = with("method = \"rk4\"\nstep_s = 0.002");
    assert!(thinned.steps > 2 * STORED_STEPS_BUDGET, "{}", thinned.steps);
    assert!(thinned.segments.len() < STORED_STEPS_BUDGET);
    // The record's shape: segment k runs from sample k to sample k + 1 (past it, for a step
    // cut at an event), and its continuous output passes through both.
    assert_eq!(thinned.samples.len(), thinned.segments.len() + 1);
    let radius_m = thinned.world.planet.radius_m;
    for (k, seg) in thinned.segments.iter().enumerate() {
        let (a, b) = (&thinned.samples[k], &thinned.samples[k + 1]);
        assert_eq!(seg.step.t0_s, a.t_s, "segment {k}");
        assert!(seg.step.t1_s() >= b.t_s - 1e-9, "segment {k}");
        let alt_m = |t: f64| seg.step.at(t)[0] - radius_m;
        assert!((alt_m(a.t_s) - a.alt_m).abs() < 1e-3, "segment {k}");
        assert!((alt_m(b.t_s) - b.alt_m).abs() < 1e-3, "segment {k}");
    }
    // RK4 at 2 ms has converged (its heat loads change by < 1e-9 from 8 ms to 1 ms) and
    // agrees with Dormand–Prince at rtol 1e-11 to 4e-8: the peaks, located on the kept steps
    // around them, and the loads, added up before any join, agree to 1e-6.
    let (a, b) = (&reference.summary, &thinned.summary);
    for (what, x, y) in [
        (
            "deceleration",
            a.peak_deceleration.value,
            b.peak_deceleration.value,
        ),
        ("heat flux", a.peak_heat_flux.value, b.peak_heat_flux.value),
        ("heat load", a.heat_load_j_m2, b.heat_load_j_m2),
        (
            "radiative load",
            a.total_heat_load_j_m2,
            b.total_heat_load_j_m2,
        ),
    ] {
        assert!((x - y).abs() <= 1e-6 * x.abs(), "{what}: {x} against {y}");
    }
    // Between the kept samples the path is a cubic over 4 steps of 2 ms (h⁴ f⁗/384 with
    // f⁗ ~ V (1/τ)⁴, τ ≥ 1 s: < 1 µm), so the resampled path is the reference's to the
    // methods' own accuracy: 1 mm in altitude.
    let t_end = reference
        .summary
        .final_sample
        .t_s
        .min(thinned.summary.final_sample.t_s);
    for k in 0..=200 {
        let t = t_end * f64::from(k) / 200.0;
        let (p, q) = (
            reference.position_at(t).expect("inside"),
            thinned.position_at(t).expect("inside"),
        );
        assert!(
            (p.alt_m - q.alt_m).abs() < 1e-3,
            "t = {t}: {} against {}",
            p.alt_m,
            q.alt_m
        );
    }
}
