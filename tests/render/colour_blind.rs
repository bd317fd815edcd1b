//! The figure's colours and the lessons' verdict colours stay apart for colour-blind readers:
//! each set of colours that must be told apart (the plot curves, the terms plot's six curves,
//! the phase bands, the peak markers, the lessons' good and off verdicts) is simulated for protanopia, deuteranopia and
//! tritanopia (Machado, Oliveira & Fernandes 2009, severity 1, on linear RGB) and every pair
//! stays at least 15 CIE76 ΔE apart in CIELAB (D65). Why 15: 2.3 is a just-noticeable
//! difference; thin curves on a plot need a difference seen at a glance, and Tableau's palette
//! that the figure used before scored 4.6 (orange against green under protanopia).

use edla::render::{Theme, ThemeKind};
use egui::Color32;

const MIN_DELTA_E: f64 = 15.0;

const MACHADO: [(&str, [[f64; 3]; 3]); 4] = [
    (
        "normal vision",
        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
    ),
    (
        "protanopia",
        [
            [0.152286, 1.052583, -0.204868],
            [0.114503, 0.786281, 0.099216],
            [-0.003882, -0.048116, 1.051998],
        ],
    ),
    (
        "deuteranopia",
        [
            [0.367322, 0.860646, -0.227968],
            [0.280085, 0.672501, 0.047413],
            [-0.011820, 0.042940, 0.968881],
        ],
    ),
    (
        "tritanopia",
        [
            [1.255528, -0.076749, -0.178779],
            [-0.078411, 0.930809, 0.147602],
            [0.004733, 0.691367, 0.303900],
        ],
    ),
];

fn linear(c: u8) -> f64 {
    let c = f64::from(c) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

fn lab(rgb: [f64; 3]) -> [f64; 3] {
    let [r, g, b] = rgb;
    let x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
    let y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
    let z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
    let f = |t: f64| {
        if t > 216.0 / 24389.0 {
            t.cbrt()
        } else {
            (24389.0 / 27.0 * t + 16.0) / 116.0
        }
    };
    let (fx, fy, fz) = (f(x), f(y), f(z));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

fn seen(c: Color32, m: &[[f64; 3]; 3]) -> [f64; 3] {
    let l = [linear(c.r()), linear(c.g()), linear(c.b())];
    let s: [f64; 3] =
        std::array::from_fn(|i| (0..3).map(|j| m[i][j] * l[j]).sum::<f64>().clamp(0.0, 1.0));
    lab(s)
}

/// The closest pair of `colours` under any of the simulations: (ΔE, vision, i, j).
fn closest(colours: &[Color32]) -> (f64, &'static str, usize, usize) {
    let mut worst = (f64::INFINITY, "", 0, 0);
    for (vision, m) in &MACHADO {
        for i in 0..colours.len() {
            for j in i + 1..colours.len() {
                let (a, b) = (seen(colours[i], m), seen(colours[j], m));
                let d =
                    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
                if d < worst.0 {
                    worst = (d, vision, i, j);
                }
            }
        }
    }
    worst
}

fn opaque(c: Color32) -> Color32 {
    let [r, g, b, _] = c.to_srgba_unmultiplied();
    Color32::from_rgb(r, g, b)
}

#[test]
fn the_figures_colours_survive_colour_blindness() {
    for kind in [ThemeKind::Light, ThemeKind::Dark] {
        let t = Theme::new(kind);
        let sets: [(&str, Vec<Color32>); 4] = [
            (
                "the terms plot's six curves",
                vec![
                    t.curves[0],
                    t.heating,
                    t.curves[2],
                    t.curves[1],
                    t.deceleration,
                    t.theory,
                ],
            ),
            (
                "curves and the closed form",
                t.curves.iter().copied().chain([t.theory]).collect(),
            ),
            ("phase bands", t.bands.iter().map(|&c| opaque(c)).collect()),
            ("peak markers", vec![t.heating, t.deceleration, t.current]),
        ];
        for (what, colours) in sets {
            let (d, vision, i, j) = closest(&colours);
            assert!(
                d >= MIN_DELTA_E,
                "{kind:?} {what}: colours {i} and {j} are {d:.1} ΔE apart under {vision}"
            );
        }
    }
}

#[test]
fn the_lessons_verdict_colours_survive_colour_blindness() {
    let css = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/web/lessons/lesson.css"
    ))
    .unwrap();
    let var = |name: &str| -> Color32 {
        let at = css
            .find(&format!("--{name}: #"))
            .unwrap_or_else(|| panic!("lesson.css: no --{name}"));
        let hex = &css[at + name.len() + 5..at + name.len() + 11];
        let v = u32::from_str_radix(hex, 16).unwrap();
        Color32::from_rgb((v >> 16) as u8, (v >> 8) as u8, v as u8)
    };
    let (d, vision, _, _) = closest(&[var("good"), var("off")]);
    assert!(
        d >= MIN_DELTA_E,
        "good and off are {d:.1} ΔE apart under {vision}"
    );
}

#[test]
fn the_old_palette_would_have_failed() {
    // The check can fail: Tableau's orange and green under protanopia.
    let (d, vision, _, _) = closest(&[
        Color32::from_rgb(255, 127, 14),
        Color32::from_rgb(44, 160, 44),
    ]);
    assert!(d < 6.0 && vision == "protanopia", "{d} {vision}");
}
