# hopsweep serve in a real browser: a coordinator and a worker run a sweep whose name is markup,
# `hopsweep serve` follows it over DDS, and Debian's headless Chromium (driven by Selenium) reads
# the pages as a person would: the sweeps list, the live progress advancing and reaching done,
# the optimum table and the plots, the query page; the name shown as text. Screenshots go to
# SERVE_TEST_OUT (default ./serve_test_output), printed at the end. Then the control endpoints
# over the real coordinator: refused without the token, submit and cancel with it.
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/browser_lib.sh"
needs_browser serve_test

# 3 m x 3 k x 2 h = 18 SLIP cells; 32,001 angles each (~576k points) keeps one worker thread
# busy for ~10 s, long enough to read the progress twice while it runs (a tenth of it took ~1 s).
name='fig <script>window.pwned=1</script> & "x"'
{ printf "name = '%s'\ndescription = \"the <b>dashboard</b> test sweep\"\n" "$name"
  sed 's/step = 0.005 }/step = 0.0005 }/' "$HOPSWEEP_SOURCE_DIR/tests/integration/serve-sweep.toml"; } >"$WORK/spec.toml"
grep -q "step = 0.0005 }" "$WORK/spec.toml" || fail "serve-sweep.toml no longer has the step this test refines"
db="$WORK/results.db"
start_coordinator "$db"
wait_until 20 test -f "$db"
printf 'it-token-0123456789abcdef\n' >"$WORK/token"
"$HOPSWEEP" serve --db "$db" --listen 127.0.0.1:0 --allow-control --token-file "$WORK/token" \
  >"$WORK/serve.out" 2>"$WORK/serve.log" &
serve_pid=$!
PIDS+=("$serve_pid")
wait_until 20 grep -q "^hopsweep serve: http://127.0.0.1:" "$WORK/serve.out"
url=$(sed -nE 's|^hopsweep serve: (http://127.0.0.1:[0-9]+)/.*|\1|p' "$WORK/serve.out")
grep -q "live progress on DDS domain $HOPSWEEP_DOMAIN" "$WORK/serve.out" || fail "serve is not live: $(cat "$WORK/serve.out")"
pass "serve listens on $url (loopback, live on domain $HOPSWEEP_DOMAIN)"

id=$("$HOPSWEEP" submit "$WORK/spec.toml" --timeout 20) || fail "submit failed"
start_worker w1
total=$(sql "$db" "SELECT total FROM sweeps WHERE id = '$id'")

cat >"$WORK/browser.py" <<'PY'
import json, os, subprocess, sys, time
from selenium.webdriver.common.by import By
sys.path.insert(0, os.environ["HOPSWEEP_SOURCE_DIR"] + "/tests/integration")
from browser_lib import Browser

url, sweep, name, out, where, hopsweep, db = sys.argv[1:8]
browser = Browser(out)
driver, fail, wait, shot = browser.driver, browser.fail, browser.wait, browser.shot

def field(name):
    return driver.find_element(By.CSS_SELECTOR, '#live [data-f="%s"]' % name).text

try:
    driver.get(url + "/")
    rows = driver.find_elements(By.CSS_SELECTOR, 'tr[data-sweep-id="%s"]' % sweep)
    if len(rows) != 1:
        fail("the sweeps list shows %d rows for %s" % (len(rows), sweep))
    shown = rows[0].find_element(By.CSS_SELECTOR, "td.name").text
    if shown != name:
        fail("the list shows the name as %r, not as the text %r" % (shown, name))
    shot("sweeps.png")
    print("PASS: the sweeps list shows the sweep, its name as text")

    driver.get(url + "/sweeps/" + sweep)
    first = int(wait("a first count", lambda: field("done") or None, 20))
    state = field("state")
    if state != "running":
        fail("the sweep is already %s at the first read (%d points): it ran too fast to watch" % (state, first))
    second = int(wait("the live count to change", lambda: int(field("done")) != first and field("done"), 30))
    source = field("source")
    shot("sweep-running.png")
    if source != "live":
        fail("progress came from %r, not from the coordinator's topic" % source)
    print("PASS: live progress advanced from %d to %d points while running (%s)" % (first, second, source))

    wait("the sweep to reach done", lambda: field("state") == "done", 300)
    total = field("total")
    if field("done") != total:
        fail("done shows %s of %s" % (field("done"), total))
    print("PASS: the live element reached done: %s of %s" % (field("done"), total))
    workers = driver.find_element(By.ID, "workers").text
    if not workers:
        fail("the workers section is empty")
    print("PASS: workers section: " + workers.splitlines()[0][:120])

    # One script reads the page at once: the JS may replace the tables between two reads.
    def views_ready():
        optima, loaded, status = driver.execute_script("""
            document.getElementById('plots').scrollIntoView();  // the figures load when near
            const imgs = Array.from(document.querySelectorAll('#plots img'));
            return [document.querySelectorAll('#optima tbody tr').length,
                    imgs.filter(i => i.complete && i.naturalWidth > 0).length,
                    document.getElementById('views-status').textContent];""")
        # Exactly the sweep's 18 cells (3 m x 3 k x 2 h): one row each, no duplicates.
        return optima == 18 and loaded >= 3 and ("from %s stored" % total) in status and (optima, loaded)
    optima, plots = wait("the optimum table and 3 plots of the finished sweep", views_ready, 120)
    print("PASS: the sweep page holds the optimum table (%d rows) and %d plots" % (optima, plots))
    errors = driver.execute_script("return document.querySelectorAll('#errors tbody tr').length")
    if errors != 18:
        fail("the error table has %d rows" % errors)
    # Issue 24: no blank cell, no raw JSON in a table, and a wide table (the errors' 22 columns)
    # scrolls inside its box instead of widening the page.
    blank = driver.execute_script("""return Array.from(document.querySelectorAll('#views td'))
            .filter(td => td.textContent.trim() === '').length""")
    if blank:
        fail("%d blank table cells on the sweep page" % blank)
    raw = driver.execute_script("""return Array.from(document.querySelectorAll('#views td'))
            .filter(td => /^\\s*[\\[{]/.test(td.textContent)).map(td => td.textContent)""")
    if raw:
        fail("raw JSON in a table: %s" % raw[:3])
    page_w, window_w = driver.execute_script("return [document.documentElement.scrollWidth, document.documentElement.clientWidth]")
    if page_w > window_w:
        fail("the page is %d px wide in a %d px window: a table runs off it" % (page_w, window_w))
    print("PASS: no blank cell, no raw JSON in a table, the page no wider than the window")
    if driver.execute_script("return window.pwned") is not None:
        fail("the spec name ran as a script")
    if driver.find_element(By.CSS_SELECTOR, "h1.name").text != name:
        fail("the heading does not show the name as text")
    scripts = driver.execute_script("return Array.from(document.scripts).map(s => s.src)")
    # explore.js adds Debian's dygraphs (served by hopsweep serve itself) when it starts.
    if scripts != [url + "/assets/dashboard.js", url + "/assets/explore.js", url + "/assets/dygraph.min.js"]:
        fail("scripts on the page: %s" % scripts)
    shot("sweep-done.png")
    print("PASS: the spec name is shown as text, nothing of it ran")

    csv = subprocess.run([hopsweep, "query", sweep, "--db", db, "--format", "csv", "--where", where],
                         check=True, capture_output=True, text=True).stdout
    expected_rows = len(csv.splitlines()) - 1
    if expected_rows < 10:
        fail("hopsweep query found only %d rows for %r" % (expected_rows, where))
    driver.get(url + "/sweeps/" + sweep + "/query")
    box = driver.find_element(By.ID, "where")
    box.send_keys(where)
    box.submit()
    wait("the query results", lambda: driver.find_elements(By.CSS_SELECTOR, "#query-results tbody tr") or None, 20)
    got = len(driver.find_elements(By.CSS_SELECTOR, "#query-results tbody tr"))
    if got != int(expected_rows):
        fail("the query page shows %d rows for %r, hopsweep query %s" % (got, where, expected_rows))
    shot("query.png")
    print("PASS: the query page returns the %d rows of %r, as hopsweep query does" % (got, where))
finally:
    driver.quit()
PY
where="m = 8 and k = 8000 and h = 0.6 and theta0_deg <= 10.0105"
/usr/bin/python3 "$WORK/browser.py" "$url" "$id" "$name" "$OUT" "$where" "$HOPSWEEP" "$db" 2>"$WORK/browser.log" || {
  cat "$WORK/browser.log" >&2
  fail "browser checks"
}
rm -rf "$OUT/.chrome-profile"

# The JSON API behind the pages: a bad filter is a 400 naming the problem.
status=$(curl -s -o "$WORK/bad.json" -w '%{http_code}' "$url/api/sweeps/$id/samples?where=ehat%20%3C")
[ "$status" = 400 ] && grep -q '"error":"bad filter at position 6' "$WORK/bad.json" || fail "bad filter: $status $(cat "$WORK/bad.json")"
pass "a bad filter is a 400 naming the problem"

# Control over the real coordinator: nothing without the token; submit and cancel with it.
cat >"$WORK/second.toml" <<'TOML'
name = "second"
model = "slip"
[robot]
h = [0.6, 0.65, 0.7]
theta0 = { from = 10.0, to = 26.0, step = 0.0001 }
TOML
# (480k points: still running when the cancel comes, however fast the worker.)
status=$(curl -s -o /dev/null -w '%{http_code}' -X POST --data-binary @"$WORK/second.toml" "$url/api/sweeps")
[ "$status" = 401 ] || fail "submit without the token: $status"
status=$(curl -s -o /dev/null -w '%{http_code}' -X POST -H "Authorization: Bearer wrong-token-0123456789" \
  --data-binary @"$WORK/second.toml" "$url/api/sweeps")
[ "$status" = 401 ] || fail "submit with a wrong token: $status"
auth="Authorization: Bearer it-token-0123456789abcdef"
status=$(curl -s -o "$WORK/submitted.json" -w '%{http_code}' -X POST -H "$auth" --data-binary @"$WORK/second.toml" "$url/api/sweeps")
[ "$status" = 201 ] || fail "submit with the token: $status $(cat "$WORK/submitted.json")"
second=$(sed -nE 's/.*"sweep_id":"([^"]+)".*/\1/p' "$WORK/submitted.json")
wait_until 20 at_least "$db" "$second" 1
status=$(curl -s -o "$WORK/cancelled.json" -w '%{http_code}' -X POST -H "$auth" --data '' "$url/api/sweeps/$second/cancel")
[ "$status" = 200 ] || fail "cancel with the token: $status $(cat "$WORK/cancelled.json")"
# A function, so that wait_until reads the state again at every poll (a $(...) argument would
# be read once, before the first).
is_cancelled() { [ "$(sweep_state "$1" "$2")" = cancelled ]; }
wait_until 20 is_cancelled "$db" "$second"
pass "control: 401 without the token; submit ($second) and cancel with it"

# SIGTERM stops the server at once (open event streams end, a views computation is not awaited).
timeout 30 curl -s -N "$url/api/events" >/dev/null &
PIDS+=($!)
sleep 1
kill -TERM "$serve_pid"
for _ in $(seq 50); do kill -0 "$serve_pid" 2>/dev/null || break; sleep 0.1; done
! kill -0 "$serve_pid" 2>/dev/null || fail "serve still runs 5 s after SIGTERM"
wait "$serve_pid" || fail "serve exited $? on SIGTERM"
grep -q "^hopsweep serve: stopped" "$WORK/serve.out" || fail "serve did not say it stopped: $(cat "$WORK/serve.out")"
pass "SIGTERM stops serve within 5 s, exit 0"
echo "screenshots: $OUT"
ls "$OUT"
