// Plots with uPlot (vendored under static/vendor/uplot): time series that grow while a job
// runs, reference curves and points beside them, and log-log error plots. Each chart's element
// carries data-points (how many samples its first series holds), which the browser test reads.

import { el } from './dom.js';

const COLOURS = ['#1f6fb2', '#d1495b', '#2e933c', '#8f5db7', '#e08e0b', '#444'];

// Two charts side by side on a wide page, one on a narrow one.
function width(container) { return Math.max(320, Math.min(((container.clientWidth || 1200) - 60) / 2, 620)); }

// Tick labels with as many decimals as the spacing of the ticks needs: a volume ratio that stays
// within 1e-4 of 1 is labelled 0.9999, 1, not 1, 1, 1.
function tickLabels(u, splits) {
  const step = splits.length > 1 ? Math.abs(splits[1] - splits[0]) : 0;
  // Enough decimals to write the step exactly: 0.25 needs 2, 5e-5 needs 5.
  let decimals = step > 0 ? Math.max(0, -Math.floor(Math.log10(step))) : 0;
  while (step > 0 && decimals < 12 && Math.abs(step * 10 ** decimals - Math.round(step * 10 ** decimals)) > 1e-6) ++decimals;
  return splits.map(v => (v === null ? '' : Math.abs(v) >= 1e5 || (v !== 0 && Math.abs(v) < 1e-4) ? v.toExponential(1) : v.toFixed(decimals)));
}

// seriesSpecs: [{label, kind: 'line' | 'points' | 'linepoints', colour}]
function uplotSeries(seriesSpecs) {
  return [{}].concat(seriesSpecs.map((s, i) => {
    const stroke = s.colour || COLOURS[i % COLOURS.length];
    if (s.kind === 'points')
      return { label: s.label, stroke, fill: stroke, width: 0, paths: () => null, points: { show: true, size: 9 } };
    if (s.kind === 'linepoints')  // a few values each (a histogram's bins): each one shown
      return { label: s.label, stroke, width: 1.5, spanGaps: true, points: { show: true, size: 5 } };
    return { label: s.label, stroke, width: 1.5, spanGaps: true, points: { show: false } };
  }));
}

// A chart of y against gamma_dot*t. `update(curves)` redraws it; curves: one [xs, ys] per series
// spec, each with its own xs (uPlot.join aligns them on one x axis).
export function timeChart(container, { title, yLabel, seriesSpecs, id, xLabel = 'γ̇t', logX = false, logY = false }) {
  const box = el('div', { class: 'chart', id, dataset: { points: '0' } });
  container.append(box);
  const opts = {
    title, width: width(container), height: 260,
    scales: { x: { time: false, distr: logX ? 3 : 1 }, y: { distr: logY ? 3 : 1 } },
    axes: [{ label: xLabel, values: logX ? undefined : tickLabels }, { label: yLabel, size: 70, values: logY ? undefined : tickLabels }],
    series: uplotSeries(seriesSpecs),
    legend: { live: false },
  };
  let plot = null;
  return {
    element: box,
    update(curves) {
      const usable = curves.map(([xs, ys]) => [xs || [], ys || []]);
      const data = window.uPlot.join(usable.map(([xs, ys]) => [xs, ys]));
      box.dataset.points = String(usable[0][0].length);
      if (!plot) plot = new window.uPlot(opts, data, box);
      else plot.setData(data);
    },
  };
}

// A non-monotonic curve (a shear-plane section) drawn as SVG with equal axes, so that the shape
// is not stretched.
export function loopsFigure(container, { title, loopsByTime }) {
  const ns = 'http://www.w3.org/2000/svg';
  const all = loopsByTime.flatMap(p => p.loops.flat());
  if (!all.length) return;
  const xs = all.map(p => p[0]), ys = all.map(p => p[1]);
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const pad = 0.05 * Math.max(x1 - x0, y1 - y0, 1e-9);
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('viewBox', `${x0 - pad} ${-(y1 + pad)} ${x1 - x0 + 2 * pad} ${y1 - y0 + 2 * pad}`);
  svg.setAttribute('class', 'loops');
  loopsByTime.forEach((profile, i) => {
    const colour = COLOURS[i % COLOURS.length];
    for (const loop of profile.loops) {
      const line = document.createElementNS(ns, 'polygon');
      line.setAttribute('points', loop.map(([x, y]) => `${x},${-y}`).join(' '));
      line.setAttribute('stroke', colour);
      line.setAttribute('fill', 'none');
      line.setAttribute('vector-effect', 'non-scaling-stroke');
      svg.append(line);
    }
  });
  const legend = el('p', { class: 'legend' }, loopsByTime.map((p, i) =>
    el('span', { class: 'swatch', dataset: { colour: String(i % COLOURS.length) } }, `γ̇t = ${p.t}`)));
  container.append(el('figure', { class: 'profiles' }, el('figcaption', {}, title), svg, legend));
}
