#!/usr/bin/env bash
# Hostile outputs and resources: standard output on a full device, files on a full file system
# (a 64 KB tmpfs; skipped, and not counted as passing, where none can be mounted), an output
# that is an input or a device node or a FIFO or a folder, a 250-character output name, stale
# temporaries of a killed run, the element budget in every command, and out of memory. Each
# failure must be one line on stderr with its exit status, leave no file, and not hang.
# Usage: hostile_outputs.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0; skips=0
dom="$src/lessons/domains/square-hole.json"
lesson="$src/lessons/06-advancing-front.json"
tmp=$(mktemp -d); mnt="$tmp/full"; mounted=0
trap '[[ $mounted -eq 1 ]] && umount "$mnt"; rm -rf "$tmp"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
# expect RC PATTERN WHAT -- ARGS...: exit status RC and one stderr line matching PATTERN.
expect() {
  local rc_want=$1 pattern=$2 what=$3; shift 4
  timeout 60 "$hymesh" "$@" >"$tmp/out" 2>"$tmp/err"; local rc=$?
  [[ $rc -eq $rc_want && $(wc -l <"$tmp/err") -eq 1 && "$(cat "$tmp/err")" == $pattern ]] ||
    fail "$what: rc=$rc (want $rc_want): $(head -c 300 "$tmp/err")"
}

# 1. Standard output on a full device: exit 4 with one line.
for cmd in "check $dom" "steps $dom --count 50" "mesh $dom -o $tmp/s.msh --stats -"; do
  # shellcheck disable=SC2086
  timeout 60 "$hymesh" $cmd >/dev/full 2>"$tmp/err"; rc=$?
  [[ $rc -eq 4 && "$(cat "$tmp/err")" == "hymesh: standard output: No space left on device" ]] ||
    fail "$cmd >/dev/full: rc=$rc: $(cat "$tmp/err")"
done

# 2. A full file system: nothing is reported as written, nothing is left.
mkdir -p "$mnt"
if mount -t tmpfs -o size=64k tmpfs "$mnt" 2>/dev/null; then
  mounted=1
  expect 4 "hymesh: $mnt/big.png: cannot write (No space left on device)" "PNG on a full disk" -- \
    render "$dom" -o "$mnt/big.png" --size 1600x1200
  expect 4 "hymesh: $mnt/les/*: cannot write (No space left on device)" "lesson on a full disk" -- \
    lesson "$lesson" --out "$mnt/les" --size 800x600
  expect 4 "hymesh: $mnt/big.svg: cannot write (No space left on device)" "SVG on a full disk" -- \
    render "$src/lessons/domains/naca0012-8-layers.json" -o "$mnt/big.svg"
  [[ -z "$(ls -A "$mnt")" ]] || fail "the full disk holds: $(ls -A "$mnt")"
else
  echo "SKIP (cannot mount a tmpfs here): full-disk checks"; skips=$((skips + 1))
fi
# The statistics cannot be written: the mesh is not written either.
expect 4 "hymesh: $tmp/no/dir/s.json: cannot write (*)" "--stats that fails" -- \
  mesh "$dom" -o "$tmp/m.msh" --stats "$tmp/no/dir/s.json"
[[ ! -e "$tmp/m.msh" ]] || fail "--stats failed but the mesh was written"

# 3. An output that is an input, a device, a FIFO or a folder is refused; nothing is replaced.
mkdir -p "$tmp/in" && cp "$dom" "$tmp/in/dom.json" && cp "$dom" "$tmp/in/d.svg" && ln -s dom.json "$tmp/in/link.json"
expect 4 "hymesh: $tmp/in/dom.json: cannot write (it is an input of this command)" "--stats over the domain" -- \
  mesh "$tmp/in/dom.json" -o "$tmp/in/m.msh" --stats "$tmp/in/dom.json"
expect 4 "hymesh: $tmp/in/link.json: cannot write (it is an input of this command)" "--stats over a link to it" -- \
  mesh "$tmp/in/dom.json" -o "$tmp/in/m.msh" --stats "$tmp/in/link.json"
expect 4 "hymesh: $tmp/in/d.svg: cannot write (it is an input of this command)" "render d.svg -o d.svg" -- \
  render "$tmp/in/d.svg" -o "$tmp/in/d.svg"
cmp -s "$dom" "$tmp/in/dom.json" && cmp -s "$dom" "$tmp/in/d.svg" && [[ -L "$tmp/in/link.json" ]] ||
  fail "an input was changed"
[[ ! -e "$tmp/in/m.msh" ]] || fail "a refused run wrote its mesh"
expect 4 "hymesh: /dev/null: cannot write (it is a device, FIFO or socket, not a regular file)" "--stats /dev/null" -- \
  mesh "$dom" -o "$tmp/in/m.msh" --stats /dev/null
[[ -c /dev/null ]] || fail "/dev/null is no longer a character device"
mkfifo "$tmp/in/f.msh"
expect 4 "hymesh: $tmp/in/f.msh: cannot write (it is a device, FIFO or socket, not a regular file)" "-o FIFO" -- \
  mesh "$dom" -o "$tmp/in/f.msh"
[[ -p "$tmp/in/f.msh" ]] || fail "the FIFO was replaced"
mkdir "$tmp/in/dir.msh"
expect 4 "hymesh: $tmp/in/dir.msh: cannot write (it is a folder)" "-o DIR" -- mesh "$dom" -o "$tmp/in/dir.msh"
[[ -z "$(ls -A "$tmp/in" | grep '\.tmp-')" ]] || fail "temporaries left: $(ls -A "$tmp/in")"

# 4. A 250-character output name (the temporary's name is cut to fit NAME_MAX).
mkdir -p "$tmp/long"; long="$tmp/long/$(printf 'n%.0s' $(seq 246)).msh"
timeout 60 "$hymesh" mesh "$dom" -o "$long" >/dev/null 2>"$tmp/err" || fail "250-character name: $(cat "$tmp/err")"
[[ -s "$long" && $(ls -A "$tmp/long" | wc -l) -eq 1 ]] || fail "250-character name: $(ls -A "$tmp/long")"

# 5. Stale temporaries of our naming for the same output are removed; fresh ones, other names kept.
mkdir -p "$tmp/st"
touch -d '-20 minutes' "$tmp/st/.m.msh.tmp-abcdeFGHIJ" "$tmp/st/.m.msh.tmp-short" "$tmp/st/.other.msh.tmp-abcdeFGHIJ"
touch "$tmp/st/.m.msh.tmp-ABCDEfghij"
timeout 60 "$hymesh" mesh "$dom" -o "$tmp/st/m.msh" >/dev/null 2>&1 || fail "mesh beside stale temporaries"
[[ "$(ls -A "$tmp/st" | sort | tr '\n' ' ')" == ".m.msh.tmp-ABCDEfghij .m.msh.tmp-short .other.msh.tmp-abcdeFGHIJ m.msh " ]] ||
  fail "stale temporaries: $(ls -A "$tmp/st" | tr '\n' ' ')"

# 6. The element budget in every command: refused at once, with the estimate, nothing written.
mkdir -p "$tmp/b"; fine=(--set density.h0=1e-7)
budget="hymesh: $dom: density: asks for about * elements, more than the limit of 2e+07 *"
SECONDS=0
expect 2 "$budget" "render over budget" -- render "$dom" "${fine[@]}" -o "$tmp/b/r.png"
expect 2 "$budget" "steps over budget" -- steps "$dom" "${fine[@]}"
expect 2 "$budget" "animate over budget" -- animate "$dom" "${fine[@]}" --from 0 --to end -o "$tmp/b/a.gif"
expect 2 "$budget" "mesh over budget" -- mesh "$dom" "${fine[@]}" -o "$tmp/b/m.msh"
expect 2 "hymesh: *: density: asks for about * elements, more than the limit of 10 *" "lesson over budget" -- \
  lesson "$lesson" --out "$tmp/b/l" --max-elements 10
[[ $SECONDS -le 20 ]] || fail "the budget checks took $SECONDS s"
[[ -z "$(ls -A "$tmp/b")" ]] || fail "over budget, written: $(ls -A "$tmp/b")"

# 7. Out of memory inside the budget: its own status and message, at once from the memory
# estimate (tests/cli/large_inputs.sh has more), or from std::bad_alloc should the estimate fit.
(ulimit -v 200000; timeout 60 "$hymesh" mesh "$dom" --set density.h0=1e-4 -o "$tmp/b/m.msh" >/dev/null 2>"$tmp/err"); rc=$?
[[ $rc -eq 5 && ( "$(cat "$tmp/err")" == "hymesh: $dom: density: about "*" MiB available (under ulimit -v / ulimit -d); use a larger h" ||
                  "$(cat "$tmp/err")" == "hymesh: mesh: out of memory ("* ) ]] || fail "out of memory: rc=$rc: $(cat "$tmp/err")"
[[ -z "$(ls -A "$tmp/b")" ]] || fail "out of memory, written: $(ls -A "$tmp/b")"

[[ $fails -eq 0 && $skips -eq 0 ]] && echo "hostile outputs: all checks passed"
[[ $fails -eq 0 && $skips -gt 0 ]] && echo "hostile outputs: passed, $skips group(s) SKIPPED"
exit $((fails > 0))
