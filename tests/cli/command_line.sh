#!/usr/bin/env bash
# The command line: every command has its generated --help (exit 0, its own options listed); bad
# usage is one line "hymesh CMD: ... (see hymesh CMD --help)" with exit status 2; the image size
# has one limit in every command (16384 px); a stage position beyond its stage's end, or in a stage
# the domain has no step in, is one line and exit 2 in render, steps and animate alike; pipeline
# warnings reach stderr in render and steps, once each. Usage: command_line.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
dom="$src/lessons/domains/square-hole.json"
lesson="$src/lessons/06-advancing-front.json"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

# 1. Generated help, per command: its usage line and an option of its own.
help_lists() {  # CMD OPTION...
  local cmd=$1; shift
  local out; out=$(timeout 20 "$hymesh" "$cmd" --help 2>&1); local rc=$?
  [[ $rc -eq 0 ]] || fail "$cmd --help: exit status $rc"
  [[ "$out" == *"Usage: hymesh $cmd "* ]] || fail "$cmd --help has no usage line: $out"
  for o in "$@"; do [[ "$out" == *"$o"* ]] || fail "$cmd --help does not list $o"; done
}
help_lists check --set
help_lists steps --stage --from --count --triangulator --smoothing-sweeps
help_lists render -o --at --stage --step --size --palette --view --labels --quality --histogram --triangulator
help_lists mesh -o --stats --max-elements --smoothing-sweeps
help_lists figures --out --domains
help_lists lesson --out --svg --check --size --palette
help_lists animate -o --from --to --every --fps --size --view --labels
help_lists wall-spacing --yplus --reynolds --chord
out=$("$hymesh" --help) || fail "hymesh --help"
for c in check steps render mesh figures lesson animate; do [[ "$out" == *"  $c "* ]] || fail "hymesh --help lacks $c"; done

# 2. Bad usage: one line on stderr, exit status 2, nothing on stdout. PREFIX is the line's start.
usage_error() {  # PREFIX FRAGMENT ARGS...
  local prefix=$1 fragment=$2; shift 2
  timeout 60 "$hymesh" "$@" >"$tmp/out" 2>"$tmp/err"; local rc=$?
  local err; err=$(grep -v '^hymesh: warning: ' "$tmp/err")
  local lines; lines=$(printf '%s\n' "$err" | wc -l)
  if [[ $rc -ne 2 || $lines -ne 1 || "$err" != "$prefix"* || "$err" != *"$fragment"* ]]; then
    fail "'$*': rc=$rc lines=$lines: $err (expected '$prefix...$fragment...')"
  fi
  [[ ! -s "$tmp/out" ]] || fail "'$*' printed on stdout: $(head -c 200 "$tmp/out")"
}
usage_error "hymesh render: " "not expected: --bogus" render "$dom" -o "$tmp/x.png" --bogus
usage_error "hymesh render: " "-o is required" render "$dom"
usage_error "hymesh check: " "DOMAIN.json is required" check
usage_error "hymesh: " "unknown command 'rendr'" rendr "$dom"
usage_error "hymesh: " "a command is needed" 
usage_error "hymesh steps: " "--triangulator" steps "$dom" --triangulator lo
usage_error "hymesh mesh: " "--smoothing-sweeps" mesh "$dom" -o "$tmp/m.msh" --smoothing-sweeps 5000
usage_error "hymesh render: " "--palette expects light or dark, got 'blue'" render "$dom" -o "$tmp/x.png" --palette blue
usage_error "hymesh wall-spacing: " "Reynolds number must be at least 1e4" wall-spacing --reynolds 100
usage_error "hymesh wall-spacing: " "--reynolds is required" wall-spacing --yplus 1
ws=$("$hymesh" wall-spacing --yplus 1 --reynolds 1e6) || fail "wall-spacing exit status"
[[ "$ws" == "first_height 2.35288e-05 "* ]] || fail "wall-spacing y+ 1 Re 1e6: $ws (expected 2.35288e-05, White's Cf = 0.026 Re^-1/7)"
usage_error "hymesh render: " "give --at or --stage/--step, not both" render "$dom" -o "$tmp/x.png" --at front --step 3

# 3. One size limit: 16384 px in render, lesson and animate alike.
limit="--size expects WxH with 16 <= W, H <= 16384, got '16385x100'"
usage_error "hymesh render: " "$limit" render "$dom" -o "$tmp/x.png" --size 16385x100
usage_error "hymesh lesson: " "$limit" lesson "$lesson" --out "$tmp/l" --size 16385x100
usage_error "hymesh animate: " "$limit" animate "$dom" --from 0 --to 5 -o "$tmp/a.gif" --size 16385x100
# An animation has at most 10000 frames, checked before anything is drawn (not 10^5 frames rendered).
usage_error "hymesh animate: " "frames between steps 0 and " animate "$dom" --set density.h0=0.02 --set density.hmax=0.04 \
  --from 0 --to end --every 1 -o "$tmp/a.gif"
[[ ! -e "$tmp/a.gif" ]] || fail "animate with too many frames left a.gif behind"
# animate --follow frames each step's operation: other pictures than one camera for all frames.
usage_error "hymesh animate: " "give --view or --follow, not both" animate "$dom" --from front:1 --to front:3 --follow \
  --view 0,0,1,1 -o "$tmp/f.gif"
timeout 60 "$hymesh" animate "$dom" --from delaunay:5 --to delaunay:9 --size 64x48 -o "$tmp/whole.gif" >/dev/null 2>&1 &&
  timeout 60 "$hymesh" animate "$dom" --from delaunay:5 --to delaunay:9 --size 64x48 --follow -o "$tmp/follow.gif" \
    >/dev/null 2>&1 || fail "animate --follow did not run"
cmp -s "$tmp/whole.gif" "$tmp/follow.gif" && fail "animate --follow drew the same frames as one camera"
rm -f "$tmp/whole.gif" "$tmp/follow.gif"
timeout 120 "$hymesh" lesson "$lesson" --check --size 10000x16 >/dev/null 2>"$tmp/err" ||
  fail "lesson refuses a 10000 px size that render allows: $(cat "$tmp/err")"

# 4. Stage positions: beyond a stage's end, in a stage without steps, or past the pipeline's end,
#    the same error in every command, exit 2, no output file.
beyond="step 999999 is beyond the end of stage 'sample' ("
usage_error "hymesh: --stage: " "$beyond" render "$dom" -o "$tmp/x.png" --stage sample --step 999999
usage_error "hymesh: --at: " "$beyond" render "$dom" -o "$tmp/x.png" --at sample:999999
usage_error "hymesh: --from: " "$beyond" steps "$dom" --from sample:999999
usage_error "hymesh: --from: " "$beyond" animate "$dom" --from sample:999999 --to end -o "$tmp/a.gif"
none="stage 'structured' has no step on this domain"
usage_error "hymesh: --at: " "$none" render "$dom" -o "$tmp/x.png" --at structured:0
usage_error "hymesh: --stage: " "$none" render "$dom" -o "$tmp/x.png" --stage structured
usage_error "hymesh: --stage: " "$none" steps "$dom" --stage structured
usage_error "hymesh: --to: " "$none" animate "$dom" --from 0 --to structured -o "$tmp/a.gif"
usage_error "hymesh: --step: " "is beyond the end of the pipeline" render "$dom" -o "$tmp/x.png" --step 99999999
usage_error "hymesh render: " "--at: unknown stage 'triangulate'" render "$dom" -o "$tmp/x.png" --at triangulate:3
[[ -z "$(ls -A "$tmp" | grep -v '^out$\|^err$')" ]] || fail "a refused command wrote: $(ls -A "$tmp")"
# The same position through both spellings draws the same figure.
"$hymesh" render "$dom" -o "$tmp/a.svg" --stage front --step 40 >/dev/null 2>&1 || fail "render --stage front --step 40"
"$hymesh" render "$dom" -o "$tmp/b.svg" --at front:40 >/dev/null 2>&1 || fail "render --at front:40"
cmp -s "$tmp/a.svg" "$tmp/b.svg" || fail "--stage front --step 40 and --at front:40 differ"
# steps --from STAGE:N starts with that stage's Nth step.
first=$("$hymesh" steps "$dom" --from front:1 --count 1)
[[ "$first" == *" front "*"front set up"* ]] || fail "steps --from front:1: $first"

# 5. Pipeline warnings (not only the domain's) reach stderr in render and steps, once each.
/usr/bin/python3 - "$src/lessons/domains/naca0012-zone-loop.json" "$tmp/nozone.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1])); d["zones"] = []; json.dump(d, open(sys.argv[2], "w"))
PY
warning="hymesh: warning: $tmp/nozone.json: loops[2]: interior loop 'ring' is the outer loop of no ring"
for cmd in "render $tmp/nozone.json -o $tmp/w.svg --at front:3" "steps $tmp/nozone.json --from front:1 --count 2" \
           "animate $tmp/nozone.json --from front:1 --to front:3 --size 64x48 -o $tmp/w.gif"; do
  # shellcheck disable=SC2086
  timeout 120 "$hymesh" $cmd >/dev/null 2>"$tmp/err" || fail "$cmd: $(cat "$tmp/err")"
  n=$(grep -cF -- "$warning" "$tmp/err")
  [[ $n -eq 1 ]] || fail "$cmd: the pipeline warning printed $n times: $(cat "$tmp/err")"
done

[[ $fails -eq 0 ]] && echo "command line: all checks passed"
exit $((fails > 0))
