// The workbench page: file list, editor with live diagnostics, plan (Gantt + program) and the
// 3D cell replay, wired to the server's endpoints. State lives here; each view renders it.
import { api } from './api.js';
import { Editor } from './editor.js';
import { renderPlan, renderProgram, highlightStep, call } from './gantt.js';
import { Cell3D } from './cell3d.js';

const $ = (id) => document.getElementById(id);
const state = { path: null, saved: '', prelude: [], viewing: null, plan: null, lowered: null, run: null, busy: null };

function status(text, kind = '') {
  const s = $('status');
  s.textContent = text;
  s.className = kind;
}

const editor = new Editor($('editor'), {
  getPath: () => (state.viewing ? null : state.path),
  onDiagnostics: (list, ms, res) => showDiagnostics(list, ms, res),
  onChange: () => { $('save').disabled = !state.path || state.viewing || editor.text() === state.saved; updateFaultTargets(); },
});

function showDiagnostics(list, ms, res) {
  const box = $('diag-list');
  box.replaceChildren();
  if (!res.ok) {
    box.append(Object.assign(document.createElement('div'), { className: 'diag error', textContent: res.json?.error ?? `check failed (${res.status})` }));
    return;
  }
  const errors = list.filter((d) => d.severity === 'error').length;
  const head = document.createElement('div');
  head.className = 'diag-head';
  head.id = 'diag-summary';
  head.dataset.errors = String(errors);
  head.dataset.ms = ms.toFixed(1);
  head.textContent = errors || list.length
    ? `${errors} error${errors === 1 ? '' : 's'}, ${list.length - errors} warning${list.length - errors === 1 ? '' : 's'}`
    : `${state.path}: ok`;
  box.append(head);
  for (const d of list) {
    const item = document.createElement('button');
    item.className = `diag ${d.severity}`;
    item.dataset.code = d.code;
    item.dataset.line = String(d.line);
    item.textContent = `${d.file}:${d.line}:${d.column} ${d.severity} ${d.code}: ${d.message}${d.hint ? ` — hint: ${d.hint}` : ''}`;
    item.addEventListener('click', () => {
      if (d.file === state.path) editor.jump(d.line, d.column, d.end_line, d.end_column);
      else openPrelude(d.file.replace(/^<|>$/g, ''), d.line);
    });
    box.append(item);
  }
}

async function loadFiles() {
  const res = await api.files();
  const ul = $('file-list');
  ul.replaceChildren();
  for (const f of res.json.files ?? []) {
    const li = document.createElement('li');
    const b = document.createElement('button');
    b.textContent = f.path;
    b.dataset.path = f.path;
    b.addEventListener('click', () => openFile(f.path));
    li.append(b);
    ul.append(li);
  }
  $('dir').textContent = res.json.dir ?? '';
  const pre = await api.prelude();
  state.prelude = pre.json.preludes ?? [];
  const pl = $('prelude-list');
  pl.replaceChildren();
  for (const p of state.prelude) {
    const li = document.createElement('li');
    const b = document.createElement('button');
    b.textContent = p.path;
    b.dataset.prelude = p.path;
    b.addEventListener('click', () => openPrelude(p.path, 1));
    li.append(b);
    pl.append(li);
  }
}

function markFile() {
  for (const b of document.querySelectorAll('#files button')) {
    b.classList.toggle('on', state.viewing ? b.dataset.prelude === state.viewing : b.dataset.path === state.path);
  }
  $('file-name').textContent = state.viewing ? `${state.viewing} (read-only prelude)` : (state.path ?? '');
  $('back').hidden = !state.viewing;
}

async function openFile(path) {
  if (state.path && !state.viewing && editor.text() !== state.saved && !confirm(`Discard the unsaved changes to ${state.path}?`)) return;
  const res = await api.read(path);
  if (!res.ok) { status(res.json.error, 'bad'); return; }
  state.path = path;
  state.saved = res.json.text;
  state.viewing = null;
  state.draft = null;
  editor.setDoc(res.json.text, false);
  $('save').disabled = true;
  markFile();
  updateFaultTargets();
  status(`opened ${path}`);
  history.replaceState(null, '', `?token=${encodeURIComponent(document.querySelector('meta[name="asmplan-token"]').content)}&file=${encodeURIComponent(path)}`);
}

// Show a prelude read-only (where the welding actions are defined); Back returns to the file.
function openPrelude(path, line) {
  const p = state.prelude.find((x) => x.path === path);
  if (!p) return;
  if (!state.viewing) state.draft = editor.text();
  state.viewing = path;
  editor.setDoc(p.text, true);
  markFile();
  editor.jump(line);
}

function back() {
  if (!state.viewing) return;
  state.viewing = null;
  editor.setDoc(state.draft ?? state.saved, false);
  markFile();
}

function currentText() { return state.viewing ? (state.draft ?? state.saved) : editor.text(); }

async function save() {
  if (!state.path || state.viewing) return;
  const text = editor.text();
  const res = await api.save(state.path, text);
  if (res.ok) { state.saved = text; $('save').disabled = true; status(`saved ${state.path} (${res.json.bytes} bytes)`, 'ok'); }
  else status(res.json.error, 'bad');
}

function openAction(name, line = 0) {
  const prelude = state.prelude.find((p) => new RegExp(`\\baction\\s+${name}\\b`).test(p.text));
  if (prelude) {
    const lines = prelude.text.split('\n');
    const at = line || lines.findIndex((l) => new RegExp(`\\baction\\s+${name}\\b`).test(l)) + 1;
    openPrelude(prelude.path, at);
    return;
  }
  back();
  const at = editor.findLine(new RegExp(`\\baction\\s+${name}\\b`));
  if (at) editor.jump(at);
}

// Abortable work: closing the request makes the server stop the job (it watches the socket).
function begin(what) {
  state.busy?.abort();
  const ctl = new AbortController();
  state.busy = ctl;
  $('cancel').hidden = false;
  status(`${what}…`, 'busy');
  return ctl;
}
function end(ctl) {
  if (state.busy === ctl) { state.busy = null; $('cancel').hidden = true; }
}

async function plan() {
  if (!state.path) return;
  const ctl = begin('planning');
  const text = currentText();
  const optimal = $('optimal').checked;
  try {
    const [p, l] = await Promise.all([
      api.plan(state.path, text, optimal, ctl.signal),
      api.lower(state.path, text, optimal, ctl.signal),
    ]);
    state.plan = p.ok ? p.json : { outcome: 'error', error: p.json.error };
    state.lowered = l.ok ? l.json : null;
    showPlan();
    editor.markPlan(state.plan.outcome === 'unsolvable' ? (state.plan.diagnostics?.length ? state.plan.diagnostics : state.plan.error?.diagnostics) : []);
    status(p.ok ? (state.plan.outcome === 'solved' ? `planned: ${state.plan.n_steps} steps` : `no plan (${state.plan.outcome})`) : 'plan failed', p.ok && state.plan.outcome === 'solved' ? 'ok' : 'bad');
    selectTab('plan');
  } catch (e) {
    if (e.name !== 'AbortError') status(String(e), 'bad'); else status('cancelled');
  } finally { end(ctl); }
}

function showPlan() {
  renderPlan($('gantt'), state.plan, state.lowered, {
    onAction: (a, step) => { highlightStep(step, call(a)); openAction(a.action); },
    onGoal: (d) => { back(); editor.jump(d.line, d.column, d.end_line, d.end_column); },
  });
  renderProgram($('program'), state.lowered, {
    onLine: (m) => {
      if (m.step) highlightStep(m.step, null);
      if (m.kind === 'body' && m.origin) {
        const [, file, line] = m.origin.match(/^<?([^>]*)>?:(\d+)$/) ?? [];
        if (file) { openPrelude(file, Number(line) + 1 + (m.body_line ?? 0)); return; }
      }
      if (m.kind === 'fn' && m.origin) {
        const [, file, line] = m.origin.match(/^<?([^>]*)>?:(\d+)$/) ?? [];
        if (file) { openPrelude(file, Number(line)); return; }
      }
      if (m.action) openAction(m.action);
    },
  });
  if (!state.lowered && state.plan?.outcome === 'solved') $('program').textContent = 'the plan could not be lowered';
}

async function run() {
  if (!state.path) return;
  const ctl = begin('simulating');
  const faults = [];
  const kind = $('fault-kind').value, target = $('fault-target').value;
  if (kind && target) faults.push(`${kind}:${target}`);
  try {
    const r = await api.run(state.path, currentText(), $('optimal').checked, faults, $('replan').checked, ctl.signal);
    if (!r.ok) { status(r.json.error ?? `run failed (${r.status})`, 'bad'); return; }
    state.run = r.json;
    selectTab('cell');
    cell.load(r.json.run, r.json.trace);
    const rep = r.json.run;
    $('verdict').textContent = `${rep.verdict.replace(/_/g, ' ')}${faults.length ? ` (fault ${faults.join(', ')})` : ''}: ` +
      `${rep.welds.length} weld${rep.welds.length === 1 ? '' : 's'}, ${rep.goals.filter((g) => g.verified).length}/${rep.goals.length} goals verified, ` +
      `${rep.sim_time_s.toFixed(1)} s simulated` + replanText(rep.replan);
    $('verdict').dataset.verdict = rep.verdict;
    $('verdict').className = rep.verdict === 'all_verified' ? 'ok' : 'bad';
    renderEvents(rep);
    status(rep.verdict === 'all_verified' ? 'run: every goal joint verified' : `run: ${rep.verdict.replace(/_/g, ' ')}`, rep.verdict === 'all_verified' ? 'ok' : 'bad');
    cell.play();
  } catch (e) {
    if (e.name !== 'AbortError') status(String(e), 'bad'); else status('cancelled');
  } finally { end(ctl); }
}

// What `run --replan` did, in a few words: how many repaired plans, and why it stopped.
function replanText(replan) {
  if (!replan) return '';
  const n = replan.replans ?? 0;
  const made = n === 0 ? 'no replan needed' : `replanned ${n}× after ${n === 1 ? 'a failure' : `${n} failures`}`;
  return `; ${made}${replan.stopped ? ` (stopped: ${replan.stopped})` : ''}`;
}

function renderEvents(rep) {
  const ul = $('events');
  ul.replaceChildren();
  for (const a of rep.replan?.attempts ?? []) {
    if (!a.failure) continue;
    const li = document.createElement('li');
    li.className = 'bad';
    li.dataset.replan = 'failure';
    li.textContent = `failed at step ${a.failure.step}, t = ${a.failure.time.toFixed(2)} s: ${a.failure.command}: ${a.failure.reason}; replanned from the observed cell`;
    li.addEventListener('click', () => cell.setTime(a.failure.time));
    ul.append(li);
  }
  for (const s of rep.steps) {
    for (const c of s.commands) {
      const li = document.createElement('li');
      li.textContent = `${s.step == null ? '-' : s.step}  ${c.call}  ${c.start.toFixed(2)}–${c.end.toFixed(2)} s  ${c.outcome}`;
      li.className = c.result?.kind === 'ok' ? '' : 'bad';
      li.addEventListener('click', () => cell.setTime(c.end));
      ul.append(li);
    }
  }
}

// Fault targets: the tubes and fasteners the file declares (`name: tube {…}`), for the menu.
function updateFaultTargets() {
  const kind = $('fault-kind').value;
  const want = kind === 'moved' ? 'fastener' : 'tube';
  const names = [];
  const re = new RegExp(`([A-Za-z_][\\w]*(?:\\s*,\\s*[A-Za-z_][\\w]*)*)\\s*:\\s*${want}\\b`, 'g');
  for (const m of currentText().matchAll(re)) for (const n of m[1].split(',')) names.push(n.trim());
  const sel = $('fault-target');
  const keep = sel.value;
  sel.replaceChildren(...names.map((n) => Object.assign(document.createElement('option'), { value: n, textContent: n })));
  if (names.includes(keep)) sel.value = keep;
  sel.disabled = !kind;
}

function selectTab(name) {
  for (const b of document.querySelectorAll('.tabs button')) b.classList.toggle('on', b.dataset.tab === name);
  for (const p of document.querySelectorAll('.tab')) p.hidden = p.id !== `tab-${name}`;
  if (name === 'cell') cell.resize();
}

const cell = new Cell3D($('cell'), {
  play: $('play'), scrub: $('scrub'), time: $('replay-time'), banner: $('failure'),
  onStep: () => {},
});

$('save').addEventListener('click', save);
$('plan').addEventListener('click', plan);
$('run').addEventListener('click', run);
$('back').addEventListener('click', back);
$('cancel').addEventListener('click', () => { state.busy?.abort(); });
$('fault-kind').addEventListener('change', updateFaultTargets);
$('play').addEventListener('click', () => cell.toggle());
$('speed').addEventListener('change', () => { cell.speed = Number($('speed').value); });
$('scrub').addEventListener('input', () => { cell.pause(); cell.scrubTo(Number($('scrub').value) / 1000); });
for (const b of document.querySelectorAll('.tabs button')) b.addEventListener('click', () => selectTab(b.dataset.tab));
document.addEventListener('keydown', (e) => {
  if ((e.ctrlKey || e.metaKey) && e.key === 's') { e.preventDefault(); save(); }
});
window.addEventListener('beforeunload', (e) => { if (state.path && !state.viewing && editor.text() !== state.saved) e.preventDefault(); });

// For the browser test (tests/web/e2e.mjs): the editor, to place the cursor before typing.
window.__workbench = { editor, state };

selectTab('plan');
cell.speed = Number($('speed').value);
loadFiles().then(() => {
  const want = new URLSearchParams(location.search).get('file');
  if (want) openFile(want);
  document.body.dataset.ready = 'true';
});
