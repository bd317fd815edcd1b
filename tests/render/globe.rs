//! The planets' surface maps on the globe: known places land on their colours, every planet's
//! globe (snapshots), and the closer views that show a trajectory over its ground.

use crate::common::globe::{colour_below, gpu};
use crate::common::snapshot::assert_snapshot;
use edla::render::camera::OrbitCamera;
use edla::render::{Figure, OffscreenRenderer, Theme, ThemeKind, View};
use edla::sim::{Scenario, preset};

const W: u32 = 480;
const H: u32 = 360;

/// Looking straight down at a place puts it at the image centre (the camera's construction,
/// checked by `tests/render.rs`): its colour there is the map's, lit.
#[test]
fn the_sahara_is_sand_and_the_pacific_blue_where_they_project() {
    let g = gpu();
    // Places clear of the 30° grid lines, lit by the head light from the camera.
    let sahara = colour_below(&g, "earth", [0.2, 0.4, 0.8], (23.0, 12.0), (W, H), 7);
    let pacific = colour_below(&g, "earth", [0.2, 0.4, 0.8], (-10.0, -165.0), (W, H), 7);
    // Sand: red above green above blue, bright (the map there is about (200, 160, 110)). The
    // Blue Marble's deep ocean is a dark navy, about (5, 15, 43): blue clearly above red and
    // green, lit and glinting a little.
    let [r, gr, b] = sahara;
    assert!(
        r > gr && gr > b && r - b > 50.0 && r > 140.0,
        "the Sahara (23° N, 12° E) is not sand-coloured: {sahara:?}"
    );
    let [r, gr, b] = pacific;
    assert!(
        b > r + 20.0 && b > gr + 15.0,
        "the Pacific (10° S, 165° W) is not blue: {pacific:?}"
    );
    // Mars' Olympus Mons against the dark Syrtis Major: the map's own contrast, placed.
    let olympus = colour_below(&g, "mars", [0.7, 0.4, 0.3], (18.65, -133.8), (W, H), 5);
    let syrtis = colour_below(&g, "mars", [0.7, 0.4, 0.3], (8.4, 69.5), (W, H), 5);
    let lum = |c: [f32; 3]| 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    assert!(
        lum(syrtis) + 20.0 < lum(olympus),
        "Syrtis Major ({syrtis:?}) is not darker than Olympus Mons ({olympus:?})"
    );
}

/// Each planet's globe with its trajectory, from above the entry point.
#[test]
fn snapshot_each_planets_globe() {
    let g = gpu();
    let venus = Scenario::from_toml(
        r#"
name = "Pioneer Venus large probe (snapshot)"
planet = "venus"
model = "rotating"
[start]
altitude_km = 200.0
speed_km_s = 11.5
flight_path_deg = -32.0
heading_deg = 90.0
latitude_deg = 4.4
longitude_deg = -55.0
[vehicle]
mass_kg = 316.0
diameter_m = 1.42
drag_coefficient = 1.0
nose_radius_m = 0.36
[stop]
speed_km_s = 0.5
"#,
        None,
    )
    .unwrap();
    let runs = [
        ("earth", preset("apollo").unwrap().scenario()),
        ("mars", preset("msl").unwrap().scenario()),
        ("venus", venus),
        ("titan", preset("huygens").unwrap().scenario()),
        ("moon", preset("apollo-lm").unwrap().scenario()),
        ("jupiter", preset("galileo").unwrap().scenario()),
    ];
    for (planet, sc) in runs {
        let traj = sc.run();
        assert_eq!(traj.world.planet.id, planet);
        let mut fig = Figure::new(&traj, &[], None, View::Globe, Theme::new(ThemeKind::Light));
        let start = &traj.samples[0];
        fig.camera = OrbitCamera {
            yaw_rad: start.lon_rad as f32,
            pitch_rad: start.lat_rad as f32,
            ..OrbitCamera::default()
        };
        fig.auto_framed = false;
        let mut r = OffscreenRenderer::new(&g, W, H, 4).unwrap();
        assert_snapshot(&format!("globe-{planet}"), &r.render(&g, &fig).unwrap());
    }
}

/// A zoomed Earth trajectory coloured by its heat flux, with the colour bar, drop lines and an
/// exaggeration of its own: what a student looks at to see where the heating peaks.
#[test]
fn snapshot_zoomed_earth_trajectory_coloured_by_heat_flux() {
    use edla::render::FigureOptions;
    use edla::render::path_colour::PathQuantity;
    let g = gpu();
    let traj = preset("apollo").unwrap().scenario().run();
    let options = FigureOptions {
        colour_by: PathQuantity::HeatFlux,
        exaggeration: Some(10.0),
        ..Default::default()
    };
    let fig = Figure::with_options(
        &traj,
        &[],
        Some(300.0),
        View::Globe,
        Theme::new(ThemeKind::Light),
        &options,
    );
    let (label, lo, hi) = fig.scene.colour_bar.clone().expect("a colour bar");
    assert_eq!(label, "total heat flux (W/cm²)");
    // The bar spans the run: from nothing to the summary's total peak (within the
    // interpolation between step samples).
    let peak = traj.summary.peak_total_heat_flux.value / 1e4;
    assert!(
        lo < 1.0 && (hi as f64 - peak).abs() < 0.02 * peak,
        "{lo}..{hi} vs peak {peak}"
    );
    assert_eq!(fig.scene.altitude_exaggeration, 10.0);
    let mut r = OffscreenRenderer::new(&g, W, H, 4).unwrap();
    assert_snapshot("globe-earth-heat-flux", &r.render(&g, &fig).unwrap());
}

/// The follow camera, 0.1 planet radii behind FIRE II over the Bahamas: close enough that the
/// 1:50m coastlines (not the 1:110m ones of the far views) are drawn, so Cuba, Andros and the
/// Exumas keep their shape.
#[test]
fn snapshot_follow_camera_over_the_bahamas() {
    use edla::render::FigureOptions;
    use edla::render::camera_control::CameraPreset;
    let g = gpu();
    let traj = preset("fire-ii").unwrap().scenario().run();
    let options = FigureOptions {
        camera: CameraPreset::Follow,
        ..Default::default()
    };
    let fig = Figure::with_options(
        &traj,
        &[],
        Some(traj.summary.final_sample.t_s),
        View::Globe,
        Theme::new(ThemeKind::Light),
        &options,
    );
    assert!(
        fig.camera.eye().length() < 1.2,
        "a close view: {:?}",
        fig.camera
    );
    let mut r = OffscreenRenderer::new(&g, 640, 400, 4).unwrap();
    assert_snapshot("globe-earth-follow", &r.render(&g, &fig).unwrap());
}

/// The limb is one scale height thick, exaggerated like the trajectory: its outer radius is
/// 1 + k·H/R (Earth's exponential H = 7.2 km over R = 6378.137 km), and an airless body has
/// none.
#[test]
fn the_atmosphere_limb_is_one_exaggerated_scale_height() {
    use edla::render::scene::GlobeScene;
    let earth = preset("fire-ii").unwrap().scenario().run();
    let scene = GlobeScene::with_exaggeration(&earth, None, Some(5.0), edla::i18n::Lang::En);
    let (rho, h_km) = scene.atmosphere.expect("Earth has an atmosphere");
    assert!((rho - (1.0 + 5.0 * 7.2 / 6378.137)).abs() < 1e-6, "{rho}");
    assert!((h_km - 7.2).abs() < 1e-6);
    let moon = preset("apollo-lm").unwrap().scenario().run();
    assert_eq!(GlobeScene::new(&moon, None).atmosphere, None);
}
