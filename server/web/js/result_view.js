// The parts of a finished job's result that are read rather than plotted: the accuracy block
// (its error against the reference), the motion regime, the final values, warnings and errors.
import { el, keyValueTable, table } from './dom.js';
import { num } from './format.js';

const REFERENCE_NAMES = {
  linear_theory: 'linear theory (Barthès-Biesel & Rallison)',
  paper: 'the paper (Eggleton & Popel 1998)',
  richardson: 'Richardson extrapolation of its sweep',
  none: 'none',
};
export function referenceName(r) { return REFERENCE_NAMES[r] || r; }

export function accuracyBlock(result) {
  const a = result.accuracy;
  if (!a) return null;
  const box = el('section', { id: 'accuracy' }, el('h2', {}, 'Accuracy'),
    el('p', {}, 'Reference: ', el('strong', {}, referenceName(a.reference))));
  const errors = Object.entries(a.errors || {});
  if (errors.length) box.append(keyValueTable(errors.map(([k, v]) => [k, num(v, 3)])));
  if (Array.isArray(a.comparisons) && a.comparisons.length)
    box.append(table(['reference', 'quantity', 'γ̇t', 'ours', 'reference value', 'difference', 'relative error', 'source'],
      a.comparisons.map(c => [c.reference, c.quantity, num(c.t, 3), num(c.ours), num(c.value), num(c.difference, 3),
        num(c.rel_error, 3), c.source || ''])));
  box.append(el('p', { class: 'muted' }, `cost: ${num(a.wall_s, 3)} s wall time, ${a.steps ?? '–'} steps`));
  if (a.note) box.append(el('p', { class: 'note' }, a.note));
  return box;
}

export function motionBlock(result) {
  const m = result.motion;
  if (!m) return null;
  const rows = Object.entries(m).filter(([k]) => k !== 'regime')
    .map(([k, v]) => [k, typeof v === 'number' ? num(v) : Array.isArray(v) ? v.map(x => num(x)).join(' … ') : String(v)]);
  return el('section', { id: 'motion' }, el('h2', {}, 'Motion'),
    el('p', {}, 'Regime: ', el('strong', { class: `regime ${m.regime}` }, m.regime)), keyValueTable(rows));
}

export function finalBlock(result) {
  if (!result.final) return null;
  return el('section', { id: 'final' }, el('h2', {}, 'Final values'),
    keyValueTable(Object.entries(result.final).map(([k, v]) => [k, num(v)])));
}

export function problemsBlock(result) {
  const items = [];
  if (result.error) items.push(el('li', { class: 'error' }, `${result.error.code}: ${result.error.message}`));
  for (const w of result.warnings || []) items.push(el('li', { class: 'warning' }, `${w.code}: ${w.message}`));
  return items.length ? el('section', { id: 'problems' }, el('ul', {}, items)) : null;
}

// What to draw beside each plotted series: the linear-theory curve of D, and each comparison
// as a point at its time. Returns [{label, kind, xs, ys}].
export function referenceCurves(result, plotted) {
  const curves = [];
  const lin = result.reference && result.reference.linear_theory;
  if (plotted.column === 'taylor_D' && lin) curves.push({ label: 'linear theory', kind: 'line', xs: lin.t, ys: lin.taylor_D });
  const byReference = {};
  for (const c of (result.accuracy && result.accuracy.comparisons) || []) {
    if (c.quantity !== plotted.finalKey || typeof c.value !== 'number') continue;
    const t = typeof c.t === 'number' ? c.t : result.final && result.final.t;
    (byReference[c.reference] ||= []).push([t, c.value + plotted.offset]);
  }
  for (const [ref, points] of Object.entries(byReference)) {
    if (ref === 'linear_theory' && lin && plotted.column === 'taylor_D') continue;  // the curve says it
    points.sort((a, b) => a[0] - b[0]);
    curves.push({ label: ref === 'paper' ? 'the paper' : ref.replace('_', ' '), kind: 'points',
      xs: points.map(p => p[0]), ys: points.map(p => p[1]) });
  }
  return curves;
}
