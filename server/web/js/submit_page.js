// #/submit : a job spec from the examples or pasted, checked (a dry run) or submitted. A refused
// spec's errors are listed with their JSON paths, and each is marked at its path in the text:
// the annotated copy below the editor highlights it, and clicking an error selects it in the
// editor.
import { api, ApiError } from './api.js';
import { clear, el } from './dom.js';
import { num } from './format.js';
import { locateJson, spanOf } from './json_locator.js';

function annotated(text, errors) {
  const spans = locateJson(text);
  const marks = [];
  for (const e of errors) {
    const found = spanOf(spans, e.path || '');
    if (found && (e.path || '') !== '') marks.push({ ...found, error: e });
  }
  // Marks cannot nest in one pass over the text: the innermost (most precise) ones win, and a mark
  // that would overlap one already kept is left to the error list.
  marks.sort((a, b) => (a.span[1] - a.span[0]) - (b.span[1] - b.span[0]));
  const kept = [];
  for (const m of marks) if (kept.every(k => m.span[1] <= k.span[0] || m.span[0] >= k.span[1])) kept.push(m);
  kept.sort((a, b) => a.span[0] - b.span[0]);
  const pre = el('pre', { id: 'spec-annotated', class: 'annotated' });
  let at = 0;
  for (const m of kept) {
    pre.append(text.slice(at, m.span[0]),
      el('mark', { dataset: { path: m.error.path }, title: `${m.error.path}: ${m.error.message}` }, text.slice(m.span[0], m.span[1])));
    at = m.span[1];
  }
  pre.append(text.slice(at));
  return { pre, spans };
}

function errorList(errors, editor, spans) {
  return el('ul', { id: 'spec-errors', class: 'errors' }, errors.map(e => {
    const select = () => {
      const found = spanOf(spans, e.path || '');
      if (!found) return;
      editor.focus();
      editor.setSelectionRange(found.span[0], found.span[1]);
    };
    return el('li', { dataset: { path: e.path || '' } },
      el('button', { type: 'button', class: 'link', onclick: select }, el('code', { class: 'path' }, e.path || '(the whole spec)')),
      ': ', e.message, e.code ? el('span', { class: 'muted' }, ` [${e.code}]`) : '');
  }));
}

function estimateText(r) {
  const e = r.estimate || {};
  if (r.children) return `valid sweep: ${e.children} children, about ${num(e.wall_s, 2)} s of runs in all`;
  return `valid: ${e.steps} steps, about ${num(e.run_time_s, 2)} s and ${num((e.memory_bytes || 0) / 1048576, 3)} MiB`;
}

export function renderSubmit(root) {
  const picker = el('select', { id: 'example-picker' }, el('option', { value: '' }, 'an example…'));
  const editor = el('textarea', { id: 'spec-editor', spellcheck: 'false', rows: '24', placeholder: 'paste a job spec (JSON) here' });
  const outcome = el('section', { id: 'submit-outcome' });
  const check = el('button', { type: 'button', id: 'dry-run' }, 'Check (dry run)');
  const submit = el('button', { type: 'submit', id: 'submit-job' }, 'Submit');
  const form = el('form', { id: 'submit-form' },
    el('p', {}, el('label', {}, 'Start from ', picker)), editor, el('p', { class: 'buttons' }, check, ' ', submit));
  clear(root).append(el('h1', {}, 'Submit a job'), form, outcome);

  const examples = new Map();
  api('/v1/examples').then(r => {
    for (const x of r.examples) {
      examples.set(x.name, x.spec);
      picker.append(el('option', { value: x.name }, x.name + (x.sweep ? ' (sweep)' : '')));
    }
  }).catch(e => outcome.append(el('p', { class: 'error' }, 'examples: ' + e.message)));
  picker.addEventListener('change', () => {
    if (examples.has(picker.value)) editor.value = JSON.stringify(examples.get(picker.value), null, 2);
    clear(outcome);
  });

  async function send(dryRun) {
    const text = editor.value;
    clear(outcome);
    try {
      const r = await api('/v1/jobs', { method: 'POST', body: text, query: dryRun ? { dry_run: 'true' } : undefined });
      if (dryRun) return outcome.append(el('p', { class: 'ok', id: 'dry-run-ok' }, estimateText(r)));
      location.hash = r.sweep_id ? `#/sweeps/${r.sweep_id}` : `#/jobs/${r.id}`;
    } catch (e) {
      if (!(e instanceof ApiError)) throw e;
      const errors = e.errors.length ? e.errors : [{ code: e.code, message: e.message, path: e.path }];
      const { pre, spans } = annotated(text, errors);
      outcome.append(el('h2', { class: 'error' }, `Refused (HTTP ${e.status})`), errorList(errors, editor, spans), pre);
    }
  }
  check.addEventListener('click', () => send(true));
  form.addEventListener('submit', ev => { ev.preventDefault(); send(false); });
}
