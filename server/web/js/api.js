// The daemon's public JSON API, as the page uses it: every request is same-origin (the page is
// served by the daemon it talks to), and carries the API token when the user has given one.
// A 401 opens the token prompt; the page retries once the user has pasted a token.

const TOKEN_KEY = 'ghostflow.token';

export class ApiError extends Error {
  constructor(status, body, text) {
    const first = (body && body.error) || {};
    super(first.message || `HTTP ${status}${text ? ': ' + text.slice(0, 200) : ''}`);
    this.status = status;
    this.code = first.code || '';
    this.path = first.path || '';
    // Every error of a refused spec (422), each {code, message, path}; else just the first.
    this.errors = (body && Array.isArray(body.errors) && body.errors.length) ? body.errors
      : (body && body.error ? [body.error] : []);
  }
}

let onUnauthorized = () => {};
// `handler(message)` is called on a 401 (tokens/auth.js shows the prompt).
export function setUnauthorizedHandler(handler) { onUnauthorized = handler; }

export function token() { return localStorage.getItem(TOKEN_KEY) || ''; }
export function setToken(value) {
  if (value) localStorage.setItem(TOKEN_KEY, value);
  else localStorage.removeItem(TOKEN_KEY);
}

// Relative to the page, so that the page works behind a proxy's path prefix too:
// "/v1/jobs" -> "v1/jobs".
function relative(path) { return path.replace(/^\/+/, ''); }

// GET (or `method`) of an API path; resolves to the decoded JSON, rejects with ApiError.
export async function api(path, { method = 'GET', body, query } = {}) {
  const headers = { Accept: 'application/json' };
  const t = token();
  if (t) headers.Authorization = 'Bearer ' + t;
  if (body !== undefined) headers['Content-Type'] = 'application/json';
  let url = relative(path);
  if (query) {
    const q = new URLSearchParams();
    for (const [k, v] of Object.entries(query)) if (v !== undefined && v !== null) q.set(k, String(v));
    if ([...q.keys()].length) url += '?' + q.toString();
  }
  const res = await fetch(url, { method, headers, body, cache: 'no-store', credentials: 'omit' });
  const text = await res.text();
  let json = null;
  try { json = text ? JSON.parse(text) : null; } catch { json = null; }
  if (res.status === 401) onUnauthorized((json && json.error && json.error.message) || 'a token is needed');
  if (!res.ok) throw new ApiError(res.status, json, text);
  return json;
}

// A path the daemon named (a snapshot's url), as a link the page can use.
export function link(path) { return relative(path); }
