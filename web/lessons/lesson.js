// A lesson page's tasks: the student writes a prediction, presses Check, moves the simulator's
// sliders to the task's values (or lets the page set them) and the page compares, live, the
// prediction with what the embedded simulator flies. A task's values are those it names, with
// every other input where the simulator started (its URL state). It talks to each simulator through its
// page API (`iframe.contentWindow.edla`, web/API.md) and nothing else.
//
// Each task's state is on its element for tests and styles: data-state = unset (no
// prediction checked yet), invalid (not a number), waiting (simulator loading), move (the
// sliders are not at the task's values), good or off (compared), failed (no simulator).

const S = JSON.parse(document.getElementById('lesson-strings').textContent);
const lang = document.documentElement.lang || 'en';
const fill = (s, vars) => s.replace(/\{(\w+)\}/g, (m, k) => (k in vars ? vars[k] : m));
const fmt = (x) => new Intl.NumberFormat(lang, { maximumSignificantDigits: 4 }).format(x);
const fmtPercent = (x) => new Intl.NumberFormat(lang, { maximumFractionDigits: x < 10 ? 1 : 0 }).format(x);

// A number as a student types it: "77", "77.4", "77,4" (the Italian decimal comma), "1 200".
function parseNumber(text) {
  let s = text.trim().replace(/[\s\u00a0\u202f]/g, '');
  if (s.includes(',') && !s.includes('.')) s = s.replace(',', '.');
  else s = s.replace(/,/g, '');
  return s === '' || !/^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(s) ? NaN : Number(s);
}

// The simulators, by id: a promise of each one's API.
const sims = new Map();
for (const frame of document.querySelectorAll('iframe[data-sim]')) {
  sims.set(frame.dataset.sim, (async () => {
    for (let waited = 0; !frame.contentWindow?.edla; waited += 50) {
      if (waited > 120_000) throw new Error('no page API after 120 s');
      await new Promise((r) => setTimeout(r, 50));
    }
    return frame.contentWindow.edla.ready;
  })());
}

const near = (v, at) => (typeof at === 'string' ? v === at : Math.abs(v - at) <= Math.max(0.01 * Math.abs(at), 1e-9));
const shown = (v) => (typeof v === 'string' ? v : fmt(v));

// Where a task's answer is defined: every input at the simulator's starting value (its URL
// state, read once it runs, before a student can move anything), except those the task names.
const starts = new Map();
function conditions(simId, api, when) {
  if (!starts.has(simId)) {
    const keys = [...api.keys().inputs.map(({ key }) => key), 'model', 'planet'];
    starts.set(simId, Object.fromEntries(keys.map((key) => [key, api.get(key)])));
  }
  return { ...starts.get(simId), ...when };
}

function setup(el) {
  const task = JSON.parse(el.dataset.task);
  const input = el.querySelector('.prediction');
  const verdict = el.querySelector('.verdict');
  let prediction = null;
  let api = null;
  const show = (state, lines) => {
    el.dataset.state = state;
    verdict.textContent = '';
    for (const line of lines) {
      const span = document.createElement('span');
      if (typeof line === 'string') span.textContent = line;
      else { span.textContent = line.text; span.className = line.className; }
      verdict.append(span, ' ');
    }
  };
  const refresh = () => {
    if (prediction === null) return;
    if (!api) return show('waiting', [S.waiting]);
    const away = Object.entries(conditions(task.sim, api, task.when)).filter(([k, at]) => !near(api.get(k), at));
    if (away.length) {
      const list = away.map(([k, at]) => fill(S.inputs[k] ?? `${k} = {value}`, { value: shown(at) })).join(', ');
      return show('move', [fill(S.move_to, { list })]);
    }
    let value;
    try {
      value = api.get(task.output);
    } catch (e) {
      return show('failed', [String(e.message ?? e)]);
    }
    el.dataset.simValue = String(value);
    const off = Math.abs(prediction - value) / Math.abs(value) * 100;
    const lines = [
      fill(S.simulator_says, { value: fmt(value), unit: task.unit }),
      fill(S.off_by, {
        value: fmt(prediction), unit: task.unit, percent: fmtPercent(off),
        direction: prediction >= value ? S.above : S.below,
      }),
      { text: fill(off <= task.good ? S.good : S.not_good, { tolerance: fmt(task.good) }), className: 'grade' },
    ];
    try {
      lines.push(fill(S.theory_says, { value: fmt(api.get('theory_' + task.output)), unit: task.unit }));
    } catch { /* the closed form gives no value for this output: nothing to add */ }
    show(off <= task.good ? 'good' : 'off', lines);
  };
  const check = () => {
    const x = parseNumber(input.value);
    if (input.value.trim() === '') { prediction = null; return show('invalid', [S.no_prediction]); }
    if (!Number.isFinite(x)) { prediction = null; return show('invalid', [fill(S.not_a_number, { text: input.value })]); }
    prediction = x;
    refresh();
  };
  el.querySelector('.check').addEventListener('click', check);
  input.addEventListener('keydown', (e) => { if (e.key === 'Enter') check(); });
  el.querySelector('.set').addEventListener('click', () => {
    if (!api) return;
    for (const [k, at] of Object.entries(conditions(task.sim, api, task.when))) {
      if (!near(api.get(k), at)) api.set(k, at);
    }
    refresh();
  });
  sims.get(task.sim).then((a) => {
    api = a;
    conditions(task.sim, a, task.when);
    a.on('update', refresh);
    refresh();
  }, (e) => show('failed', [fill(S.sim_failed, { error: String(e.message ?? e) })]));
}

document.querySelectorAll('.task').forEach(setup);
