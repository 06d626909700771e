// The hymesh pages' script, loaded before hymesh.js (emscripten's output): sets up Module (the
// canvas, the viewer's arguments from the URL), the JavaScript API window.hymesh, the file
// picker, dropping a domain JSON anywhere on the page, and the downloads of the view and the mesh.
// URL parameters: ?lesson=04&beat=2 or ?domain=naca0012-8-layers&step=7000 (a lesson page's own
// lesson is its default; the URL wins). The page's lines show the state (and a lesson's beat)
// from hymesh.state(), as the viewer's panels do on the canvas.
(function () {
  'use strict';
  var params = new URLSearchParams(window.location.search);
  var args = [];
  var lesson = params.get('lesson') || document.body.dataset.lesson || '';
  if (params.get('domain')) lesson = '';
  if (lesson) args.push('--lesson', lesson);
  if (params.get('beat')) args.push('--beat', params.get('beat'));
  if (params.get('domain')) args.push('--domain', params.get('domain'));
  if (params.get('step')) args.push('--step', params.get('step'));

  var readyResolve;
  var ready = new Promise(function (resolve) { readyResolve = resolve; });
  var log = [];
  var t0 = performance.now();

  window.Module = {
    canvas: document.getElementById('canvas'),
    arguments: args,
    print: function (text) { log.push(text); console.log(text); },
    printErr: function (text) { log.push(text); console.error(text); },
    onFirstFrame: function () {
      hymesh.firstFrameMs = performance.now() - t0;
      readyResolve();
    },
  };

  function call(name, ret, types, values) { return Module.ccall(name, ret, types, values); }
  var hymesh = {
    ready: ready,            // resolves at the first frame drawn
    firstFrameMs: null,      // from this script's start to the first frame
    log: log,                // what the viewer printed
    step: function (n) { call('hymesh_step', null, ['number'], [n === undefined ? 1 : n]); return hymesh.state(); },
    back: function (n) { call('hymesh_step', null, ['number'], [-(n === undefined ? 1 : n)]); return hymesh.state(); },
    seek: function (n) { call('hymesh_seek', null, ['number'], [n]); return hymesh.state(); },
    beat: function (n) { call('hymesh_beat', null, ['number'], [n]); return hymesh.state(); },
    state: function () { return JSON.parse(call('hymesh_state', 'string', [], [])); },
    presentation: function (on) { call('hymesh_presentation', null, ['number'], [on ? 1 : 0]); },
    // Opens a domain JSON given as text under that file name, as a dropped file is.
    openText: function (name, text) {
      var path = '/upload/' + name.replace(/[\/\\]/g, '_');
      try { Module.FS.mkdir('/upload'); } catch (e) { /* exists */ }
      Module.FS.writeFile(path, text);
      call('hymesh_open', null, ['string'], [path]);
      return hymesh.state();
    },
    // The view (png, svg) or the mesh (msh, vtu) as bytes, or null with the reason in state().status.
    exportBytes: function (ext) {
      var path = '/export/' + (hymesh.state().domain || 'hymesh') + '.' + ext;
      try { Module.FS.mkdir('/export'); } catch (e) { /* exists */ }
      if (!call('hymesh_export', 'number', ['string'], [path])) return null;
      return { name: path.substring(8), bytes: Module.FS.readFile(path) };
    },
    // The canvas' pixels as a PNG (a frame drawn and read back at once), as bytes.
    canvasPng: function () {
      call('hymesh_canvas_png', null, ['string'], ['/canvas.png']);
      return Module.FS.readFile('/canvas.png');
    },
    download: function (ext) {
      var f = hymesh.exportBytes(ext);
      if (!f) return false;
      var types = { png: 'image/png', svg: 'image/svg+xml', msh: 'text/plain', vtu: 'application/xml' };
      var a = document.createElement('a');
      a.href = URL.createObjectURL(new Blob([f.bytes], { type: types[ext] }));
      a.download = f.name;
      document.body.appendChild(a);
      a.click();
      setTimeout(function () { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
      return true;
    },
  };
  // Touch: the same view state the mouse moves (emscripten's GLFW has no touch events).
  hymesh.touchZoom = function (x, y, factor) { call('hymesh_touch_zoom', null, ['number', 'number', 'number'], [x, y, factor]); };
  hymesh.touchPan = function (dx, dy) { call('hymesh_touch_pan', null, ['number', 'number'], [dx, dy]); };
  window.hymesh = hymesh;

  // One finger pans; two pinch (zoom about their midpoint) and pan with the midpoint. Points are
  // CSS pixels from the canvas' top left.
  var touches = null;
  function touchPoints(e) {
    var r = Module.canvas.getBoundingClientRect(), pts = [];
    for (var i = 0; i < e.touches.length && i < 2; i++)
      pts.push({ x: e.touches[i].clientX - r.left, y: e.touches[i].clientY - r.top });
    return pts;
  }
  function onTouch(e) {
    e.preventDefault();
    var now = touchPoints(e);
    if (e.type === 'touchmove' && touches && touches.length === now.length) {
      if (now.length === 1) {
        hymesh.touchPan(now[0].x - touches[0].x, now[0].y - touches[0].y);
      } else if (now.length === 2) {
        var mid = function (p) { return { x: 0.5 * (p[0].x + p[1].x), y: 0.5 * (p[0].y + p[1].y) }; };
        var span = function (p) { return Math.hypot(p[0].x - p[1].x, p[0].y - p[1].y); };
        var m0 = mid(touches), m1 = mid(now), d0 = span(touches), d1 = span(now);
        hymesh.touchPan(m1.x - m0.x, m1.y - m0.y);
        if (d0 > 0 && d1 > 0) hymesh.touchZoom(m1.x, m1.y, d1 / d0);
      }
    }
    touches = now.length ? now : null;
  }
  ['touchstart', 'touchmove', 'touchend', 'touchcancel'].forEach(function (type) {
    Module.canvas.addEventListener(type, onTouch, { passive: false });
  });

  function openFile(file) {
    file.text().then(function (text) { hymesh.openText(file.name, text); });
  }
  document.getElementById('file').addEventListener('change', function (e) {
    if (e.target.files.length) openFile(e.target.files[0]);
    e.target.value = '';
  });
  // Drops anywhere on the page (the canvas' own GLFW drop handler is not used: one path for all).
  window.addEventListener('dragover', function (e) { e.preventDefault(); document.body.classList.add('dropping'); }, true);
  window.addEventListener('dragleave', function () { document.body.classList.remove('dropping'); }, true);
  window.addEventListener('drop', function (e) {
    e.preventDefault();
    e.stopPropagation();
    document.body.classList.remove('dropping');
    if (e.dataTransfer.files.length) openFile(e.dataTransfer.files[0]);
  }, true);
  document.querySelectorAll('button[data-export]').forEach(function (b) {
    b.addEventListener('click', function () { hymesh.download(b.dataset.export); });
  });

  // The state lines, four times a second.
  ready.then(function () {
    var status = document.getElementById('status'), error = document.getElementById('error');
    var beatTitle = document.getElementById('beat-title'), beatCaption = document.getElementById('beat-caption');
    function update() {
      var s = hymesh.state();
      status.textContent = s.summary || '';
      error.textContent = s.error || '';
      beatTitle.textContent = s.beat ? s.beat + '/' + s.beats + '. ' + s.beat_title : '';
      beatCaption.textContent = s.beat ? s.beat_caption : '';
    }
    update();
    setInterval(update, 250);
  });
})();
