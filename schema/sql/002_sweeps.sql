-- 002: sweeps. One submission with "sweep": {"domain.grid": [32, 64], ...} becomes one row here
-- and one ordinary job per combination of values, each pointing back at its sweep and carrying
-- its own settings. Jobs submitted alone keep sweep_id NULL.

CREATE TABLE sweeps (
  id         INTEGER PRIMARY KEY AUTOINCREMENT,  -- its own id space, separate from jobs
  name       TEXT NOT NULL,
  spec       TEXT NOT NULL,                      -- the submission as sent (with "sweep", without "priority")
  axes       TEXT NOT NULL,                      -- JSON [{"path": "domain.grid", "values": [32, 64]}, ...]
  created_at REAL NOT NULL
);

ALTER TABLE jobs ADD COLUMN sweep_id INTEGER REFERENCES sweeps (id);
ALTER TABLE jobs ADD COLUMN sweep_settings TEXT;  -- JSON {"domain.grid": 32, ...} of this child

CREATE INDEX jobs_by_sweep ON jobs (sweep_id, id) WHERE sweep_id IS NOT NULL;
