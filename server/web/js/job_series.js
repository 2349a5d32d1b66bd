// A job's time series, followed while it runs: each fetch asks only for the samples after the
// last one it has (after_seq), page by page, and appends them.
import { api } from './api.js';

// Titles for the columns read most; any other column is titled by its observable's help line.
const LABELS = {
  taylor_D: { title: 'Taylor deformation D(t)', yLabel: 'D' },
  inclination_deg: { title: 'Inclination', yLabel: 'θ (degrees)' },
  area_ratio: { title: 'Area A/A₀', yLabel: 'A/A₀' },
  volume_ratio: { title: 'Volume V/V₀', yLabel: 'V/V₀' },
};

let plotted = null;

// The columns the job page plots, from the daemon's observable table (GET /v1/schema): every
// column of every observable, each with the `final` key it ends as and the offset that turns a
// comparison's value (a change, A/A0 - 1) into the series' unit (a ratio, A/A0).
export async function plottedColumns() {
  if (plotted) return plotted;
  const schema = await api('/v1/schema');
  const columns = [];
  for (const o of schema.observables || [])
    for (const column of o.columns) {
      const final = (o.finals || []).find(f => f.column === column);
      const label = LABELS[column] || { title: o.help, yLabel: o.unit ? `${column} (${o.unit})` : column };
      columns.push({ column, ...label, finalKey: final ? final.key : null, offset: final ? final.offset : 0 });
    }
  plotted = columns;
  return plotted;
}

export class SeriesFollower {
  constructor(jobId) {
    this.jobId = jobId;
    this.lastSeq = -1;
    this.columns = {};  // name -> values, aligned with this.t
    this.t = [];
  }

  // Fetches what was stored since the last call; resolves to how many samples it added.
  async fetchNew() {
    let added = 0;
    for (let page = 0; page < 100; ++page) {
      const query = { limit: 5000 };
      if (this.lastSeq >= 0) query.after_seq = this.lastSeq;
      const r = await api(`/v1/jobs/${this.jobId}/series`, { query });
      const s = r.series || {};
      const seq = s.seq || [];
      this.t.push(...(s.t || []));
      for (const c of r.columns || []) (this.columns[c] ||= []).push(...(s[c] || []));
      added += seq.length;
      if (seq.length) this.lastSeq = seq[seq.length - 1];
      if (r.next_after_seq === undefined) break;
    }
    return added;
  }
}
