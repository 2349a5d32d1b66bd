// #/ : every job, newest first, with its state, progress and ETA, and the sweeps; refreshed
// every two seconds.
import { api } from './api.js';
import { clear, el, table } from './dom.js';
import { num } from './format.js';
import { poll } from './poller.js';
import { etaText, progressBar, statusBadge } from './status_view.js';

function jobRow(job) {
  const p = job.progress || {};
  return [
    el('a', { href: `#/jobs/${job.id}` }, job.id),
    el('a', { href: `#/jobs/${job.id}` }, job.name || '(unnamed)'),
    statusBadge(job.status),
    progressBar(job),
    `${num(p.t, 3)} / ${num(p.t_end, 3)}`,
    etaText(job),
    job.sweep_id ? el('a', { href: `#/sweeps/${job.sweep_id}` }, `sweep ${job.sweep_id}`) : '',
  ];
}

function sweepRow(sweep) {
  const counts = sweep.counts || {};
  return [
    el('a', { href: `#/sweeps/${sweep.id}` }, sweep.id),
    sweep.name || '',
    statusBadge(sweep.status),
    Object.entries(counts).filter(([, n]) => n > 0).map(([s, n]) => `${n} ${s}`).join(', '),
  ];
}

export function renderJobs(root) {
  const jobsBox = el('section', { id: 'jobs' }), sweepsBox = el('section', { id: 'sweeps' });
  clear(root).append(el('h1', {}, 'Jobs'), jobsBox, sweepsBox);
  return poll(async () => {
    const [jobs, sweeps] = await Promise.all([api('/v1/jobs', { query: { limit: 100 } }), api('/v1/sweeps', { query: { limit: 50 } })]);
    clear(jobsBox).append(jobs.jobs.length
      ? table(['ID', 'name', 'status', 'progress', 'γ̇t', 'ETA', 'sweep'], jobs.jobs.map(jobRow), 'grid jobs')
      : el('p', { class: 'muted' }, 'No jobs yet: ', el('a', { href: '#/submit' }, 'submit one'), '.'));
    if (jobs.total > jobs.jobs.length) jobsBox.append(el('p', { class: 'muted' }, `${jobs.jobs.length} of ${jobs.total} shown`));
    clear(sweepsBox);
    if (sweeps.sweeps && sweeps.sweeps.length)
      sweepsBox.append(el('h2', {}, 'Sweeps'), table(['ID', 'name', 'status', 'children'], sweeps.sweeps.map(sweepRow)));
  }, 2000);
}
