//! `edla figures`: the lecturer's figure kit. Renders every figure the lessons use (each
//! embedded simulator's URL state, `web/lessons/lessons.toml`) and every preset's, offscreen,
//! into PNGs, so a course's slides are rebuilt by one command in CI.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;

use super::CliError;
use super::render::{ThemeArg, parse_size};
use crate::app::lessons::Manifest;
use crate::app::url::state_from_query;
use crate::i18n::Lang;
use crate::render::{Gpu, OffscreenRenderer, Theme, ThemeKind};
use crate::sim::scenario::PRESETS;

/// `edla figures`.
#[derive(Debug, Args)]
pub struct FiguresArgs {
    /// Only the lessons' figures (without it, the lessons' and every preset's).
    #[arg(long)]
    pub lessons: bool,
    /// The folder to write into (`lessons/<lesson>-<sim>.png`, `presets/<id>.png`, and
    /// `figures.json` listing each file with the URL state it shows).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Image size WIDTHxHEIGHT in pixels.
    #[arg(long, default_value = "1600x900", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Colour theme (light for printed notes and slides on white).
    #[arg(long, value_enum, default_value_t = ThemeArg::Light)]
    pub theme: ThemeArg,
    /// The language of the plots' titles and axes: en or it.
    #[arg(long, default_value = "en", value_parser = ["en", "it"])]
    pub lang: String,
}

/// The figures to draw: (file under `--out`, the app's URL state).
pub fn figure_list(lessons_only: bool) -> Result<Vec<(String, String)>, CliError> {
    let manifest = Manifest::load().map_err(CliError)?;
    let problems = manifest.check();
    if !problems.is_empty() {
        return Err(CliError(format!(
            "web/lessons/lessons.toml: {}",
            problems.join("; ")
        )));
    }
    let mut list: Vec<(String, String)> = manifest
        .figures()
        .into_iter()
        .map(|(name, q)| (format!("lessons/{name}.png"), q))
        .collect();
    if !lessons_only {
        list.extend(
            PRESETS
                .iter()
                .map(|p| (format!("presets/{}.png", p.id), format!("preset={}", p.id))),
        );
    }
    Ok(list)
}

/// Runs `edla figures`.
pub fn run(a: &FiguresArgs) -> Result<String, CliError> {
    let list = figure_list(a.lessons)?;
    let gpu = Gpu::headless().map_err(|e| CliError(e.to_string()))?;
    let mut renderer =
        OffscreenRenderer::new(&gpu, a.size.0, a.size.1, 4).map_err(|e| CliError(e.to_string()))?;
    let theme = match a.theme {
        ThemeArg::Light => ThemeKind::Light,
        ThemeArg::Dark => ThemeKind::Dark,
    };
    let t0 = Instant::now();
    let mut index = Vec::new();
    for (file, query) in &list {
        let mut st = state_from_query(query);
        st.lang = Lang::parse(&a.lang).unwrap_or_default();
        st.rebuild_figure();
        let mut figure = st.figure.clone();
        figure.theme = Theme::new(theme);
        let img = renderer
            .render(&gpu, &figure)
            .map_err(|e| CliError(format!("{file}: {e}")))?;
        let path = a.out.join(file);
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| {
                CliError(format!(
                    "--out {}: cannot create folder: {e}",
                    dir.display()
                ))
            })?;
        }
        img.save_png(&path)
            .map_err(|e| CliError(format!("--out {}: {e}", path.display())))?;
        index.push(serde_json::json!({"file": file, "query": query}));
    }
    let json = serde_json::to_string_pretty(&serde_json::json!({
        "size": [a.size.0, a.size.1],
        "theme": match theme { ThemeKind::Light => "light", ThemeKind::Dark => "dark" },
        "lang": a.lang,
        "figures": index,
    }))
    .map_err(|e| CliError(format!("figures.json: {e}")))?;
    super::write(&a.out.join("figures.json"), "--out", &json)?;
    Ok(format!(
        "wrote {} figures ({}x{} px) into {} in {:.1} s\n",
        list.len(),
        a.size.0,
        a.size.1,
        a.out.display(),
        t0.elapsed().as_secs_f64()
    ))
}
