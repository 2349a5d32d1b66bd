-- 011: the queue is fair between owners (JobStore::claim_next): it counts each owner's running
-- jobs and finds when each owner's last job started.
CREATE INDEX jobs_by_owner_start ON jobs (owner, started_at);
