#!/usr/bin/env bash
# Lessons and animations through the real program: `hymesh lesson` renders lesson 6 (every beat a
# PNG and an SVG, an index.html naming each beat's title and figure) and lesson 4's comparison of
# the two column correspondences; every shipped lesson passes
# `hymesh lesson --check`; a lesson with an unknown stage, a step beyond the end of its stage or a
# missing domain fails with one line naming the file and the JSON path, exit status 2, and writes
# nothing; `hymesh animate` writes a GIF with more than one frame. Usage: lessons.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

# 1. Render one real lesson.
lesson="$src/lessons/06-advancing-front.json"
if ! timeout 60 "$hymesh" lesson "$lesson" --out "$tmp/out" --svg --size 400x300 >"$tmp/log" 2>&1; then
  fail "lesson render: $(cat "$tmp/log")"
fi
beats=$(grep -c '"at"' "$lesson")
# An exercise beat adds its answer's figure (NN-slug-answer.png, lesson_exercise.sh checks it).
pngs=$(ls "$tmp/out"/[0-9][0-9]-*.png 2>/dev/null | grep -vc -- '-answer\.png$')
svgs=$(ls "$tmp/out"/[0-9][0-9]-*.svg 2>/dev/null | grep -vc -- '-answer\.svg$')
[[ $pngs -eq $beats && $svgs -eq $beats ]] || fail "expected $beats PNGs and SVGs, got $pngs and $svgs"
for f in "$tmp/out"/*.png; do
  [[ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" == "89504e470d0a1a0a" ]] || fail "$f is not a PNG"
done
html="$tmp/out/index.html"
[[ -s "$html" ]] || fail "no index.html"
n_sections=$(grep -c '<section class="beat"' "$html")
[[ $n_sections -eq $beats ]] || fail "index.html has $n_sections beats, expected $beats"
for f in "$tmp/out"/*.png; do grep -q "src=\"$(basename "$f")\"" "$html" || fail "index.html does not show $(basename "$f")"; done
grep -q '<h2>3. Proximity rejection</h2>' "$html" || fail "index.html lacks the title of beat 3"
grep -q '<code>hymesh steps</code>' "$html" || fail "index.html lacks the Markdown-lite code of beat 3"

# 1b. Captions name the stage whose work the figure shows, and a stage that stopped says so: lesson 5
#    shows the end of the structured stage (not "Advancing-front points", the stage to come) and,
#    in beat 4, a ring that folds (not "pipeline finished").
if timeout 120 "$hymesh" lesson "$src/lessons/05-structured-layers.json" --out "$tmp/l5" --size 160x120 >"$tmp/log" 2>&1; then
  captions=$(grep -o '<figcaption>[^<]*</figcaption>' "$tmp/l5/index.html")
  first=$(printf '%s\n' "$captions" | sed -n 1p); fourth=$(printf '%s\n' "$captions" | sed -n 4p)
  [[ "$first" == "<figcaption>Structured zones H(u,v): step "* ]] || fail "lesson 5 beat 1 caption: $first"
  [[ "$fourth" == "<figcaption>Structured zones H(u,v): stopped at step "*"zones[0].outer_start=21</figcaption>" ]] ||
    fail "lesson 5 beat 4 caption: $fourth"
  [[ "$captions" != *"finished"* && "$captions" != *"Advancing-front"* ]] || fail "lesson 5 captions: $captions"
else
  fail "lesson 5 render: $(cat "$tmp/log")"
fi

# 1c. Lesson 4's last beat shows both column correspondences on one trailing edge: its page names
#    them, its figure is the side-by-side one (the caption names both pipelines) and is written.
if timeout 120 "$hymesh" lesson "$src/lessons/04-the-h-mapping.json" --out "$tmp/l4" --size 320x200 >"$tmp/log" 2>&1; then
  html4="$tmp/l4/index.html"
  grep -q '<h2>5. The correspondence decides the quality</h2>' "$html4" || fail "lesson 4 lacks beat 5"
  grep -q 'chord-length correspondence' "$html4" && grep -q 'columns normal to the wall' "$html4" ||
    fail "lesson 4 beat 5 does not name both correspondences"
  cap5=$(grep -o '<figcaption>[^<]*</figcaption>' "$html4" | sed -n 5p)
  [[ "$cap5" == *"zones[0].columns=chord"*"zones[0].columns=normal"* ]] || fail "lesson 4 beat 5 caption: $cap5"
  [[ -s "$tmp/l4/05-the-correspondence-decides-the-quality.png" ]] || fail "lesson 4 beat 5 has no figure"
else
  fail "lesson 4 render: $(cat "$tmp/log")"
fi

# 2. Every shipped lesson validates, and every beat of every lesson reaches its position and
#    renders headlessly (small figures, to keep the test short).
n=0
for l in "$src"/lessons/[0-9][0-9]-*.json; do
  n=$((n + 1))
  timeout 60 "$hymesh" lesson "$l" --check >"$tmp/log" 2>&1 || fail "check $(basename "$l"): $(cat "$tmp/log")"
  out="$tmp/all/$(basename "$l" .json)"
  timeout 120 "$hymesh" lesson "$l" --out "$out" --size 160x120 >"$tmp/log" 2>&1 || fail "render $(basename "$l"): $(cat "$tmp/log")"
  want=$(grep -c '"at"' "$l"); got=$(ls "$out"/[0-9][0-9]-*.png 2>/dev/null | grep -vc -- '-answer\.png$')
  [[ $want -eq $got ]] || fail "$(basename "$l"): $got figures for $want beats"
done
[[ $n -eq 10 ]] || fail "expected 10 lessons, found $n"

# 3. Broken lessons: one line naming the file and the JSON path, exit 2, nothing written.
bad() {  # NAME JSON EXPECTED-FRAGMENT
  printf '%s\n' "$2" >"$tmp/$1.json"
  timeout 60 "$hymesh" lesson "$tmp/$1.json" --out "$tmp/bad-$1" >/dev/null 2>"$tmp/err"; rc=$?
  err=$(grep -v '^hymesh: warning: ' "$tmp/err")
  lines=$(printf '%s\n' "$err" | wc -l)
  if [[ $rc -ne 2 || $lines -ne 1 || "$err" != "hymesh: $tmp/$1.json: $3"* ]]; then
    fail "$1: rc=$rc lines=$lines: $err (expected: $3)"
  fi
  [[ ! -e "$tmp/bad-$1" ]] || fail "$1: wrote $tmp/bad-$1"
}
dom="$src/lessons/domains/square-hole.json"
bad unknown-stage "{\"title\": \"t\", \"domain\": \"$dom\", \"beats\": [{\"title\": \"b\", \"at\": {\"stage\": \"triangulate\", \"step\": 1}}]}" \
  "beats[0].at.stage: unknown stage 'triangulate' (stages: sample, structured, front, delaunay, recover, smooth)"
bad beyond-end "{\"title\": \"t\", \"domain\": \"$dom\", \"beats\": [{\"title\": \"b\", \"at\": {\"stage\": \"front\", \"step\": 0}}, {\"title\": \"c\", \"at\": {\"stage\": \"sample\", \"step\": 99999}}]}" \
  "beats[1].at.step: step 99999 is beyond the end of stage 'sample' ("
bad missing-domain "{\"title\": \"t\", \"domain\": \"domains/nowhere.json\", \"beats\": [{\"title\": \"b\", \"at\": {\"end\": true}}]}" \
  "domain: no such domain file '$tmp/domains/nowhere.json'"

# 4. An animation of a short range: a GIF89a with more than one frame (image descriptors 0x2C
#    counted by walking the GIF blocks).
if ! timeout 60 "$hymesh" animate "$dom" --from delaunay:0 --to delaunay:60 --every 20 --size 200x150 -o "$tmp/a.gif" >"$tmp/log" 2>&1; then
  fail "animate: $(cat "$tmp/log")"
fi
[[ "$(head -c 6 "$tmp/a.gif" 2>/dev/null)" == "GIF89a" ]] || fail "a.gif does not start with GIF89a"
frames=$(/usr/bin/python3 - "$tmp/a.gif" <<'PY'
import sys
d = open(sys.argv[1], 'rb').read()
i = 13 + (3 << ((d[10] & 7) + 1) if d[10] & 0x80 else 0)
frames = 0
def skip_blocks(i):
    while d[i]: i += d[i] + 1
    return i + 1
while i < len(d) and d[i] != 0x3B:
    if d[i] == 0x21: i = skip_blocks(i + 2)
    elif d[i] == 0x2C:
        frames += 1
        flags = d[i + 9]
        i += 10 + (3 << ((flags & 7) + 1) if flags & 0x80 else 0)
        i = skip_blocks(i + 1)
    else: raise SystemExit("bad block 0x%02x at %d" % (d[i], i))
print(frames)
PY
)
[[ "$frames" == 4 ]] || fail "a.gif has '$frames' frames, expected 4 (steps 0, 20, 40, 60 of the stage)"

[[ $fails -eq 0 ]] && echo "lessons: all checks passed"
exit $((fails > 0))
