-- 008: the grids whose FFTW plans this daemon's wisdom file holds (server/api/fft_plan_record.hpp),
-- so that a dry run or a plan prices a grid seen before at the cost of reading its wisdom rather
-- than of measuring its plans again. One row per grid, thread count and solver (Stokes and
-- Navier-Stokes plan different transforms: out of place and pruned, or in place), with the strongest
-- planning effort a job that succeeded has made them with (sim::FftPlanning: 0 estimate, 1
-- measure, 2 patient). Emptied at a start that finds no wisdom file.

CREATE TABLE fft_plans (
  grid INTEGER NOT NULL,
  threads INTEGER NOT NULL,
  navier_stokes INTEGER NOT NULL,  -- 0 Stokes, 1 Navier-Stokes (reynolds > 0)
  planning INTEGER NOT NULL,
  recorded_at REAL NOT NULL,
  PRIMARY KEY (grid, threads, navier_stokes)
);
