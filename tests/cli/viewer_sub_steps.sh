#!/usr/bin/env bash
# The viewer's granularity control under Xvfb (script mode): in "sub-step" granularity `step`
# and `back` (the Step and Back buttons) move by sub-steps of a Bowyer-Watson insertion, the
# report says which, the view exported at a sub-step holds the pixels `hymesh render --at
# delaunay:N.K` draws, back by sub-steps returns to the whole step, and "operation" granularity
# steps whole operations again; a bad granularity is a script error naming its line.
# Usage: viewer_sub_steps.sh HYMESH SOURCE_DIR (run from the build directory).
set -u
hymesh=$1; src=$2
viewer="$(dirname "$hymesh")/hymesh-view"
py=/usr/bin/python3
out=viewer_sub_steps.out; rm -rf "$out"; mkdir -p "$out"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() { xvfb-run -a -s "-screen 0 1600x1000x24" "$viewer" "$@"; }
domain="$src/lessons/domains/square-hole.json"
# PNG helper: "info FILE" prints W H; "stats FILE" prints W H distinct-colours reddish-pixels;
# "diff A B" prints the fraction of pixels that differ by more than 8 in a channel.
cat > "$out/png.py" <<'PY'
import struct, sys, zlib
def read(path):
    d = open(path, 'rb').read()
    assert d[:8] == b'\x89PNG\r\n\x1a\n', path + ': not a PNG'
    pos, idat = 8, b''
    while pos < len(d):
        n, = struct.unpack('>I', d[pos:pos + 4]); kind = d[pos + 4:pos + 8]; body = d[pos + 8:pos + 8 + n]; pos += 12 + n
        if kind == b'IHDR': w, h, depth, ctype = struct.unpack('>IIBB', body[:10])
        elif kind == b'IDAT': idat += body
    bpp = {2: 3, 6: 4}[ctype]; raw = zlib.decompress(idat); stride = w * bpp
    rows, prev, i = [], bytearray(stride), 0
    for _ in range(h):
        f = raw[i]; line = bytearray(raw[i + 1:i + 1 + stride]); i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0; b = prev[x]; c = prev[x - bpp] if x >= bpp else 0
            if f == 1: line[x] = (line[x] + a) & 255
            elif f == 2: line[x] = (line[x] + b) & 255
            elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c; pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line)); prev = line
    return w, h, bpp, b''.join(rows)
cmd = sys.argv[1]
if cmd == 'info':
    d = open(sys.argv[2], 'rb').read(24); print(*struct.unpack('>II', d[16:24]))
elif cmd == 'stats':
    w, h, bpp, px = read(sys.argv[2])
    colours, red = set(), 0
    for i in range(0, len(px), bpp):
        r, g, b = px[i], px[i + 1], px[i + 2]
        colours.add((r, g, b))
        red += r > g + 40 and r > b + 40
    print(w, h, len(colours), red)
elif cmd == 'diff':
    w1, h1, b1, p1 = read(sys.argv[2]); w2, h2, b2, p2 = read(sys.argv[3])
    if (w1, h1) != (w2, h2): print(1.0); sys.exit()
    bad = sum(1 for i in range(w1 * h1) if max(abs(p1[i * b1 + k] - p2[i * b2 + k]) for k in range(3)) > 8)
    print(bad / (w1 * h1))
PY

first=$("$hymesh" steps "$domain" --stage delaunay --count 1 | awk '{print $1}')  # the stage's set-up step
n=$((first + 200))  # global step of delaunay:201
cat > "$out/sub.txt" <<S
stage delaunay
step 200
report
granularity sub-step
step 3
report
palette light
export $out/sub.png
back 2
report
back 1
report
step 1
granularity operation
report
step 1
report
granularity sub-step
step 4
S
log=$(run "$domain" --size 1024x768 --script "$out/sub.txt" --screenshot "$out/sub-1024x768.png"); rc=$?
[[ $rc -eq 0 ]] || fail "script: exit $rc: $log"
mapfile -t reports < <(printf '%s\n' "$log" | grep "report:")
[[ ${#reports[@]} -eq 6 ]] || fail "expected 6 reports, got ${#reports[@]}: $log"
expect() {  # report index, step, granularity, sub-step
  [[ "${reports[$1]}" == *"step $2, granularity $3, sub-step $4"* ]] || fail "report $1: expected step $2, $3, sub-step $4: ${reports[$1]}"
}
expect 0 $((n - 1)) operation 0
expect 1 $((n - 1)) sub-step 3
expect 2 $((n - 1)) sub-step 1
expect 3 $((n - 1)) sub-step 0
expect 4 $((n - 1)) operation 0   # leaving sub-step granularity goes back to the whole step under it
expect 5 "$n" operation 0
read -r vw vh < <($py "$out/png.py" info "$out/sub.png")
"$hymesh" render "$domain" --at "delaunay:201.3" --size "${vw}x${vh}" --palette light -o "$out/cli.png" >/dev/null \
  || fail "hymesh render --at delaunay:201.3 failed"
# The verdict's text is a label, in the viewer's labels layer (off by default; the narration
# panel says it): the pictures differ by that text only, less than from the step before.
"$hymesh" render "$domain" --at "delaunay:200" --size "${vw}x${vh}" --palette light -o "$out/before.png" >/dev/null
frac=$($py "$out/png.py" diff "$out/sub.png" "$out/cli.png")
before=$($py "$out/png.py" diff "$out/sub.png" "$out/before.png")
$py -c "import sys; sys.exit(0 if float('$frac') < 0.01 and float('$before') > float('$frac') else 1)" \
  || fail "viewer export at a sub-step and hymesh render differ in a fraction $frac of the pixels (from the step before: $before)"
read -r w h colours red < <($py "$out/png.py" stats "$out/sub-1024x768.png")
[[ "$w $h" == "1024 768" ]] || fail "screenshot is ${w}x${h}"
[[ ${colours:-0} -gt 100 ]] || fail "screenshot looks blank ($colours colours)"

printf 'granularity fine\n' > "$out/bad.txt"
log=$(run "$domain" --script "$out/bad.txt" 2>&1); rc=$?
[[ $rc -eq 2 && "$log" == *"bad.txt:1: granularity: expected operation or sub-step"* ]] || fail "bad granularity: exit $rc: $log"

[[ $fails -eq 0 ]] && echo "viewer_sub_steps: ok"
exit $((fails > 0))
