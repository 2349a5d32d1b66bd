// #/sweeps/ID : a sweep's children (one row each: settings, state, wall time, values and their
// errors) and each child's error against the wall time it cost, on log axes, refreshed until
// every child has finished.
import { api } from './api.js';
import { timeChart } from './charts.js';
import { clear, el, keyValueTable, table } from './dom.js';
import { num } from './format.js';
import { poll } from './poller.js';
import { statusBadge } from './status_view.js';

function rowError(row, quantity) {
  const own = row.accuracy && row.accuracy.errors && row.accuracy.errors[quantity];
  if (typeof own === 'number') return own;
  const r = row.richardson_errors && row.richardson_errors[quantity];
  return typeof r === 'number' ? r : undefined;
}

function settingsText(settings) {
  return Object.entries(settings || {}).map(([k, v]) => `${k} = ${typeof v === 'object' ? JSON.stringify(v) : v}`).join(', ');
}

function errorPlot(box, table_, quantity) {
  const points = (table_.rows || [])
    .map(r => ({ wall: r.wall_s, error: rowError(r, quantity) }))
    .filter(p => p.wall > 0 && p.error > 0)
    .sort((a, b) => a.wall - b.wall);
  if (!points.length) {
    box.append(el('p', { class: 'muted' }, `No child has an error of ${quantity} yet: the plot appears once they have finished.`));
    return;
  }
  const chart = timeChart(box, {
    id: 'chart-sweep-errors', title: `Relative error of ${quantity} against wall time`, xLabel: 'wall time (s)',
    yLabel: 'relative error', logX: true, logY: true, seriesSpecs: [{ label: quantity, kind: 'points' }],
  });
  chart.update([[points.map(p => p.wall), points.map(p => p.error)]]);
}

function rowsTable(t, quantity) {
  return table(['job', 'settings', 'status', 'wall (s)', 'steps', quantity, 'relative error', 'reference'],
    (t.rows || []).map(r => [
      el('a', { href: `#/jobs/${r.id}` }, r.id), settingsText(r.settings), statusBadge(r.status), num(r.wall_s, 3),
      r.steps ?? '–', num(r.values && r.values[quantity], 5), num(rowError(r, quantity), 3),
      (r.accuracy && r.accuracy.reference) || '–']), 'grid sweep-table');
}

export function renderSweep(root, id) {
  const head = el('section', { id: 'sweep-status' }), plot = el('section', { id: 'sweep-plot' });
  const rows = el('section', { id: 'sweep-rows' });
  let quantity = null;
  clear(root).append(el('h1', {}, `Sweep ${id}`), head, plot, rows);
  return poll(async () => {
    const [sweep, t] = await Promise.all([api(`/v1/sweeps/${id}`), api(`/v1/sweeps/${id}/table`)]);
    const quantities = t.quantities || [];
    if (!quantity || !quantities.includes(quantity)) quantity = quantities.includes('taylor_D') ? 'taylor_D' : quantities[0];
    const picker = el('select', { id: 'sweep-quantity', onchange: e => { quantity = e.target.value; draw(); } },
      quantities.map(q => el('option', { value: q, selected: q === quantity }, q)));
    function draw() {
      clear(plot);
      if (quantity) { plot.append(el('p', {}, el('label', {}, 'quantity ', picker))); errorPlot(plot, t, quantity); }
      clear(rows).append(rowsTable(t, quantity || 'taylor_D'));
      if (t.extrapolated) rows.append(el('h2', {}, 'Richardson extrapolation'),
        keyValueTable(Object.entries(t.extrapolated).map(([k, v]) => [k, num(v, 6)])));
      if (t.note) rows.append(el('p', { class: 'note' }, t.note));
    }
    clear(head).append(el('h2', {}, sweep.name || ''), keyValueTable([
      ['status', statusBadge(sweep.status)],
      ['children', Object.entries(sweep.counts || {}).filter(([, n]) => n).map(([s, n]) => `${n} ${s}`).join(', ')],
      ['axes', (sweep.axes || []).map(a => `${a.path}: ${JSON.stringify(a.values)}`).join('; ')],
    ]));
    draw();
    const c = sweep.counts || {};
    return (c.queued || 0) + (c.running || 0) > 0;
  }, 3000);
}
