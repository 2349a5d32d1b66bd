-- 001: the job store of ghostflowd.
-- One row per job in `jobs`; what a run produces (series samples, strain histograms, shear-plane
-- profiles) in tables keyed by (job_id, seq), so a client can follow a running job and a requeued
-- job's partial outputs can be deleted in one statement each. Times are Unix seconds (UTC, REAL);
-- JSON documents are stored as text (SQLite's json_extract reads them).

CREATE TABLE jobs (
  id              INTEGER PRIMARY KEY AUTOINCREMENT,  -- AUTOINCREMENT: ids are never reused
  name            TEXT    NOT NULL,
  status          TEXT    NOT NULL
                  CHECK (status IN ('queued', 'running', 'succeeded', 'failed', 'cancelled')),
  priority        INTEGER NOT NULL DEFAULT 0,         -- higher runs first; FIFO within a priority
  spec            TEXT    NOT NULL,                   -- the job as submitted (without "priority")
  normalised_spec TEXT    NOT NULL,                   -- the spec as it runs, every default filled in
  created_at      REAL    NOT NULL,
  started_at      REAL,                               -- of the current (or last) attempt
  finished_at     REAL,
  error           TEXT,                               -- {"code", "message", ...} of a failed or cancelled run
  result          TEXT,                               -- the result JSON, once finished
  progress        TEXT,                               -- {"step", "steps_total", "t", ...}, the latest flush
  attempts        INTEGER NOT NULL DEFAULT 0          -- runs started (a restart starts another)
);
-- The queue: the next job is the first queued row by (priority desc, id).
CREATE INDEX jobs_by_status ON jobs (status, priority DESC, id);

-- One row per sample of the time series; `values_json` holds only the fields the job asked for,
-- e.g. {"taylor_D": 0.1, "area_ratio": 1.001}. seq counts from 0 without gaps.
CREATE TABLE samples (
  job_id      INTEGER NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
  seq         INTEGER NOT NULL,
  t           REAL    NOT NULL,                       -- gamma_dot * t
  values_json TEXT    NOT NULL,
  PRIMARY KEY (job_id, seq)
) WITHOUT ROWID;

CREATE TABLE histograms (
  job_id    INTEGER NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
  seq       INTEGER NOT NULL,
  t         REAL    NOT NULL,
  bin_width REAL    NOT NULL,
  centres   TEXT    NOT NULL,                         -- JSON array of E/E0 - 1 bin centres
  weights   TEXT    NOT NULL,                         -- JSON array, area fraction per bin
  PRIMARY KEY (job_id, seq)
) WITHOUT ROWID;

CREATE TABLE profiles (
  job_id INTEGER NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
  seq    INTEGER NOT NULL,
  t      REAL    NOT NULL,
  loops  TEXT    NOT NULL,                            -- JSON [[[x, y], ...], ...], box coordinates
  PRIMARY KEY (job_id, seq)
) WITHOUT ROWID;

-- The lifecycle of each job: submitted, started, cancel requested, requeued after restart, ...
CREATE TABLE events (
  id     INTEGER PRIMARY KEY,
  job_id INTEGER NOT NULL REFERENCES jobs (id) ON DELETE CASCADE,
  at     REAL    NOT NULL,
  event  TEXT    NOT NULL,
  detail TEXT    NOT NULL DEFAULT ''
);
CREATE INDEX events_by_job ON events (job_id, id);
