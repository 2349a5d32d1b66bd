-- 003: several capsules in one job. Samples hold every capsule's columns in one row (capsule c's
-- named "column@c", capsule 0's plainly, so that a one-capsule job's rows read as before);
-- histograms and profiles are per capsule and say which.

ALTER TABLE histograms ADD COLUMN capsule INTEGER NOT NULL DEFAULT 0;
ALTER TABLE profiles ADD COLUMN capsule INTEGER NOT NULL DEFAULT 0;
