// A job's state as the lists and the job page show it: a badge, a progress bar, the ETA.
import { el } from './dom.js';
import { duration, percent } from './format.js';

export function statusBadge(status) { return el('span', { class: `badge ${status}` }, status); }

export function progressBar(job) {
  const p = job.progress || {};
  const fraction = job.status === 'succeeded' ? 1 : (p.fraction || 0);
  return el('span', { class: 'progress', title: `step ${p.step ?? 0} of ${p.steps_total ?? '?'}` },
    el('progress', { max: '1', value: String(fraction) }), ' ', percent(fraction));
}

// "ETA 2 min 5 s" while running; how long it ran once it has finished.
export function etaText(job) {
  const p = job.progress || {};
  if (job.status === 'running') return typeof p.eta_s === 'number' ? duration(p.eta_s) : 'estimating…';
  if (job.status === 'queued') return 'queued';
  return typeof job.wall_s === 'number' ? `ran ${duration(job.wall_s)}` : '–';
}
