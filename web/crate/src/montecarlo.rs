//! The page's pump of the Monte Carlo and the corridor: flies their runs between frames, a slice per `setTimeout(0)`
//! task, and asks for a frame when [`BetweenFrames`] says the progress is due. Input and the
//! page's own timers are answered between two slices (a timer queues behind one slice at most;
//! a stream of `MessageChannel` messages, tried first, starved the page's timers for a second);
//! drawing, which a software rasterizer makes slow, no longer sets the pace of the runs.

use std::cell::RefCell;

use edla::app::montecarlo::{BETWEEN_FRAMES_SLICE_MS, BetweenFrames};
use wasm_bindgen::prelude::*;

use super::{WebApp, has_panicked, repaint, running_app, window};

/// The callback the slices are queued with, and the pacing state.
struct Pump {
    on_timeout: Closure<dyn FnMut()>,
    pacer: BetweenFrames,
    /// A slice is posted and not yet flown.
    posted: bool,
    /// When the last slice ended (ms, `performance.now()`).
    last_end_ms: f64,
    /// Frames drawn when the last slice ended.
    frames: u64,
    /// The longest slice so far (ms): what the runs can add to the wait of a click or a key.
    longest_ms: f64,
}

thread_local! {
    static PUMP: RefCell<Option<Pump>> = const { RefCell::new(None) };
}

fn now_ms() -> f64 {
    window().performance().map_or(0.0, |p| p.now())
}

/// Called after each frame: starts the pump when the app has a Monte Carlo under way and no
/// slice is posted.
pub fn after_frame(app: &WebApp) {
    if !app.inner.state.analysis_under_way() {
        return;
    }
    PUMP.with(|p| {
        let mut p = p.borrow_mut();
        let pump = p.get_or_insert_with(new_pump);
        if !pump.posted {
            pump.frames = app.inner.frames;
            pump.last_end_ms = now_ms();
            post(pump);
        }
    });
}

/// The longest slice the page has flown (ms; 0 before any).
pub fn longest_slice_ms() -> f64 {
    PUMP.with(|p| p.borrow().as_ref().map_or(0.0, |pump| pump.longest_ms))
}

fn new_pump() -> Pump {
    Pump {
        on_timeout: Closure::<dyn FnMut()>::new(slice),
        pacer: BetweenFrames::default(),
        posted: false,
        last_end_ms: 0.0,
        frames: 0,
        longest_ms: 0.0,
    }
}

fn post(pump: &mut Pump) {
    pump.posted = window()
        .set_timeout_with_callback_and_timeout_and_arguments_0(
            pump.on_timeout.as_ref().unchecked_ref(),
            0,
        )
        .is_ok();
}

/// One slice: flies runs for [`BETWEEN_FRAMES_SLICE_MS`], posts the next one while runs remain,
/// and asks for a frame when the progress is due or the last run is in.
fn slice() {
    let start_ms = now_ms();
    // `None`: the app is busy (a frame, a page API call) and the slice is posted again, or
    // it has panicked and the pump stops.
    let flown = running_app(|app| {
        let remain = app.inner.state.step_analysis(BETWEEN_FRAMES_SLICE_MS);
        let finished = !remain && app.inner.state.analysis_started();
        Ok((remain, finished, app.inner.frames))
    })
    .ok();
    let end_ms = now_ms();
    let draw = PUMP.with(|p| {
        let mut p = p.borrow_mut();
        let pump = p.as_mut()?;
        pump.posted = false;
        let Some((remain, finished, frames)) = flown else {
            if !has_panicked() {
                post(pump);
            }
            return Some(false);
        };
        let frame_drawn = frames != pump.frames;
        let due =
            pump.pacer
                .after_slice(frame_drawn, start_ms - pump.last_end_ms, end_ms - start_ms);
        pump.frames = frames;
        pump.last_end_ms = end_ms;
        pump.longest_ms = pump.longest_ms.max(end_ms - start_ms);
        if remain {
            post(pump);
        } else {
            pump.pacer = BetweenFrames::default();
        }
        Some(due || finished)
    });
    if draw == Some(true) {
        repaint();
    }
}
