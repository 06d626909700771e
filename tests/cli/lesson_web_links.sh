#!/usr/bin/env bash
# `hymesh lesson --web-site URL` links every beat of the lesson page to the browser build's page of
# that lesson at that beat (URL/lesson-NN.html?beat=K, NN from the lesson file's name), once per
# beat and in order; without the option the page has no such links; a lesson file whose name has
# no number is refused with one line and exit status 2. Usage: lesson_web_links.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

lesson=$(ls "$src"/lessons/04-*.json)
beats=$(/usr/bin/python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['beats']))" "$lesson")
timeout 120 "$hymesh" lesson "$lesson" --out "$tmp/with" --size 200x150 --web-site ../site >"$tmp/log" 2>&1 \
  || fail "hymesh lesson --web-site: $(cat "$tmp/log")"
links=$(grep -o 'href="[^"]*"' "$tmp/with/index.html" | grep 'lesson-04' | tr '\n' ' ')
want=$(for k in $(seq "$beats"); do printf 'href="../site/lesson-04.html?beat=%d" ' "$k"; done)
[[ "$links" == "$want" ]] || fail "links: got '$links', expected '$want'"
timeout 120 "$hymesh" lesson "$lesson" --out "$tmp/slash" --size 200x150 --web-site https://example.org/hymesh/ >/dev/null 2>&1
grep -q 'href="https://example.org/hymesh/lesson-04.html?beat=1"' "$tmp/slash/index.html" || fail "a URL ending in / gets no second /"
timeout 120 "$hymesh" lesson "$lesson" --out "$tmp/without" --size 200x150 >/dev/null 2>&1
if grep -q 'lesson-04.html' "$tmp/without/index.html"; then fail "links without --web-site"; fi
cp "$lesson" "$tmp/unnumbered.json"
sed -i "s#\"domains/#\"$src/lessons/domains/#g" "$tmp/unnumbered.json"
err=$("$hymesh" lesson "$tmp/unnumbered.json" --out "$tmp/u" --web-site ../site 2>&1 >/dev/null); rc=$?
[[ $rc -eq 2 && $(printf '%s\n' "$err" | wc -l) -eq 1 && "$err" == *"--web-site"*"two-digit number"* ]] \
  || fail "unnumbered lesson: exit $rc, '$err'"
[[ $fails -eq 0 ]] && echo "lesson_web_links: all passed"
exit $((fails > 0))
