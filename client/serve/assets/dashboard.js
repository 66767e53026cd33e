// hopsweep dashboard: live progress (Server-Sent Events), sortable and paginated tables from
// the JSON API, and the placeholders of views still being computed. Self-contained: no
// libraries, no network but this server. Text from the server is always set as textContent.
'use strict';

const $ = (sel, root = document) => root.querySelector(sel);
const $$ = (sel, root = document) => Array.from(root.querySelectorAll(sel));

// As client::CellText and HtmlTable (client/output/html_table.h): no blank cell, a list as text.
function cellText(v) {
  if (v === null || v === undefined || v === '') return '–';
  if (Array.isArray(v)) return v.length ? v.map(cellText).join(', ') : '–';
  if (typeof v === 'boolean') return v ? 'yes' : 'no';
  if (typeof v === 'number') return Number.isInteger(v) ? String(v) : String(Number(v.toPrecision(6)));
  return String(v);
}

function el(tag, text, attrs = {}) {
  const e = document.createElement(tag);
  if (text !== undefined) e.textContent = text;
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
}

function renderTable(columns, rows, cls) {
  const wrap = el('div', undefined, {class: 'scroll'});
  const table = wrap.appendChild(el('table', undefined, cls ? {class: cls} : {}));
  const head = table.appendChild(el('thead')).appendChild(el('tr'));
  for (const c of columns) head.appendChild(el('th', c, {'data-col': c}));
  const body = table.appendChild(el('tbody'));
  for (const row of rows) {
    const tr = body.appendChild(el('tr'));
    for (const v of row) tr.appendChild(el('td', cellText(v)));
  }
  return wrap;
}

async function getJson(url) {
  const r = await fetch(url, {headers: {Accept: 'application/json'}});
  const body = await r.json();
  if (!r.ok) throw new Error(body.error || r.statusText);
  return body;
}

function formatEta(s) { return s === null || s === undefined ? '' : `${Math.round(s)} s`; }

// Writes one progress state into the data-f fields under `root`.
function showProgress(root, s) {
  const set = (f, text) => { const e = $(`[data-f="${f}"]`, root); if (e) e.textContent = text; };
  set('state', s.state);
  set('done', String(s.done));
  set('total', String(s.total));
  set('failed', String(s.failed));
  set('recomputed', String(s.recomputed_samples));
  set('duplicates', String(s.duplicates));
  set('refused', String(s.refused_samples));
  set('rate', s.samples_per_s === null ? '' : `${cellText(s.samples_per_s)}/s`);
  set('eta', s.state === 'running' ? formatEta(s.eta_s) : '');
  set('source', s.source);
  const bar = $('[data-f="bar"]', root);
  if (bar) { bar.max = Math.max(1, s.total); bar.value = s.done; }
  root.dataset.version = String(s.version);
}

// A paginated, sortable table backed by a JSON endpoint ({columns, rows, total_rows}).
class TableView {
  constructor(root) {
    this.root = root;
    this.sort = '';
    this.order = 'asc';
    this.offset = 0;
    this.limit = Number(root.dataset.limit) || 50;
    this.total = Number(root.dataset.total) || 0;
    this.wire();
  }
  wire() {
    for (const th of $$('th', this.root)) {
      th.addEventListener('click', () => {
        const col = th.dataset.col;
        this.order = this.sort === col && this.order === 'asc' ? 'desc' : 'asc';
        this.sort = col;
        this.offset = 0;
        this.load();
      });
      if (th.dataset.col === this.sort) th.classList.add(`sorted-${this.order}`);
    }
    if ($('.pending', this.root)) return;  // nothing to page through yet
    let pager = $('.pager', this.root);
    if (!pager) pager = this.root.appendChild(el('div', undefined, {class: 'pager'}));
    pager.textContent = '';
    const prev = pager.appendChild(el('button', '◀ previous', {type: 'button'}));
    const next = pager.appendChild(el('button', 'next ▶', {type: 'button'}));
    const last = Math.min(this.total, this.offset + this.limit);
    pager.appendChild(el('span', this.total ? `rows ${this.offset + 1}–${last} of ${this.total}` : 'no rows'));
    prev.disabled = this.offset === 0;
    next.disabled = last >= this.total;
    prev.addEventListener('click', () => { this.offset = Math.max(0, this.offset - this.limit); this.load(); });
    next.addEventListener('click', () => { this.offset += this.limit; this.load(); });
  }
  async load() {
    const q = new URLSearchParams({offset: this.offset, limit: this.limit});
    if (this.sort) { q.set('sort', this.sort); q.set('order', this.order); }
    const page = await getJson(`${this.root.dataset.endpoint}?${q}`);
    this.total = page.total_rows;
    this.root.textContent = '';
    if (page.views.status !== 'ready') { this.root.appendChild(el('p', 'computing…', {class: 'pending'})); return page; }
    this.root.appendChild(renderTable(page.columns, page.rows));
    this.wire();
    return page;
  }
}

function renderFits(root, fits) {
  root.textContent = '';
  for (const f of fits) {
    root.appendChild(el('h3', f.name));
    if (f.note) { root.appendChild(el('p', `not fitted: ${f.note}`, {class: 'note'})); continue; }
    if (f.coefficients.rows.length) root.appendChild(renderTable(f.coefficients.columns, f.coefficients.rows));
    // As the server's RenderFits: an empty list (no dropped_terms) says "none".
    const rows = Object.entries(f.summary).map(([k, v]) => [k, Array.isArray(v) && !v.length ? 'none' : v]);
    root.appendChild(renderTable(['field', 'value'], rows, 'kv'));
  }
}

function renderPlots(root, plots, version) {
  root.textContent = '';
  for (const p of plots) {
    if (!p.url) { root.appendChild(el('p', `${p.caption}: not drawn: ${p.note}`, {class: 'note'})); continue; }
    const fig = root.appendChild(el('figure', undefined, {class: 'plot', 'data-plot': p.name}));
    fig.appendChild(el('img', undefined, {src: `${p.url}?v=${version}`, alt: p.caption, width: 500, height: 340, loading: 'lazy', decoding: 'async'}));
    fig.appendChild(el('figcaption', p.caption));
  }
}

// Re-reads every view of the sweep (after a recomputation, or once it first becomes ready).
async function reloadViews(id, tables) {
  const base = `/api/sweeps/${encodeURIComponent(id)}`;
  const [errors, fits, plots] = await Promise.all([getJson(`${base}/errors?limit=1`), getJson(`${base}/fits`), getJson(`${base}/plots`)]);
  for (const t of tables) await t.load().then(() => {});
  const sums = $('#error-summaries');
  sums.textContent = '';
  for (const s of errors.summaries) { sums.appendChild(el('h3', s.title)); sums.appendChild(renderTable(s.columns, s.rows)); }
  renderFits($('#fits'), fits.fits);
  renderPlots($('#plots'), plots.plots, plots.views.computed_at);
  const notes = $('#notes');
  notes.textContent = '';
  for (const n of plots.notes) notes.appendChild(el('li', n, {class: 'note'}));
  const v = plots.views;
  document.dispatchEvent(new CustomEvent('hopsweep:views'));  // explore.js re-reads its cells
  $('#views-status').textContent = `computed from ${v.done} stored points at ${new Date(v.computed_at * 1000).toISOString()} (${cellText(v.compute_s)} s)`;
}

async function showWorkers(id) {
  const root = $('#workers');
  try {
    const w = await getJson(`/api/sweeps/${encodeURIComponent(id)}/workers`);
    root.textContent = '';
    if (!w.available) {
      root.appendChild(el('p', `per-worker status not available: ${w.reason}` +
        (w.workers_alive !== null && w.workers_alive !== undefined ? ` (${w.workers_alive} workers alive)` : ''), {class: 'note'}));
      return;
    }
    const rows = w.workers.map(x => [x.id, x.host, x.threads, x.samples_per_s, x.last_seen_s]);
    root.appendChild(renderTable(['worker', 'host', 'threads', 'samples/s', 'last seen (s ago)'], rows));
    if (w.ignored_messages) {
      const causes = Object.entries(w.ignored_messages).map(([cause, n]) => `${cause} ${n}`).join(', ');
      root.appendChild(el('p', `results and messages the coordinator refused or dropped since it started: ${causes}`,
                          {class: 'note', id: 'ignored-messages'}));
    }
  } catch (e) {
    root.textContent = '';
    root.appendChild(el('p', `per-worker status not available: ${e.message}`, {class: 'note'}));
  }
}

function token() {
  const input = $('#token');
  let t = input ? input.value : sessionStorage.getItem('hopsweep-token');
  if (!t) t = window.prompt('control token (printed by hopsweep serve at start)') || '';
  sessionStorage.setItem('hopsweep-token', t);
  return t;
}

async function control(url, body, out) {
  out.textContent = '…';
  const r = await fetch(url, {method: 'POST', body, headers: {Authorization: `Bearer ${token()}`, 'Content-Type': 'text/plain'}});
  const j = await r.json();
  out.textContent = r.ok ? JSON.stringify(j) : `refused (${r.status}): ${j.error}`;
  out.className = r.ok ? '' : 'error';
}

function sweepPage(id) {
  const live = $('#live');
  const tables = $$('.table-view').map(root => new TableView(root));
  let stamp = $('#views').dataset.stamp;  // "done:computed_at" of the views the page shows
  let running = $('[data-f="state"]', live).textContent === 'running';
  const source = new EventSource(`/api/sweeps/${encodeURIComponent(id)}/events`);
  source.addEventListener('progress', ev => {
    const s = JSON.parse(ev.data);
    showProgress(live, s);
    document.dispatchEvent(new CustomEvent('hopsweep:progress', {detail: s}));  // explore.js follows it
    running = s.state === 'running';
    if (!running) source.close();
  });
  showWorkers(id);
  // The views: one small JSON look every 2 s while the sweep runs or its views are not final.
  const poll = async () => {
    try {
      const v = (await getJson(`/api/sweeps/${encodeURIComponent(id)}`)).views;
      const now = v.status === 'ready' ? `${v.done}:${v.computed_at.toFixed(3)}` : '';
      if (now && now !== stamp) {
        stamp = now;
        await reloadViews(id, tables);
      }
      if (running) showWorkers(id);
      // Until the views are those of the ended sweep (the last recomputation follows its end).
      if (running || v.status !== 'ready' || v.recomputing || v.state === 'running') setTimeout(poll, 2000);
    } catch (e) { setTimeout(poll, 5000); }
  };
  setTimeout(poll, stamp ? 2000 : 500);
  const cancel = $('#cancel');
  if (cancel) cancel.addEventListener('click', () => control(`/api/sweeps/${encodeURIComponent(id)}/cancel`, '', $('#cancel-result')));
}

function sweepsPage() {
  const source = new EventSource('/api/events');
  source.addEventListener('progress', ev => {
    const s = JSON.parse(ev.data);
    const row = $$('tr[data-sweep-id]').find(r => r.dataset.sweepId === s.id);
    if (row) showProgress(row, s);
  });
  const submit = $('#submit');
  if (submit) submit.addEventListener('click', () => control('/api/sweeps', $('#submit-spec').value, $('#submit-result')));
}

document.addEventListener('DOMContentLoaded', () => {
  const page = document.body.dataset.page;
  if (page === 'sweep') sweepPage(document.body.dataset.sweep);
  if (page === 'sweeps') sweepsPage();
});
