// Where the browser's frame time goes: opens the built bundle in headless Chromium, moves the
// flight-path slider 40 times (each a re-simulation and a redraw) and prints the median app
// frame CPU and re-simulation times; with PROFILE=1 it also records V8's sampling profile and
// prints the heaviest functions by inclusive time under the app's frame.
//
//   KEEP_NAMES=1 bash web/build.sh   # keeps the function names for PROFILE=1
//   bash web/serve.sh 8765 &
//   cd web/test && node profile.mjs '?preset=stardust&view=all&theory=1'    [PROFILE=1]
//
// A diagnosis tool, not a test: browser.mjs holds the frames to the budget.

import { chromium } from 'playwright-core';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const BASE = `http://127.0.0.1:${Number(process.env.PORT || 8765)}/`;
const query = process.argv[2] || '?preset=stardust&view=all&theory=1&plots=altitude-speed,deceleration,total-heat-flux,terms';
const PROFILE = process.env.PROFILE === '1';
const FRAMES = 40;

const dir = mkdtempSync(join(tmpdir(), 'edla-profile-'));
const context = await chromium.launchPersistentContext(dir, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader'],
  viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1,
});
try {
  const page = await context.newPage();
  await page.goto(BASE + query, { waitUntil: 'load' });
  await page.waitForFunction(() => window.__edla_ready === true, null, { timeout: 180_000 });
  const cdp = await context.newCDPSession(page);
  if (PROFILE) {
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
    await cdp.send('Profiler.start');
  }
  const frames = await page.evaluate(async (n) => {
    const api = window.__edla_api;
    const raf = () => new Promise((r) => requestAnimationFrame(r));
    const base = Number(new URLSearchParams(location.search).get('flight_path_deg') || -8);
    const out = [];
    for (let i = 0; i < n; i++) {
      const f0 = window.__edla_frames;
      api.set_input('flight_path_deg', base - 0.1 * (i + 1));
      while (window.__edla_frames <= f0) await raf();
      out.push({ frame_ms: window.__edla_frame_ms, sim_ms: JSON.parse(api.metrics()).last_update_ms });
    }
    return out;
  }, FRAMES);
  const median = (v) => { const s = [...v].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };
  console.log(`${query}: ${FRAMES} slider steps, median app frame CPU ${median(frames.map((f) => f.frame_ms)).toFixed(1)} ms ` +
    `(re-simulation + figure ${median(frames.map((f) => f.sim_ms)).toFixed(1)} ms), max ${Math.max(...frames.map((f) => f.frame_ms)).toFixed(1)} ms`);
  if (PROFILE) {
    const { profile } = await cdp.send('Profiler.stop');
    const file = join(process.env.OUT || tmpdir(), 'edla.cpuprofile');
    writeFileSync(file, JSON.stringify(profile));
    console.log(`profile (Chrome DevTools format): ${file}`);
    report(profile, 'WebApp as eframe::epi::App>::ui', FRAMES);
  }
} finally {
  await context.close();
  rmSync(dir, { recursive: true, force: true });
}

// The call tree under `root`, children merged by name, with each function's inclusive time
// per frame (ms), down to 0.05 ms.
function report(profile, root, frames) {
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const self = new Map();
  profile.samples.forEach((id, i) => self.set(id, (self.get(id) || 0) + profile.timeDeltas[i]));
  const name = (n) => n.callFrame.functionName.replace(/::h[0-9a-f]{16}$/, '').replace(/\[[0-9a-f]{16}\]/g, '');
  const incl = (n) => (self.get(n.id) || 0) + (n.children || []).reduce((a, c) => a + incl(byId.get(c)), 0);
  const skip = /Frame::show|show_dyn|scope|call_once|closure|allocate_ui|show_inside|vtable/;
  const walk = (nodes, depth) => {
    const merged = new Map();
    for (const n of nodes) {
      const e = merged.get(name(n)) || { us: 0, kids: [] };
      e.us += incl(n);
      e.kids.push(...(n.children || []).map((c) => byId.get(c)));
      merged.set(name(n), e);
    }
    for (const [k, e] of [...merged.entries()].sort((a, b) => b[1].us - a[1].us)) {
      const ms = e.us / 1000 / frames;
      if (ms < 0.05) continue;
      const shown = !skip.test(k);
      if (shown) console.log(`${' '.repeat(2 * depth)}${ms.toFixed(2)} ms  ${k.slice(0, 110)}`);
      if (depth < 12) walk(e.kids, depth + (shown ? 1 : 0));
    }
  };
  walk(profile.nodes.filter((n) => name(n).includes(root)), 0);
}
