#!/usr/bin/env bash
# The HTML report in a browser (issue 24): the paper's report, a 7-joint URDF arm's plan, a
# four-method comparison, a URDF arm drawn with primitive visuals and a motion program
# (`geotraj run`), each opened from disk with the network refused and checked by
# report-test.mjs, first in headless Chromium, then in
# Firefox (Debian's firefox-esr). Firefox creates no WebGL context when headless on Linux, so it
# runs with its window on a virtual X display (xvfb-run), drawing with Mesa's software renderer.
# Usage: run.sh GEOTRAJ_BINARY [SCREENSHOT_DIR]
set -euo pipefail
bin=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
# The browsers, the virtual X display (xvfb-run needs xauth) and Mesa's software OpenGL.
missing=()
for package in chromium firefox-esr xvfb xauth libgl1-mesa-dri; do
    dpkg -s "$package" >/dev/null 2>&1 || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$here/package.json" "$here/package-lock.json" "$here/report-test.mjs" "$work/"
(cd "$work" && npm ci --no-audit --no-fund --loglevel=error)
shots=${2:-$work/shots}
"$bin" paper --out "$work/paper" >/dev/null
"$bin" plan --robot "$repo/crates/geotraj/tests/data/robots/panda.urdf" --tip panda_link8 \
    --from 0,-0.3,0,-2,0,1.8,0.5 --to 0.6,0.2,-0.4,-1.5,0.5,1.4,1.0 --rate 100 \
    --out "$work/panda.csv" --report "$work/panda.html" >/dev/null
"$bin" compare --robot ur5 --from 0,-1.2,1.5,-1.8,-1.57,0 --to 0.6,-1.0,1.3,-1.9,-1.57,0.3 \
    --duration 2 --rate 200 --out "$work/compare" --report "$work/compare.html" >/dev/null
"$bin" plan --robot "$repo/crates/geotraj/tests/data/robots/primitives.urdf" --tip tool0 \
    --from 0,0,0 --to 1.2,-0.8,0.08 --rate 100 \
    --out "$work/primitives.csv" --report "$work/primitives.html" >/dev/null
"$bin" run "$repo/programs/weld-seam.toml" --rate 200 \
    --out "$work/program.csv" --report "$work/program.html" >/dev/null
reports=(
    "$work/paper/report.html:$work/paper/trajectory.csv"
    "$work/panda.html:$work/panda.csv"
    "$work/compare.html"
    "$work/primitives.html:$work/primitives.csv:7"
    "$work/program.html:$work/program.csv"
)
node "$work/report-test.mjs" --browser chromium "$shots/chromium" "${reports[@]}"
xvfb-run --auto-servernum --server-args="-screen 0 1600x1200x24" \
    node "$work/report-test.mjs" --browser firefox "$shots/firefox" "${reports[@]}"
