-- 010: each finished job's result without its time series, histograms and profiles (the same for
-- each entry of capsules[]): what a sweep's table and the planner read, so that neither parses
-- every sample of every child. JobStore::finish writes it beside the result from now on.

ALTER TABLE jobs ADD COLUMN summary TEXT;

UPDATE jobs SET summary =
  CASE WHEN json_valid(result) THEN
    CASE WHEN json_type(result, '$.capsules') = 'array' THEN
      json_set(json_remove(result, '$.series', '$.histograms', '$.profiles'), '$.capsules',
               json((SELECT json_group_array(json(json_remove(value, '$.series', '$.histograms', '$.profiles')))
                     FROM json_each(result, '$.capsules'))))
    ELSE json_remove(result, '$.series', '$.histograms', '$.profiles') END
  END
WHERE result IS NOT NULL;
