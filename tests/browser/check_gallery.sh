#!/usr/bin/env bash
# Browser check of the figures gallery: headless Chromium opens DIR/index.html from disk, every
# <img> must load at the natural size index.html expects (its inline check writes the verdict
# into <pre id="image-check">, read here from --dump-dom), and a screenshot is taken.
#
# usage: tests/browser/check_gallery.sh DIR [SCREENSHOT.png]
#   DIR         output of `phong3ds figures -o DIR`
#   SCREENSHOT  where the screenshot goes (default: DIR/../gallery_screenshot.png)
# Exit: 0 pass, 1 fail, 77 skipped (no chromium; a skip for CTest unless P3DS_REQUIRE_CORPUS).
# CHROMIUM=/path/to/chromium overrides the browser found on PATH.
set -euo pipefail

dir=${1:?usage: check_gallery.sh DIR [SCREENSHOT.png]}
[[ -f "$dir/index.html" ]] || { echo "check_gallery: $dir/index.html not found" >&2; exit 1; }
dir=$(cd "$dir" && pwd)
shot=${2:-$(dirname "$dir")/gallery_screenshot.png}

chrome=${CHROMIUM:-}
if [[ -z "$chrome" ]]; then
  chrome=$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)
fi
if [[ -z "$chrome" ]]; then
  echo "check_gallery: SKIP — chromium is not installed (Debian package 'chromium')"
  exit 77
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
       --disable-background-networking --disable-component-update --disable-sync
       --user-data-dir="$work/profile")
url="file://$dir/index.html"

# 1. Every image loads, at its expected natural size.
if ! timeout 120 "$chrome" "${flags[@]}" --virtual-time-budget=15000 --dump-dom "$url" \
    >"$work/dom.html" 2>"$work/chrome-dom.log"; then
  echo "check_gallery: chromium --dump-dom failed:" >&2
  tail -n 20 "$work/chrome-dom.log" >&2
  exit 1
fi
expected=$(grep -o '<img ' "$dir/index.html" | wc -l)
report=$(sed -n '/<pre id="image-check">/,/<\/pre>/p' "$work/dom.html" | sed -e 's/<[^>]*>//g')
echo "$report"
summary=$(grep -E '^images: [0-9]+ ok, [0-9]+ failed$' <<<"$report" || true)
if [[ -z "$summary" ]]; then
  echo "check_gallery: FAIL — the page's image check did not run" >&2
  exit 1
fi
ok=$(sed -E 's/^images: ([0-9]+) ok.*/\1/' <<<"$summary")
failed=$(sed -E 's/.* ([0-9]+) failed$/\1/' <<<"$summary")
if [[ "$failed" != 0 || "$ok" != "$expected" ]]; then
  echo "check_gallery: FAIL — $ok of $expected images loaded at their expected size" >&2
  exit 1
fi
grep -q 'data-image-check="pass"' "$work/dom.html" || { echo "check_gallery: FAIL — page verdict not 'pass'" >&2; exit 1; }

# 2. A screenshot of the page.
width=1400 height=5200  # tall enough for the whole page
rm -f "$shot"
if ! timeout 120 "$chrome" "${flags[@]}" --hide-scrollbars --window-size=$width,$height \
    --virtual-time-budget=15000 --screenshot="$shot" "$url" >"$work/chrome-shot.log" 2>&1; then
  echo "check_gallery: chromium --screenshot failed:" >&2
  tail -n 20 "$work/chrome-shot.log" >&2
  exit 1
fi
[[ -s "$shot" ]] || { echo "check_gallery: FAIL — no screenshot written" >&2; exit 1; }
# PNG signature and IHDR width/height (big-endian at bytes 16..23).
sig=$(head -c 8 "$shot" | od -An -tx1 | tr -d ' \n')
[[ "$sig" == 89504e470d0a1a0a ]] || { echo "check_gallery: FAIL — screenshot is not a PNG" >&2; exit 1; }
w=$(( $(od -An -tu1 -j16 -N4 "$shot" | awk '{print ($1*16777216)+($2*65536)+($3*256)+$4}') ))
h=$(( $(od -An -tu1 -j20 -N4 "$shot" | awk '{print ($1*16777216)+($2*65536)+($3*256)+$4}') ))
if [[ $w -ne $width || $h -ne $height ]]; then
  echo "check_gallery: FAIL — screenshot is ${w}x${h}, expected ${width}x${height}" >&2
  exit 1
fi
echo "check_gallery: PASS — $ok images loaded; screenshot ${w}x${h} at $shot"
