// Hostile files dropped on the page (issue 12): each is refused, or bounded, with a message
// in the app's status line, and the page keeps answering: frames go on while the file is read,
// and a slider re-simulates after it. The files are made inside the page (a 10 MB string is
// not sent over the DevTools protocol).

import { readFileSync } from 'node:fs';
import { join } from 'node:path';

/// A drop of `make()`'s content as the file `name` on the canvas; resolves with the status
/// line once it names the file, how long that took and the longest gap between two frames.
async function drop(page, name, make) {
  return page.evaluate(async ([name, make]) => {
    const content = new Function(`return (${make});`)();
    const dt = new DataTransfer();
    dt.items.add(new File([content], name, { type: 'text/plain' }));
    let maxGap = 0;
    let last = performance.now();
    let stop = false;
    const tick = () => {
      const now = performance.now();
      maxGap = Math.max(maxGap, now - last);
      last = now;
      if (!stop) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
    const t0 = performance.now();
    const canvas = document.getElementById('app');
    canvas.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
    while (!window.__edla_api.status().includes(name) && performance.now() - t0 < 30_000) {
      await new Promise((r) => setTimeout(r, 10));
    }
    const ms = performance.now() - t0;
    const memory = window.__edla_wasm.memory.buffer.byteLength;
    // Two more frames, so a frame that held the page is counted.
    for (let i = 0; i < 2; i++) await new Promise((r) => requestAnimationFrame(() => r()));
    stop = true;
    return { status: window.__edla_api.status(), ms, maxGap, memory };
  }, [name, make]);
}

/// The hostile cases: each file's content (a JS expression), and what the status must say.
function cases(repo) {
  const fire = readFileSync(join(repo, 'scenarios', 'fire-ii.toml'), 'utf8');
  // RK4 at 1 µs for 1000 s: 10⁹ steps, of which the app flies its 100 000.
  const slow = fire
    .replace('[stop]', '[integrator]\nmethod = "rk4"\nstep_s = 1e-6\n[stop]\nmax_steps = 100000000\ntime_s = 1000.0')
    .replace('altitude_km = 10.0', '');
  return [
    ['ten-mb.toml', `${JSON.stringify(fire)} + '#'.repeat(10 << 20)`, /ten-mb\.toml: scenario: \d+ bytes is too large for a scenario file: allowed \[0, 1048576\]/],
    ['million-rows.toml', `${JSON.stringify(fire)} + '\\n[x]\\nrows = [' + Array.from({ length: 1e6 }, (_, i) => '[' + i + '.0, 1.3]').join(',') + ']'`, /million-rows\.toml: scenario: \d+ bytes is too large/],
    ['deep-array.toml', `'x = ' + '['.repeat(100000) + ']'.repeat(100000)`, /deep-array\.toml: scenario: not valid TOML: .*recursion/],
    ['deep-tables.toml', `'x = ' + '{ y = '.repeat(50000) + '1' + ' }'.repeat(50000)`, /deep-tables\.toml: scenario: not valid TOML: .*recursion/],
    ['binary.toml', 'new Uint8Array([0x89, 0x50, 0x4e, 0x47, 0xff, 0xfe, 0x00])', /binary\.toml: scenario: not UTF-8 text/],
    ['slow.toml', JSON.stringify(slow), /imported slow\.toml\nstopped at the app's limit of 100000 steps/],
  ];
}

/// Drops every hostile case on a FIRE II page and checks the message and the page's answers.
export async function hostileImports({ context, open, check, redraw, repo, f1 }) {
  const { page, errors } = await open(context, '?preset=fire-ii&view=all');
  const memory0 = await page.evaluate(() => window.__edla_wasm.memory.buffer.byteLength);
  let angle = -14.0;
  for (const [name, make, want] of cases(repo)) {
    const r = await drop(page, name, make);
    const line = r.status.replace(/\n$/, '').replace(/\n/g, ' | ');
    // The wasm memory only grows: its growth bounds what the file and its run took.
    const grew = (r.memory - memory0) / 1e6;
    check(want.test(r.status) && grew < 20, `hostile file ${name}: refused or bounded with a message`,
      `"${line.slice(0, 160)}" after ${f1(r.ms)} ms; wasm memory ${f1(r.memory / 1e6)} MB (+${f1(grew)} MB)`);
    angle -= 0.1;
    const after = await redraw(page, 'flight_path_deg', angle);
    // SwiftShader draws a 1280×800 frame of this page in ~0.5 s here, and the message shows
    // on the third frame after the drop (read, queued, shown). A frame may also hold the page
    // for one run: the slow file's 100 000 steps (~0.45 s in wasm); a refused file is refused
    // by its size or before it is parsed.
    check(r.maxGap < 2000 && after.peak_g > 0, `hostile file ${name}: the page keeps answering`,
      `longest frame gap ${f1(r.maxGap)} ms; a slider re-simulated after it in ${f1(after.e2e_ms)} ms`);
  }
  check(errors.length === 0, 'hostile files: no console errors', errors.join(' | '));
  await page.close();
}
