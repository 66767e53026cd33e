// hopsweep dashboard: the interactive plots of a sweep page, drawn in the browser from the JSON
// API (/cells: one row per cell; /curves: a few cells' e_hat curves, thinned by the server).
// Curves are a dygraphs chart (Debian's libjs-dygraphs, served by hopsweep serve itself): hover
// shows a sample's values, drag zooms (double-click resets), the cell list chooses the lines.
// The heatmap is plain SVG: hover shows a cell's values, a click adds or removes its curve.
// While the sweep runs the curves follow the progress events dashboard.js relays.
// Text from the server is always set as textContent.
'use strict';

(() => {
  const MAX_LINES = 16;          // as the report's curves: a larger legend is unreadable
  const POINTS_PER_CURVE = 600;  // about one per pixel of the chart's width
  const QUANTITIES = {
    theta0_opt_deg: 'θ0,opt (deg)', ehat_min: 'ê_min (J/m)', s_eq41: 's of Eq. 41 (%)',
    stable_premium_pct: 'stable premium (%)',
  };
  const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#e377c2', '#17becf',
                  '#7f7f7f', '#bcbd22', '#393b79', '#637939', '#8c6d31', '#843c39', '#7b4173', '#3182bd'];

  const ex = {cells: null, selected: [], curves: new Map(), chart: null, sweep: '', axes: {}, fetches: 0};
  window.hopsweepExplore = ex;  // for the browser test

  const $ = (sel, root = document) => root.querySelector(sel);
  const el = (tag, text, attrs = {}) => {
    const e = document.createElement(tag);
    if (text !== undefined) e.textContent = text;
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    return e;
  };
  const svg = (tag, attrs = {}) => {
    const e = document.createElementNS('http://www.w3.org/2000/svg', tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    return e;
  };
  const num = v => (v === null || v === undefined ? '—' : typeof v === 'number' ? String(Number(v.toPrecision(5))) : String(v));
  const api = what => `/api/sweeps/${encodeURIComponent(ex.sweep)}/${what}`;
  async function getJson(url) {
    const r = await fetch(url, {headers: {Accept: 'application/json'}});
    const body = await r.json();
    if (!r.ok) throw new Error(body.error || r.statusText);
    return body;
  }

  function loadLibrary() {
    return new Promise((resolve, reject) => {
      const css = el('link', undefined, {rel: 'stylesheet', href: '/assets/dygraph.min.css'});
      document.head.appendChild(css);
      document.head.appendChild(el('link', undefined, {rel: 'stylesheet', href: '/assets/explore.css'}));
      const s = el('script', undefined, {src: '/assets/dygraph.min.js'});
      s.onload = () => resolve();
      s.onerror = () => reject(new Error('this server has no plotting library (Debian package libjs-dygraphs)'));
      document.head.appendChild(s);
    });
  }

  // --- cells -------------------------------------------------------------------------------
  function col(name) { return ex.cells.columns.indexOf(name); }
  function cellById(id) { return ex.cells.byId.get(id); }
  function cellLabel(row) {
    return ex.cells.varying.map(c => `${c}=${num(row[col(c)])}`).join(' ') || `cell ${row[0]}`;
  }
  function numericAxes() {
    return ex.cells.varying.filter(c => ex.cells.rows.every(r => r[col(c)] === null || typeof r[col(c)] === 'number'));
  }

  // The first panel of the paper's Fig. 3: the first cell's values in every varying column but
  // the first numeric one, one line per value of that one.
  function defaultSelection() {
    const axis = numericAxes()[0];
    const first = ex.cells.rows[0];
    const same = r => ex.cells.varying.every(c => c === axis || r[col(c)] === first[col(c)]);
    return ex.cells.rows.filter(same).slice(0, MAX_LINES).map(r => r[0]);
  }

  async function loadCells(pending) {
    const cells = await (pending || getJson(api('cells')));
    if (cells.views.status !== 'ready') return false;
    // The listing order is by text ("10" before "8"): order by each varying column's value.
    const at = c => cells.columns.indexOf(c);
    cells.rows.sort((p, q) => {
      for (const c of cells.varying) {
        const a = p[at(c)], b = q[at(c)];
        if (a === b) continue;
        if (a === null || b === null) return a === null ? 1 : -1;
        return typeof a === 'number' && typeof b === 'number' ? a - b : String(a) < String(b) ? -1 : 1;
      }
      return 0;
    });
    cells.byId = new Map(cells.rows.map(r => [r[0], r]));
    ex.cells = cells;
    if (!cells.rows.length) { status('no cell with a gait yet'); return true; }
    ex.selected = ex.selected.filter(id => cells.byId.has(id));
    // Until a reader chooses, the first panel is redrawn with the cells a running sweep adds.
    if (!ex.chosen || !ex.selected.length) ex.selected = defaultSelection();
    drawCellList();
    if (!ex.axesChosen) ex.axes = {};  // the first two varying columns, as the running sweep adds some
    drawHeatmapControls();
    drawHeatmap();
    await loadCurves();
    return true;
  }

  function status(text) { $('#explore-status').textContent = text; }

  function toggle(id) {
    ex.chosen = true;
    const i = ex.selected.indexOf(id);
    if (i >= 0) ex.selected.splice(i, 1);
    else if (ex.selected.length >= MAX_LINES) { status(`at most ${MAX_LINES} curves at once: remove one first`); return; }
    else ex.selected.push(id);
    drawCellList();
    drawHeatmap();
    loadCurves();
  }

  // A checkbox per cell (the selected ones first); with many cells, the selected and the first
  // 200 others, the heatmap reaching the rest.
  function drawCellList() {
    const root = $('#explore-cells');
    root.textContent = '';
    const rows = ex.cells.rows;
    const shown = ex.selected.map(cellById).concat(rows.filter(r => !ex.selected.includes(r[0])).slice(0, 200));
    for (const r of shown) {
      const label = root.appendChild(el('label', undefined, {'data-cell': String(r[0])}));
      const box = label.appendChild(el('input', undefined, {type: 'checkbox'}));
      box.checked = ex.selected.includes(r[0]);
      box.addEventListener('change', () => toggle(r[0]));
      label.appendChild(document.createTextNode(' ' + cellLabel(r)));
    }
    if (shown.length < rows.length) root.appendChild(el('p', `${rows.length - shown.length} more cells: click them in the heatmap`, {class: 'note'}));
  }

  // --- curves ------------------------------------------------------------------------------
  async function loadCurves() {
    const ids = ex.selected.slice();
    if (!ids.length) { drawChart([]); return; }
    const reply = await getJson(api(`curves?cells=${ids.join(',')}&points=${POINTS_PER_CURVE}`));
    ex.fetches += 1;
    for (const c of reply.curves) ex.curves.set(c.cell_id, c);
    drawChart(ids);
  }

  // Dygraphs takes rows [x, y1, y2, ...]: the union of the curves' theta0, null where a curve
  // has no sample there (connectSeparatedPoints joins its own points).
  function chartData(ids) {
    const xs = new Map();
    ids.forEach((id, j) => {
      for (const p of ex.curves.get(id).points) {
        if (!xs.has(p[0])) xs.set(p[0], new Array(ids.length).fill(null));
        xs.get(p[0])[j] = p[1];
      }
    });
    return Array.from(xs.entries()).sort((a, b) => a[0] - b[0]).map(([x, ys]) => [x, ...ys]);
  }

  function pointAt(id, x) { return ex.curves.get(id).points.find(p => p[0] === x); }

  function showSample(x, seriesName) {
    const j = ex.chartLabels.indexOf(seriesName) - 1;
    const id = ex.chartIds[j];
    const p = id === undefined ? null : pointAt(id, x);
    if (!p) return;
    $('#explore-readout').textContent = `${cellLabel(cellById(id))}: θ0 = ${num(p[0])}°, ê = ${num(p[1])} J/m, ` +
      `λ = ${num(p[2])}${p[2] === null ? '' : Math.abs(p[2]) < 1 ? ' (self-stable)' : ' (not self-stable)'}, ` +
      `motor ${p[3] ? 'feasible' : 'saturates'}`;
  }

  // Each curve's optimum (a ring) and stability boundary (a dashed tick) in its colour.
  function markOptima(ctx, area, g) {
    ex.chartIds.forEach((id, j) => {
      const r = cellById(id);
      if (!r) return;
      ctx.strokeStyle = COLORS[j % COLORS.length];
      const [ox, oy] = g.toDomCoords(r[col('theta0_opt_deg')], r[col('ehat_min')]);
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(ox, oy, 5, 0, 2 * Math.PI);
      ctx.stroke();
      const b = r[col('theta0_stable_from_deg')];
      if (b !== null) {
        const [bx] = g.toDomCoords(b, 0);
        ctx.setLineDash([4, 3]);
        ctx.beginPath();
        ctx.moveTo(bx, area.y + area.h);
        ctx.lineTo(bx, area.y + area.h - 18);
        ctx.stroke();
        ctx.setLineDash([]);
      }
    });
  }

  // Beside the chart, never over its data: one swatch and label per curve.
  function drawLegend(ids) {
    const root = $('#explore-legend');
    root.textContent = '';
    ids.forEach((id, j) => {
      const item = root.appendChild(el('div', undefined, {class: 'explore-key', 'data-cell': String(id)}));
      item.appendChild(el('span', '', {class: 'swatch'})).style.background = COLORS[j % COLORS.length];
      item.appendChild(document.createTextNode(' ' + cellLabel(cellById(id))));
    });
  }

  function drawChart(ids) {
    const root = $('#explore-chart');
    const ready = ids.filter(id => ex.curves.has(id) && ex.curves.get(id).points.length);
    const stored = ready.reduce((n, id) => n + ex.curves.get(id).stored, 0);
    const sent = ready.reduce((n, id) => n + ex.curves.get(id).points.length, 0);
    $('#explore-count').textContent = `${ready.length} curves, ${sent} of ${stored} gait points drawn` +
      (sent < stored ? ' (thinned by the server, keeping each stretch\'s lowest and highest ê)' : '');
    ex.chartIds = ready;
    ex.chartLabels = ['θ0 (deg)', ...ready.map(id => cellLabel(cellById(id)))];
    if (!ready.length) {
      if (ex.chart) { ex.chart.destroy(); ex.chart = null; }
      root.textContent = '';
      root.appendChild(el('p', 'no curve chosen: tick a cell, or click one in the heatmap', {class: 'note'}));
      return;
    }
    const options = {
      file: chartData(ready), labels: ex.chartLabels, colors: ready.map((_, j) => COLORS[j % COLORS.length]),
      xlabel: 'θ0 (deg)', ylabel: 'ê (J/m)', connectSeparatedPoints: true, drawPoints: true, pointSize: 1.5,
      strokeWidth: 1.5, legend: 'never',  // dygraphs' legend is HTML with inline styles, refused by the page's CSP
      highlightSeriesOpts: {strokeWidth: 3}, highlightCallback: (e, x, pts, row, name) => showSample(x, name),
      underlayCallback: markOptima, animatedZooms: false,
    };
    drawLegend(ready);
    if (ex.chart && ex.chart.numColumns() === ready.length + 1) {
      ex.chart.updateOptions(options);  // keeps the zoom
    } else {
      if (ex.chart) ex.chart.destroy();
      root.textContent = '';
      const data = options.file;
      delete options.file;
      ex.chart = new Dygraph(root, data, options);
    }
    if (ex.interactiveAt === undefined) ex.interactiveAt = performance.now();  // for the benchmark
  }

  // --- heatmap ------------------------------------------------------------------------------
  function drawHeatmapControls() {
    const root = $('#explore-heat-controls');
    root.textContent = '';
    const axes = numericAxes();
    if (axes.length < 2) return;
    const pick = (name, values, current, labels = {}) => {
      const label = root.appendChild(el('label', `${name} `));
      const s = label.appendChild(el('select', undefined, {'data-axis': name}));
      for (const v of values) {
        const o = s.appendChild(el('option', labels[v] || String(v), {value: String(v)}));
        if (String(v) === String(current)) o.selected = true;
      }
      s.addEventListener('change', () => { ex.axes[name] = s.value; ex.axesChosen = true; drawHeatmapControls(); drawHeatmap(); });
      return s;
    };
    const a = ex.axes;
    if (!a.x || !axes.includes(a.x)) a.x = axes[0];
    if (!a.y || !axes.includes(a.y) || a.y === a.x) a.y = axes.find(c => c !== a.x);
    if (!a.z) a.z = 'theta0_opt_deg';
    pick('z', Object.keys(QUANTITIES), a.z, QUANTITIES);
    pick('x', axes, a.x);
    pick('y', axes.filter(c => c !== a.x), a.y);
    // Every other varying column is held at one value: one slice of the cells at a time.
    for (const c of ex.cells.varying.filter(c => c !== a.x && c !== a.y)) {
      const values = Array.from(new Set(ex.cells.rows.map(r => r[col(c)])));
      if (!values.some(v => String(v) === String(a['at ' + c]))) a['at ' + c] = String(values[0]);
      pick('at ' + c, values, a['at ' + c]);
    }
  }

  // Viridis-like: dark blue (low) to yellow (high).
  function colour(t) {
    const stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
    const u = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
    const i = Math.min(Math.floor(u), stops.length - 2), f = u - i;
    const c = stops[i].map((v, k) => Math.round(v + f * (stops[i + 1][k] - v)));
    return `rgb(${c[0]},${c[1]},${c[2]})`;
  }

  function drawHeatmap() {
    const root = $('#explore-heatmap');
    root.textContent = '';
    const a = ex.axes;
    if (numericAxes().length < 2) {
      root.appendChild(el('p', 'no heatmap: the cells vary in fewer than two numeric columns', {class: 'note'}));
      return;
    }
    const inSlice = r => ex.cells.varying.every(c => c === a.x || c === a.y || String(r[col(c)]) === a['at ' + c]);
    const rows = ex.cells.rows.filter(inSlice);
    const xs = Array.from(new Set(rows.map(r => r[col(a.x)]))).sort((p, q) => p - q);
    const ys = Array.from(new Set(rows.map(r => r[col(a.y)]))).sort((p, q) => p - q);
    const zs = rows.map(r => r[col(a.z)]).filter(v => v !== null);
    const lo = Math.min(...zs), hi = Math.max(...zs);
    const left = 70, top = 10, w = Math.max(18, Math.min(60, 560 / xs.length)), h = Math.max(14, Math.min(40, 320 / ys.length));
    const width = left + w * xs.length + 110, height = top + h * ys.length + 50;
    const s = root.appendChild(svg('svg', {width, height, viewBox: `0 0 ${width} ${height}`, id: 'explore-heat-svg'}));
    for (const r of rows) {
      const i = xs.indexOf(r[col(a.x)]), j = ys.indexOf(r[col(a.y)]);
      const z = r[col(a.z)];
      const rect = s.appendChild(svg('rect', {
        x: left + i * w, y: top + (ys.length - 1 - j) * h, width: w - 1, height: h - 1, 'data-cell': String(r[0]),
        fill: z === null ? '#ccc' : colour(hi > lo ? (z - lo) / (hi - lo) : 0.5),
        class: ex.selected.includes(r[0]) ? 'chosen' : '',
      }));
      rect.addEventListener('mouseenter', () => {
        $('#explore-heat-readout').textContent = `${cellLabel(r)}: ${QUANTITIES[a.z]} = ${num(z)}`;
      });
      rect.addEventListener('click', () => toggle(r[0]));
    }
    const every = (n, max) => Math.max(1, Math.ceil(n / max));
    xs.forEach((x, i) => {
      if (i % every(xs.length, 10)) return;
      s.appendChild(svg('text', {x: left + (i + 0.5) * w, y: top + h * ys.length + 14, 'text-anchor': 'middle'})).textContent = num(x);
    });
    ys.forEach((y, j) => {
      if (j % every(ys.length, 12)) return;
      s.appendChild(svg('text', {x: left - 4, y: top + (ys.length - 1 - j + 0.5) * h + 4, 'text-anchor': 'end'})).textContent = num(y);
    });
    s.appendChild(svg('text', {x: left + w * xs.length / 2, y: height - 8, 'text-anchor': 'middle'})).textContent = a.x;
    s.appendChild(svg('text', {x: 12, y: top + h * ys.length / 2, 'text-anchor': 'middle',
                               transform: `rotate(-90 12 ${top + h * ys.length / 2})`})).textContent = a.y;
    // The colour scale beside the cells, never over them.
    const bx = left + w * xs.length + 16, bh = h * ys.length;
    for (let k = 0; k < 20; ++k) {
      s.appendChild(svg('rect', {x: bx, y: top + bh * (1 - (k + 1) / 20), width: 14, height: bh / 20 + 0.5, fill: colour((k + 0.5) / 20)}));
    }
    if (zs.length) {
      s.appendChild(svg('text', {x: bx + 18, y: top + 10})).textContent = num(hi);
      s.appendChild(svg('text', {x: bx + 18, y: top + bh})).textContent = num(lo);
    }
  }

  // --- the page -----------------------------------------------------------------------------
  function buildSection() {
    const plots = $('#plots');
    const section = el('section', undefined, {id: 'explore'});
    section.appendChild(el('h2', 'Interactive plots'));
    section.appendChild(el('p', 'Hover for a sample\'s values; drag across the chart to zoom, double-click to reset; tick cells ' +
                                'to draw them; click a heatmap cell to add or remove its curve.', {class: 'note'}));
    section.appendChild(el('p', '', {id: 'explore-status', class: 'note'}));
    const curves = section.appendChild(el('div', undefined, {class: 'explore-row'}));
    curves.appendChild(el('div', undefined, {id: 'explore-chart'}));
    curves.appendChild(el('div', undefined, {id: 'explore-legend'}));
    section.appendChild(el('p', '', {id: 'explore-readout'}));
    section.appendChild(el('p', '', {id: 'explore-count', class: 'note'}));
    section.appendChild(el('details', undefined, {id: 'explore-cells-box', open: ''})).append(el('summary', 'cells'), el('div', undefined, {id: 'explore-cells'}));
    section.appendChild(el('h3', 'Heatmap'));
    section.appendChild(el('div', undefined, {id: 'explore-heat-controls'}));
    section.appendChild(el('div', undefined, {id: 'explore-heatmap'}));
    section.appendChild(el('p', '', {id: 'explore-heat-readout'}));
    const heading = plots.previousElementSibling;
    plots.parentNode.insertBefore(section, heading && heading.tagName === 'H2' ? heading : plots);
  }

  // The static figures below (a dozen SVGs of up to 200 KB) take the browser's main thread for
  // seconds at 10^4 cells: they are put back once the interactive plots are drawn.
  function holdStaticFigures() {
    const held = Array.from(document.querySelectorAll('#plots img')).filter(i => !i.complete);
    for (const i of held) { i.dataset.src = i.getAttribute('src'); i.removeAttribute('src'); }
    return () => { for (const i of held) if (!i.getAttribute('src')) i.setAttribute('src', i.dataset.src); };
  }

  async function start(id) {
    ex.sweep = id;
    const release = holdStaticFigures();
    buildSection();
    const first = getJson(api('cells'));  // asked for while the library loads
    first.catch(() => null);
    try {
      await loadLibrary();
    } catch (e) {
      release();
      status(`interactive plots not available: ${e.message}; the figures below are static`);
      return;
    }
    let pending = first;
    const tryCells = async () => {
      const asked = pending;
      pending = null;
      try {
        if (!(await loadCells(asked))) { status('the cells are being computed…'); setTimeout(tryCells, 2000); return; }
        status('');
      } catch (e) { status(`cannot load the cells: ${e.message}`); setTimeout(tryCells, 5000); }
    };
    await tryCells();
    release();
    // Live: the curves come from the store, so they grow with every progress event (at most one
    // request in flight and one per second); the cells follow each recomputation of the views.
    let busy = false, last = 0;
    let final = false;
    document.addEventListener('hopsweep:progress', async ev => {
      const ended = ev.detail && ev.detail.state !== 'running';
      if (!ex.cells || final || (busy && !ended) || (!ended && Date.now() - last < 1000)) return;
      final = ended;
      while (busy) await new Promise(r => setTimeout(r, 100));
      busy = true;
      last = Date.now();
      try { await loadCurves(); } catch (e) { status(`live update failed: ${e.message}`); }
      busy = false;
    });
    document.addEventListener('hopsweep:views', () => { tryCells(); });
  }

  document.addEventListener('DOMContentLoaded', () => {
    if (document.body.dataset.page === 'sweep' && $('#plots')) start(document.body.dataset.sweep);
  });
})();
