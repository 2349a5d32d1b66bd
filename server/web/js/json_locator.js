// Where each value of a JSON text is: JSON pointer -> [start, end) offsets of the value (for an
// object member, from its key's opening quote). With it the form marks a refused spec's errors
// at their paths in the text the user pasted. A text that is not JSON gives an empty map.

export function locateJson(text) {
  const spans = new Map();
  let i = 0;
  const ws = () => { while (i < text.length && ' \t\r\n'.includes(text[i])) ++i; };
  const fail = () => { throw new SyntaxError('not JSON at ' + i); };
  const escape = s => s.replace(/~/g, '~0').replace(/\//g, '~1');

  function string() {
    if (text[i] !== '"') fail();
    const start = i++;
    while (i < text.length && text[i] !== '"') i += text[i] === '\\' ? 2 : 1;
    if (i >= text.length) fail();
    ++i;
    return JSON.parse(text.slice(start, i));
  }

  function value(pointer, start) {
    ws();
    const from = start ?? i;
    const c = text[i];
    if (c === '{') {
      ++i; ws();
      if (text[i] === '}') ++i;
      else for (;;) {
        ws();
        const keyStart = i;
        const key = string();
        ws(); if (text[i++] !== ':') fail();
        value(pointer + '/' + escape(key), keyStart);
        ws();
        if (text[i] === ',') { ++i; continue; }
        if (text[i++] !== '}') fail();
        break;
      }
    } else if (c === '[') {
      ++i; ws();
      if (text[i] === ']') ++i;
      else for (let n = 0; ; ++n) {
        value(pointer + '/' + n);
        ws();
        if (text[i] === ',') { ++i; continue; }
        if (text[i++] !== ']') fail();
        break;
      }
    } else if (c === '"') {
      string();
    } else {
      const m = /^(-?\d+(\.\d+)?([eE][+-]?\d+)?|true|false|null)/.exec(text.slice(i, i + 400));
      if (!m) fail();
      i += m[0].length;
    }
    spans.set(pointer, [from, i]);
  }

  try {
    value('');
    ws();
    if (i !== text.length) fail();
  } catch {
    return new Map();
  }
  return spans;
}

// The span of `pointer`, or of its nearest ancestor that the text has (a missing field is
// marked at the object that should hold it); null when not even the root is there.
export function spanOf(spans, pointer) {
  for (let p = pointer; ; p = p.slice(0, p.lastIndexOf('/'))) {
    if (spans.has(p)) return { pointer: p, span: spans.get(p) };
    if (p === '') return null;
  }
}
