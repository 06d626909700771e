#!/usr/bin/env python3
"""The web tests' checks (tests/web/web_site.sh): reads the JSON a case of session.html left in
the dumped DOM and compares it with the native program's output.
  compare.py stages DOM HYMESH DOMAIN OUTDIR   each canvas' view block against `hymesh render`
  compare.py lessons DOM LESSON_OUT_DIR...     titles and captions against `hymesh lesson` pages
  compare.py bad DOM EXPECTED_LINE             the page's error line
Prints one line per failure and exits 1 if there was any."""
import base64, html, json, re, struct, subprocess, sys, zlib


def dom_json(path):
    text = open(path, encoding='utf-8').read()
    m = re.search(r'<pre id="out">(.*?)</pre>', text, re.S)
    if not m:
        sys.exit('FAIL: no <pre id="out"> in the dumped page')
    body = html.unescape(m.group(1))
    if body == 'pending':
        sys.exit('FAIL: the page did not finish its case (still "pending")')
    data = json.loads(body)
    if isinstance(data, dict) and 'exception' in data:
        sys.exit('FAIL: the page threw: ' + data['exception'])
    return data


def read_png(data):
    assert data[:8] == b'\x89PNG\r\n\x1a\n', 'not a PNG'
    pos, idat = 8, b''
    while pos < len(data):
        n, = struct.unpack('>I', data[pos:pos + 4]); kind = data[pos + 4:pos + 8]; body = data[pos + 8:pos + 8 + n]; pos += 12 + n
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
    return w, h, bpp, rows


def stages(dom, hymesh, domain, outdir):
    data = dom_json(dom)
    fails = []
    if len(data['shots']) < 3:
        fails.append('only %d stages seen' % len(data['shots']))
    print('web: pipeline end at step %d, stepping all of it took %.0f ms, first frame %.0f ms after the page script'
          % (data['end'], data['step_all_ms'], data['firstFrameMs'] or -1))
    for shot in data['shots']:
        x, y, vw, vh = shot['view']
        cw, ch, cb, crows = read_png(base64.b64decode(shot['png']))
        ref = '%s/render-%d.png' % (outdir, shot['step'])
        r = subprocess.run([hymesh, 'render', domain, '--step', str(shot['step']), '--size', '%dx%d' % (vw, vh),
                            '--palette', 'dark', '-o', ref], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if r.returncode != 0:
            fails.append('%s step %d: hymesh render: %s' % (shot['stage'], shot['step'], r.stderr.strip())); continue
        rw, rh, rb, rrows = read_png(open(ref, 'rb').read())
        if (rw, rh) != (vw, vh):
            fails.append('%s: render is %dx%d, the view %dx%d' % (shot['stage'], rw, rh, vw, vh)); continue
        bad = 0
        for j in range(vh):
            c = crows[y + j]; r = rrows[j]
            for i in range(vw):
                ci, ri = (x + i) * cb, i * rb
                if max(abs(c[ci + k] - r[ri + k]) for k in range(3)) > 8: bad += 1
        frac = bad / float(vw * vh)
        print('web: %s step %d: %dx%d view, %.4f of the pixels differ from hymesh render' % (shot['stage'], shot['step'], vw, vh, frac))
        if shot['state_stage'] != shot['stage']:
            fails.append('step %d: state says stage %s, expected %s' % (shot['step'], shot['state_stage'], shot['stage']))
        if frac > 0.01:
            fails.append('%s step %d: %.4f of the view pixels differ from hymesh render (%s)' % (shot['stage'], shot['step'], frac, ref))
            open('%s/canvas-%d.png' % (outdir, shot['step']), 'wb').write(base64.b64decode(shot['png']))
    return fails


def lessons(dom, out_dirs):
    data = dom_json(dom)
    expected = {}
    for d in out_dirs:
        page = open(d + '/index.html', encoding='utf-8').read()
        titles = [html.unescape(t) for t in re.findall(r'<h2>\d+\. (.*?)</h2>', page)]
        captions = [html.unescape(c) for c in re.findall(r'<figcaption>(.*?)</figcaption>', page)]
        expected[d] = (titles, captions)
    fails, seen = [], 0
    by_lesson = {}
    for b in data:
        by_lesson.setdefault(b['lesson'].split('/')[-1].split('.')[0], []).append(b)
    for d, (titles, captions) in expected.items():
        name = d.rstrip('/').split('/')[-1]
        beats = by_lesson.get(name, [])
        if len(beats) != len(titles):
            fails.append('%s: the page has %d beats, hymesh lesson %d' % (name, len(beats), len(titles))); continue
        for k, b in enumerate(beats):
            seen += 1
            if b['error']: fails.append('%s beat %d: error %s' % (name, k + 1, b['error']))
            if b['title'] != titles[k]: fails.append('%s beat %d: title %r, hymesh lesson %r' % (name, k + 1, b['title'], titles[k]))
            if b['caption'] not in captions:
                fails.append('%s beat %d: caption %r is not one of hymesh lesson\'s' % (name, k + 1, b['caption']))
    print('web: %d beats of %d lessons checked' % (seen, len(expected)))
    return fails


def bad(dom, expected):
    data = dom_json(dom)
    fails = []
    line = data['error_line']
    if line != expected: fails.append('the page shows %r, the command line %r' % (line, expected))
    if '\n' in line: fails.append('the error is not one line')
    if not data['state']['loaded'] or data['state']['domain'] == '': fails.append('the good domain before was not kept')
    return fails


if __name__ == '__main__':
    cmd = sys.argv[1]
    f = {'stages': lambda: stages(*sys.argv[2:6]), 'lessons': lambda: lessons(sys.argv[2], sys.argv[3:]),
         'bad': lambda: bad(sys.argv[2], sys.argv[3])}[cmd]()
    for line in f: print('FAIL: ' + line)
    sys.exit(1 if f else 0)
