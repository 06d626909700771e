#!/usr/bin/env bash
# hymesh-view's Parameters, Quality, Element and Export-mesh panels and lesson mode, under Xvfb:
# (1) a parameter changed mid-run keeps the global step, and the mesh exported afterwards is
#     byte-identical to `hymesh mesh --set` of the same value (so the change really re-ran the
#     pipeline); the .msh loads in gmsh; a pipeline option (smoothing sweeps) changes the mesh;
# (2) a bad value shows its error, keeps the step and the last good state (the export still equals
#     the good mesh); an unknown parameter is reported the same way;
# (3) a Quality histogram bar highlights exactly the elements whose quality lies in it (counted
#     independently from the exported .vtu with meshio), also after a click on the bar itself;
# (4) a click in the view pins the element under it (a triangle of the unstructured zone);
# (5) lesson mode: --lesson shows the first beat at its position; next / prev / beat N and
#     PageDown move between beats, a free step and `beat N` return to the beat's step.
# Usage: viewer_params.sh HYMESH SOURCE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2
viewer="$(dirname "$hymesh")/hymesh-view"
py=/usr/bin/python3
out=viewer_params.out; rm -rf "$out"; mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { xvfb-run -a -s "-screen 0 1600x1000x24" "$viewer" "$@"; }
domain="$src/lessons/domains/naca0012-8-layers.json"

# (1) + (2) + (3) in one window: change, export, bad values, histogram bars.
cat > "$out/params.txt" <<S
seek 3000
set zones[0].layers 5
frames 1
export $out/layers5-step3000.msh
key End
export $out/layers5.msh
export $out/layers5.vtu
set zones[0].layers -3
set density.terms[9].h0 1
export $out/after-bad.msh
histogram jacobian 9
S
log=$(run "$domain" --size 1400x900 --script "$out/params.txt" --screenshot "$out/params.png" 2>&1); rc=$?
[[ $rc -eq 0 ]] || fail "params script: exit $rc: $log"
[[ "$log" == *"step "*", finished; highlighted "*" elements of jacobian bar 9; error: "*"density.terms[9]"* ]] \
  || fail "params script: expected the finished state, the highlight and the bad-parameter error, got: $log"
"$hymesh" mesh "$domain" --set 'zones[0].layers=5' -o "$out/cli-layers5.msh" 2>/dev/null || fail "hymesh mesh --set failed"
cmp -s "$out/layers5.msh" "$out/cli-layers5.msh" || fail "the viewer's mesh after 'set zones[0].layers 5' differs from hymesh mesh --set"
cmp -s "$out/after-bad.msh" "$out/cli-layers5.msh" || fail "a bad value did not keep the last good state"
gmsh "$out/layers5.msh" -0 -o "$out/gmsh-copy.msh" > "$out/gmsh.log" 2>&1 && ! grep -qi error "$out/gmsh.log" \
  || fail "gmsh cannot load the exported mesh: $(cat "$out/gmsh.log")"
$py - "$out/layers5.vtu" > "$out/quads.txt" <<'PY' || fail "cannot read the exported .vtu"
import sys, meshio
m = meshio.read(sys.argv[1])
quads = 0; top = 0; layers = None
for block, q in zip(m.cells, m.cell_data["quality"]):
    if block.type == "quad":
        quads += len(q); top += sum(1 for v in q if v >= 0.9)
print(quads, top)
PY
read -r quads top < "$out/quads.txt"
[[ "$log" == *"highlighted $top elements of jacobian bar 9"* && ${top:-0} -gt 0 ]] \
  || fail "the jacobian bar 9 should highlight the $top quads (of $quads) with scaled Jacobian >= 0.9: $log"
# 5 layers instead of 8: 5/8 of the quads of the default ring.
"$hymesh" mesh "$domain" -o "$out/cli-default.vtu" 2>/dev/null
default_quads=$($py -c "import meshio,sys; m=meshio.read(sys.argv[1]); print(sum(len(b.data) for b in m.cells if b.type=='quad'))" "$out/cli-default.vtu")
[[ $((quads * 8)) -eq $((default_quads * 5)) ]] || fail "5 layers gave $quads quads, the default 8 layers $default_quads"

# The step is kept by a change (and clamped at the end), and the error names the bad value.
printf 'seek 2500\nset zones[0].layers 5\nframes 1\nset zones[0].layers -3\n' > "$out/keep.txt"
log=$(run "$domain" --script "$out/keep.txt" 2>&1); rc=$?
[[ $rc -eq 0 && "$log" == "hymesh-view: step 2500, "*"; error: "*"zones[0].layers"* ]] || fail "keep step / bad value: exit $rc, $log"
printf 'seek 99999999\nset smoothing_sweeps 0\nexport %s\n' "$out/sweeps0.msh" > "$out/sweeps.txt"
log=$(run "$domain" --script "$out/sweeps.txt" 2>&1); rc=$?
[[ $rc -eq 0 && "$log" == *"finished"* && "$log" != *"error"* ]] || fail "smoothing_sweeps: exit $rc, $log"
"$hymesh" mesh "$domain" -o "$out/cli-default.msh" 2>/dev/null
[[ -s "$out/sweeps0.msh" ]] && ! cmp -s "$out/sweeps0.msh" "$out/cli-default.msh" || fail "smoothing_sweeps 0 did not change the mesh"
printf 'set smoothing_sweeps many\n' > "$out/badopt.txt"
log=$(run "$domain" --script "$out/badopt.txt" 2>&1); rc=$?
[[ $rc -eq 0 && "$log" == *"error: smoothing_sweeps: expected a number, got 'many'"* ]] || fail "bad option: exit $rc, $log"

# (3b) A real click (through ImGui) on bar 11 of the triangle min-angle histogram, where the
# Quality panel drew it, and (4) a click in the view that pins the element under it.
printf 'key End\nframes 1\nclick-bar min-angle 11\nframes 1\n' > "$out/click.txt"
log=$(run "$domain" --size 1400x900 --script "$out/click.txt" 2>&1); rc=$?
top_angle=$($py - "$out/cli-default.vtu" <<'PY'
import sys, meshio, numpy as np
m = meshio.read(sys.argv[1]); p = m.points[:, :2]; n = 0
for block in m.cells:
    if block.type != "triangle": continue
    t = p[block.data]
    angles = []
    for k in range(3):
        u = t[:, (k + 1) % 3] - t[:, k]; v = t[:, (k + 2) % 3] - t[:, k]
        c = (u * v).sum(1) / np.linalg.norm(u, axis=1) / np.linalg.norm(v, axis=1)
        angles.append(np.degrees(np.arccos(np.clip(c, -1, 1))))
    n += int((np.min(angles, axis=0) >= 55).sum())
print(n)
PY
)
[[ $rc -eq 0 && "$log" == *"highlighted $top_angle elements of min-angle bar 11"* && ${top_angle:-0} -gt 0 ]] \
  || fail "histogram click: expected the $top_angle triangles with min angle >= 55 highlighted: exit $rc, $log"
printf 'key End\nframes 1\nclick-bar min-angle 11\nclick-bar min-angle 11\n' > "$out/unclick.txt"
log=$(run "$domain" --size 1400x900 --script "$out/unclick.txt" 2>&1); rc=$?
[[ $rc -eq 0 && "$log" != *"highlighted"* ]] || fail "a second click on the bar should clear the highlight: exit $rc, $log"
printf 'key End\nzoom 30\nclick 700 520\nframes 1\n' > "$out/pin.txt"
log=$(run "$domain" --size 1400x900 --script "$out/pin.txt" 2>&1); rc=$?
[[ $rc -eq 0 && "$log" == *"pinned ("*") in triangle "*" of unstructured (nodes "*"min angle"* ]] || fail "pin element: exit $rc, $log"

# (5) A lesson over the shipped 8-layer domain, with an override.
cat > "$out/lesson.json" <<J
{ "title": "Test lesson",
  "domain": "$domain",
  "overrides": { "zones[0].layers": 4 },
  "beats": [
    { "title": "The boundary", "text": "The *sampled* boundary.\n\nSecond paragraph.", "at": { "stage": "sample", "end": true },
      "layers": { "hide": ["label"] } },
    { "title": "Insertion", "text": "Bowyer-Watson at work.", "at": { "stage": "delaunay", "step": 40 },
      "view": [-0.2, -0.4, 1.2, 0.4] },
    { "title": "The mesh", "text": "All done.", "at": { "end": true } } ] }
J
cat > "$out/lesson.txt" <<'S'
next
step 7
next
prev
key PageDown
key PageUp
frames 2
S
log=$(run --lesson "$out/lesson.json" --size 1400x900 --script "$out/lesson.txt" --screenshot "$out/lesson.png" 2>&1); rc=$?
[[ $rc -eq 0 && "$log" == "hymesh-view: step "*", delaunay; beat 2/3" ]] || fail "lesson: exit $rc, $log"
beat2=${log#hymesh-view: step }; beat2=${beat2%%,*}
printf 'beat 2\nstep 5\nback 2\nbeat 2\n' > "$out/return.txt"
log=$(run --lesson "$out/lesson.json" --script "$out/return.txt" 2>&1); rc=$?
[[ $rc -eq 0 && "$log" == "hymesh-view: step $beat2, delaunay; beat 2/3" ]] || fail "lesson return: exit $rc, $log"
printf 'beat 3\n' > "$out/end.txt"
log=$(run --lesson "$out/lesson.json" --script "$out/end.txt" 2>&1); rc=$?
[[ $rc -eq 0 && "$log" == *", finished; beat 3/3" ]] || fail "lesson end: exit $rc, $log"
log=$(run --lesson "$src/tests/data/bad/open-loop.json" --script "$out/end.txt" 2>&1); rc=$?
[[ $rc -eq 0 && "$log" == *"no domain loaded; error: "*"open-loop.json"* ]] || fail "bad lesson: exit $rc, $log"
printf 'beat 0\n' > "$out/beat0.txt"
err=$(run --lesson "$out/lesson.json" --script "$out/beat0.txt" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && "$err" == *"beat0.txt:1: beat: expected a beat number >= 1"* ]] || fail "beat 0: exit $rc, $err"

echo "viewer_params: $fails failed"
[[ $fails -eq 0 ]]
