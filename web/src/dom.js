// Small DOM helpers. Every piece of run data enters the page as text (textContent), never as
// markup, so a case name or warning cannot inject HTML.

export function el(tag, attrs = {}, children = []) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null) continue;
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of [].concat(children)) {
    if (c === null || c === undefined || c === false) continue;
    e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c);
  }
  return e;
}

export function table(headers, rows, attrs = {}) {
  return el('table', attrs, [
    el('thead', {}, el('tr', {}, headers.map((h) => el('th', { text: h })))),
    el('tbody', {}, rows),
  ]);
}

export function section(id, title, children) {
  return el('section', { id, class: 'card' }, [el('h2', { text: title }), ...[].concat(children)]);
}

export function note(text, cls = 'note') {
  return el('p', { class: cls, text });
}
