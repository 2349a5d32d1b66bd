-- 009: the store remembers that its API needs tokens. Once any token was created, a daemon in the
-- default auth mode (tokens-if-any) keeps asking for one after the last is revoked: revoking every
-- token locks the API instead of opening it. Only --auth off serves it without tokens again.

CREATE TABLE store_settings (
  key   TEXT PRIMARY KEY,
  value TEXT NOT NULL
);

-- A store that already has tokens (revoked ones included: their rows stay) is locked from now.
INSERT INTO store_settings (key, value)
  SELECT 'auth_locked_at', CAST(MIN(created_at) AS TEXT) FROM tokens HAVING COUNT(*) > 0;
