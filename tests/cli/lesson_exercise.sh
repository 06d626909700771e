#!/usr/bin/env bash
# Exercise beats on the lesson page (`hymesh lesson`): the last beats of lessons 6 (next front
# point) and 7 (cavity) are exercises; each shows its question figure outside and its answer figure
# (NN-slug-answer.png, written) inside a <details> element whose summary is "Show the answer",
# with the exercise's prompt before it; the page is the same byte for byte when rendered twice.
# A beat whose next step is not of its kind fails --check with one line naming the JSON path and
# the step that would do, exit status 2. Usage: lesson_exercise.sh HYMESH SOURCE_DIR
set -u
hymesh=$1; src=$2; fails=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL $*"; fails=$((fails + 1)); }

for n in 06 07; do
  lesson=$(ls "$src"/lessons/$n-*.json)
  if ! timeout 120 "$hymesh" lesson "$lesson" --out "$tmp/$n" --size 400x300 >"$tmp/log" 2>&1; then
    fail "lesson $n: $(cat "$tmp/log")"; continue
  fi
  timeout 120 "$hymesh" lesson "$lesson" --out "$tmp/$n-again" --size 400x300 >/dev/null 2>&1
  cmp -s "$tmp/$n/index.html" "$tmp/$n-again/index.html" || fail "lesson $n: index.html differs between two runs"
  /usr/bin/python3 - "$tmp/$n" "$lesson" <<'PY' || fail "lesson $n: the exercise beat's page"
import json, os, re, sys
out, lesson = sys.argv[1], sys.argv[2]
beats = json.load(open(lesson))['beats']
html = open(os.path.join(out, 'index.html')).read()
sections = re.findall(r'<section class="beat" id="beat-(\d+)">(.*?)</section>', html, re.S)
assert len(sections) == len(beats), (len(sections), len(beats))
kinds = [b.get('exercise') for b in beats]
assert kinds[-1] in ('next-point', 'cavity'), kinds
for (num, body), kind in zip(sections, kinds):
    details = re.findall(r'<details class="answer">(.*?)</details>', body, re.S)
    if kind is None:
        assert not details, num + ': an answer on a beat that is no exercise'
        continue
    assert len(details) == 1, num + ': expected one <details>'
    inner = details[0]
    assert inner.lstrip().startswith('<summary>Show the answer</summary>'), inner[:80]
    answer_imgs = re.findall(r'<img src="([^"]+)"', inner)
    assert len(answer_imgs) == 1 and answer_imgs[0].endswith('-answer.png'), answer_imgs
    assert os.path.getsize(os.path.join(out, answer_imgs[0])) > 1000, answer_imgs[0]
    outside = body.replace(details[0], '')
    question_imgs = re.findall(r'<img src="([^"]+)"', outside)
    assert len(question_imgs) == 1 and not question_imgs[0].endswith('-answer.png'), question_imgs
    assert '<strong>Exercise (' + kind + '):</strong>' in outside, num + ': no prompt outside the answer'
    assert body.index('<p class="exercise">') < body.index('<details'), num + ': the prompt after the answer'
print('ok')
PY
done

# A beat whose next step is of another kind: one line naming the path, exit 2.
cat > "$tmp/bad.json" <<JSON
{"title": "t", "domain": "$src/lessons/domains/square-hole.json",
 "beats": [{"title": "b", "at": {"stage": "front", "step": 5}, "exercise": "cavity"}]}
JSON
"$hymesh" lesson "$tmp/bad.json" --check >"$tmp/out.txt" 2>"$tmp/err.txt"; status=$?
[[ $status -eq 2 ]] || fail "bad exercise beat: exit $status, expected 2"
[[ $(wc -l <"$tmp/err.txt") -eq 1 ]] || fail "bad exercise beat: expected one line, got: $(cat "$tmp/err.txt")"
grep -q 'beats\[0\].exercise: the step after this position (step [0-9]*) inserts no point; the next one that does is step' "$tmp/err.txt" ||
  fail "bad exercise beat: $(cat "$tmp/err.txt")"

[[ $fails -eq 0 ]] && echo "lesson_exercise: ok"
exit $((fails > 0))
