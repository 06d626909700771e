#!/usr/bin/env bash
# The one output path: an animation whose name holds quotes is written (GIF, and MP4 through
# ffmpeg run without a shell); SIGINT during an animation (GIF and MP4) or a lesson leaves no file
# at all in the output folder; a lesson folder is replaced whole, a folder that is not a lesson's
# is refused; an output that cannot be written exits with status 4. Usage: output_path.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
dom="$src/lessons/domains/square-hole.json"
big="$src/lessons/domains/naca0012-8-layers.json"
lesson="$src/lessons/06-advancing-front.json"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
formats=(gif)
if command -v ffmpeg >/dev/null; then formats+=(mp4); else echo "SKIP mp4: ffmpeg is not installed (scripts/install-deps.sh --all)"; fi

# 1. Quotes in the output name.
for ext in "${formats[@]}"; do
  mkdir -p "$tmp/q"
  name="$tmp/q/it's a \"quoted\" name.$ext"
  timeout 120 "$hymesh" animate "$dom" --from delaunay:0 --to delaunay:40 --every 20 --size 200x150 -o "$name" \
      >"$tmp/log" 2>&1 || fail "animate -o with quotes ($ext): $(cat "$tmp/log")"
  [[ -s "$name" ]] || fail "no $name"
  if [[ $ext == gif ]]; then
    [[ "$(head -c 6 "$name")" == GIF89a ]] || fail "$name is not a GIF"
  else
    frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$name")
    [[ "$frames" -ge 3 ]] || fail "$name has '$frames' frames"
  fi
  [[ $(ls -A "$tmp/q" | wc -l) -eq 1 ]] || fail "animate ($ext) left: $(ls -A "$tmp/q")"
  rm -rf "$tmp/q"
done

# 2. SIGINT in the middle of a long run: no file at all in the output folder.
interrupt() {  # WHAT ARGS... (the output goes into $tmp/int)
  local what=$1; shift
  rm -rf "$tmp/int"; mkdir -p "$tmp/int"
  "$hymesh" "$@" >/dev/null 2>"$tmp/err" &
  local pid=$! k
  for k in $(seq 100); do  # until the output is being written
    [[ -n "$(ls -A "$tmp/int")" ]] && break
    sleep 0.05
  done
  [[ -n "$(ls -A "$tmp/int")" ]] || fail "$what: nothing was being written after 5 s"
  sleep 0.3
  kill -INT "$pid"
  wait "$pid"; local rc=$?
  [[ $rc -ne 0 ]] || fail "$what: exited 0 after SIGINT"
  [[ -z "$(ls -A "$tmp/int")" ]] || fail "$what: SIGINT left: $(ls -A "$tmp/int")"
}
for ext in "${formats[@]}"; do
  interrupt "animate $ext" animate "$big" --from 0 --to end --every 3 --size 640x480 -o "$tmp/int/long.$ext"
done
interrupt "lesson" lesson "$lesson" --out "$tmp/int/lesson" --size 1600x1200 --svg

# 3. Lesson folders: written whole, replaced whole; a folder that is not a lesson's is refused.
timeout 120 "$hymesh" lesson "$lesson" --out "$tmp/l" --size 160x120 --svg >/dev/null 2>&1 || fail "lesson --svg"
timeout 120 "$hymesh" lesson "$lesson" --out "$tmp/l" --size 160x120 >/dev/null 2>&1 || fail "lesson over its own folder"
[[ -z "$(ls "$tmp/l" | grep '\.svg$')" ]] || fail "the second lesson run kept the first one's SVGs"
[[ -s "$tmp/l/index.html" ]] || fail "no index.html after the second run"
[[ -z "$(ls -A "$tmp" | grep '\.tmp-')" ]] || fail "temporaries left: $(ls -A "$tmp")"
mkdir -p "$tmp/mine" && echo keep >"$tmp/mine/notes.txt"
timeout 60 "$hymesh" lesson "$lesson" --out "$tmp/mine" --size 160x120 >/dev/null 2>"$tmp/err"; rc=$?
[[ $rc -eq 2 && "$(cat "$tmp/err")" == *"exists and is not a lesson folder"* ]] || fail "lesson over a user's folder: rc=$rc $(cat "$tmp/err")"
[[ "$(ls -A "$tmp/mine")" == notes.txt ]] || fail "the user's folder was touched: $(ls -A "$tmp/mine")"

# 4. An output that cannot be written: one line, exit status 4.
timeout 60 "$hymesh" mesh "$dom" -o "$tmp/no/such/dir/m.msh" >/dev/null 2>"$tmp/err"; rc=$?
[[ $rc -eq 4 && $(wc -l <"$tmp/err") -eq 1 && "$(cat "$tmp/err")" == "hymesh: $tmp/no/such/dir/m.msh: cannot write ("* ]] ||
  fail "unwritable output: rc=$rc: $(cat "$tmp/err")"

[[ $fails -eq 0 ]] && echo "output path: all checks passed"
exit $((fails > 0))
