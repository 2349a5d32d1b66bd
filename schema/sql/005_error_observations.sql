-- 005: the planner's error model (server/plan/error_model.hpp). One row per axis and quantity of
-- a finished job whose result estimated or measured its own error: a companion run (its axis's
-- estimate) or, later, a refinement sweep's Richardson comparison. The planner refreshes it from
-- the jobs that finished since it last looked (error_model_scanned) and fits its constants on the
-- rows of similar scenes.

CREATE TABLE error_observations (
  job_id INTEGER NOT NULL,
  source TEXT NOT NULL,          -- companion
  axis TEXT NOT NULL,            -- grid, mesh, dt
  quantity TEXT NOT NULL,        -- a final-value key
  shape TEXT NOT NULL,
  law TEXT NOT NULL,
  ca REAL NOT NULL,
  basis REAL NOT NULL,           -- h, n^-2 or (dt/tau)^p of the job
  axis_order REAL NOT NULL,
  rel_error REAL NOT NULL,
  PRIMARY KEY (job_id, source, axis, quantity)
);
CREATE INDEX error_observations_class ON error_observations (shape, law, quantity);

-- Finished jobs already read into error_observations (with or without rows).
CREATE TABLE error_model_scanned (job_id INTEGER PRIMARY KEY);
