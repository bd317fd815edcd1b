//! The wgpu renderer, for real, on whatever adapter the machine has (in CI: the lavapipe
//! software Vulkan driver that `.ci/run` installs). No adapter is a failure, never a skip.

use crate::common::snapshot::assert_snapshot;
use edla::render::camera::{OrbitCamera, lat_lon_to_world};
use edla::render::scene::GlobeScene;
use edla::render::{Figure, Gpu, Image, OffscreenRenderer, Theme, ThemeKind, View};
use edla::sim::preset;
use glam::Vec2;

const W: u32 = 800;
const H: u32 = 450;

use crate::common::globe::gpu;

fn figure(id: &str, view: View, overlays: bool) -> Figure {
    let sc = preset(id).unwrap().scenario();
    let traj = sc.run();
    let extra: Vec<(String, edla::sim::Trajectory)> = if overlays {
        sc.model_variants()
    } else {
        Vec::new()
    };
    let refs: Vec<(String, &edla::sim::Trajectory)> =
        extra.iter().map(|(l, t)| (l.clone(), t)).collect();
    Figure::new(&traj, &refs, None, view, Theme::new(ThemeKind::Light))
}

fn render(gpu: &Gpu, fig: &Figure, msaa: u32) -> Image {
    let mut r = OffscreenRenderer::new(gpu, W, H, msaa).unwrap();
    r.render(gpu, fig).unwrap()
}

#[test]
fn snapshot_default_scenario_full_figure() {
    let g = gpu();
    assert_snapshot(
        "fire-ii-all",
        &render(&g, &figure("fire-ii", View::All, true), 4),
    );
}

#[test]
fn snapshot_globe_from_two_camera_angles() {
    let g = gpu();
    let mut fig = figure("apollo-skip", View::Globe, false);
    fig.camera = OrbitCamera {
        yaw_rad: (-150f32).to_radians(),
        pitch_rad: 25f32.to_radians(),
        ..OrbitCamera::default()
    };
    assert_snapshot("apollo-skip-globe-pacific", &render(&g, &fig, 4));
    fig.camera = OrbitCamera {
        yaw_rad: 10f32.to_radians(),
        pitch_rad: (-20f32).to_radians(),
        ..OrbitCamera::default()
    };
    assert_snapshot("apollo-skip-globe-africa", &render(&g, &fig, 4));
}

/// A guided entry's figure: the target on the globe with the miss, the bank flown and
/// commanded with the reversal, the range to go and crossrange, the miss under the title.
#[test]
fn snapshot_guided_entry() {
    let g = gpu();
    assert_snapshot(
        "msl-guided-all",
        &render(&g, &figure("msl-guided", View::All, false), 4),
    );
}

#[test]
fn snapshot_plots_with_model_overlays() {
    let g = gpu();
    assert_snapshot(
        "shuttle-plots",
        &render(&g, &figure("shuttle", View::Plots, true), 4),
    );
}

/// The plot picker with the closed form: a ballistic preset (FIRE II, Allen–Eggers) with the
/// term magnitudes, and a lifting one (the Shuttle, the equilibrium glide) with the total heat
/// flux and the nondimensional axes.
#[test]
fn snapshot_theory_overlay_and_terms() {
    use edla::render::FigureOptions;
    use edla::render::plots::PlotKind;
    use edla::sim::theory::report::TheoryReport;
    let g = gpu();
    for (id, plots, name) in [
        (
            "fire-ii",
            "altitude-speed,deceleration,heat-flux,terms",
            "fire-ii-theory-terms",
        ),
        (
            "soyuz-ballistic",
            "deceleration,heat-flux,radiative-heat-flux,nondimensional",
            "soyuz-ballistic-theory",
        ),
        (
            "shuttle",
            "altitude-speed,deceleration,total-heat-flux,terms",
            "shuttle-theory-terms",
        ),
    ] {
        let sc = preset(id).unwrap().scenario();
        let traj = sc.run();
        let opts = FigureOptions {
            plots: PlotKind::parse_list(plots).unwrap(),
            theory: Some(TheoryReport::of(&traj)),
            log_time: None,
            ..Default::default()
        };
        let fig = Figure::with_options(
            &traj,
            &[],
            None,
            View::Plots,
            Theme::new(ThemeKind::Light),
            &opts,
        );
        assert_snapshot(name, &render(&g, &fig, 4));
    }
}

/// The descent views: Huygens' three canopies over 2.5 h on the log time axis (altitude,
/// descent rate with the touchdown, loads with the opening shocks, the deploys marked), and the
/// Apollo lunar module's powered descent (profile with the gate, descent rate, throttle,
/// propellant) beside its globe with the touchdown's coordinates.
#[test]
fn snapshot_descent_views() {
    let g = gpu();
    assert_snapshot(
        "huygens-descent-plots",
        &render(&g, &figure("huygens", View::Plots, false), 4),
    );
    assert_snapshot(
        "apollo-lm-powered-descent",
        &render(&g, &figure("apollo-lm", View::All, false), 4),
    );
}

/// The ascent views: Saturn V from the pad to the parking orbit (the orbit drawn on the globe;
/// profile with the burnouts, speeds, acceleration, max-Q, mass, pitch, the Δv waterfall) with
/// the non-rotating model overlaid, and the sounding rocket's plots to its apogee.
#[test]
fn snapshot_ascent_views() {
    let g = gpu();
    assert_snapshot(
        "saturn-v-ascent",
        &render(&g, &figure("saturn-v", View::All, true), 4),
    );
    assert_snapshot(
        "sounding-plots",
        &render(&g, &figure("sounding", View::Plots, false), 4),
    );
}

/// A Monte Carlo of FIRE II (300 runs, the default spread): the footprint with its 3σ ellipse,
/// the histograms of peak g and heat load with p01/p99, the scatter against the input that
/// drives peak g, and the runs faint behind the nominal one on the globe.
#[test]
fn snapshot_montecarlo_figure() {
    use edla::sim::dispersion::{Dispersions, MonteCarlo};
    let g = gpu();
    let sc = preset("fire-ii").unwrap().scenario();
    let mut d = Dispersions::default_for(&sc);
    d.runs = 300;
    let mc = MonteCarlo::new(&sc, d);
    let results = mc.runs(0..300);
    let faint: Vec<_> = (0..20).filter_map(|i| mc.trajectory(i)).collect();
    let fig = Figure::monte_carlo(
        &sc.run(),
        &mc,
        &results,
        &faint,
        View::All,
        Theme::new(ThemeKind::Light),
        edla::i18n::Lang::En,
    );
    assert_snapshot("fire-ii-montecarlo", &render(&g, &fig, 4));
}

/// A guided Monte Carlo beside the same draws flown open loop (MSL, 60 runs of the preset's
/// dispersions): both clouds and their ellipses on the footprint and on the globe, which frames
/// the wider open-loop one; the guided ellipse is the smaller (the whole point of the guidance:
/// 1000 runs give 0.90 × 0.72 km against 27.6 × 2.6 km).
#[test]
fn snapshot_montecarlo_guided_and_open_loop() {
    use edla::sim::dispersion::MonteCarlo;
    let g = gpu();
    let sc = preset("msl-guided").unwrap().scenario();
    let mut d = sc.dispersions.clone().expect("msl-guided has dispersions");
    d.runs = 60;
    let mc = MonteCarlo::new(&sc, d.clone());
    let results = mc.runs(0..60);
    let open = MonteCarlo::new(&sc.open_loop(), d);
    let open_results = open.runs(0..60);
    let (fp, open_fp) = (
        mc.footprint(&results, mc.footprint_sigma).unwrap(),
        open.footprint(&open_results, mc.footprint_sigma).unwrap(),
    );
    assert!(
        fp.semi_major_km * fp.semi_minor_km < open_fp.semi_major_km * open_fp.semi_minor_km / 4.0,
        "guided {fp:?}, open loop {open_fp:?}"
    );
    let faint: Vec<_> = (0..10).filter_map(|i| mc.trajectory(i)).collect();
    let fig = Figure::monte_carlo_compared(
        &sc.run(),
        &mc,
        &results,
        &open,
        &open_results,
        &faint,
        View::All,
        Theme::new(ThemeKind::Light),
        edla::i18n::Lang::En,
    );
    // Every open-loop mark inside the globe's square view.
    let size = Vec2::splat(600.0);
    assert!(!fig.scene.compared_marks.is_empty());
    for p in fig.scene.compared_marks.iter().flat_map(|m| m.iter()) {
        let at = fig.camera.project(*p, Vec2::ZERO, size).expect("in front");
        assert!(
            at.min_element() >= 0.0 && at.max_element() <= 600.0,
            "an open-loop mark at {at}"
        );
    }
    let footprint = fig
        .plots
        .iter()
        .find(|p| p.kind == edla::render::plots::PlotKind::McFootprint)
        .unwrap();
    let compared = footprint.mc.as_ref().unwrap().compared.as_ref().unwrap();
    assert_eq!(compared.points.len(), open_results.len());
    assert!(footprint.note.as_deref().unwrap().contains("open loop"));
    // Beside them, the bank histories: the ten guided runs' banks differ from one another (each
    // steers against its own dispersions) and from the nominal's, drawn last, which is the
    // schedule the open loop flies.
    let bank = fig
        .plots
        .iter()
        .find(|p| p.kind == edla::render::plots::PlotKind::Bank)
        .expect("the bank histories");
    assert_eq!(bank.curves.len(), faint.len() + 1);
    let points = bank.curve_points();
    let schedule = points.last().unwrap();
    let differs =
        |a: &[[f64; 2]], b: &[[f64; 2]]| a.iter().zip(b).any(|(p, q)| (p[1] - q[1]).abs() > 1.0);
    assert!(points[..faint.len()].iter().all(|c| differs(c, schedule)));
    assert!(differs(&points[0], &points[1]));
    assert_snapshot("msl-guided-montecarlo-open-loop", &render(&g, &fig, 4));
}

/// The Monte Carlo's globe is zoomed to the landing area: every end point and the ellipse
/// project inside a square view and visible, spanning at least a third of it (the framing fills
/// 60 % of the half-height with the area's extent), where the whole-flight framing shows the
/// ~10 km area as a dot; the nominal end marker among them.
#[test]
fn the_monte_carlo_globe_frames_the_landing_area() {
    use edla::sim::dispersion::{Dispersions, MonteCarlo};
    use glam::Vec2;
    let sc = preset("fire-ii").unwrap().scenario();
    let mut d = Dispersions::default_for(&sc);
    d.runs = 100;
    let mc = MonteCarlo::new(&sc, d);
    let results = mc.runs(0..100);
    let nominal = sc.run();
    let fig = Figure::monte_carlo(
        &nominal,
        &mc,
        &results,
        &[],
        View::All,
        Theme::new(ThemeKind::Light),
        edla::i18n::Lang::En,
    );
    let size = Vec2::splat(600.0);
    let span = |cam: &edla::render::camera::OrbitCamera| {
        let px: Vec<Vec2> = fig
            .scene
            .ground_marks
            .iter()
            .flat_map(|m| m.iter())
            .map(|&p| {
                assert!(!cam.occluded(p), "a mark behind the globe");
                cam.project(p, Vec2::ZERO, size)
                    .expect("in front of the camera")
            })
            .collect();
        let (lo, hi) = px
            .iter()
            .fold((px[0], px[0]), |(lo, hi), &p| (lo.min(p), hi.max(p)));
        (lo, hi)
    };
    let (lo, hi) = span(&fig.camera);
    assert!(
        lo.min_element() >= 0.0 && hi.max_element() <= 600.0,
        "{lo} {hi}"
    );
    assert!((hi - lo).max_element() > 200.0, "{lo} {hi}");
    // The nominal run's end marker sits among the end points, not at its stop altitude times
    // the exaggeration (which put it 140 px below the ellipse in the app's 440 px view).
    let stop = fig
        .scene
        .markers
        .iter()
        .find(|m| m.kind == edla::render::scene::MarkerKind::Stop)
        .expect("the nominal run's end marker");
    let at = fig.camera.project(stop.position, Vec2::ZERO, size).unwrap();
    assert!(
        at.cmpge(lo).all() && at.cmple(hi).all(),
        "the end marker at {at}, the marks within {lo} {hi}"
    );
    let whole = Figure::new(&nominal, &[], None, View::All, Theme::new(ThemeKind::Light));
    let (lo, hi) = span(&whole.camera);
    assert!(
        (hi - lo).max_element() < 20.0,
        "the whole-flight view: {lo} {hi}"
    );
}

#[test]
fn same_inputs_give_the_same_bytes() {
    let g = gpu();
    let fig = figure("fire-ii", View::All, true);
    let a = render(&g, &fig, 4);
    let b = render(&g, &fig, 4);
    assert!(a.rgba == b.rgba, "two renders of one figure differ");
    assert_eq!(a.to_png().unwrap(), b.to_png().unwrap());
}

/// Renders the globe alone filling the whole image, with `scene` and `camera`.
fn globe_only(gpu: &Gpu, scene: GlobeScene, camera: OrbitCamera) -> Image {
    crate::common::globe::globe_only(gpu, scene, camera, W, H)
}

fn is_white(p: [u8; 4]) -> bool {
    p[0] > 250 && p[1] > 250 && p[2] > 250
}

fn is_trajectory_red(p: [u8; 4]) -> bool {
    p[0] > 150 && p[1] < 90 && p[2] < 90
}

/// A short straight path from (lat, lon) = (0°, 0°) eastwards at 400 km, no markers.
fn test_scene() -> GlobeScene {
    let path: Vec<glam::Vec3> = (0..50)
        .map(|k| lat_lon_to_world(0.0, (k as f32 * 0.2).to_radians(), 1.0 + 400.0 / 6378.0))
        .collect();
    GlobeScene {
        path,
        ..crate::common::globe::bare_scene("earth", [0.2, 0.4, 0.8])
    }
}

#[test]
fn globe_limb_is_at_the_radius_the_camera_predicts() {
    // Closed form: a unit sphere seen from distance d with vertical field of view f has an
    // apparent radius tan(asin(1/d)) / tan(f/2) × H/2 pixels.
    let g = gpu();
    let cam = OrbitCamera {
        yaw_rad: 0.0,
        pitch_rad: 0.0,
        distance: 4.2,
        ..OrbitCamera::default()
    };
    let img = globe_only(
        &g,
        GlobeScene {
            path: Vec::new(),
            ..test_scene()
        },
        cam,
    );
    let expected = (1.0f32 / 4.2).asin().tan() / (15f32.to_radians()).tan() * H as f32 * 0.5;
    let (cx, cy) = (W / 2, H / 2);
    // Along the centre row, leftwards and rightwards: the first white pixel is past the limb.
    let left = (0..cx).rev().find(|&x| is_white(img.pixel(x, cy))).unwrap();
    let right = (cx..W).find(|&x| is_white(img.pixel(x, cy))).unwrap();
    let up = (0..cy).rev().find(|&y| is_white(img.pixel(cx, y))).unwrap();
    for (name, r) in [
        ("left", (cx - left) as f32),
        ("right", (right - cx) as f32),
        ("up", (cy - up) as f32),
    ] {
        assert!(
            (r - expected).abs() <= 2.0,
            "{name} limb at {r} px, expected {expected:.1}"
        );
    }
}

#[test]
fn trajectory_start_is_drawn_at_the_projected_pixel_of_its_latitude_and_longitude() {
    let g = gpu();
    // Looking at (0°, 0°) from above: the start projects to the image centre by construction
    // of an orbit camera; an off-centre view checks the projection itself.
    for (yaw_deg, pitch_deg) in [(0.0f32, 0.0f32), (8.0, 6.0)] {
        let cam = OrbitCamera {
            yaw_rad: yaw_deg.to_radians(),
            pitch_rad: pitch_deg.to_radians(),
            distance: 2.0,
            ..OrbitCamera::default()
        };
        let scene = test_scene();
        let start = scene.path[0];
        let img = globe_only(&g, scene, cam);
        let want = cam
            .project(start, Vec2::ZERO, Vec2::new(W as f32, H as f32))
            .unwrap();
        if yaw_deg == 0.0 {
            assert!((want - Vec2::new(W as f32 / 2.0, H as f32 / 2.0)).length() < 0.01);
        }
        // The red pixels of the path nearest to the expected start: the path goes east from
        // the start, so the westernmost red pixel near `want` is the start.
        let mut best = None::<(f32, Vec2)>;
        for y in 0..H {
            for x in 0..W {
                if is_trajectory_red(img.pixel(x, y)) {
                    let p = Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
                    let d = (p - want).length();
                    if best.is_none_or(|b| d < b.0) {
                        best = Some((d, p));
                    }
                }
            }
        }
        let (d, p) = best.unwrap_or_else(|| {
            let out = std::env::temp_dir().join("edla-start-marker.png");
            img.save_png(&out).unwrap();
            panic!(
                "no red trajectory pixels; image written to {}",
                out.display()
            )
        });
        assert!(
            d <= 2.0,
            "view ({yaw_deg}°, {pitch_deg}°): nearest path pixel {p} is {d:.2} px from the projected start {want}"
        );
    }
}

/// The aerocapture corridor's figure (Mars, 2000 km): its apoapsis curves cross the target
/// line at the bisected limits, to the sampling's spacing there (0.0075° within 0.15° of a
/// limit), and the figure itself against its snapshot.
#[test]
fn snapshot_aerocapture_corridor() {
    use edla::i18n::Lang;
    use edla::sim::aerocapture::{CorridorMode, corridor};
    let sc =
        edla::sim::Scenario::from_toml(include_str!("../../scenarios/aerocapture/mars.toml"), None)
            .unwrap();
    let bracket = ((-30f64).to_radians(), (-2f64).to_radians());
    let c = corridor(&sc, 2.0e6, bracket, CorridorMode::Lift).unwrap();
    let fig = Figure::corridor(&sc, &c, bracket, Theme::new(ThemeKind::Light), Lang::En);
    let d = fig.plots[0].corridor.as_ref().expect("the apoapsis plot");
    let crossing = |pts: &[[f64; 2]]| {
        pts.windows(2).find_map(|w| {
            let (a, b) = (w[0], w[1]);
            (a[1].is_finite() && b[1].is_finite() && (a[1] - 2000.0) * (b[1] - 2000.0) <= 0.0)
                .then(|| a[0] + (2000.0 - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
        })
    };
    let up = crossing(&d.series[1].1).expect("lift up crosses the target");
    assert!((up - d.limits.1).abs() < 0.0075, "{up} vs {}", d.limits.1);
    assert_eq!(d.target, Some(2000.0));
    assert_snapshot("mars-corridor", &render(&gpu(), &fig, 4));
}
