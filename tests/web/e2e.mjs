// The workbench end to end in a real browser: headless Debian Chromium driven by
// playwright-core against `asmplan serve` over a copy of examples/. It opens frame.asm, types
// a typo and sees its diagnostic at its line with its code, fixes it, plans (8 steps in the
// Gantt), runs and replays to the end (four welds), injects `slip` and sees the failure at its
// step; plans a cell with no plan and sees the reason on its goals in the editor; replays the
// two-arm example. Screenshots of each state go to $OUT (default tests/web/out); assertions are on the
// DOM, and the replay's 3D canvas is checked for being drawn (not blank).
// Usage: node tests/web/e2e.mjs [path/to/asmplan]   (figures are printed as `figure: …`).
import { createRequire } from 'node:module';
import { spawn } from 'node:child_process';
import { mkdtempSync, mkdirSync, copyFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { join, dirname, resolve } from 'node:path';
import { tmpdir } from 'node:os';
import { fileURLToPath } from 'node:url';

const repo = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const require = createRequire(join(repo, 'web', 'package.json'));
const { chromium } = require('playwright-core');
const bin = resolve(process.argv[2] ?? process.env.ASMPLAN_BIN ?? join(repo, 'target', 'debug', 'asmplan'));
const out = process.env.OUT ?? join(repo, 'tests', 'web', 'out');
const big = process.env.BIG_ASM; // optional: a large cell (genframes 250) for the diagnostics figure
mkdirSync(out, { recursive: true });

let failures = 0;
function check(cond, what) {
  if (cond) console.log(`ok: ${what}`);
  else { console.log(`FAIL: ${what}`); failures++; }
}

const dir = mkdtempSync(join(tmpdir(), 'asmplan-e2e-'));
mkdirSync(join(dir, 'examples'));
for (const f of readdirSync(join(repo, 'examples'))) if (f.endsWith('.asm')) copyFileSync(join(repo, 'examples', f), join(dir, 'examples', f));
if (big) copyFileSync(big, join(dir, 'big.asm'));

const t0 = performance.now();
const server = spawn(bin, ['serve', dir, '--addr', '127.0.0.1:0'], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((ok, fail) => {
  let buf = '';
  server.stdout.on('data', (d) => { buf += d; const i = buf.indexOf('\n'); if (i >= 0) ok(buf.slice(0, i).trim()); });
  server.on('exit', (c) => fail(new Error(`asmplan serve exited with ${c}`)));
});

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
}).catch((e) => { server.kill(); throw e; });
// The canvas as the screen shows it (a WebGL canvas cannot be read back reliably), its pixels
// counted in the page: the share unlike the background and the number of colours.
async function canvasDrawn(page, name) {
  const png = await page.locator('#cell-canvas').screenshot({ path: join(out, `${name}.png`) });
  return page.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const t = document.createElement('canvas');
    t.width = img.width; t.height = img.height;
    const g = t.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, t.width, t.height).data;
    const bg = [0xee, 0xf1, 0xf5];
    let differ = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 16) {
      if (Math.abs(d[i] - bg[0]) + Math.abs(d[i + 1] - bg[1]) + Math.abs(d[i + 2] - bg[2]) > 30) differ++;
      colours.add((d[i] >> 4) * 256 + (d[i + 1] >> 4) * 16 + (d[i + 2] >> 4));
    }
    return { share: differ / (d.length / 16), colours: colours.size };
  }, png.toString('base64'));
}
const shot = (page, name) => page.screenshot({ path: join(out, `${name}.png`) });

try {
  const page = await browser.newPage({ viewport: { width: 1500, height: 900 } });
  const errors = [];
  globalThis.pageErrors = errors;
  page.on('pageerror', (e) => errors.push(String(e)));
  // A cell with no plan cannot be lowered: the server answers `lower` with 422 (the CLI's exit
  // 3), which the browser logs as a failed resource; that one is expected.
  page.on('console', (m) => { if (m.type() === 'error' && !m.text().includes('status of 422')) errors.push(m.text()); });
  page.setDefaultTimeout(Number(process.env.E2E_TIMEOUT_MS ?? 240_000));

  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]');
  const ready = performance.now() - t0;
  console.log(`figure: page ready ${ready.toFixed(0)} ms after the server was started`);
  await page.click('button[data-path="examples/frame.asm"]');
  await page.waitForSelector('#diag-summary[data-errors="0"]');
  check((await page.textContent('#file-name')).includes('examples/frame.asm'), 'frame.asm is open');

  // A typo in the goal line: `corner90(bottom, right)` → `corner9(bottom, right)`.
  const goalLine = await page.evaluate(() => window.__workbench.editor.findLine(/corner90\(bottom, right\)/));
  await page.evaluate((l) => window.__workbench.editor.jump(l, 17, l, 17), goalLine);
  await page.keyboard.press('Backspace');
  const diag = await page.waitForSelector(`.diag.error[data-line="${goalLine}"]`);
  const code = await diag.getAttribute('data-code');
  const text = await diag.textContent();
  check(/^E\d{4}$/.test(code), `a diagnostic with a code (${code}) at line ${goalLine}: ${text}`);
  check(text.includes('corner9'), 'the diagnostic names the typo');
  await page.waitForSelector('.cm-lintRange-error');
  check(await page.locator('.cm-lintRange-error').count() >= 1, 'the span is underlined in the editor');
  await page.hover('.cm-lintRange-error');
  await page.waitForSelector('.cm-tooltip-lint', { timeout: 10_000 }).catch(() => null);
  const tip = await page.locator('.cm-tooltip-lint').first().textContent().catch(() => '');
  check(tip.includes(code), `the hover shows the code (${tip.slice(0, 80)}…)`);
  await shot(page, 'editor-diagnostic');
  const cli = await new Promise((ok) => {
    const c = spawn(bin, ['check', '--json', 'examples/frame.asm'], { cwd: dir });
    let s = ''; c.stdout.on('data', (d) => { s += d; }); c.on('exit', () => ok(s));
  });
  check(cli.includes('[]'), 'the CLI agrees the saved file is clean (the typo is only in the editor)');

  // Fix it.
  await page.keyboard.type('0');
  await page.waitForSelector('#diag-summary[data-errors="0"]');
  const ms = Number(await page.getAttribute('#diag-summary', 'data-ms'));
  console.log(`figure: diagnostics round trip for frame.asm ${ms.toFixed(0)} ms (typing to list, without the 300 ms debounce)`);
  check(true, 'the fix clears the diagnostics');

  // Plan.
  await page.click('#plan');
  await page.waitForSelector('#gantt-grid');
  const steps = await page.locator('#gantt-grid .step-head').count();
  check(steps === 8, `the Gantt has 8 step columns (${steps})`);
  check((await page.textContent('#proof')).includes('8 steps'), 'the proof line says 8 steps');
  check(await page.locator('#gantt-grid .lane-name').count() === 1, 'one lane for the one robot');
  check(await page.locator('.sline.op').count() === 8, 'the program has 8 action calls linked to the plan');
  await page.click('.action[data-step="3"]');
  check(await page.locator('.sline.on').count() >= 1, 'clicking an action highlights its program lines');
  check((await page.textContent('#file-name')).includes('std::welding'), 'clicking an action opens its .asm source');
  await shot(page, 'plan-gantt');
  await page.click('#back');

  // Run and replay to the end.
  await page.click('.tabs button[data-tab="cell"]');
  await page.selectOption('#speed', '16');
  await page.evaluate(() => { if (window.__replay) window.__replay.stale = true; });
  await page.click('#run');
  await page.waitForFunction(() => window.__replay && !window.__replay.stale && window.__replay.end > 0 && !window.__replay.playing && window.__replay.t >= window.__replay.end - 1e-6, null, { timeout: 600_000 });
  const rep = await page.evaluate(() => ({ ...window.__replay }));
  const fps = rep.frames / Math.max(rep.seconds, 1e-6);
  console.log(`figure: replay frame rate ${fps.toFixed(1)} frames/s (frame.asm at 16x, headless Chromium, software WebGL)`);
  check(rep.welds === 4, `four welds shown at the end (${rep.welds})`);
  check(await page.getAttribute('#verdict', 'data-verdict') === 'all_verified', 'the run verified every goal');
  const drawn = await canvasDrawn(page, 'cell-canvas');
  check(drawn.share > 0.05 && drawn.colours > 20, `the 3D canvas is drawn (${(drawn.share * 100).toFixed(1)}% non-background, ${drawn.colours} colours)`);
  await shot(page, 'cell-replay');

  // Slip: the tube `bottom` slips out of the gripper; the failure shows at its step.
  const pickStep = await page.evaluate(() => {
    const b = [...document.querySelectorAll('.action')].find((x) => /^PickAndPlace\(.*, bottom\)$/.test(x.dataset.call));
    return b ? Number(b.dataset.step) : null;
  });
  await page.selectOption('#fault-kind', 'slip');
  await page.selectOption('#fault-target', 'bottom');
  await page.click('#run');
  await page.waitForFunction(() => window.__replay && window.__replay.failed && !window.__replay.playing, null, { timeout: 600_000 });
  const failStep = Number(await page.getAttribute('#failure', 'data-step'));
  const failText = await page.textContent('#failure');
  check(failStep === pickStep, `the failure is at the step that picks bottom (${failStep} vs ${pickStep}): ${failText}`);
  check(await page.getAttribute('#verdict', 'data-verdict') === 'execution_failed', 'the verdict is execution failed');
  await shot(page, 'cell-failure');

  // The same slip with replanning: the page asks for `run --replan`, the cell is observed,
  // planned again and finished; the failure stays in the events, the verdict is verified.
  await page.check('#replan');
  await page.click('#run');
  await page.waitForFunction(() => document.querySelector('#verdict')?.textContent.includes('replanned'), null, { timeout: 600_000 });
  check(await page.getAttribute('#verdict', 'data-verdict') === 'all_verified', `with replanning the slip is recovered (${await page.textContent('#verdict')})`);
  check(await page.locator('#events li[data-replan="failure"]').count() === 1, 'the failure that was recovered is listed');
  await shot(page, 'cell-replan');
  await page.uncheck('#replan');

  // No plan: the explanation is drawn on the goals it names, in the editor and the plan pane.
  await page.click('button[data-path="examples/no_plan_conflict.asm"]');
  await page.waitForFunction(() => document.querySelector('#file-name')?.textContent.includes('no_plan_conflict.asm'));
  await page.waitForSelector('#diag-summary[data-errors="0"]');
  await page.click('#plan');
  await page.waitForSelector('#no-plan .goal-why');
  const why = await page.textContent('#no-plan');
  check(why.includes('E0603') && why.includes('corner90(tube1, tube2)'), `the no-plan reason names the goals (${why.slice(0, 100)}…)`);
  await page.waitForSelector('.cm-lintRange-error');
  const goalsLine = await page.evaluate(() => window.__workbench.editor.findLine(/corner90\(tube1, tube2\)/));
  const marked = await page.evaluate(() => [...document.querySelectorAll('.cm-lintRange-error')].map((e) => e.closest('.cm-line')?.textContent ?? ''));
  check(marked.some((t) => t.includes('corner90(tube1, tube2)')), `the goals on line ${goalsLine} are marked in the editor`);
  await page.hover('.cm-lintRange-error');
  await page.waitForSelector('.cm-tooltip-lint', { timeout: 10_000 }).catch(() => null);
  const whyTip = await page.locator('.cm-tooltip-lint').first().textContent().catch(() => '');
  check(whyTip.includes('E0603'), `the goal's hover gives the planner's code (${whyTip.slice(0, 80)}…)`);
  await shot(page, 'plan-no-plan');

  // Two arms: plan, run and replay; the frame rate of the two-arm replay is a figure.
  await page.click('button[data-path="examples/two_arms.asm"]');
  await page.waitForFunction(() => document.querySelector('#file-name')?.textContent.includes('two_arms.asm'));
  await page.waitForSelector('#diag-summary[data-errors="0"]');
  await page.click('.tabs button[data-tab="cell"]');
  await page.selectOption('#fault-kind', '');
  await page.selectOption('#speed', '16');
  // Mark the frame's finished replay as stale, or the wait below would be met by it at once
  // (the page replaces `window.__replay` when the new trace loads).
  await page.evaluate(() => { if (window.__replay) window.__replay.stale = true; });
  await page.click('#run');
  await page.waitForFunction(() => window.__replay && !window.__replay.stale && window.__replay.end > 0 && !window.__replay.playing && !window.__replay.failed && window.__replay.t >= window.__replay.end - 1e-6, null, { timeout: 600_000 });
  const rep2 = await page.evaluate(() => ({ ...window.__replay }));
  console.log(`figure: replay frame rate ${(rep2.frames / Math.max(rep2.seconds, 1e-6)).toFixed(1)} frames/s (two_arms.asm at 16x, headless Chromium, software WebGL)`);
  check(rep2.welds === 8, `eight welds shown at the end of the two-arm replay (${rep2.welds})`);
  check(await page.getAttribute('#verdict', 'data-verdict') === 'all_verified', 'the two-arm run verified every goal');
  const drawn2 = await canvasDrawn(page, 'cell-canvas-two-arms');
  check(drawn2.share > 0.05 && drawn2.colours > 20, `the two-arm 3D canvas is drawn (${(drawn2.share * 100).toFixed(1)}% non-background, ${drawn2.colours} colours)`);
  await shot(page, 'cell-two-arms');

  if (big) {
    await page.click('button[data-path="big.asm"]');
    await page.waitForSelector('#diag-summary[data-errors="0"]', { timeout: 120_000 });
    const l = await page.evaluate(() => window.__workbench.editor.findLine(/^\s*goal\s*\{/));
    await page.evaluate((x) => window.__workbench.editor.jump(x + 1, 9, x + 1, 9), l);
    await page.keyboard.type('x');
    await page.waitForSelector('#diag-summary:not([data-errors="0"])', { timeout: 120_000 });
    const bms = Number(await page.getAttribute('#diag-summary', 'data-ms'));
    console.log(`figure: diagnostics round trip for big.asm ${bms.toFixed(0)} ms`);
  }
  check(errors.length === 0, `no errors in the page's console (${errors.join(' | ')})`);
} catch (e) {
  const page = browser.contexts()[0]?.pages()[0];
  if (page) {
    console.log(`page errors: ${globalThis.pageErrors?.join(' | ')}`);
    console.log(`status: ${await page.textContent('#status').catch(() => '?')}`);
    console.log(`plan pane: ${(await page.innerHTML('#gantt').catch(() => '?')).slice(0, 400)}`);
    await shot(page, 'error').catch(() => {});
  }
  throw e;
} finally {
  await browser.close();
  server.kill();
  rmSync(dir, { recursive: true, force: true });
}
if (failures) { console.log(`${failures} check(s) failed`); process.exit(1); }
console.log('e2e: all checks passed');
