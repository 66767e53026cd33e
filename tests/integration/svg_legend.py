"""Whether a figure's legend covers its data, checked in the browser on the figure's SVG.

The report's figures are drawn by PLplot's svgcairo device (client/plot/plot_stream.cc), so the
SVG is cairo's: every stroke or fill a <path> with its colour in its style attribute, in drawing
order, each glyph a <use> of a glyph symbol inside a <g> carrying the glyph's fill colour. A line
plot's pllegend (client/plot/line_plot.cc, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX) is drawn
last: its white background, a filled rectangle, then its black bounding box over the same
rectangle, then its entries. So the legend is the white rectangle followed by a black outline of
the same rectangle, and the data are what comes before it, less what is no data: the axes box,
ticks and text (black), the grid (light grey), the page (white). That is: every other stroked
path (the series and the marker lines), every other filled path (the shaded intervals) and every
coloured glyph (the marked points). Geometry is the browser's: each path's points through its
getScreenCTM(), each glyph's getBoundingClientRect(), all in the page's CSS pixels.

check(driver) runs on the SVG document the driver has open and returns what it found; outline()
draws the legend box it found, for the screenshot."""

_JS_COMMON = r"""
const svg = document.documentElement;
const WHITE = '255,255,255', BLACK = '0,0,0', LIGHT_GREY = '215,215,215';  // plot_stream.cc's palette
// A colour of data: not the page, the axes and text, the grid; nor none or unset.
const dataColour = c => !!c && c !== 'none' && ![BLACK, WHITE, LIGHT_GREY].includes(c);
const drawn = () => Array.from(svg.querySelectorAll('path, use')).filter(e => !e.closest('defs'));
function styleColour(el, prop) {
  const style = el.getAttribute('style') || '';
  if (new RegExp('(^|;)\\s*' + prop + ':\\s*none').test(style)) return 'none';
  const m = style.match(new RegExp('(?:^|;)\\s*' + prop + ':\\s*rgb\\(([-\\d.]+)%,([-\\d.]+)%,([-\\d.]+)%\\)'));
  return m ? [1, 2, 3].map(i => Math.round(parseFloat(m[i]) * 2.55)).join(',') : null;
}
// A path's subpaths as lists of points in CSS pixels (cairo writes absolute M, L, C, Z only;
// a curve counts as the polyline of its control points, which contains it).
function subpaths(el) {
  const t = (el.getAttribute('d') || '').match(/[A-Za-z]|-?[\d.]+(?:e[-+]?\d+)?/g) || [];
  const m = el.getScreenCTM(), out = [];
  let cur = null, cmd = null, i = 0, curved = false;
  const pt = () => { const p = new DOMPoint(+t[i], +t[i + 1]).matrixTransform(m); i += 2; return {x: p.x, y: p.y}; };
  while (i < t.length) {
    if (/[A-Za-z]/.test(t[i])) { cmd = t[i++]; if (cmd === 'Z' || cmd === 'z') { if (cur && cur.length) cur.push(cur[0]); continue; } }
    if (cmd === 'M') { cur = [pt()]; out.push(cur); cmd = 'L'; }
    else if (cmd === 'L') cur.push(pt());
    else if (cmd === 'C') { curved = true; cur.push(pt(), pt(), pt()); }
    else throw new Error('path command ' + cmd + ' in ' + el.outerHTML.slice(0, 200));
  }
  return {subpaths: out, curved};
}
// The axis-aligned rectangle one closed subpath of 4 corners draws, else null.
function rectangle(el) {
  const s = subpaths(el).subpaths;
  if (s.length !== 1) return null;
  const p = s[0].slice();
  if (p.length === 5 && Math.abs(p[4].x - p[0].x) < 0.01 && Math.abs(p[4].y - p[0].y) < 0.01) p.pop();
  if (p.length !== 4) return null;
  const xs = p.map(q => q.x), ys = p.map(q => q.y);
  const box = {x0: Math.min(...xs), x1: Math.max(...xs), y0: Math.min(...ys), y1: Math.max(...ys)};
  const corner = q => (Math.abs(q.x - box.x0) < 0.01 || Math.abs(q.x - box.x1) < 0.01) &&
                      (Math.abs(q.y - box.y0) < 0.01 || Math.abs(q.y - box.y1) < 0.01);
  return p.every(corner) && box.x1 - box.x0 > 1 && box.y1 - box.y0 > 1 ? box : null;
}
const same = (a, b) => ['x0', 'x1', 'y0', 'y1'].every(k => Math.abs(a[k] - b[k]) < 0.01);
// The legends: a white rectangle whose next path is a black outline of the same rectangle.
function legends() {
  const paths = Array.from(svg.querySelectorAll('path')).filter(p => !p.closest('defs'));
  const found = [];
  for (let k = 0; k + 1 < paths.length; ++k) {
    if (styleColour(paths[k], 'fill') !== WHITE) continue;
    const box = rectangle(paths[k]);
    const next = paths[k + 1];
    if (!box || styleColour(next, 'fill') !== 'none' || styleColour(next, 'stroke') !== BLACK) continue;
    const border = rectangle(next);
    if (border && same(box, border)) found.push({el: paths[k], box});
  }
  return found;
}
"""

CHECK_JS = _JS_COMMON + r"""
// Liang-Barsky: whether segment ab meets the closed box.
function segmentHits(a, b, box) {
  let t0 = 0, t1 = 1;
  const dx = b.x - a.x, dy = b.y - a.y;
  for (const [p, q] of [[-dx, a.x - box.x0], [dx, box.x1 - a.x], [-dy, a.y - box.y0], [dy, box.y1 - a.y]]) {
    if (p === 0) { if (q < 0) return false; continue; }
    const t = q / p;
    if (p < 0) t0 = Math.max(t0, t); else t1 = Math.min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}
function inside(q, poly) {  // even-odd rule
  let c = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const a = poly[i], b = poly[j];
    if ((a.y > q.y) !== (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) c = !c;
  }
  return c;
}
const found = legends();
const result = {legends: found.map(l => l.box), lines: 0, segments: 0, shades: 0, glyphs: 0, hits: [], curved: 0};
if (found.length === 1) {
  const legend = found[0], box = legend.box;
  // The browser's own box of the legend's path must be the one its points give.
  const r = legend.el.getBoundingClientRect();
  result.client_box = {x0: r.left, x1: r.right, y0: r.top, y1: r.bottom};
  const items = drawn();
  const describe = (e, what) => what + ' ' + e.outerHTML.slice(0, 160);
  for (const e of items.slice(0, items.indexOf(legend.el))) {
    if (e.tagName === 'use') {
      const fill = styleColour(e.parentNode, 'fill');
      if (!dataColour(fill)) continue;
      result.glyphs++;
      const g = e.getBoundingClientRect();
      if (g.left <= box.x1 && g.right >= box.x0 && g.top <= box.y1 && g.bottom >= box.y0)
        result.hits.push(describe(e, 'marked point (' + fill + ')'));
      continue;
    }
    const fill = styleColour(e, 'fill'), stroke = styleColour(e, 'stroke');
    const {subpaths: parts, curved} = subpaths(e);
    if (fill === 'none') {
      if (!dataColour(stroke)) continue;
      result.lines++;
      if (curved) result.curved++;
      let hit = false;
      for (const s of parts) for (let i = 0; i + 1 < s.length; ++i) {
        result.segments++;
        hit = hit || segmentHits(s[i], s[i + 1], box);
      }
      if (hit) result.hits.push(describe(e, 'line (' + stroke + ')'));
    } else if (dataColour(fill)) {
      result.shades++;
      const corners = [{x: box.x0, y: box.y0}, {x: box.x1, y: box.y0}, {x: box.x1, y: box.y1}, {x: box.x0, y: box.y1}];
      const hit = parts.some(s => s.some((q, i) => i + 1 < s.length && segmentHits(q, s[i + 1], box)) ||
                                  corners.some(c => inside(c, s)));
      if (hit) result.hits.push(describe(e, 'shaded area (' + fill + ')'));
    }
  }
}
return result;
"""

OUTLINE_JS = _JS_COMMON + r"""
const inverse = svg.getScreenCTM().inverse();
for (const {box} of legends()) {
  const a = new DOMPoint(box.x0, box.y0).matrixTransform(inverse), b = new DOMPoint(box.x1, box.y1).matrixTransform(inverse);
  const r = document.createElementNS('http://www.w3.org/2000/svg', 'rect');
  r.setAttribute('x', Math.min(a.x, b.x) - 2); r.setAttribute('y', Math.min(a.y, b.y) - 2);
  r.setAttribute('width', Math.abs(b.x - a.x) + 4); r.setAttribute('height', Math.abs(b.y - a.y) + 4);
  r.setAttribute('style', 'fill:none;stroke:rgb(255,0,255);stroke-width:2;stroke-dasharray:6,3');
  svg.appendChild(r);
}
"""

# Moves the legend (its background and everything drawn after it) so that its box's centre is
# on the middle vertex of the longest data line before it: a legend that covers data.
COVER_JS = _JS_COMMON + r"""
const [legend] = legends();
const items = drawn();
let target = null, longest = 0;
for (const e of items.slice(0, items.indexOf(legend.el))) {
  if (e.tagName !== 'path' || styleColour(e, 'fill') !== 'none' || !dataColour(styleColour(e, 'stroke'))) continue;
  for (const s of subpaths(e).subpaths) if (s.length > longest) { longest = s.length; target = s[Math.floor(s.length / 2)]; }
}
const box = legend.box, inverse = svg.getScreenCTM().inverse();
const from = new DOMPoint((box.x0 + box.x1) / 2, (box.y0 + box.y1) / 2).matrixTransform(inverse);
const to = new DOMPoint(target.x, target.y).matrixTransform(inverse);
const g = document.createElementNS('http://www.w3.org/2000/svg', 'g');
g.setAttribute('transform', 'translate(' + (to.x - from.x) + ',' + (to.y - from.y) + ')');
// The legend's elements: the background and what follows it, as siblings of its ancestors.
legend.el.parentNode.insertBefore(g, legend.el);
const moved = [];
for (let n = legend.el; n; n = n.nextSibling) moved.push(n);
moved.forEach(n => g.appendChild(n));
return new XMLSerializer().serializeToString(document);
"""


def check(driver):
    return driver.execute_script(CHECK_JS)


def outline(driver):
    driver.execute_script(OUTLINE_JS)


def covered_copy(driver):
    """The open figure's SVG text with its legend moved onto its data."""
    return driver.execute_script(COVER_JS)


# The failing counterparts' page, in cairo's structure (y up, as cairo writes PLplot's pages): an
# axes box, DATA, the legend at x 150..250, y 100..200 of a 400 x 300 page and its one entry.
_HAND_WRITTEN = """<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="400pt" height="300pt" viewBox="0 0 400 300" version="1.1">
<defs><g><symbol overflow="visible" id="glyph0-1"><path style="stroke:none;" d="M 0 0 L 6 0 L 6 -6 L 0 -6 Z"/></symbol></g></defs>
<g id="surface1">
<rect x="0" y="0" width="400" height="300" style="fill:rgb(100%,100%,100%);fill-opacity:1;stroke:none;"/>
<path style="fill:none;stroke-width:1;stroke:rgb(0%,0%,0%);" d="M 5 5 L 395 5 L 395 295 L 5 295 L 5 5" transform="matrix(1,0,0,-1,0,300)"/>
DATA
<path style="fill-rule:nonzero;fill:rgb(100%,100%,100%);stroke:rgb(100%,100%,100%);" d="M 150 200 L 150 100 L 250 100 L 250 200 L 150 200 " transform="matrix(1,0,0,-1,0,300)"/>
<path style="fill:none;stroke-width:1;stroke:rgb(0%,0%,0%);" d="M 150 200 L 150 100 L 250 100 L 250 200 L 150 200 " transform="matrix(1,0,0,-1,0,300)"/>
<path style="fill:none;stroke-width:2;stroke:rgb(12.156863%,46.666667%,70.588235%);" d="M 160 180 L 180 180 " transform="matrix(1,0,0,-1,0,300)"/>
</g>
</svg>
"""
_LINE = '<path style="fill:none;stroke-width:2;stroke:rgb(12.156863%,46.666667%,70.588235%);" d="{d}" transform="matrix(1,0,0,-1,0,300)"/>'
SHADE = '<path style="fill-rule:nonzero;fill:rgb(100%,83.921569%,83.921569%);stroke:rgb(100%,83.921569%,83.921569%);" d="M 100 50 L 300 50 L 300 250 L 100 250 Z" transform="matrix(1,0,0,-1,0,300)"/>'
POINT = '<g style="fill:rgb(100%,49.803922%,5.490196%);"><use xlink:href="#glyph0-1" x="200" y="150"/></g>'


def line(d):
    """A series' line (the first series colour) along the path data d, in page units, y up."""
    return _LINE.replace("{d}", d)


def hand_written(data):
    """The counterparts' page with `data` (path or glyph elements) drawn before its legend."""
    return _HAND_WRITTEN.replace("DATA\n", data + "\n")
