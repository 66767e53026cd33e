# The dashboard's interactive plots in a real browser: a coordinator and a worker run a sweep,
# `hopsweep serve` follows it over DDS, and Debian's headless Chromium (Selenium) checks each
# interaction of assets/explore.js: the curves grow while the sweep runs (live), hover shows a
# sample's values, a drag zooms and a double-click resets, unticking a cell removes its line,
# clicking a heatmap cell adds its curve, and the server thins long curves. Then a server
# without the plotting library still starts and says so. Screenshots go to
# SERVE_EXPLORE_TEST_OUT (default ./serve_explore_test_output), printed at the end.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/browser_lib.sh"
needs_browser serve_explore_test
[ -f /usr/share/javascript/dygraphs/dygraph.min.js ] || fail "libjs-dygraphs is needed (deploy/install-deps.sh)"

# 3 m x 3 k x 2 h = 18 cells of 32001 angles (~576k points) at rtol 1e-12 (~30 s on one worker
# thread; at the spec's 1e-8 the science core now takes ~10 s, too short to see a curve grow
# under a loaded CI), and each curve longer than the 600 points a page asks for.
{ echo 'name = "explore"'
  sed -e 's/step = 0.005 }/step = 0.0005 }/' -e 's/rtol = 1e-8/rtol = 1e-12/' \
    "$HOPSWEEP_SOURCE_DIR/tests/integration/serve-sweep.toml"; } >"$WORK/spec.toml"
grep -q "step = 0.0005 }" "$WORK/spec.toml" && grep -q "rtol = 1e-12" "$WORK/spec.toml" ||
  fail "serve-sweep.toml no longer has the step and rtol this test refines"
db="$WORK/results.db"
start_coordinator "$db"
wait_until 20 test -f "$db"
"$HOPSWEEP" serve --db "$db" --listen 127.0.0.1:0 >"$WORK/serve.out" 2>"$WORK/serve.log" &
serve_pid=$!
PIDS+=("$serve_pid")
wait_until 20 grep -q "^hopsweep serve: http://127.0.0.1:" "$WORK/serve.out"
url=$(sed -nE 's|^hopsweep serve: (http://127.0.0.1:[0-9]+)/.*|\1|p' "$WORK/serve.out")
! grep -q "interactive plots off" "$WORK/serve.out" || fail "serve did not find dygraphs: $(cat "$WORK/serve.out")"
pass "serve listens on $url with the plotting library"

id=$("$HOPSWEEP" submit "$WORK/spec.toml" --timeout 20) || fail "submit failed"
start_worker w1

cat >"$WORK/explore.py" <<'PY'
import os, sys
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
sys.path.insert(0, os.environ["HOPSWEEP_SOURCE_DIR"] + "/tests/integration")
from browser_lib import Browser

url, sweep, out = sys.argv[1:4]
browser = Browser(out, height=2400)  # tall enough for the whole interactive section in one element shot
driver, fail, wait = browser.driver, browser.fail, browser.wait

def js(expr):
    return driver.execute_script("const ex = window.hopsweepExplore; return " + expr)

def element_shot(file):
    section = driver.find_element(By.ID, "explore")
    driver.execute_script("arguments[0].scrollIntoView()", section)
    section.screenshot(os.path.join(out, file))

def state():
    return driver.find_element(By.CSS_SELECTOR, '#live [data-f="state"]').text

try:
    driver.get(url + "/sweeps/" + sweep)
    # Live: while the sweep runs, the drawn curves gain points from the progress events.
    # What the plots hold: cells (the heatmap, the cell list) and the drawn curves' points. A
    # job stores whole stretches of cells, so it is their sum that grows, not every curve.
    drawn = "ex.chart ? ex.cells.rows.length + ex.chartIds.reduce((n, id) => n + ex.curves.get(id).stored, 0) : 0"
    first = wait("a first curve while running", lambda: js(drawn), 60)
    if state() != "running":
        fail("the sweep is already %s when the first curve is drawn" % state())
    element_shot("explore-running.png")
    grown = wait("the drawn curves to grow (%d points, %s fetches, state %s)" % (first, js("ex.fetches"), state()),
                 lambda: (lambda n: n > first and n)(js(drawn)), 60)
    if state() != "running":
        fail("the curves grew only once the sweep was %s" % state())
    print("PASS: live: cells + drawn points grew from %d to %d while the sweep ran" % (first, grown))

    wait("the sweep to reach done", lambda: state() == "done", 300)
    total = driver.find_element(By.CSS_SELECTOR, '#live [data-f="total"]').text
    wait("the views of the finished sweep",
         lambda: ("from %s stored" % total) in driver.find_element(By.ID, "views-status").text, 120)
    # The final curves: 32001 angles of which every one with a gait is stored; the page asks for
    # 600 per curve, so each is thinned, and the count line says so.
    def final():
        return js("ex.chart && ex.chartIds.every(id => ex.curves.get(id).stored > 30000) && ex.chartIds.length")
    lines = wait("the finished curves", final, 60)
    if lines != 3:  # the last views' reload may still be drawing
        lines = wait("3 finished curves (%s drawn of %s selected)" % (js("ex.chartIds"), js("ex.selected")),
                     lambda: final() == 3 and 3, 20)
    sent = js("ex.chartIds.map(id => ex.curves.get(id).points.length)")
    if max(sent) > 600:
        fail("a curve sent %d points, more than the 600 asked for" % max(sent))
    count = driver.find_element(By.ID, "explore-count").text
    if "thinned" not in count:
        fail("the count line does not say the curves are thinned: %r" % count)
    # Fig. 3's first panel by default: one line per mass, the rest held at the first cell's values.
    if lines != 3:
        fail("%d lines drawn by default, not the 3 masses of the first panel" % lines)
    legend = len(driver.find_elements(By.CSS_SELECTOR, "#explore-legend .explore-key"))
    if legend != lines:
        fail("the legend has %d entries for %d lines" % (legend, lines))
    print("PASS: %d curves of the first panel, thinned to at most 600 points (%s); legend beside the chart" % (lines, count))

    # The legend lies outside the chart's data area.
    chart = driver.find_element(By.ID, "explore-chart").rect
    key = driver.find_element(By.ID, "explore-legend").rect
    if key["x"] < chart["x"] + chart["width"]:
        fail("the legend (x %s) overlaps the chart (right edge %s)" % (key["x"], chart["x"] + chart["width"]))

    # Hover: a sample's values in the readout.
    canvas = driver.find_element(By.CSS_SELECTOR, "#explore-chart canvas")
    ActionChains(driver).move_to_element_with_offset(canvas, 0, 0).perform()
    readout = wait("the hover readout", lambda: driver.find_element(By.ID, "explore-readout").text, 10)
    if "θ0 =" not in readout or "ê =" not in readout or "J/m" not in readout:
        fail("the hover readout lacks the sample's values: %r" % readout)
    element_shot("explore-hover.png")
    print("PASS: hover shows a sample: " + readout)

    # Zoom: a drag across a fifth of the chart narrows the theta0 range; a double-click resets it.
    before = js("ex.chart.xAxisRange()")
    w = canvas.rect["width"]
    ActionChains(driver).move_to_element_with_offset(canvas, -int(w * 0.2), 0).click_and_hold() \
        .move_by_offset(int(w * 0.2), 0).release().perform()
    zoomed = wait("the zoom", lambda: (lambda r: r[1] - r[0] < 0.6 * (before[1] - before[0]) and r)(js("ex.chart.xAxisRange()")), 10)
    element_shot("explore-zoomed.png")
    ActionChains(driver).double_click(canvas).perform()
    wait("the zoom to reset", lambda: not js("ex.chart.isZoomed()"), 10)
    print("PASS: zoom from %.2f-%.2f deg to %.2f-%.2f deg, and back" % (before[0], before[1], zoomed[0], zoomed[1]))

    # Choose cells: unticking a drawn cell removes its line and its legend entry.
    drawn = js("ex.chartIds.slice()")
    box = driver.find_element(By.CSS_SELECTOR, '#explore-cells label[data-cell="%d"] input' % drawn[-1])
    box.click()
    wait("the unticked line to go", lambda: js("ex.chartIds.length") == len(drawn) - 1, 20)
    if js("ex.chartIds.includes(%d)" % drawn[-1]):
        fail("the unticked cell %d is still drawn" % drawn[-1])
    print("PASS: unticking cell %d removed its line (%d left)" % (drawn[-1], len(drawn) - 1))

    # Heatmap: a click on a cell not drawn adds its curve and marks the cell.
    # 3 m x 3 k at one apex height (once the finished sweep's cells are loaded: it may lag the status).
    heat_cells = lambda: len(driver.find_elements(By.CSS_SELECTOR, "#explore-heatmap rect[data-cell]"))
    wait("the heatmap of 3 m x 3 k cells (it has %d)" % heat_cells(), lambda: heat_cells() == 9, 20)
    rects = driver.find_elements(By.CSS_SELECTOR, "#explore-heatmap rect[data-cell]")
    target = next(r for r in rects if int(r.get_attribute("data-cell")) not in js("ex.chartIds"))
    cell = int(target.get_attribute("data-cell"))
    ActionChains(driver).move_to_element(target).perform()
    heat = wait("the heatmap readout", lambda: driver.find_element(By.ID, "explore-heat-readout").text, 10)
    if "θ0,opt" not in heat:
        fail("the heatmap readout lacks the value: %r" % heat)
    target.click()
    wait("the clicked cell's curve", lambda: js("ex.chartIds.includes(%d)" % cell), 20)
    marked = driver.find_element(By.CSS_SELECTOR, '#explore-heatmap rect[data-cell="%d"]' % cell).get_attribute("class")
    if "chosen" not in marked:
        fail("the clicked heatmap cell is not marked")
    element_shot("explore-heatmap-click.png")
    browser.shot("explore-page.png")
    print("PASS: hover on heatmap cell %d shows %r; its click drew its curve" % (cell, heat))
finally:
    driver.quit()
PY
/usr/bin/python3 "$WORK/explore.py" "$url" "$id" "$OUT" 2>"$WORK/browser.log" || {
  cat "$WORK/browser.log" >&2
  fail "browser checks"
}
rm -rf "$OUT/.chrome-profile"

# The endpoints' bounds: points= is capped, cells= must be ids.
cell=$(curl -s "$url/api/sweeps/$id/cells" | python3 -c 'import json,sys; print(json.load(sys.stdin)["rows"][0][0])')
n=$(curl -s "$url/api/sweeps/$id/curves?cells=$cell&points=50" | python3 -c 'import json,sys; print(len(json.load(sys.stdin)["curves"][0]["points"]))')
[ "$n" -le 50 ] && [ "$n" -ge 25 ] || fail "points=50 gave $n points"
status=$(curl -s -o "$WORK/bad.json" -w '%{http_code}' "$url/api/sweeps/$id/curves?cells=1,x")
[ "$status" = 400 ] || fail "cells=1,x: $status $(cat "$WORK/bad.json")"
status=$(curl -s -o /dev/null -w '%{http_code}' "$url/api/sweeps/$id/curves?cells=$cell&points=100000")
[ "$status" = 400 ] || fail "points=100000: $status"
pass "curves: points=50 gives $n points; bad cells= and points= are 400s"

# Without the library the server starts, says so, and keeps its static figures.
HOPSWEEP_JS_DIR="$WORK/no-js" "$HOPSWEEP" serve --db "$db" --listen 127.0.0.1:0 >"$WORK/bare.out" 2>"$WORK/bare.log" &
bare_pid=$!
PIDS+=("$bare_pid")
wait_until 20 grep -q "^hopsweep serve: http://127.0.0.1:" "$WORK/bare.out"
grep -q "interactive plots off (static figures only): cannot read $WORK/no-js/dygraphs/dygraph.min.js (Debian package libjs-dygraphs)" \
  "$WORK/bare.out" || fail "no message for the missing library: $(cat "$WORK/bare.out")"
bare=$(sed -nE 's|^hopsweep serve: (http://127.0.0.1:[0-9]+)/.*|\1|p' "$WORK/bare.out")
[ "$(curl -s -o /dev/null -w '%{http_code}' "$bare/assets/dygraph.min.js")" = 404 ] || fail "a missing library is served"
[ "$(curl -s -o /dev/null -w '%{http_code}' "$bare/sweeps/$id")" = 200 ] || fail "the page fails without the library"
pass "without libjs-dygraphs serve starts, names the missing file, and serves its pages"
kill -TERM "$serve_pid" "$bare_pid"
wait "$serve_pid" "$bare_pid" 2>/dev/null || true
echo "screenshots: $OUT"
ls "$OUT"
