// Numbers, times and states as the page shows them.

export function num(v, digits = 4) {
  if (typeof v !== 'number' || !isFinite(v)) return '–';
  if (v !== 0 && (Math.abs(v) < 1e-3 || Math.abs(v) >= 1e5)) return v.toExponential(digits - 1);
  return String(Number(v.toPrecision(digits)));
}

export function percent(fraction) {
  return typeof fraction === 'number' ? (100 * fraction).toFixed(1) + ' %' : '–';
}

// 4.58 -> "5 s", 125 -> "2 min 5 s", 7300 -> "2 h 2 min".
export function duration(seconds) {
  if (typeof seconds !== 'number' || !isFinite(seconds) || seconds < 0) return '–';
  const s = Math.round(seconds);
  if (s < 60) return `${s} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min ${s % 60} s`;
  return `${Math.floor(s / 3600)} h ${Math.floor((s % 3600) / 60)} min`;
}

export function isFinished(status) { return ['succeeded', 'failed', 'cancelled'].includes(status); }
