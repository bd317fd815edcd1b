// The lessons (issue 13), in both languages: every page opens with no console error, its
// simulators start, and every task is answered through the page's own inputs: a word is
// refused, a prediction asks for the sliders to be moved, "set the simulator for me" moves
// them and the comparison appears, with the native answer (the wasm flies the same bits); a
// prediction at the simulator's value is graded good, one twice as large off; moving a slider
// away through the page API (what a student's drag does) turns the verdict back to "move",
// live. axe-core finds no serious or critical violation on any page. Screenshots are written.

import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { execFileSync } from 'node:child_process';

const AXE = readFileSync(new URL('./node_modules/axe-core/axe.min.js', import.meta.url), 'utf8');

const state = (task) => task.evaluate((el) => ({ state: el.dataset.state, text: el.querySelector('.verdict').textContent, value: el.dataset.simValue }));

async function waitState(task, want, ms = 20_000) {
  const t0 = Date.now();
  for (;;) {
    const s = await state(task);
    if (want.includes(s.state) || Date.now() - t0 > ms) return s;
    await new Promise((r) => setTimeout(r, 50));
  }
}

export async function lessonChecks({ context, base, check, out, repo }) {
  const manifest = JSON.parse(execFileSync('cargo', ['run', '-q', '--example', 'lesson_answers'], { cwd: repo, encoding: 'utf8' }));
  const lessons = Object.keys(manifest).reduce((m, k) => { const [l, t] = k.split('/'); (m[l] ??= []).push(t); return m; }, {});
  // The index: lessons/?lang=it lands on the Italian list, which links every lesson.
  for (const [query, lang] of [['?lang=it', 'it'], ['', 'en']]) {
    const page = await context.newPage();
    await page.goto(`${base}lessons/${query}`, { waitUntil: 'load' });
    await page.waitForURL(`**/lessons/${lang}/index.html`, { timeout: 10_000 }).catch(() => {});
    const links = await page.$$eval('ol.lessons a', (as) => as.map((a) => a.getAttribute('href')));
    const all = Object.keys(lessons).every((id) => links.includes(`${id}.html`));
    check(page.url().endsWith(`/lessons/${lang}/index.html`) && all && links.length === Object.keys(lessons).length,
      `lessons/${query}: the ${lang} index lists every lesson`, `${page.url()}, ${links.length} links`);
    await page.close();
  }
  for (const lang of ['en', 'it']) {
    for (const [id, tasks] of Object.entries(lessons)) {
      const page = await context.newPage();
      const errors = [];
      page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
      page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
      page.on('requestfailed', (r) => errors.push(`requestfailed: ${r.url()}`));
      await page.goto(`${base}lessons/${lang}/${id}.html`, { waitUntil: 'load' });
      const what = `lesson ${lang}/${id}`;
      check(await page.evaluate(() => document.documentElement.lang) === lang, `${what}: the page says its language`);
      const frames = page.frames().slice(1);
      await Promise.all(frames.map((f) => f.waitForFunction(() => window.__edla_ready === true, null, { timeout: 180_000 }).catch(() => {})));
      const ready = await Promise.all(frames.map((f) => f.evaluate(() => window.__edla_ready === true)));
      check(ready.length > 0 && ready.every(Boolean), `${what}: its simulators run`, `${ready.length} of them`);
      for (const t of tasks) {
        const task = page.locator(`#task-${t}`);
        const input = task.locator('.prediction');
        await input.fill('lots');
        await task.locator('.check').click();
        const refused = await waitState(task, ['invalid']);
        await input.fill('1');
        await task.locator('.check').click();
        const move = await waitState(task, ['move']);
        await task.locator('.set').click();
        const compared = await waitState(task, ['good', 'off']);
        const want = manifest[`${id}/${t}`];
        const got = Number(compared.value);
        // The prediction at the simulator's value, typed as a student in that language would.
        const typed = new Intl.NumberFormat(lang, { maximumSignificantDigits: 6, useGrouping: false }).format(got);
        await input.fill(typed);
        await input.press('Enter');
        const good = await waitState(task, ['good']);
        await input.fill(String(2 * got));
        await task.locator('.check').click();
        const off = await waitState(task, ['off']);
        // The student drags a slider away: the verdict follows, live, through edla:update.
        const spec = JSON.parse(await task.getAttribute('data-task'));
        const [simId, key] = [spec.sim, Object.keys(spec.when)[0]];
        const simFrame = (await Promise.all(frames.map(async (f) => [f, await f.frameElement().then((e) => e.getAttribute('data-sim'))]))).find(([, s]) => s === simId)[0];
        await simFrame.evaluate((k) => {
          const e = window.edla;
          const v = e.get(k);
          if (k === 'model') return e.set(k, v === 'rotating' ? 'non-rotating' : 'rotating');
          const { min, max } = e.keys().inputs.find((i) => i.key === k);
          const step = 0.1 * (max - min);
          return e.set(k, v + step <= max ? v + step : v - step);
        }, key);
        const moved = await waitState(task, ['move']);
        const ok = refused.state === 'invalid' && move.state === 'move' && ['good', 'off'].includes(compared.state)
          && Math.abs(got - want) <= 1e-9 * Math.abs(want) && good.state === 'good' && off.state === 'off' && moved.state === 'move';
        check(ok, `${what}: task ${t} answered through the page`,
          `${refused.state} → ${move.state} → ${compared.state} (simulator ${got}, native ${want}) → typed "${typed}": ${good.state}, ×2: ${off.state} → slider moved: ${moved.state}`);
      }
      await screenshot(page, join(out, `lesson-${lang}-${id}.png`));
      await page.addScriptTag({ content: AXE });
      const axe = await page.evaluate(async () => {
        const r = await window.axe.run({ exclude: [['iframe']] }, { resultTypes: ['violations'] });
        return r.violations.map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.length, help: v.help }));
      });
      const serious = axe.filter((v) => v.impact === 'serious' || v.impact === 'critical');
      check(serious.length === 0, `${what}: axe-core finds no serious or critical violation`,
        axe.length ? axe.map((v) => `${v.impact} ${v.id} ×${v.nodes}: ${v.help}`).join('; ') : 'none at all');
      check(errors.length === 0, `${what}: no console errors`, errors.join(' | '));
      await page.close();
    }
  }
}

async function screenshot(page, file) {
  await page.screenshot({ path: file, fullPage: true });
  console.log(`     screenshot: ${file}`);
}
