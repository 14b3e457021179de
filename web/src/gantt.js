// The plan view: the proof line (steps, actions, engine, optimal or not), a Gantt chart with
// one lane per robot and one column per parallel step, each action clickable to its source,
// the planner's statistics; for "no plan", the explanation on the goals it names.
// Lanes come from the lowered program's `track(robot)` lines; an action sits in the lane of
// the robot among its arguments.

const el = (tag, attrs = {}, ...kids) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k === 'id') e.id = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (k === 'style') e.setAttribute('style', v);
    else e.dataset[k] = v;
  }
  for (const k of kids) e.append(k);
  return e;
};

export function call(a) { return `${a.action}(${a.args.join(', ')})`; }

// The robots: the script's `track(robot)` lines, else its declared scene's robots.
export function robotsOf(lowered) {
  const robots = [];
  for (const l of lowered?.map?.lines ?? []) if (l.kind === 'track' && !robots.includes(l.robot)) robots.push(l.robot);
  for (const m of (lowered?.script ?? '').matchAll(/^scene_object\("([^"]+)", "[^"]*", "robot"/gm)) {
    if (!robots.includes(m[1])) robots.push(m[1]);
  }
  return robots;
}

export function renderPlan(root, plan, lowered, { onAction, onGoal }) {
  root.replaceChildren();
  if (!plan) return;
  const proof = el('div', { class: 'proof', id: 'proof' });
  root.append(proof);
  if (plan.outcome === 'solved') {
    proof.textContent = `plan: ${plan.n_steps} steps, ${plan.n_actions} actions (engine ${plan.engine}; ` +
      `${plan.optimal ? 'the step count is proven optimal' : 'the step count is not proven optimal'})` +
      (plan.stats?.lower_bound != null ? ` — lower bound ${plan.stats.lower_bound}` : '');
    proof.classList.add('ok');
    const robots = robotsOf(lowered);
    const lanes = robots.length ? [...robots] : [];
    const laneOf = (a) => a.args.find((x) => robots.includes(x)) ?? '(cell)';
    // Steps as the CLI's plan JSON gives them: [{step, actions: [...]}], 1-based.
    const steps = plan.steps.map((s) => (Array.isArray(s) ? s : (s.actions ?? [])));
    for (const s of steps) for (const a of s) { const l = laneOf(a); if (!lanes.includes(l)) lanes.push(l); }
    const grid = el('div', { class: 'gantt', id: 'gantt-grid', style: `grid-template-columns: 7em repeat(${plan.n_steps}, minmax(9em, 1fr))` });
    grid.append(el('div', { class: 'corner' }, 'robot \\ step'));
    steps.forEach((_, i) => grid.append(el('div', { class: 'step-head' }, String(i + 1))));
    for (const lane of lanes) {
      grid.append(el('div', { class: 'lane-name' }, lane));
      steps.forEach((s, i) => {
        const cell = el('div', { class: 'cell' });
        for (const a of s.filter((a) => laneOf(a) === lane)) {
          cell.append(el('button', {
            class: 'action', step: String(i + 1), action: a.action, call: call(a),
            onclick: () => onAction(a, i + 1),
          }, call(a)));
        }
        grid.append(cell);
      });
    }
    root.append(grid);
  } else if (plan.outcome === 'unsolvable') {
    proof.textContent = `no plan: ${plan.reason}`;
    proof.classList.add('bad');
    const box = el('div', { class: 'why', id: 'no-plan' });
    for (const d of (plan.diagnostics?.length ? plan.diagnostics : plan.error?.diagnostics) ?? []) {
      box.append(el('button', { class: 'goal-why', line: String(d.line), onclick: () => onGoal(d) },
        `${d.file}:${d.line}:${d.column} ${d.code}: ${d.message}${d.hint ? ` (hint: ${d.hint})` : ''}`));
    }
    root.append(box);
  } else if (plan.outcome === 'limit') {
    proof.textContent = `no answer: ${plan.limit}`;
    proof.classList.add('bad');
  } else {
    proof.textContent = plan.error ?? 'no plan';
    proof.classList.add('bad');
  }
  if (plan.stats) root.append(statsTable(plan.stats));
}

function statsTable(st) {
  const t = el('table', { class: 'stats', id: 'stats' });
  const row = (k, v) => t.append(el('tr', {}, el('th', {}, k), el('td', {}, String(v))));
  for (const k of ['facts', 'operators', 'levels', 'level_off', 'mutex_pairs', 'lower_bound', 'nodes', 'memo_hits', 'memo_size', 'graph_bytes']) {
    if (st[k] != null) row(k.replace(/_/g, ' '), st[k]);
  }
  for (const p of st.phases_ms ?? []) row(`${p.phase} (ms)`, p.ms.toFixed(1));
  for (const a of st.attempts ?? []) row(`engine ${a.engine}`, a.note);
  return t;
}

// The program view: the lowered script, each mapped line linked to its plan step and action.
export function renderProgram(root, lowered, { onLine }) {
  root.replaceChildren();
  if (!lowered) return;
  const byLine = new Map((lowered.map?.lines ?? []).map((l) => [l.line, l]));
  const fnLine = new Map((lowered.map?.actions ?? []).map((a) => [a.line, a]));
  const pre = el('div', { class: 'script', id: 'script' });
  lowered.script.split('\n').forEach((text, i) => {
    const n = i + 1;
    const m = byLine.get(n);
    const f = fnLine.get(n);
    const line = el('div', { class: `sline ${m ? m.kind : (f ? 'fn' : '')}`, line: String(n) },
      el('span', { class: 'ln' }, String(n)), el('span', { class: 'tx' }, text || ' '));
    if (m) {
      line.dataset.kind = m.kind;
      if (m.step) line.dataset.step = String(m.step);
      if (m.action) line.dataset.action = m.action;
    }
    if (m || f) line.addEventListener('click', () => onLine(m ?? { kind: 'fn', action: f.name, origin: f.origin }, n));
    pre.append(line);
  });
  root.append(pre);
}

export function highlightStep(step, callText) {
  for (const e of document.querySelectorAll('.sline.on, .action.on')) e.classList.remove('on');
  const lines = [...document.querySelectorAll(`.sline[data-step="${step}"]`)];
  for (const l of lines) {
    if (l.dataset.kind === 'op' && callText && !l.textContent.includes(callText)) continue;
    l.classList.add('on');
  }
  const first = lines.find((l) => l.classList.contains('on'));
  first?.scrollIntoView({ block: 'nearest' });
  for (const b of document.querySelectorAll(`.action[data-step="${step}"]`)) {
    if (!callText || b.dataset.call === callText) b.classList.add('on');
  }
}
