# For the browser tests (sourced after lib.sh): needs_browser NAME checks that Debian's
# chromium, chromium-driver and python3-selenium are there and sets OUT, the folder the test's
# screenshots are kept in: $NAME_OUT (upper case) or ./NAME_output, emptied first.
needs_browser() {
  local var
  var=$(echo "$1_OUT" | tr '[:lower:]' '[:upper:]')
  OUT=${!var:-$(pwd)/$1_output}
  rm -rf "$OUT" && mkdir -p "$OUT"
  command -v chromium >/dev/null && command -v chromedriver >/dev/null || fail "chromium and chromium-driver are needed (deploy/install-deps.sh)"
  /usr/bin/python3 -c "import selenium" 2>/dev/null || fail "python3-selenium is needed (deploy/install-deps.sh)"
}
