-- 006: owners and tokens. A daemon that has tokens serves only requests that carry one
-- (Authorization: Bearer gf_<id>_<secret>); each job and sweep belongs to the user whose token
-- submitted it. Rows from before (or from a daemon without tokens) have owner NULL: the anonymous
-- loopback user, whose jobs only an admin sees once tokens exist.

CREATE TABLE tokens (
  id           TEXT    PRIMARY KEY,                  -- public: the <id> part of the token, shown by `token list`
  user         TEXT    NOT NULL,
  admin        INTEGER NOT NULL DEFAULT 0 CHECK (admin IN (0, 1)),
  secret_hash  TEXT    NOT NULL,                     -- hex SHA-256 of the whole token; the token itself is never stored
  created_at   REAL    NOT NULL,
  last_used_at REAL,                                 -- updated at most once a minute
  revoked_at   REAL                                  -- set by `token revoke`; the row stays as a record
);
CREATE INDEX tokens_by_user ON tokens (user);

ALTER TABLE jobs ADD COLUMN owner TEXT;    -- the token's user that submitted it; NULL: anonymous
ALTER TABLE sweeps ADD COLUMN owner TEXT;  -- its children have the same owner

-- Per-user quotas count a user's queued and running jobs; lists filter by owner.
CREATE INDEX jobs_by_owner ON jobs (owner, status) WHERE owner IS NOT NULL;
