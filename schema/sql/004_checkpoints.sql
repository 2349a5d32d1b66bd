-- 004: checkpoints of running jobs. At most one per job, its latest: the engine's state at the end
-- of a step (an opaque blob the engine reads back), written in the same transaction as every
-- output produced before it. The next seq of each output table at that moment tells which stored
-- rows came after it (and are deleted when the job resumes), so a resumed job's seq stays
-- contiguous. Deleted when the job finishes.

CREATE TABLE checkpoints (
  job_id        INTEGER PRIMARY KEY REFERENCES jobs (id) ON DELETE CASCADE,
  step          INTEGER NOT NULL,
  t             REAL    NOT NULL,                    -- gamma_dot * t at that step
  sample_seq    INTEGER NOT NULL,                    -- rows with seq >= these came after it
  histogram_seq INTEGER NOT NULL,
  profile_seq   INTEGER NOT NULL,
  snapshots     TEXT    NOT NULL,                    -- JSON [[t, "file"], ...] written before it
  state         BLOB    NOT NULL,
  written_at    REAL    NOT NULL
);
