//! The query string as the app's state: `?preset=ID&speed_km_s=…&flight_path_deg=…&view=…
//! &embed=1&theme=light`. Parsing reports every invalid or unknown parameter and ignores it;
//! the app writes the state back so the address is a share link.

use super::i18n::{tr, trf};
use super::inputs::{INPUTS, Input};
use super::state::AppState;
use crate::render::camera_control::CameraPreset;
use crate::render::path_colour::PathQuantity;
use crate::render::plots::PlotKind;
use crate::render::{ThemeKind, View};
use crate::sim::planet::PLANETS;
use crate::sim::scenario::{PRESETS, preset};
use crate::sim::world::PlanetModel;

/// Keys other than the inputs.
const OTHER_KEYS: [&str; 25] = [
    "preset",
    "lang",
    "controls",
    "planet",
    "model",
    "view",
    "theme",
    "embed",
    "models",
    "glide",
    "t",
    "plots",
    "theory",
    "time",
    "mc",
    "mc_open_loop",
    "corridor",
    "corridor_bracket",
    "corridor_beta",
    "solve",
    "camera",
    "colour",
    "exaggeration",
    "guidance",
    "target",
];

/// Splits `a=1&b=2` (a leading `?` is allowed) into decoded pairs.
pub fn pairs(query: &str) -> Vec<(String, String)> {
    query
        .trim_start_matches('?')
        .split('&')
        .filter(|p| !p.is_empty())
        .map(|p| {
            let (k, v) = p.split_once('=').unwrap_or((p, ""));
            (decode(k), decode(v))
        })
        .collect()
}

fn decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        match b[i] {
            b'+' => out.push(b' '),
            b'%' if i + 2 < b.len() => {
                match u8::from_str_radix(std::str::from_utf8(&b[i + 1..i + 3]).unwrap_or("zz"), 16)
                {
                    Ok(v) => {
                        out.push(v);
                        i += 2;
                    }
                    Err(_) => out.push(b'%'),
                }
            }
            c => out.push(c),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// The state a query string describes, with a message for every parameter it ignored.
pub fn state_from_query(query: &str) -> AppState {
    let kv = pairs(query);
    let mut notices = Vec::new();
    // The notices are written in the link's language, wherever `lang=` stands in it.
    let lang = kv
        .iter()
        .rev()
        .find(|(k, _)| k == "lang")
        .and_then(|(_, v)| super::i18n::Lang::parse(v))
        .unwrap_or_default();
    let allowed = |list: &str| trf(lang, "notice.allowed", &[("list", &list)]);
    let preset_id = kv
        .iter()
        .find(|(k, _)| k == "preset")
        .map(|(_, v)| v.clone());
    let mut s = match preset_id.as_deref() {
        Some(id) if preset(id).is_some() => AppState::new(id),
        Some(id) => {
            notices.push(trf(
                lang,
                "notice.unknown_preset",
                &[
                    ("value", &format!("{id:?}")),
                    ("list", &PRESETS.map(|p| p.id).join(", ")),
                ],
            ));
            AppState::new("")
        }
        None => AppState::new(""),
    };
    let mut time = None;
    let mut monte_carlo = None;
    let mut corridor: Option<super::corridor::CorridorRequest> = None;
    let mut solve: Option<super::solve::SolveRequest> = None;
    for (k, v) in &kv {
        let bad = |what: &str| {
            trf(
                lang,
                "notice.ignored",
                &[("key", k), ("value", &format!("{v:?}")), ("what", &what)],
            )
        };
        match k.as_str() {
            "preset" => {}
            "planet" => match PLANETS.iter().find(|p| p.id == v) {
                Some(p) => s.planet = p.id.to_string(),
                None => notices.push(bad(&allowed(&PLANETS.map(|p| p.id).join(", ")))),
            },
            "model" => match PlanetModel::by_id(v) {
                Some(m) => s.model = m,
                None => notices.push(bad(&allowed("rotating, non-rotating, flat"))),
            },
            "view" => match View::parse(v) {
                Some(view) => s.view = view,
                None => notices.push(bad(&allowed("globe, plots, all"))),
            },
            "lang" => match super::i18n::Lang::parse(v) {
                Some(l) => s.lang = l,
                None => notices.push(bad(&allowed(
                    &super::i18n::Lang::ALL.map(|l| l.id()).join(", "),
                ))),
            },
            "theme" => match v.as_str() {
                "light" => s.theme = ThemeKind::Light,
                "dark" => s.theme = ThemeKind::Dark,
                _ => notices.push(bad(&allowed("light, dark"))),
            },
            "colour" => match PathQuantity::parse(v) {
                Ok(q) => s.colour_by = q,
                Err(_) => {
                    notices.push(bad(&allowed(&PathQuantity::ALL.map(|q| q.id()).join(", "))))
                }
            },
            "exaggeration" => match v.parse::<f32>() {
                Ok(k) if (1.0..=1000.0).contains(&k) => s.exaggeration = Some(k),
                _ => notices.push(bad(tr(lang, "notice.factor"))),
            },
            "camera" => match CameraPreset::parse(v) {
                Ok(c) => s.camera_preset = c,
                Err(_) => {
                    notices.push(bad(&allowed(&CameraPreset::ALL.map(|c| c.id()).join(", "))))
                }
            },
            "time" => match v.as_str() {
                "log" => s.log_time = Some(true),
                "linear" => s.log_time = Some(false),
                _ => notices.push(bad(&allowed("log, linear"))),
            },
            "mc" => match v.parse::<usize>() {
                Ok(n) if (10..=super::montecarlo::MAX_APP_RUNS).contains(&n) => {
                    monte_carlo = Some(n)
                }
                _ => notices.push(bad(&trf(
                    lang,
                    "notice.runs",
                    &[("max", &super::montecarlo::MAX_APP_RUNS)],
                ))),
            },
            "corridor" => match v.parse::<f64>() {
                Ok(km) if km.is_finite() => {
                    corridor.get_or_insert(s.corridor_request).apoapsis_km = km;
                }
                _ => notices.push(bad(tr(lang, "notice.not_a_number"))),
            },
            "corridor_bracket" => match parse_pair(v) {
                Some(b) => corridor.get_or_insert(s.corridor_request).bracket_deg = b,
                None => notices.push(bad(tr(lang, "notice.corridor_bracket"))),
            },
            "solve" => match super::solve::SolveRequest::parse(v, lang) {
                Ok(r) => solve = Some(r),
                Err(e) => notices.push(e),
            },
            "corridor_beta" => match v.parse::<f64>() {
                Ok(r) if r.is_finite() => {
                    corridor.get_or_insert(s.corridor_request).beta_ratio = r;
                }
                _ => notices.push(bad(tr(lang, "notice.not_a_number"))),
            },
            "mc_open_loop" => match v.as_str() {
                _ if !s.has_entry_guidance() => {
                    notices.push(tr(lang, "notice.no_open_loop").to_string())
                }
                "1" | "true" => s.monte_carlo_open_loop = true,
                "0" | "false" => s.monte_carlo_open_loop = false,
                _ => notices.push(bad(&allowed("0, 1"))),
            },
            "plots" => match PlotKind::parse_list(v) {
                Ok(p) => s.plots = p,
                Err(e) => notices.push(trf(lang, "notice.plots", &[("error", &e)])),
            },
            "controls" => match v.as_str() {
                "1" | "true" => s.controls = Some(true),
                "0" | "false" => s.controls = Some(false),
                _ => notices.push(bad(&allowed("0, 1"))),
            },
            "target" => match parse_target(v) {
                _ if !s.has_target() => notices.push(tr(lang, "notice.no_target").to_string()),
                Ok(t) => s.target_deg = Some(t),
                Err(e) => notices.push(trf(lang, "notice.refused", &[("error", &e)])),
            },
            "guidance" if !s.has_entry_guidance() => {
                notices.push(tr(lang, "notice.no_guidance").to_string());
            }
            "embed" | "models" | "glide" | "theory" | "guidance" => match v.as_str() {
                "1" | "true" => set_flag(&mut s, k, true),
                "0" | "false" => set_flag(&mut s, k, false),
                _ => notices.push(bad(&allowed("0, 1"))),
            },
            "t" => match v.parse::<f64>() {
                Ok(t) if t.is_finite() && t >= 0.0 => time = Some(t),
                _ => notices.push(bad(tr(lang, "notice.time"))),
            },
            key => match Input::by_key(key) {
                Some(i) if !i.applies(&s.scenario) => notices.push(trf(
                    lang,
                    if i == Input::EngineThrust {
                        "notice.no_engine"
                    } else {
                        "notice.no_parachute"
                    },
                    &[("key", &key)],
                )),
                Some(i) => match v
                    .parse::<f64>()
                    .map_err(|_| bad(tr(lang, "notice.not_a_number")))
                    .and_then(|x| {
                        i.spec()
                            .check_in(x, lang)
                            .map_err(|e| trf(lang, "notice.refused", &[("error", &e)]))
                    }) {
                    Ok(x) => s.set_input(i, x),
                    Err(e) => notices.push(e),
                },
                None => notices.push(trf(
                    lang,
                    "notice.unknown_key",
                    &[
                        ("key", &key),
                        (
                            "list",
                            &format!(
                                "{}, {}",
                                OTHER_KEYS.join(", "),
                                INPUTS.map(|i| i.key).join(", ")
                            ),
                        ),
                    ],
                )),
            },
        }
    }
    s.resimulate(false);
    if let Some(e) = &s.error {
        notices.push(trf(lang, "notice.invalid", &[("error", e)]));
    }
    if let Some(n) = monte_carlo {
        // Started here, flown a slice per frame by the app.
        s.monte_carlo_runs = n;
        s.start_monte_carlo(n);
    }
    if let Some(req) = corridor {
        // Started here (a request out of range is refused on the panel, with its range).
        if let Err(e) = req.check(lang) {
            notices.push(trf(lang, "notice.refused", &[("error", &e)]));
        } else if !s.corridor_applies() {
            notices.push(tr(lang, "notice.corridor_flat").to_string());
        } else {
            s.start_corridor(req);
        }
    }
    if let Some(req) = solve {
        // Started here, flown a step per frame as the corridor.
        s.solve_request = req;
        if let Err(e) = s.start_solve(req) {
            notices.push(trf(lang, "notice.refused", &[("error", &e)]));
        }
    }
    if let Some(t) = time {
        s.set_time(t);
    }
    s.notices = notices.iter().map(|n| one_line_notice(n)).collect();
    s
}

/// The longest notice shown (characters): a parameter's echoed value is cut there.
const NOTICE_MAX_CHARS: usize = 400;

/// A notice as the page shows it: one line ([`crate::words::one_line`]) of at most
/// [`NOTICE_MAX_CHARS`] characters.
fn one_line_notice(n: &str) -> String {
    let line = crate::words::one_line(n);
    match line.char_indices().nth(NOTICE_MAX_CHARS) {
        Some((cut, _)) => format!("{}…", &line[..cut]),
        None => line,
    }
}

/// `target=LAT,LON` (degrees): each checked against its key's range in the parameter table.
fn parse_target(v: &str) -> Result<(f64, f64), String> {
    use crate::sim::params as P;
    let (lat, lon) = v
        .split_once(',')
        .ok_or_else(|| format!("target: {v:?} is not LAT,LON in degrees"))?;
    let num = |p: &crate::sim::params::Param, x: &str| -> Result<f64, String> {
        let x: f64 = x
            .trim()
            .parse()
            .map_err(|_| format!("{}: {x:?} is not a number", p.key))?;
        p.check(x).map_err(|e| e.to_string())
    };
    Ok((
        num(&P::TARGET_LATITUDE, lat)?,
        num(&P::TARGET_LONGITUDE, lon)?,
    ))
}

fn set_flag(s: &mut AppState, key: &str, on: bool) {
    match key {
        "embed" => s.embed = on,
        "theory" => s.theory = on,
        "glide" => s.show_glide = on,
        "guidance" => s.guidance = on,
        _ => s.show_models = on,
    }
}

/// The query string of a state: the preset and whatever differs from it.
pub fn query_of(s: &AppState) -> String {
    let mut parts = vec![format!("preset={}", s.preset_id)];
    let base = s.preset_inputs();
    for i in Input::ALL {
        let v = s.input(i);
        if (v - base[i as usize]).abs() > 1e-6 * v.abs().max(1e-9) {
            parts.push(format!("{}={}", i.spec().key, trim(v)));
        }
    }
    if s.planet != s.preset_planet() {
        parts.push(format!("planet={}", s.planet));
    }
    if s.model != s.preset_model() {
        parts.push(format!("model={}", s.model.id()));
    }
    match s.view {
        View::All => {}
        View::Globe => parts.push("view=globe".into()),
        View::Plots => parts.push("view=plots".into()),
    }
    if s.theme == ThemeKind::Dark {
        parts.push("theme=dark".into());
    }
    if s.lang != super::i18n::Lang::En {
        parts.push(format!("lang={}", s.lang.id()));
    }
    if s.colour_by != PathQuantity::Plain {
        parts.push(format!("colour={}", s.colour_by.id()));
    }
    if let Some(k) = s.exaggeration {
        parts.push(format!("exaggeration={}", trim(f64::from(k))));
    }
    if s.camera_preset != CameraPreset::Side {
        parts.push(format!("camera={}", s.camera_preset.id()));
    }
    if s.embed {
        parts.push("embed=1".into());
    }
    if let Some(c) = s.controls {
        parts.push(format!("controls={}", u8::from(c)));
    }
    if !s.show_models {
        parts.push("models=0".into());
    }
    if !s.plots.is_empty() {
        parts.push(format!(
            "plots={}",
            s.plots.iter().map(|k| k.id()).collect::<Vec<_>>().join(",")
        ));
    }
    if !s.theory {
        parts.push("theory=0".into());
    }
    if let Some(log) = s.log_time {
        parts.push(format!("time={}", if log { "log" } else { "linear" }));
    }
    if s.show_glide {
        parts.push("glide=1".into());
    }
    if !s.guidance && s.has_entry_guidance() {
        parts.push("guidance=0".into());
    }
    if let Some((lat, lon)) = s.target_deg {
        parts.push(format!("target={},{}", trim(lat), trim(lon)));
    }
    if let Some(r) = &s.corridor {
        let d = super::corridor::CorridorRequest::default();
        parts.push(format!("corridor={}", trim(r.request.apoapsis_km)));
        if r.request.bracket_deg != d.bracket_deg {
            let (a, b) = r.request.bracket_deg;
            parts.push(format!("corridor_bracket={},{}", trim(a), trim(b)));
        }
        if matches!(
            r.mode,
            crate::sim::aerocapture::CorridorMode::DragModulation { .. }
        ) {
            parts.push(format!("corridor_beta={}", trim(r.request.beta_ratio)));
        }
    }
    if let Some(r) = &s.solve {
        parts.push(format!("solve={}", r.request.query_value()));
    }
    if let Some(r) = &s.monte_carlo {
        parts.push(format!("mc={}", r.mc.dispersions.runs));
        if r.open_loop.is_some() {
            parts.push("mc_open_loop=1".into());
        }
    }
    format!("?{}", parts.join("&"))
}

/// A number with at most 6 significant decimals and no trailing zeros.
fn trim(v: f64) -> String {
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

/// `A,B` as two finite numbers.
fn parse_pair(v: &str) -> Option<(f64, f64)> {
    let (a, b) = v.split_once(',')?;
    let (a, b) = (a.trim().parse::<f64>().ok()?, b.trim().parse::<f64>().ok()?);
    (a.is_finite() && b.is_finite()).then_some((a, b))
}
