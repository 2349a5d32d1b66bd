// The web page in a real browser: Debian's chromium, headless, driven by playwright-core, against
// a real ghostflowd on a free loopback port with a data directory of its own.
//
//   node tests/browser/browser_test.mjs GHOSTFLOWD_PATH SCREENSHOT_DIR
//
// Checks: a job submitted from the page's form is in the job list; a running job's D(t) plot
// grows; a bad spec shows its error at its JSON path; a finished job shows its accuracy, motion,
// histograms, profiles and snapshots; a sweep page draws its error plot; the page logs no
// error (a Content-Security-Policy violation is one); and against a daemon with tokens the page
// asks for one and, given it, lists the user's jobs. Screenshots of each page go to
// SCREENSHOT_DIR. Every wait polls for a state with a generous bound, never a fixed sleep.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { chromium } from 'playwright-core';

const [ghostflowd, shots] = process.argv.slice(2);
if (!ghostflowd || !shots) {
  console.error('usage: node browser_test.mjs GHOSTFLOWD_PATH SCREENSHOT_DIR');
  process.exit(2);
}
fs.mkdirSync(shots, { recursive: true });
const scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'ghostflow-browser-'));
const dataDir = path.join(scratch, 'data');
const results = [];
let daemon = null, context = null;
const daemons = [];  // every ghostflowd started, stopped at the end

function check(name, ok, detail = '') {
  results.push({ name, ok });
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ': ' + detail : ''}`);
}

async function until(what, fn, timeoutMs = 60000, intervalMs = 200) {
  const end = Date.now() + timeoutMs;
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await new Promise(r => setTimeout(r, intervalMs));
  }
}

async function startDaemon(dir = dataDir) {
  fs.mkdirSync(dir, { recursive: true });
  const log = fs.openSync(path.join(scratch, 'daemon.log'), 'a');
  daemon = spawn(ghostflowd, ['serve', '--listen', '127.0.0.1:0', '--data', dir, '--workers', '1',
    '--threads-per-job', '1'], { stdio: ['ignore', log, log], env: { ...process.env, OMP_WAIT_POLICY: 'passive' } });
  daemons.push(daemon);
  const addr = await until('listen.addr', () => {
    if (daemon.exitCode !== null) throw new Error('ghostflowd exited: ' + fs.readFileSync(path.join(scratch, 'daemon.log'), 'utf8'));
    const f = path.join(dir, 'listen.addr');
    return fs.existsSync(f) && fs.readFileSync(f, 'utf8').trim();
  }, 30000);
  return `http://${addr.replace(/^.*?(\d+\.\d+\.\d+\.\d+:\d+).*$/s, '$1')}/`;
}

// Jobs small enough for a loaded 2-core machine: quick.json with mesh n 8 (about 0.25 ms a step).
function tinyJob(name, end) {
  const job = JSON.parse(fs.readFileSync(new URL('../../schema/examples/quick.json', import.meta.url), 'utf8'));
  job.name = name;
  job.capsule.mesh.n = 8;
  job.time.end = end;
  return job;
}

async function apiJson(base, p, init) {
  const r = await fetch(base + p.replace(/^\//, ''), init);
  return r.json();
}

async function submitFromForm(page, base, job) {
  await page.goto(base + '#/submit');
  await page.waitForSelector('#example-picker option[value="quick"]', { state: 'attached' });
  await page.fill('#spec-editor', JSON.stringify(job, null, 2));
  await page.click('#submit-job');
}

async function main() {
  const base = await startDaemon();
  console.log('daemon at ' + base);
  context = await chromium.launchPersistentContext(path.join(scratch, 'profile'), {
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1400, height: 1000 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
  const page = context.pages()[0] || await context.newPage();
  const pageErrors = [];
  // The browser logs every 4xx answer; the 422 of the bad spec is expected, nothing else is.
  const expected = /^Failed to load resource: the server responded with a status of 422/;
  page.on('console', m => { if (m.type() === 'error' && !expected.test(m.text())) pageErrors.push(m.text()); });
  page.on('pageerror', e => pageErrors.push(String(e)));

  // 1. A job submitted from the form (a same-origin POST the origin check lets through) is listed.
  await submitFromForm(page, base, tinyJob('browser-long', 60));
  const longId = (await until('the job page after submitting', async () => /#\/jobs\/(\d+)/.exec(page.url())))[1];
  await page.goto(base + '#/');
  const row = await page.waitForSelector(`table.jobs a[href="#/jobs/${longId}"]`, { timeout: 30000 }).catch(() => null);
  const listed = row && (await page.textContent('table.jobs')).includes('browser-long');
  check('the job list shows the submitted job', Boolean(listed));

  // 2. The running job's D(t) plot grows between two polls of the page.
  await page.goto(base + `#/jobs/${longId}`);
  const points = () => page.$eval('#chart-taylor_D', e => Number(e.dataset.points)).catch(() => 0);
  const first = await until('the first samples in the plot', async () => (await points()) || null, 90000);
  let grew = 0;
  try { grew = await until('the plot to grow', async () => { const n = await points(); return n > first ? n : null; }, 90000); } catch {}
  check('a running job\'s plot grows', grew > first, `${first} -> ${grew} points`);
  await page.waitForSelector('#job-status .badge.running', { timeout: 5000 }).catch(() => {});
  await page.screenshot({ path: path.join(shots, 'job-running.png'), fullPage: true });
  await page.click('#cancel-job').catch(() => {});
  await until('the cancel', async () => (await apiJson(base, `/v1/jobs/${longId}`)).status === 'cancelled', 60000);

  // 3. A bad spec shows its error at its path.
  const bad = tinyJob('bad', 0.1);
  bad.capsule.membrane.G = -1;
  await submitFromForm(page, base, bad);
  const item = await page.waitForSelector('#spec-errors li[data-path="/capsule/membrane/G"]', { timeout: 15000 }).catch(() => null);
  const mark = await page.$('#spec-annotated mark[data-path="/capsule/membrane/G"]');
  const itemText = item ? await item.textContent() : '';
  check('a bad spec shows its error path', Boolean(item && mark && itemText.includes('/capsule/membrane/G')), itemText);
  await page.screenshot({ path: path.join(shots, 'submit-error.png'), fullPage: true });

  // 4. A finished job with every output: its references, accuracy, motion, histograms, profiles and snapshots.
  const full = tinyJob('browser-full', 0.5);
  const times = [0.0, 0.25, 0.5];
  full.outputs.histograms = { times, bin_width: 0.002 };
  full.outputs.profiles = { times };
  full.outputs.snapshots = { times };
  full.outputs.reference = 'linear_theory';
  // energy is plotted because the daemon's observable table (GET /v1/schema) lists it, not the page.
  full.outputs.series = [...new Set([...(full.outputs.series || []), 'taylor', 'energy'])];
  const fullId = (await apiJson(base, '/v1/jobs', { method: 'POST', body: JSON.stringify(full) })).id;
  await until('the full job to finish', async () => (await apiJson(base, `/v1/jobs/${fullId}`)).status === 'succeeded', 180000, 500);
  await page.goto(base + `#/jobs/${fullId}`);
  await page.waitForSelector('#accuracy', { timeout: 30000 }).catch(() => {});
  await page.waitForSelector('#snapshots table', { timeout: 30000 }).catch(() => {});
  const parts = await page.evaluate(() => ['#accuracy', '#motion', '#chart-energy', '#chart-histograms', 'svg.loops polygon', '#snapshots a[href$=".pvd"]']
    .map(s => [s, Boolean(document.querySelector(s))]));
  check('a finished job shows accuracy, motion, histograms, profiles and snapshots', parts.every(([, ok]) => ok), JSON.stringify(parts));
  const pvdHref = await page.$eval('#snapshots a[href$=".pvd"]', a => a.href).catch(() => '');
  const pvd = pvdHref ? await (await fetch(pvdHref)).text() : '';
  check('the page links the ParaView collection', (pvd.match(/<DataSet /g) || []).length === 3);
  await page.screenshot({ path: path.join(shots, 'job-finished.png'), fullPage: true });

  // 5. A sweep page draws each child's error against its wall time.
  const sweep = tinyJob('browser-sweep', 0.2);
  sweep.sweep = { 'domain.grid': [12, 16, 20] };
  const sweepId = (await apiJson(base, '/v1/jobs', { method: 'POST', body: JSON.stringify(sweep) })).sweep_id;
  await page.goto(base + `#/sweeps/${sweepId}`);
  const drawn = await page.waitForSelector('#chart-sweep-errors canvas', { timeout: 180000 }).catch(() => null);
  check('a sweep page plots its errors against wall time', Boolean(drawn));
  await page.screenshot({ path: path.join(shots, 'sweep.png'), fullPage: true });

  await page.goto(base + '#/');
  await page.waitForSelector('table.jobs');
  await page.screenshot({ path: path.join(shots, 'jobs.png'), fullPage: true });

  check('the page logged no errors (CSP violations included)', pageErrors.length === 0, pageErrors.join(' | '));

  // 6. A daemon with tokens: the page asks for one, and with it shows the user's jobs.
  const tokenDir = path.join(scratch, 'data-tokens');
  fs.mkdirSync(tokenDir, { recursive: true });
  const created = spawnSync(ghostflowd, ['token', 'create', '--data', tokenDir, '--user', 'alice'], { encoding: 'utf8' });
  const token = (created.stdout || '').trim();
  check('a token is created for the daemon', created.status === 0 && token.length > 0, created.status === 0 ? '' : created.stderr);
  const guarded = await startDaemon(tokenDir);
  const withToken = { headers: { Authorization: 'Bearer ' + token } };
  const ownId = (await apiJson(guarded, '/v1/jobs', { method: 'POST', body: JSON.stringify(tinyJob('alice-job', 0.05)), ...withToken })).id;
  const tokenPage = await context.newPage();
  tokenPage.on('pageerror', e => pageErrors.push(String(e)));
  await tokenPage.goto(guarded + '#/');
  const asked = await tokenPage.waitForSelector('#token-dialog[open]', { timeout: 30000 }).catch(() => null);
  check('without a token the page asks for one', Boolean(asked), asked ? await tokenPage.textContent('#token-reason') : '');
  await tokenPage.screenshot({ path: path.join(shots, 'token-prompt.png'), fullPage: true });
  await tokenPage.fill('#token-input', token);
  await tokenPage.click('#token-form button[type="submit"]');
  const ownRow = await tokenPage.waitForSelector(`table.jobs a[href="#/jobs/${ownId}"]`, { timeout: 30000 }).catch(() => null);
  const closed = await tokenPage.$('#token-dialog[open]') === null;
  check('with the token the page lists the user\'s job and the prompt is gone', Boolean(ownRow) && closed);
  await tokenPage.screenshot({ path: path.join(shots, 'token-accepted.png'), fullPage: true });
}

let failed = false;
try {
  await main();
} catch (e) {
  console.error('FAIL', e);
  failed = true;
} finally {
  if (context) await context.close().catch(() => {});
  for (const d of daemons)
    if (d.exitCode === null) {
      d.kill('SIGTERM');
      await until('ghostflowd to stop', () => d.exitCode !== null || d.signalCode !== null, 20000).catch(() => d.kill('SIGKILL'));
    }
  if (failed || results.some(r => !r.ok)) {
    const log = path.join(scratch, 'daemon.log');
    if (fs.existsSync(log)) console.error('daemon log (tail):\n' + fs.readFileSync(log, 'utf8').slice(-3000));
  }
  fs.rmSync(scratch, { recursive: true, force: true });
}
const passed = results.filter(r => r.ok).length;
console.log(`${passed} passed, ${results.length - passed + (failed ? 1 : 0)} failed`);
process.exit(failed || passed !== results.length ? 1 : 0);
