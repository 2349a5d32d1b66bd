-- 013: a finished sweep's table (wire/sweep_table.hpp), kept once made: every child's result asks
-- for it (its Richardson comparison), and making it reads every child's summary. Written only
-- while every child it counts is finished; deleting a child drops it.

ALTER TABLE sweeps ADD COLUMN finished_table TEXT;
