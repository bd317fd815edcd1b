// Builds the lesson pages into web/dist/lessons/: one page per lesson and language
// (`<lang>/<id>.html`), an index per language, and the shared lesson.js, lesson.css and
// KaTeX's stylesheet and fonts. The equations are typeset here, at build time, by KaTeX (HTML
// for the eye, MathML for screen readers), so a page loads nothing from outside the folder.
//
// Inputs: lessons.toml (the pages' structure, shared with `edla figures --lessons`) and
// ../../i18n/lessons/<lang>.toml (the words). A string missing from a language falls back to English;
// one missing from English, an unknown block, or TeX that does not parse stops the build.
//
// Usage: node build.mjs [OUT]   (OUT defaults to ../dist/lessons)

import { readFileSync, writeFileSync, mkdirSync, copyFileSync, readdirSync, rmSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import katex from 'katex';
import { parse } from 'smol-toml';

const HERE = dirname(fileURLToPath(import.meta.url));
const OUT = process.argv[2] ?? join(HERE, '..', 'dist', 'lessons');
const LANGS = ['en', 'it'];
const LANG_NAMES = { en: 'English', it: 'Italiano' };

const manifest = parse(readFileSync(join(HERE, 'lessons.toml'), 'utf8'));
const tables = Object.fromEntries(
  LANGS.map((l) => [l, parse(readFileSync(join(HERE, '..', '..', 'i18n', 'lessons', `${l}.toml`), 'utf8')).lessons ?? {}]),
);

// The unit of an output or input, from the end of its name (the names carry their units).
const UNITS = [
  ['_km_s', 'km/s'], ['_m_s', 'm/s'], ['_w_cm2', 'W/cm²'], ['_j_cm2', 'J/cm²'], ['_kg_m2', 'kg/m²'],
  ['_kpa', 'kPa'], ['_km', 'km'], ['_kg', 'kg'], ['_deg', '°'], ['_g', 'g'], ['_s', 's'], ['_m', 'm'],
];
const unitOf = (key) => (UNITS.find(([suffix]) => key.endsWith(suffix)) ?? [null, ''])[1];

const missing = [];
function t(lang, section, key) {
  const pick = (l) => {
    const v = key.split('.').reduce((o, k) => (o == null ? undefined : o[k]), tables[l][section]);
    return typeof v === 'string' ? v : undefined;
  };
  const v = pick(lang) ?? pick('en');
  if (v === undefined) throw new Error(`i18n/lessons/en.toml: no [lessons.${section}] ${key}`);
  if (pick(lang) === undefined) missing.push(`${lang}: lessons.${section}.${key}`);
  return v;
}

const esc = (s) => String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
const tex = (src, displayMode) => katex.renderToString(src, { displayMode, throwOnError: true, output: 'htmlAndMathml' });
// Prose: our own tables' HTML, with inline TeX \( … \) typeset.
const prose = (s) => s.replace(/\\\((.+?)\\\)/g, (_, m) => tex(m, false));
const fill = (s, vars) => s.replace(/\{(\w+)\}/g, (m, k) => (k in vars ? vars[k] : m));

function simUrl(query, lang) {
  const q = new URLSearchParams(query);
  q.set('embed', '1');
  if (!q.has('theme')) q.set('theme', 'light');
  q.set('lang', lang);
  return `../../index.html?${q.toString()}`;
}

function taskBlock(lesson, task, lang) {
  const id = `${lesson.id}-${task.id}`;
  const unit = unitOf(task.output);
  const data = { sim: task.sim, output: task.output, when: task.when, good: task.good_percent, unit };
  return `<div class="task" role="group" id="task-${esc(task.id)}" data-task="${esc(JSON.stringify(data))}" data-state="unset" aria-labelledby="h-${esc(id)}">
  <h2 id="h-${esc(id)}">${esc(t(lang, 'common', 'task'))}</h2>
  <p class="prompt">${prose(t(lang, lesson.id, `task_${task.id}`))}</p>
  <div class="answer">
    <label for="p-${esc(id)}">${esc(fill(t(lang, 'common', 'prediction'), { unit }))}</label>
    <input id="p-${esc(id)}" class="prediction" type="text" inputmode="decimal" autocomplete="off" spellcheck="false">
    <button type="button" class="check">${esc(t(lang, 'common', 'check'))}</button>
    <button type="button" class="set">${esc(t(lang, 'common', 'set_for_me'))}</button>
  </div>
  <p class="verdict" role="status" aria-live="polite"></p>
</div>`;
}

function simBlock(lesson, sim, lang) {
  const title = t(lang, lesson.id, sim.title);
  return `<figure class="sim">
  <iframe data-sim="${esc(sim.id)}" src="${esc(simUrl(sim.query, lang))}" title="${esc(title)}" loading="eager"></iframe>
  <figcaption>${prose(title)} <a href="${esc(simUrl(sim.query, lang).replace('embed=1&', ''))}" target="_blank" rel="noopener">${esc(t(lang, 'common', 'open_app'))}</a></figcaption>
</figure>`;
}

function block(lesson, b, lang) {
  if ('text' in b) return `<p>${prose(t(lang, lesson.id, b.text))}</p>`;
  if ('eq' in b) {
    const src = b.eq.replace(/\{\{(\w+)\}\}/g, (_, k) => t(lang, lesson.id, k));
    return `<div class="equation" role="group" aria-label="${esc(t(lang, 'common', 'equation'))}">${tex(src, true)}</div>`;
  }
  if ('sim' in b) return simBlock(lesson, lesson.sim.find((s) => s.id === b.sim), lang);
  if ('task' in b) return taskBlock(lesson, lesson.task.find((x) => x.id === b.task), lang);
  throw new Error(`lesson ${lesson.id}: unknown block ${JSON.stringify(b)}`);
}

// Strings the page script needs at run time (verdicts, the slider names).
function runtimeStrings(lang) {
  const keys = ['move_to', 'waiting', 'no_prediction', 'not_a_number', 'simulator_says', 'off_by', 'above', 'below', 'good', 'not_good', 'theory_says', 'sim_failed'];
  const s = Object.fromEntries(keys.map((k) => [k, t(lang, 'common', k)]));
  s.inputs = Object.fromEntries(Object.keys(tables.en.common.inputs).map((k) => [k, t(lang, 'common', `inputs.${k}`)]));
  return s;
}

function page({ lang, title, body, otherLangHref, nav }) {
  const other = LANGS.filter((l) => l !== lang);
  return `<!DOCTYPE html>
<html lang="${lang}">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>${esc(title)} · ${esc(t(lang, 'common', 'site_title'))}</title>
<link rel="icon" href="data:,">
<link rel="stylesheet" href="../katex/katex.min.css">
<link rel="stylesheet" href="../lesson.css">
</head>
<body>
<header>
  <nav aria-label="${esc(t(lang, 'common', 'all_lessons'))}">
    <a href="index.html">${esc(t(lang, 'common', 'all_lessons'))}</a>
    ${nav ?? ''}
    <span class="lang">${esc(t(lang, 'common', 'language'))}: ${other.map((l) => `<a href="${otherLangHref(l)}" hreflang="${l}" lang="${l}">${LANG_NAMES[l]}</a>`).join(' ')}</span>
  </nav>
</header>
<main>
${body}
</main>
<script type="application/json" id="lesson-strings">${JSON.stringify(runtimeStrings(lang)).replace(/</g, '\\u003c')}</script>
<script type="module" src="../lesson.js"></script>
</body>
</html>
`;
}

rmSync(OUT, { recursive: true, force: true });
for (const lang of LANGS) mkdirSync(join(OUT, lang), { recursive: true });
const lessons = manifest.lesson;
for (const lang of LANGS) {
  lessons.forEach((lesson, i) => {
    const title = t(lang, lesson.id, 'title');
    const prev = lessons[i - 1], next = lessons[i + 1];
    const nav = [
      prev && `<a href="${prev.id}.html" rel="prev">← ${esc(t(lang, 'common', 'previous'))}: ${esc(t(lang, prev.id, 'title'))}</a>`,
      next && `<a href="${next.id}.html" rel="next">${esc(t(lang, 'common', 'next'))}: ${esc(t(lang, next.id, 'title'))} →</a>`,
    ].filter(Boolean).join('\n    ');
    const section = lesson.section ? `<span class="section">${esc(fill(t(lang, 'common', 'section'), { section: lesson.section }))}</span> ` : '';
    const body = `<h1>${section}${esc(title)}</h1>
${lesson.content.map((b) => block(lesson, b, lang)).join('\n')}`;
    writeFileSync(join(OUT, lang, `${lesson.id}.html`), page({ lang, title, body, nav, otherLangHref: (l) => `../${l}/${lesson.id}.html` }));
  });
  const list = lessons.map((l) => `<li><a href="${l.id}.html"><span class="section">${esc(l.section)}</span> ${esc(t(lang, l.id, 'title'))}</a></li>`).join('\n');
  const body = `<h1>${esc(t(lang, 'common', 'index_title'))}</h1>
<p>${prose(t(lang, 'common', 'index_intro'))}</p>
<ol class="lessons">
${list}
</ol>`;
  writeFileSync(join(OUT, lang, 'index.html'), page({ lang, title: t(lang, 'common', 'index_title'), body, otherLangHref: (l) => `../${l}/index.html` }));
}
// lessons/index.html: the language the URL asks for (lang=it), else the browser's, else English.
writeFileSync(join(OUT, 'index.html'), `<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>EDLA lessons</title>
<meta http-equiv="refresh" content="0; url=en/index.html">
<script>
  const want = new URLSearchParams(location.search).get('lang') || (navigator.language || 'en').slice(0, 2);
  location.replace((${JSON.stringify(LANGS)}.includes(want) ? want : 'en') + '/index.html');
</script></head>
<body><p><a href="en/index.html">English</a> · <a href="it/index.html" lang="it">Italiano</a></p></body></html>
`);
for (const f of ['lesson.js', 'lesson.css']) copyFileSync(join(HERE, f), join(OUT, f));
const katexDist = join(HERE, 'node_modules', 'katex', 'dist');
mkdirSync(join(OUT, 'katex', 'fonts'), { recursive: true });
copyFileSync(join(katexDist, 'katex.min.css'), join(OUT, 'katex', 'katex.min.css'));
for (const f of readdirSync(join(katexDist, 'fonts')).filter((f) => f.endsWith('.woff2'))) {
  copyFileSync(join(katexDist, 'fonts', f), join(OUT, 'katex', 'fonts', f));
}
console.log(`lessons: ${lessons.length} lessons × ${LANGS.length} languages into ${OUT}`);
const fellBack = [...new Set(missing)];
if (fellBack.length) console.log(`lessons: ${fellBack.length} strings fall back to English: ${fellBack.join(', ')}`);
