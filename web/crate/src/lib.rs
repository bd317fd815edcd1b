//! EDLA in the browser: starts the app on `<canvas id="app">` with the page's query string as
//! its state, gives it the browser's files and address bar, and exposes small hooks for the
//! headless-browser test (`web/test/browser.mjs`).
//!
//! Exports: `start()`; the page API that `index.html` wraps as `window.edla` (`api_get`,
//! `api_set`, `api_keys`, `api_outputs`, `api_query`, and the `edla:update` event after every run; see
//! `web/API.md`); for the test harness `set_input(key, value)` (as if a slider moved),
//! `metrics()` (JSON), `digest(query)` (the trajectory digest of a scenario, to compare with
//! native) and `has_panicked()`.

#![cfg(target_arch = "wasm32")]

mod imagery;
mod montecarlo;

use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;

use edla::app::i18n::{Lang, trf};
use edla::app::inputs::Input;
use edla::app::{AppState, EdlaApp, Platform};
use wasm_bindgen::prelude::*;

thread_local! {
    static RUNNER: RefCell<Option<eframe::WebRunner>> = const { RefCell::new(None) };
    static CTX: RefCell<Option<egui::Context>> = const { RefCell::new(None) };
}

type Imports = Rc<RefCell<VecDeque<(String, Result<String, String>)>>>;

/// The browser as the app's platform.
struct WebPlatform {
    imports: Imports,
}

fn window() -> web_sys::Window {
    web_sys::window().expect("a browser window")
}

fn repaint() {
    CTX.with(|c| {
        if let Some(ctx) = &*c.borrow() {
            ctx.request_repaint();
        }
    });
}

impl Platform for WebPlatform {
    fn flies_monte_carlo_between_frames(&self) -> bool {
        true
    }

    fn save(&mut self, name: &str, bytes: &[u8], mime: &str, lang: Lang) -> String {
        let download = || -> Result<(), JsValue> {
            let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
            let opts = web_sys::BlobPropertyBag::new();
            opts.set_type(mime);
            let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &opts)?;
            let url = web_sys::Url::create_object_url_with_blob(&blob)?;
            let a: web_sys::HtmlAnchorElement = window()
                .document()
                .ok_or("no document")?
                .create_element("a")?
                .dyn_into()?;
            a.set_href(&url);
            a.set_download(name);
            a.click();
            web_sys::Url::revoke_object_url(&url)?;
            Ok(())
        };
        match download() {
            Ok(()) => trf(lang, "status.downloaded", &[("name", &name)]),
            Err(e) => trf(
                lang,
                "status.download_failed",
                &[("name", &name), ("error", &format!("{e:?}"))],
            ),
        }
    }

    fn render_png(&mut self, _st: &AppState) -> Result<Vec<u8>, String> {
        // The current view is what the canvas shows: take its pixels.
        let canvas: web_sys::HtmlCanvasElement = window()
            .document()
            .and_then(|d| d.get_element_by_id("app"))
            .and_then(|e| e.dyn_into().ok())
            .ok_or("no canvas")?;
        let url = canvas
            .to_data_url_with_type("image/png")
            .map_err(|e| format!("{e:?}"))?;
        let b64 = url
            .split_once(',')
            .map(|(_, b)| b)
            .ok_or("not a data URL")?;
        let bin = window().atob(b64).map_err(|e| format!("{e:?}"))?;
        Ok(bin.chars().map(|c| c as u8).collect())
    }

    fn set_query(&mut self, query: &str) {
        if let Ok(h) = window().history() {
            let _ = h.replace_state_with_url(&JsValue::NULL, "", Some(query));
        }
    }

    fn pick_toml(&mut self, _lang: Lang) -> Result<(), String> {
        let imports = self.imports.clone();
        let pick = || -> Result<(), JsValue> {
            let input: web_sys::HtmlInputElement = window()
                .document()
                .ok_or("no document")?
                .create_element("input")?
                .dyn_into()?;
            input.set_type("file");
            input.set_accept(".toml,text/plain");
            let el = input.clone();
            let on_change = Closure::<dyn FnMut()>::new(move || {
                if let Some(file) = el.files().and_then(|f| f.get(0)) {
                    let imports = imports.clone();
                    let name = file.name();
                    // Refused by its size before it is read: a 10 MB file is never loaded.
                    if let Err(e) = edla::app::import::size_ok(&name, file.size() as u64) {
                        imports.borrow_mut().push_back((name, Err(e)));
                        repaint();
                        return;
                    }
                    wasm_bindgen_futures::spawn_local(async move {
                        let text = match wasm_bindgen_futures::JsFuture::from(file.text()).await {
                            Ok(t) => t
                                .as_string()
                                .ok_or_else(|| format!("{name}: not text; not imported")),
                            Err(e) => Err(format!("{name}: cannot read: {e:?}; not imported")),
                        };
                        imports.borrow_mut().push_back((name, text));
                        repaint();
                    });
                }
            });
            input.set_onchange(Some(on_change.as_ref().unchecked_ref()));
            on_change.forget();
            input.click();
            Ok(())
        };
        pick().map_err(|e| format!("file picker: {e:?}"))
    }

    fn open_lessons(&mut self, lang: Lang) -> String {
        let url = format!("./lessons/{}/index.html", lang.id());
        match window().open_with_url_and_target(&url, "_blank") {
            Ok(_) => trf(lang, "status.lessons_opened", &[("url", &url)]),
            Err(e) => trf(
                lang,
                "status.lessons_failed",
                &[("url", &url), ("error", &format!("{e:?}"))],
            ),
        }
    }

    fn take_import(&mut self) -> Option<(String, Result<String, String>)> {
        self.imports.borrow_mut().pop_front()
    }

    fn accept_dropped(&mut self, name: String, file: egui::DroppedFileHandle) {
        let imports = self.imports.clone();
        // Refused by its size before its bytes are read into the page's memory.
        if let Some(Err(e)) = file
            .web_file()
            .map(|f| edla::app::import::size_ok(&name, f.size() as u64))
        {
            imports.borrow_mut().push_back((name, Err(e)));
            repaint();
            return;
        }
        wasm_bindgen_futures::spawn_local(async move {
            let text = match file.bytes_async().await {
                Ok(b) => edla::app::import::text_of(&name, b),
                Err(e) => Err(format!("{name}: cannot read: {e}; not imported")),
            };
            imports.borrow_mut().push_back((name, text));
            repaint();
        });
    }
}

/// The app, plus the page properties the test harness reads after each frame.
struct WebApp {
    inner: EdlaApp<WebPlatform>,
    pending: Vec<(Input, f64)>,
    last_update_ms: f64,
    /// The run whose `edla:update` event the page has been sent.
    runs_announced: u64,
    /// Frames drawn with a Monte Carlo part flown (some runs in, not all), for the test
    /// harness.
    mc_progress_frames: u64,
}

/// Sends the page `edla:update` with the outputs of the run now shown, once per run.
fn announce_run(app: &mut WebApp) {
    if app.runs_announced == app.inner.state.runs {
        return;
    }
    app.runs_announced = app.inner.state.runs;
    let detail = edla::app::page_api::outputs_json(&app.inner.state);
    // Sent once the frame (or the `set`) that made the run has returned, so that a listener
    // calling `edla.get` or `edla.set` finds the app free.
    wasm_bindgen_futures::spawn_local(async move {
        let init = web_sys::CustomEventInit::new();
        init.set_detail(&js_sys::JSON::parse(&detail).unwrap_or(JsValue::NULL));
        if let Ok(ev) = web_sys::CustomEvent::new_with_event_init_dict("edla:update", &init) {
            let _ = window().dispatch_event(&ev);
        }
    });
}

fn set_prop(name: &str, value: &JsValue) {
    let _ = js_sys::Reflect::set(&window(), &JsValue::from_str(name), value);
}

impl eframe::App for WebApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let t0 = window().performance().map_or(0.0, |p| p.now());
        if !self.pending.is_empty() {
            for (i, v) in self.pending.drain(..) {
                self.inner.state.set_input(i, v);
            }
            self.inner.state.resimulate(false);
            self.last_update_ms = self.inner.state.last_update_ms;
        }
        // The current planet's surface map, fetched once (the globe draws the procedural
        // surface until it is there).
        imagery::request(self.inner.state.current.world.planet.id, repaint);
        self.inner.ui(ui, frame);
        announce_run(self);
        let t1 = window().performance().map_or(0.0, |p| p.now());
        if self.inner.frames == 1 {
            set_prop("__edla_first_frame_ms", &JsValue::from_f64(t1));
            if let Some(rs) = frame.wgpu_render_state() {
                let info = rs.adapter.get_info();
                set_prop(
                    "__edla_backend",
                    &JsValue::from_str(&info.backend.to_string()),
                );
                set_prop("__edla_adapter", &JsValue::from_str(&info.name));
                // What the about box names: WebGPU or WebGL2, and the adapter.
                set_prop(
                    "__edla_graphics",
                    &JsValue::from_str(&edla::app::about::describe_graphics(&info)),
                );
            }
            set_prop("__edla_ready", &JsValue::TRUE);
        }
        set_prop(
            "__edla_frames",
            &JsValue::from_f64(self.inner.frames as f64),
        );
        set_prop("__edla_frame_ms", &JsValue::from_f64(t1 - t0));
        if self
            .inner
            .state
            .monte_carlo
            .as_ref()
            .is_some_and(|r| !r.results.is_empty() && !r.done())
        {
            self.mc_progress_frames += 1;
        }
        montecarlo::after_frame(self);
    }

    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(self)
    }
}

fn show_error(msg: &str) {
    log::error!("{msg}");
    let Some(doc) = window().document() else {
        return;
    };
    if let Some(el) = doc.get_element_by_id("error") {
        el.set_text_content(Some(msg));
        let _ = el.set_attribute("style", "display:block");
    }
    if let Some(c) = doc.get_element_by_id("app") {
        let _ = c.set_attribute("style", "display:none");
    }
}

fn probe_graphics() -> String {
    let w = window();
    let has_gpu = js_sys::Reflect::has(&w.navigator(), &"gpu".into()).unwrap_or(false);
    let has_webgl2 = w
        .document()
        .and_then(|d| d.create_element("canvas").ok())
        .and_then(|c| c.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        .and_then(|c| c.get_context("webgl2").ok().flatten())
        .is_some();
    format!("navigator.gpu present: {has_gpu}; WebGL2 available: {has_webgl2}")
}

/// Starts the app on `<canvas id="app">`; on failure the page's `#error` box says why.
#[wasm_bindgen]
pub async fn start() -> Result<(), JsValue> {
    eframe::WebLogger::init(log::LevelFilter::Warn).ok();
    let r = start_inner().await;
    if let Err(e) = &r {
        let e = e.as_string().unwrap_or_else(|| format!("{e:?}"));
        show_error(&format!(
            "EDLA could not start: {e}\n\nIt needs WebGPU or WebGL2 in the browser. {}",
            probe_graphics()
        ));
    }
    r
}

async fn start_inner() -> Result<(), JsValue> {
    let query = window().location().search().unwrap_or_default();
    let state = edla::app::url::state_from_query(&query);
    for n in &state.notices {
        log::warn!("{n}");
    }
    let canvas: web_sys::HtmlCanvasElement = window()
        .document()
        .ok_or("no document")?
        .get_element_by_id("app")
        .ok_or("no <canvas id=\"app\"> in the page")?
        .dyn_into()
        .map_err(|_| "#app is not a canvas")?;
    let options = eframe::WebOptions {
        depth_buffer: 32,
        ..Default::default()
    };
    let runner = eframe::WebRunner::new();
    RUNNER.with(|r| *r.borrow_mut() = Some(runner.clone()));
    runner
        .start(
            canvas,
            options,
            Box::new(move |cc| {
                CTX.with(|c| *c.borrow_mut() = Some(cc.egui_ctx.clone()));
                let platform = WebPlatform {
                    imports: Rc::new(RefCell::new(VecDeque::new())),
                };
                Ok(Box::new(WebApp {
                    inner: EdlaApp::new(cc, state, platform),
                    pending: Vec::new(),
                    last_update_ms: 0.0,
                    runs_announced: 0,
                    mc_progress_frames: 0,
                }))
            }),
        )
        .await
}

fn running_app<T>(f: impl FnOnce(&mut WebApp) -> Result<T, JsValue>) -> Result<T, JsValue> {
    let runner = RUNNER
        .with(|r| r.borrow().clone())
        .ok_or("EDLA has not started yet")?;
    let mut app = runner.app_mut::<WebApp>().ok_or("EDLA is not running")?;
    f(&mut app)
}

/// `edla.get(key)`: an input's value, an output's or a word (`stop_reason`, …) of the run now
/// shown; throws naming the key when there is none.
#[wasm_bindgen]
pub fn api_get(key: &str) -> Result<JsValue, JsValue> {
    running_app(
        |app| match edla::app::page_api::get(&app.inner.state, key) {
            Ok(edla::app::page_api::Value::Number(x)) => Ok(JsValue::from_f64(x)),
            Ok(edla::app::page_api::Value::Text(t)) => Ok(JsValue::from_str(&t)),
            Err(e) => Err(js_sys::Error::new(&e).into()),
        },
    )
}

/// `edla.set(key, value)`: sets an input (a number, in its unit) or `model`/`planet` (a word)
/// and re-simulates at once, so a `get` right after reads the new run; throws naming the key
/// and what it allows when the value is bad.
#[wasm_bindgen]
pub fn api_set(key: &str, value: JsValue) -> Result<(), JsValue> {
    let value = match (value.as_string(), value.as_f64()) {
        (Some(t), _) => edla::app::page_api::Value::Text(t),
        (None, Some(x)) => edla::app::page_api::Value::Number(x),
        (None, None) => {
            return Err(js_sys::Error::new(&format!(
                "{key}: the value must be a number or a word"
            ))
            .into());
        }
    };
    running_app(|app| {
        edla::app::page_api::set_value(&mut app.inner.state, key, &value)
            .map_err(|e| JsValue::from(js_sys::Error::new(&e)))?;
        app.last_update_ms = app.inner.state.last_update_ms;
        announce_run(app);
        Ok(())
    })?;
    repaint();
    Ok(())
}

/// `edla.keys()`: the inputs (with units and ranges), outputs and words the API knows (JSON).
#[wasm_bindgen]
pub fn api_keys() -> String {
    edla::app::page_api::keys_json()
}

/// `edla.outputs()`: every input and output of the run now shown (JSON; `null` where none).
#[wasm_bindgen]
pub fn api_outputs() -> Result<String, JsValue> {
    running_app(|app| Ok(edla::app::page_api::outputs_json(&app.inner.state)))
}

/// `edla.query()`: the run now shown as its address's query (`preset=fire-ii&flight_path_deg=
/// -30&…`, what the address bar will read once it settles), for a host that flies it again
/// (the notebook widget reads the run back natively).
#[wasm_bindgen]
pub fn api_query() -> Result<String, JsValue> {
    running_app(|app| {
        Ok(edla::app::url::query_of(&app.inner.state)
            .trim_start_matches('?')
            .to_string())
    })
}

/// Sets an input as if its slider moved (key as in the URL, e.g. `flight_path_deg`); the app
/// re-simulates and redraws on the next frame.
#[wasm_bindgen]
pub fn set_input(key: &str, value: f64) -> Result<(), JsValue> {
    let input = Input::by_key(key).ok_or_else(|| format!("unknown input {key:?}"))?;
    input
        .spec()
        .check(value)
        .map_err(|e| JsValue::from_str(&e))?;
    let runner = RUNNER.with(|r| r.borrow().clone()).ok_or("not started")?;
    runner
        .app_mut::<WebApp>()
        .ok_or("app not running")?
        .pending
        .push((input, value));
    repaint();
    Ok(())
}

/// `{"frames": …, "last_update_ms": …, "frame_cpu_ms": …, "peak_g": …, "mc_done": …,
/// "mc_total": …, "mc_slice_max_ms": …, "mc_progress_frames": …, "corridor": "none" | "search"
/// | "sweep" | "done" | "failed", "corridor_done": …, "corridor_total": …, "planet": …, "imagery":
/// "pending" | "ready" | "failed" | "none", "eye": [x, y, z]}`: counters for the test harness
/// (`mc_done`, `mc_total`: the Monte Carlo's runs flown and to fly, the open loop's included;
/// `mc_slice_max_ms`: the longest slice of Monte Carlo runs flown between frames;
/// `mc_progress_frames`: frames drawn with a Monte Carlo part flown; `eye`: the globe camera's
/// eye, planet radii from the centre).
#[wasm_bindgen]
pub fn metrics() -> Result<String, JsValue> {
    let runner = RUNNER.with(|r| r.borrow().clone()).ok_or("not started")?;
    let app = runner.app_mut::<WebApp>().ok_or("app not running")?;
    let (mc_done, mc_total) = app
        .inner
        .state
        .monte_carlo
        .as_ref()
        .map_or((0, 0), edla::app::montecarlo::McRun::progress);
    let (corridor_stage, corridor_done, corridor_total) =
        app.inner
            .state
            .corridor
            .as_ref()
            .map_or(("none", 0, 0), |r| {
                let (n, total, stage) = r.progress();
                (
                    if r.done() && stage == "sweep" {
                        "done"
                    } else {
                        stage
                    },
                    n,
                    total,
                )
            });
    let planet = app.inner.state.current.world.planet.id;
    let map = match imagery::state(planet) {
        Some(imagery::Load::Pending) => "pending",
        Some(imagery::Load::Ready) => "ready",
        Some(imagery::Load::Failed) => "failed",
        None => "none",
    };
    let eye = app.inner.state.figure.camera.eye();
    Ok(format!(
        "{{\"frames\":{},\"last_update_ms\":{},\"frame_cpu_ms\":{},\"peak_g\":{},\"mc_done\":{},\"mc_total\":{},\"mc_slice_max_ms\":{},\"mc_progress_frames\":{},\"corridor\":\"{corridor_stage}\",\"corridor_done\":{corridor_done},\"corridor_total\":{corridor_total},\"planet\":\"{planet}\",\"imagery\":\"{map}\",\"eye\":[{},{},{}]}}",
        app.inner.frames,
        app.last_update_ms,
        app.inner.frame_cpu_ms,
        app.inner.state.current.summary.peak_deceleration.value,
        mc_done,
        mc_total,
        montecarlo::longest_slice_ms(),
        app.mc_progress_frames,
        eye.x,
        eye.y,
        eye.z
    ))
}

/// The app's status line (an import's or an export's result) and, on a second line, the
/// current run's notice (stopped at the app's step limit), for the browser test.
#[wasm_bindgen]
pub fn status() -> Result<String, JsValue> {
    let runner = RUNNER.with(|r| r.borrow().clone()).ok_or("not started")?;
    let app = runner.app_mut::<WebApp>().ok_or("app not running")?;
    Ok(format!(
        "{}\n{}",
        app.inner.ui_state.status,
        app.inner.state.run_notice.as_deref().unwrap_or("")
    ))
}

/// The trajectory digest of the scenario a query string describes (compare with
/// `edla simulate --json`'s `digest`).
#[wasm_bindgen]
pub fn digest(query: &str) -> String {
    edla::app::url::state_from_query(query).current.digest()
}

/// Whether the app panicked.
#[wasm_bindgen]
pub fn has_panicked() -> bool {
    RUNNER.with(|r| r.borrow().as_ref().is_some_and(|r| r.has_panicked()))
}
