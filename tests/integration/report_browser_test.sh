# The main job's report in a real browser: `hopsweep run examples/paper.toml` (real workers over
# DDS), `hopsweep report`, and Debian's headless Chromium (Selenium) reads the page: the number
# of figures, every image decoded, no heatmap of one cell (the h = 0.57 m panels are rows of a
# value table instead), Fig. 3 drawn per model and apex height, and every legend off the data:
# each figure's SVG opened in Chromium, its legend box and its data found in the SVG's elements
# and no data line, shaded area or marked point meeting the box (svg_legend.py), and the same
# check shown to fail on a legend moved onto the data. The SVG is the PNG's drawing: the report's
# FigureEmbedder renders both through plot::RenderFigureBytes -> RenderBytes (line_plot.cc,
# legend spot from legend_place.h), the one difference the device (pngcairo or svgcairo).
# Screenshots (the page, each figure, each figure's SVG with its legend box outlined, the
# covered counterparts) go to REPORT_BROWSER_TEST_OUT (default ./report_browser_test_output).
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/browser_lib.sh"
needs_browser report_browser_test

db="$WORK/paper.db"
"$HOPSWEEP" run "$HOPSWEEP_SOURCE_DIR/examples/paper.toml" --workers 2 --db "$db" >"$WORK/run.out" 2>"$WORK/run.log" ||
  fail "hopsweep run exited $?"
id=$(sql "$db" "SELECT id FROM sweeps LIMIT 1")
"$HOPSWEEP" report "$id" --db "$db" --out "$WORK/report" >"$WORK/report.out" 2>"$WORK/report.log" || fail "hopsweep report exited $?"
pass "the main job ran and its report was written"

cat >"$WORK/report.py" <<'PY'
import os, sys
from selenium.webdriver.common.by import By
sys.path.insert(0, os.environ["HOPSWEEP_SOURCE_DIR"] + "/tests/integration")
from browser_lib import Browser

import svg_legend

# Which figures draw a legend: the line plots (e_hat curves, motor plot), one each; the heatmaps
# have a colour bar beside the plot area instead, and must show no legend.
def has_legend(caption):
    return caption.startswith("e_hat vs theta0") or caption.startswith("motor-limited optimum")

def legend_hits(browser, path):
    browser.driver.get("file://" + path)
    return svg_legend.check(browser.driver)

def shot_svg(browser, name):
    """The open SVG, its legend outlined, in a window as large as it (a taller page holds the
    legend below the plot)."""
    d = browser.driver
    svg_legend.outline(d)
    w, h = d.execute_script("const r = document.documentElement.getBoundingClientRect(); return [r.width, r.height]")
    d.set_window_size(max(browser.width, int(w) + 50), max(browser.height, int(h) + 200))
    d.find_element(By.CSS_SELECTOR, "svg").screenshot(os.path.join(browser.out, name))
    d.set_window_size(browser.width, browser.height)

def check_legends(browser, folder, svgs, captions):
    fail = browser.fail
    with_legend = []
    for href, caption in zip(svgs, captions):
        r = legend_hits(browser, os.path.join(folder, href))
        name = os.path.basename(href)
        shot_svg(browser, "svg-" + name.replace(".svg", ".png"))
        if not has_legend(caption):
            if r["legends"]:
                fail("%s (%s): a legend where the report draws none: %s" % (name, caption, r["legends"]))
            continue
        if len(r["legends"]) != 1:
            fail("%s (%s): %d legends, expected one" % (name, caption, len(r["legends"])))
        box, client = r["legends"][0], r["client_box"]
        if any(abs(box[k] - client[k]) > 1 for k in box):
            fail("%s: the legend's box from its points %s is not the browser's %s" % (name, box, client))
        if r["lines"] == 0 or r["segments"] == 0:
            fail("%s: no data line found before the legend: %s" % (name, r))
        if r["hits"]:
            fail("%s (%s): the legend %s covers data: %s" % (name, caption, box, r["hits"]))
        with_legend.append("%s: %d lines (%d segments), %d shaded, %d points" %
                           (name, r["lines"], r["segments"], r["shades"], r["glyphs"]))
    expected = sum(1 for c in captions if has_legend(c))
    if len(with_legend) != expected or expected != 2 * 3:  # per model: two e_hat plots and the motor plot
        fail("%d figures with a legend checked, the report draws %d (expected 6)" % (len(with_legend), expected))
    print("PASS: %d legends, none over data (%s); %d heatmaps without one" %
          (len(with_legend), "; ".join(with_legend), len(captions) - len(with_legend)))
    # The failing counterparts. A real figure with its legend moved onto its longest line:
    first = os.path.join(folder, svgs[[has_legend(c) for c in captions].index(True)])
    browser.driver.get("file://" + first)
    covered = os.path.join(browser.out, "covered-" + os.path.basename(first))
    with open(covered, "w") as f:
        f.write(svg_legend.covered_copy(browser.driver))
    r = legend_hits(browser, covered)
    shot_svg(browser, os.path.basename(covered).replace(".svg", ".png"))
    if len(r["legends"]) != 1 or not r["hits"]:
        fail("the check accepts %s, whose legend is moved onto its data: %s" % (covered, r))
    print("PASS: the check fails a legend moved onto the data (%s): %d hits, e.g. %s" %
          (os.path.basename(covered), len(r["hits"]), r["hits"][0][:80]))
    # Hand-written SVGs in cairo's structure: a line through the legend with no vertex in it, a
    # shaded area under all of it, a marked point inside it; and the line beside it, accepted.
    for name, data, hit in [
            ("crossing", svg_legend.line("M 10 10 L 390 290"), True), ("shaded", svg_legend.SHADE, True),
            ("point", svg_legend.POINT, True), ("beside", svg_legend.line("M 10 10 L 390 40"), False)]:
        path = os.path.join(browser.out, "counterpart-%s.svg" % name)
        with open(path, "w") as f:
            f.write(svg_legend.hand_written(data))
        r = legend_hits(browser, path)
        shot_svg(browser, "counterpart-%s.png" % name)
        if len(r["legends"]) != 1 or bool(r["hits"]) != hit or (r["lines"] + r["shades"] + r["glyphs"]) != 1:
            fail("counterpart %s: expected %s, the check says %s" % (name, "a hit" if hit else "no hit", r))
    print("PASS: the check fails a line crossing the legend between its vertices, a shaded area under it "
          "and a point in it, and accepts the line beside it")

page, out = sys.argv[1:3]
browser = Browser(out)
driver, fail, wait = browser.driver, browser.fail, browser.wait
try:
    driver.get("file://" + page)
    figures = driver.find_elements(By.CSS_SELECTOR, "figure")
    captions = [f.find_element(By.TAG_NAME, "figcaption").text for f in figures]
    # Per model (slip, full): curves at h = 0.57 and 0.7 m, the motor plot (h = 0.57 m: the one
    # robot with V_max), and the optimum, error and premium heatmaps of the seven robots at
    # h = 0.7 m with the Fig. 3 motor. (The two h = 0.57 m cells are one-cell panels.)
    expected = 2 * (2 + 1 + 3)
    if len(figures) != expected:
        fail("%d figures, expected %d: %s" % (len(figures), expected, captions))
    broken = driver.execute_script(
        "return Array.from(document.querySelectorAll('figure img')).filter(i => !(i.complete && i.naturalWidth > 0)).length")
    if broken:
        fail("%d figures' images did not decode" % broken)
    heatmaps = [c for c in captions if "over two cell axes" in c or "relative error s" in c]
    one_cell = [c for c in heatmaps if "h = 0.57 m" in c]
    if one_cell:
        fail("heatmaps of one cell: %s" % one_cell)
    tables = driver.find_elements(By.CSS_SELECTOR, "p.single-cells")
    if len(tables) != 6:
        fail("%d tables of one-cell panels, expected 6 (optimum, errors and premium, per model)" % len(tables))
    rows = driver.execute_script("""return Array.from(document.querySelectorAll('p.single-cells'))
        .map(p => p.nextElementSibling.querySelectorAll('tr').length)""")
    if any(r != 3 for r in rows):  # a header and the two h = 0.57 m panels (the two motors)
        fail("a one-cell table lacks its two h = 0.57 m panels: rows %s" % rows)
    if "not drawn" in driver.page_source:
        fail("a figure is not drawn: " + driver.page_source[driver.page_source.find("not drawn") - 300:][:400])
    for model in ("slip", "full"):
        curves = [c for c in captions if c.startswith("e_hat vs theta0 per cell, optimum marked (model %s): h = " % model)]
        if len(curves) != 2:
            fail("model %s: %d curve figures, not one per apex height: %s" % (model, len(curves), curves))
    links = driver.execute_script("""return Array.from(document.querySelectorAll('figure'))
        .filter(f => { const d = f.nextElementSibling; return d && d.matches('p.downloads') &&
                       d.querySelector('a[href$=".svg"]') && d.querySelector('a[href$=".csv"]'); }).length""")
    if links != len(figures):
        fail("%d of %d figures have their SVG and CSV links" % (links, len(figures)))
    print("PASS: %d figures, all decoded; no one-cell heatmap (6 value tables instead); Fig. 3 per model and apex height" % len(figures))
    browser.shot("report.png")
    for i, f in enumerate(figures):
        driver.execute_script("arguments[0].scrollIntoView()", f)
        f.screenshot(os.path.join(out, "figure-%02d.png" % i))
    svgs = driver.execute_script("""return Array.from(document.querySelectorAll('figure'))
        .map(f => f.nextElementSibling.querySelector('a[href$=".svg"]').getAttribute('href'))""")
    check_legends(browser, os.path.dirname(page), svgs, captions)
finally:
    driver.quit()
PY
/usr/bin/python3 "$WORK/report.py" "$WORK/report/index.html" "$OUT" 2>"$WORK/browser.log" || {
  cat "$WORK/browser.log" >&2
  fail "browser checks"
}
rm -rf "$OUT/.chrome-profile"
# The files the links name: each figure as SVG, its data as CSV.
[ "$(ls "$WORK/report/figures/"*.svg | wc -l)" = 12 ] && [ "$(ls "$WORK/report/figures/"*.csv | wc -l)" = 12 ] ||
  fail "figures/: $(ls "$WORK/report/figures" | tr '\n' ' ')"
grep -q "<svg" "$WORK/report/figures/fig00.svg" || fail "fig00.svg is not an SVG"
pass "every figure downloadable: 12 SVGs and 12 CSVs in figures/"
echo "screenshots: $OUT"
ls "$OUT" | head -30
