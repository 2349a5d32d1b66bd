// #/jobs/ID : one job, live while it runs (status, progress, ETA, and its series growing as they
// are stored), and once it has finished its references, accuracy, motion, strain histograms,
// shear-plane profiles and snapshots.
import { api, ApiError, link } from './api.js';
import { timeChart, loopsFigure } from './charts.js';
import { clear, el, keyValueTable, table } from './dom.js';
import { isFinished, num } from './format.js';
import { plottedColumns, SeriesFollower } from './job_series.js';
import { poll } from './poller.js';
import { accuracyBlock, finalBlock, motionBlock, problemsBlock, referenceCurves } from './result_view.js';
import { etaText, progressBar, statusBadge } from './status_view.js';

function header(job) {
  const p = job.progress || {};
  const rows = [
    ['status', statusBadge(job.status)],
    ['progress', progressBar(job)],
    ['γ̇t', `${num(p.t, 4)} of ${num(p.t_end, 4)}`],
    [job.status === 'running' ? 'ETA' : 'time', etaText(job)],
    ['created', job.created_at || '–'],
  ];
  if (job.sweep_id) rows.push(['sweep', el('a', { href: `#/sweeps/${job.sweep_id}` }, `sweep ${job.sweep_id}`)]);
  if (job.error) rows.push(['error', `${job.error.code}: ${job.error.message}`]);
  return keyValueTable(rows);
}

// A plot of each column the job records (`plotted`, from plottedColumns()); with the result, each
// also gets its references.
class SeriesCharts {
  constructor(container, follower, plotted) {
    this.container = container;
    this.follower = follower;
    this.plotted = plotted;
    this.charts = null;
    this.result = null;
  }

  draw() {
    const columns = this.plotted.filter(p => this.follower.columns[p.column]);
    if (!this.charts) {
      clear(this.container);
      this.charts = columns.map(p => {
        const refs = this.result ? referenceCurves(this.result, p) : [];
        const specs = [{ label: 'this run', kind: 'line' }].concat(refs.map(r => ({ label: r.label, kind: r.kind })));
        return { p, refs, chart: timeChart(this.container, { id: `chart-${p.column}`, title: p.title, yLabel: p.yLabel, seriesSpecs: specs }) };
      });
    }
    for (const { p, refs, chart } of this.charts)
      chart.update([[this.follower.t, this.follower.columns[p.column]]].concat(refs.map(r => [r.xs, r.ys])));
  }

  withResult(result) {
    this.result = result;
    this.charts = null;  // rebuilt with the reference series
    this.draw();
  }
}

function histogramsSection(box, histograms) {
  clear(box);
  if (!histograms.length) return;
  box.append(el('h2', {}, 'Strain histograms'));
  const chart = timeChart(box, {
    id: 'chart-histograms', title: 'Area-weighted distribution of E/E₀ − 1', xLabel: 'E/E₀ − 1', yLabel: 'fraction',
    seriesSpecs: histograms.map(h => ({ label: `γ̇t = ${h.t}`, kind: 'linepoints' })),
  });
  chart.update(histograms.map(h => [h.centres, h.weights]));
}

function profilesSection(box, profiles) {
  clear(box);
  if (!profiles.length) return;
  box.append(el('h2', {}, 'Shear-plane profiles'));
  loopsFigure(box, { title: 'Section of the membrane by the shear plane (x: flow, y: gradient)', loopsByTime: profiles });
}

function snapshotsSection(box, listing) {
  clear(box);
  if (!listing.snapshots.length) return;
  box.append(el('h2', {}, 'Snapshots'),
    el('p', {}, el('a', { href: link(listing.collection.url), download: listing.collection.name }, listing.collection.name),
      ' opens them all in ParaView as one time series (download it beside the .vtp files), or: ',
      el('code', {}, `ghostflow fetch ${listing.id} --what snapshots -o DIR`)),
    table(['γ̇t', 'legacy VTK', 'VTK XML', 'size'], listing.snapshots.map(s => [
      num(s.t, 6),
      el('a', { href: link(s.url), download: s.name }, s.name),
      el('a', { href: link(s.vtp.url), download: s.vtp.name }, s.vtp.name),
      `${(s.bytes / 1024).toFixed(0)} KiB`])));
}

async function cancel(id, button) {
  button.disabled = true;
  try { await api(`/v1/jobs/${id}/cancel`, { method: 'POST' }); } catch (e) { button.after(el('span', { class: 'error' }, ' ' + e.message)); }
}

export function renderJob(root, id) {
  const title = el('h1', {}, `Job ${id}`);
  const head = el('section', { id: 'job-status' });
  const actions = el('p', { class: 'buttons' });
  const problems = el('div');
  const charts = el('section', { id: 'charts', class: 'charts' });
  const blocks = el('div', { class: 'blocks' });
  const histograms = el('section', { id: 'histograms' }), profiles = el('section', { id: 'profiles' });
  const snapshots = el('section', { id: 'snapshots' });
  clear(root).append(title, head, actions, problems, charts, blocks, histograms, profiles, snapshots);

  let follower = new SeriesFollower(id), plots = null;
  let attempts = null, outputsFetched = false, ticks = 0;

  async function fetchOutputs() {
    const [h, p, s] = await Promise.all([api(`/v1/jobs/${id}/histograms`), api(`/v1/jobs/${id}/profiles`), api(`/v1/jobs/${id}/snapshots`)]);
    histogramsSection(histograms, h.histograms);
    profilesSection(profiles, p.profiles);
    snapshotsSection(snapshots, s);
  }

  async function showResult(job) {
    if (job.status === 'cancelled' && !(job.progress && job.progress.step)) return;
    const result = await api(`/v1/jobs/${id}/result`);
    plots.withResult(result);
    clear(blocks).append(...[accuracyBlock(result), motionBlock(result), finalBlock(result)].filter(Boolean));
    const p = problemsBlock(result);
    clear(problems).append(...(p ? [p] : []));
  }

  return poll(async () => {
    if (!plots) plots = new SeriesCharts(charts, follower, await plottedColumns());
    let job;
    try {
      job = await api(`/v1/jobs/${id}`);
    } catch (e) {
      if (e instanceof ApiError && e.status === 404) { clear(head).append(el('p', { class: 'error' }, e.message)); return false; }
      throw e;
    }
    title.textContent = `Job ${job.id}: ${job.name || '(unnamed)'}`;
    clear(head).append(header(job));
    clear(actions);
    if (!isFinished(job.status))
      actions.append(el('button', { type: 'button', id: 'cancel-job', onclick: e => cancel(id, e.target) }, 'Cancel'));
    if (attempts !== null && job.attempts !== attempts) {  // run again from t = 0 after a restart
      follower = new SeriesFollower(id);
      plots = new SeriesCharts(charts, follower, plots.plotted);
    }
    attempts = job.attempts;
    if (job.status !== 'queued' && (await follower.fetchNew()) > 0) plots.draw();
    // Histograms, profiles and snapshots come a few times a run: every fifth tick is often enough.
    if (!outputsFetched && (isFinished(job.status) || (job.status === 'running' && ticks % 5 === 0))) {
      outputsFetched = isFinished(job.status);
      await fetchOutputs();
    }
    ++ticks;
    if (isFinished(job.status)) {
      await showResult(job);
      return false;  // nothing changes any more
    }
  }, 1000);
}
