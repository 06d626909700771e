#!/usr/bin/env bash
# The browser build's tests (CTest "web: site", registered with -DHYMESH_WEB_TESTS=ON; the site
# must have been built by scripts/web.sh, else this fails). Serves the site with tests/web/session.html
# beside it on 127.0.0.1 and loads pages in headless Chromium on SwiftShader (WebGL2 without a GPU):
# (1) a scripted session through window.hymesh seeks to the first steps of each stage of slot-plate
#     and to its end, and the canvas' view block matches `hymesh render` of the same step and size (palette dark)
#     in all but 1% of the pixels; the first frame comes within 2 s of the page script;
# (2) every beat of every lesson, through the API, has the title and caption `hymesh lesson` writes;
# (3) a lesson page opened by URL (lesson-04.html?beat=2) shows that beat's title and caption;
# (4) a broken domain JSON dropped on the page shows the same one-line error as `hymesh render` on
#     that file, and the domain before stays loaded;
# (5) hymesh.wasm + hymesh.js are under 6 MB;
# (6) touch: a synthetic two-finger pinch to twice the spread doubles the camera's scale about the
#     pinch's midpoint and a one-finger drag of 50 px pans by 50 px; the Delaunay step time;
# (7) the wasm32 core under node (hymesh-node.js beside the site, cmake/web.cmake) narrates every
#     step and writes the mesh byte for byte as the native program for four-curves and slot-plate
#     (no sin, cos or atan reaches their meshes: emscripten's musl and glibc differ in their last
#     bits; see README "In the browser"); for the other domains what differs is printed.
# Usage: web_site.sh HYMESH SOURCE_DIR SITE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2; site=$3
py=/usr/bin/python3
out=$PWD/web_site.out; rm -rf "$out"; mkdir -p "$out/root"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
for f in hymesh.js hymesh.wasm hymesh.data index.html lesson-04.html hymesh-page.js hymesh.css; do
  [[ -f "$site/$f" ]] || { echo "FAIL: $site/$f is missing: build the site with scripts/web.sh"; exit 1; }
done
command -v chromium >/dev/null || { echo "FAIL: chromium is not installed (scripts/install-deps.sh --web)"; exit 1; }
for f in "$site"/*; do ln -s "$f" "$out/root/"; done
cp "$src/tests/web/session.html" "$out/root/"

port=$((20000 + RANDOM % 20000))
$py -m http.server --bind 127.0.0.1 --directory "$out/root" "$port" >"$out/server.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null' EXIT
for _ in $(seq 50); do
  $py -c "import socket; socket.create_connection(('127.0.0.1', $port), 0.2)" 2>/dev/null && break
  sleep 0.1
done
# dump URL OUT [BUDGET_MS]: the page's DOM after the virtual time budget.
dump() {
  timeout 300 chromium --headless --no-sandbox --use-gl=swiftshader --enable-unsafe-swiftshader \
    --virtual-time-budget="${3:-20000}" --window-size=1500,1200 --dump-dom "http://127.0.0.1:$port/$1" >"$2" 2>"$2.log"
}

# (1) stages
# slot-plate (lesson 8): a domain the wasm core meshes as the native one (see (7))
dump "session.html?case=stages&domain=slot-plate" "$out/stages.html" 120000
$py "$src/tests/web/compare.py" stages "$out/stages.html" "$hymesh" "$src/lessons/domains/slot-plate.json" "$out" \
  | tee "$out/stages.txt" || fail "stages: canvas and hymesh render differ (see above)"
first=$(sed -n 's/.*first frame \([0-9]*\) ms.*/\1/p' "$out/stages.txt")
[[ -n "$first" && "$first" -lt 2000 ]] || fail "first frame after ${first:-?} ms, budget 2000"

# (2) lessons
dirs=()
for l in "$src"/lessons/[0-9][0-9]-*.json; do
  name=$(basename "$l" .json)
  "$hymesh" lesson "$l" --out "$out/lesson/$name" --size 320x240 >/dev/null 2>"$out/lesson-$name.err" || fail "hymesh lesson $name failed"
  dirs+=("$out/lesson/$name")
done
dump "session.html?case=lessons" "$out/lessons.html" 120000
$py "$src/tests/web/compare.py" lessons "$out/lessons.html" "${dirs[@]}" || fail "lessons: beats differ from hymesh lesson"

# (3) a lesson page at a beat, by URL
dump "lesson-04.html?beat=2" "$out/lesson04.html" 20000
want_title=$($py -c "import html,re,sys; t=re.findall(r'<h2>\d+\. (.*?)</h2>', open(sys.argv[1]).read()); print(html.unescape(t[1]))" \
  "$out/lesson/04-the-h-mapping/index.html")
got_title=$($py -c "import html,re,sys; m=re.search(r'<span id=\"beat-title\">(.*?)</span>', open(sys.argv[1]).read()); print(html.unescape(m.group(1)) if m else '')" \
  "$out/lesson04.html")
[[ "$got_title" == "2/"*". $want_title" ]] || fail "lesson-04.html?beat=2 shows beat '$got_title', expected '2/N. $want_title'"

# (4) a broken domain dropped on the page
bad='{"name": "broken", "loops": [ {"curves": [}'
printf '%s' "$bad" >"$out/bad.json"
cli_err=$(cd "$out" && "$hymesh" render bad.json -o bad.png 2>&1 >/dev/null); rc=$?
[[ $rc -ne 0 ]] || fail "hymesh render accepted the broken file"
want=${cli_err#hymesh: }
want=${want//bad.json//upload/bad.json}
enc=$($py -c "import sys, urllib.parse; print(urllib.parse.quote(sys.argv[1]))" "$bad")
dump "session.html?case=bad&domain=naca0012&text=$enc" "$out/bad.html" 20000
$py "$src/tests/web/compare.py" bad "$out/bad.html" "$want" || fail "bad domain: the page's error differs from the command line's"

# (5) size
size=$(( $(stat -c %s "$site/hymesh.wasm") + $(stat -c %s "$site/hymesh.js") ))
echo "web: hymesh.wasm + hymesh.js = $size bytes, hymesh.data = $(stat -c %s "$site/hymesh.data") bytes"
[[ $size -lt 6000000 ]] || fail "hymesh.wasm + hymesh.js = $size bytes, budget 6 MB"

# (6) touch, and the time of a Delaunay step
dump "session.html?case=touch&domain=naca0012" "$out/touch.html" 20000
$py - "$out/touch.html" <<'PY' || fail "touch: pinch and drag did not zoom and pan the view"
import html, json, re, sys
r = json.loads(html.unescape(re.search(r'<pre id="out">(.*?)</pre>', open(sys.argv[1]).read(), re.S).group(1)))
b, z, p = r['before'], r['pinched'], r['panned']
ratio = z['pixels_per_unit'] / b['pixels_per_unit']
moved = (b['center'][0] - z['center'][0], b['center'][1] - z['center'][1])
pan = ((z['center'][0] - p['center'][0]) * p['pixels_per_unit'], (z['center'][1] - p['center'][1]) * p['pixels_per_unit'])
print(f"web: touch: pinch x{ratio:.4f}, centre moved {moved[0]:.2e}, {moved[1]:.2e}; drag {pan[0]:.2f}, {pan[1]:.2f} px")
assert abs(ratio - 2) < 1e-9, ratio
assert abs(moved[0]) < 1e-9 * max(1, abs(b['center'][0])) + 2 / z['pixels_per_unit'] and abs(moved[1]) < 2 / z['pixels_per_unit'], moved
assert abs(abs(pan[0]) - 50) < 1e-6 and abs(pan[1]) < 1e-6, pan
assert p['pixels_per_unit'] == z['pixels_per_unit']
PY
# The page's clocks stand still under --virtual-time-budget: the wall time of 3000 Delaunay steps
# is the difference of two page runs (0 and 3000 steps), against the native program's 3000 steps.
wall_ms() { local t0; t0=$(date +%s%N); "$@" >/dev/null 2>&1; echo $(( ($(date +%s%N) - t0) / 1000000 )); }
# The smallest of three runs each, on this shared machine.
min_ms() { local best=999999999 t; for _ in 1 2 3; do t=$(wall_ms "$@"); ((t < best)) && best=$t; done; echo $best; }
base=$(min_ms dump "session.html?case=timing&domain=naca0012&n=0" "$out/timing0.html" 60000)
full=$(min_ms dump "session.html?case=timing&domain=naca0012&n=3000" "$out/timing.html" 60000)
grep -q '"steps":3000,"stage":"delaunay"' "$out/timing.html" || fail "timing: the page did not take 3000 Delaunay steps"
native0=$(min_ms "$hymesh" steps "$src/lessons/domains/naca0012.json" --from delaunay:1 --count 1)
native=$(min_ms "$hymesh" steps "$src/lessons/domains/naca0012.json" --from delaunay:1 --count 3000)
echo "web: 3000 Delaunay steps of NACA0012: $((full - base)) ms in the page, $((native - native0)) ms natively (hymesh steps, narration printed)"

# (7) the same steps and mesh under node
node_cli=$site/../hymesh-node.js
if [[ ! -f "$node_cli" ]]; then
  fail "$node_cli is missing: build the site with scripts/web.sh"
else
  # Node 18+ has a fetch that emscripten 3.1.6's loader mistakes for a browser's.
  node_run() { node --no-experimental-fetch "$node_cli" "$@"; }
  for d in "$src"/lessons/domains/*.json; do
    b=$(basename "$d" .json)
    "$hymesh" steps "$d" >"$out/native-$b.steps" 2>&1
    node_run steps "$d" >"$out/node-$b.steps" 2>&1
    first=$(cmp "$out/native-$b.steps" "$out/node-$b.steps" 2>/dev/null >/dev/null || \
            diff "$out/native-$b.steps" "$out/node-$b.steps" | sed -n '1s/^\([0-9]*\).*/\1/p')
    "$hymesh" mesh "$d" -o "$out/native-$b.msh" >/dev/null 2>&1
    node_run mesh "$d" -o "$out/node-$b.msh" >/dev/null 2>&1
    msh=identical; cmp -s "$out/native-$b.msh" "$out/node-$b.msh" || msh=differs
    if [[ -z "$first" && $msh == identical ]]; then
      echo "web: node: $b: steps and .msh identical"
    else
      steps=identical; [[ -z "$first" ]] || steps="differ from step $first on"
      echo "web: node: $b: steps $steps, .msh $msh (sin/cos/atan)"
      case $b in four-curves|slot-plate) fail "node: $b: the wasm core's steps or mesh differ from the native ones" ;; esac
    fi
  done
fi

[[ $fails -eq 0 ]] && echo "web_site: all passed"
exit $((fails > 0))
