#!/usr/bin/env bash
# Loads a ringtire report in headless Chromium, takes a screenshot and fails on console errors,
# missing images, external resources or invalid HTML.
#
#   tests/browser/check_report.sh REPORT_DIR [SCREENSHOT.png]
#
# Needs Debian's chromium (scripts/install-deps.sh) and xmllint (libxml2-utils).
set -euo pipefail

dir=${1:?usage: check_report.sh REPORT_DIR [SCREENSHOT.png]}
shot=${2:-$dir/screenshot.png}
page="$dir/index.html"
fail() { echo "check_report: FAIL: $*" >&2; exit 1; }

[ -f "$page" ] || fail "$page does not exist"
command -v chromium >/dev/null || fail "chromium is not installed (scripts/install-deps.sh)"

# Every image the page names exists and is not empty.
images=$(grep -o '<img src="[^"]*"' "$page" | sed 's/<img src="//; s/"$//' || true)
count=0
for img in $images; do
  [ -s "$dir/$img" ] || fail "image $img is missing or empty"
  count=$((count + 1))
done

# Offline: no resource is loaded from the network (links to files in the folder only).
if grep -Eq '(src|href)="(https?:)?//' "$page"; then
  fail "the page loads an external resource"
fi
for svg in "$dir"/*.svg; do
  [ -e "$svg" ] || continue
  if grep -Eq '(xlink:)?href="https?://' "$svg"; then fail "$svg references an external resource"; fi
done

# Well-formed markup: the report is written as polyglot HTML5 (void elements closed), so an
# XML parser finds any unclosed or misnested tag. (xmllint's HTML parser predates HTML5.)
command -v xmllint >/dev/null || fail "xmllint is not installed (scripts/install-deps.sh)"
if ! errors=$(xmllint --noout "$page" 2>&1) || [ -n "$errors" ]; then
  fail "malformed HTML: $(echo "$errors" | head -5)"
fi

profile=$(mktemp -d)
log=$(mktemp)
trap 'rm -rf "$profile" "$log"' EXIT
abs_page=$(cd "$dir" && pwd)/index.html
rm -f "$shot"
timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile" --enable-logging=stderr --v=0 --hide-scrollbars \
  --window-size=1280,2400 --virtual-time-budget=10000 \
  --screenshot="$shot" "file://$abs_page" >"$log" 2>&1 || fail "chromium failed: $(tail -5 "$log")"

# The page writes to the console only for an error (a broken image, a script error).
if grep -q 'CONSOLE' "$log"; then
  fail "console messages: $(grep 'CONSOLE' "$log" | head -5)"
fi
[ -s "$shot" ] || fail "no screenshot written"

# Each chapter alone (index.html?only=ID), in a desktop and in a phone-sized window: a screenshot
# beside the first, and no image wider than the window or text that overflows its box (the
# page's script reports them).
chapters=$(grep -o '<section class="chapter" id="[^"]*"' "$page" | sed 's/.*id="//; s/"$//' || true)
for ch in $chapters; do
  for size in 1280,1600 420,900; do
    out="${shot%.png}-$ch-${size%%,*}.png"
    timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
      --disable-background-networking --disable-component-update --disable-sync \
      --user-data-dir="$profile" --enable-logging=stderr --v=0 --hide-scrollbars \
      --window-size="$size" --virtual-time-budget=10000 \
      --screenshot="$out" "file://$abs_page?only=$ch" >"$log" 2>&1 || fail "chromium failed: $(tail -5 "$log")"
    if grep -q 'CONSOLE' "$log"; then
      fail "$ch at ${size%%,*} px: $(grep 'CONSOLE' "$log" | head -5)"
    fi
    [ -s "$out" ] || fail "no screenshot of $ch written"
  done
done
echo "check_report: ok: $count images, no console errors or overflow; screenshots $shot and" \
  "$(echo "$chapters" | wc -w) chapters at 1280 and 420 px"
