// Runs `tick` now and then every `interval_ms` until stopped (the page left) or `tick` returns
// false (nothing left to follow). A tick never overlaps the previous one.
export function poll(tick, interval_ms) {
  let stopped = false, timer = null;
  async function run() {
    if (stopped) return;
    let again = true;
    try { again = (await tick()) !== false; } catch (e) { console.warn('poll', e); }
    if (!stopped && again) timer = setTimeout(run, interval_ms);
  }
  run();
  return () => { stopped = true; clearTimeout(timer); };
}
