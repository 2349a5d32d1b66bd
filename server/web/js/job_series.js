// A job's time series, followed while it runs: each fetch asks only for the samples after the
// last one it has (after_seq), page by page, and appends them.
import { api } from './api.js';

// The columns the job page plots, each with the `final` key and the offset that turn a
// comparison's value (a change, A/A0 - 1) into the series' unit (a ratio, A/A0).
export const PLOTTED = [
  { column: 'taylor_D', title: 'Taylor deformation D(t)', yLabel: 'D', finalKey: 'taylor_D', offset: 0 },
  { column: 'inclination_deg', title: 'Inclination', yLabel: 'θ (degrees)', finalKey: 'inclination_deg', offset: 0 },
  { column: 'area_ratio', title: 'Area A/A₀', yLabel: 'A/A₀', finalKey: 'area_change', offset: 1 },
  { column: 'volume_ratio', title: 'Volume V/V₀', yLabel: 'V/V₀', finalKey: 'volume_change', offset: 1 },
];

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
