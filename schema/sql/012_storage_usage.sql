-- 012: what each job keeps on disk, for the per-user storage quota (--max-stored-per-user).
-- stored_bytes: its rows in this store (spec, result, summary, samples, histograms, profiles,
-- checkpoint), kept by JobStore as they are written and counted again exactly when a job ends or
-- is requeued; snapshot_bytes: its VTK files under snapshots/<id>/, counted by the daemon (at
-- every start, and when the job ends). Sizes are those of the stored text and blobs.

ALTER TABLE jobs ADD COLUMN stored_bytes INTEGER NOT NULL DEFAULT 0;
ALTER TABLE jobs ADD COLUMN snapshot_bytes INTEGER NOT NULL DEFAULT 0;

UPDATE jobs SET stored_bytes =
    coalesce(length(spec), 0) + coalesce(length(normalised_spec), 0) + coalesce(length(result), 0)
  + coalesce(length(summary), 0) + coalesce(length(progress), 0)
  + (SELECT coalesce(sum(length(values_json) + 24), 0) FROM samples WHERE job_id = jobs.id)
  + (SELECT coalesce(sum(length(centres) + length(weights) + 32), 0) FROM histograms WHERE job_id = jobs.id)
  + (SELECT coalesce(sum(length(loops) + 24), 0) FROM profiles WHERE job_id = jobs.id)
  + (SELECT coalesce(sum(length(state) + length(snapshots)), 0) FROM checkpoints WHERE job_id = jobs.id);
