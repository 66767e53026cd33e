# The main job's report in a real browser: `hopsweep run examples/paper.toml` (real workers over
# DDS), `hopsweep report`, and Debian's headless Chromium (Selenium) reads the page: the number
# of figures, every image decoded, no heatmap of one cell (the h = 0.57 m panels are rows of a
# value table instead), Fig. 3 drawn per model and apex height. Screenshots (the page and each
# figure) go to REPORT_BROWSER_TEST_OUT (default ./report_browser_test_output).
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
