-- 007: the planner also learns from finished refinement sweeps. A sweep along one refinement axis
-- (domain.grid, capsule.mesh.n or time.dt) gives, for each child, its relative error against the
-- sweep's Richardson extrapolation: rows in error_observations with source 'richardson' (job_id
-- the child). A sweep is read once, when all its children have finished.

CREATE TABLE error_model_scanned_sweeps (sweep_id INTEGER PRIMARY KEY);
