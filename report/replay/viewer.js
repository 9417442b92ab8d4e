// snakebot replay viewer: draws the trial recorded in the page's #replay-data JSON (format:
// docs/formats.md, "Replay page") with three.js (the global THREE, inlined before this script).
// World axes as in the simulation: x along the corridor, z up, metres.
(function () {
  'use strict';

  const body = document.body;

  // Any failure is shown on the page and in the console, and the page says so in
  // data-replay-status (the browser test reads it).
  function fail(message) {
    const box = document.getElementById('error');
    box.textContent = 'This replay cannot be shown: ' + message;
    box.hidden = false;
    body.dataset.replayStatus = 'error';
    console.error('snakebot replay: ' + message);
  }
  window.addEventListener('error', function (e) {
    fail(e.message || String(e));
  });

  function check(condition, message) {
    if (!condition) throw new Error(message);
  }

  // ---- The data ------------------------------------------------------------------------------
  function readData() {
    const text = document.getElementById('replay-data').textContent;
    let data;
    try {
      data = JSON.parse(text);
    } catch (e) {
      throw new Error('the page\'s data is not valid JSON (' + e.message + ')');
    }
    check(data.format === 'snakebot-replay', 'the page\'s data is not a snakebot replay');
    check(data.version === 1, 'replay data version ' + data.version + ' (this viewer reads 1)');
    const f = data.frames;
    const n = f.count;
    const segs = data.segment_count;
    check(Number.isInteger(n) && n >= 1, 'no recorded frame');
    check(f.com.length === 3 * n, 'frames.com holds ' + f.com.length + ' numbers, not ' + 3 * n);
    check(f.segments.length === 3 * segs * n, 'frames.segments has the wrong length');
    check(f.rays.length === 4 * segs * n, 'frames.rays has the wrong length');
    check(f.progress_m.length === n && f.fitness.length === n, 'frames.progress_m or fitness');
    return data;
  }

  // ---- Playback state ------------------------------------------------------------------------
  const SPEEDS = [0.25, 0.5, 1, 2, 4];

  // When each phase of loading ended, ms from navigation: three.js parsed and run (this
  // script starts), the data read, the WebGL context made, the scene built, its shaders
  // compiled, the first frame drawn (docs/manual.md gives the figures; the page reports them in
  // data-phase-ms).
  const phases = { script: performance.now() };

  function start() {
    const data = readData();
    phases.data = performance.now();
    const U = data.unit_m;
    const F = data.frames;
    const N = F.count;
    const S = data.segment_count;
    const DT = data.control_step_s;
    const DURATION = (N - 1) * DT;
    const R = data.segment_radius_m;
    const scn = data.scene;
    const trial = data.trial;

    let t = 0;
    let playing = false;
    let speed = 1;
    let follow = true;
    let dirty = true;

    // Frame k's coordinate c (0..2) of point `index` in a flat array of `stride` points per frame.
    function coord(array, stride, k, index, c) {
      return array[(k * stride + index) * 3 + c] * U;
    }
    // Catmull-Rom through the recorded frames (C1: no kinks at the control steps), at time `time`.
    function smooth(array, stride, index, time, out) {
      const u = Math.min(Math.max(time / DT, 0), N - 1);
      const k = Math.min(Math.floor(u), N - 1);
      const s = u - k;
      const k0 = Math.max(k - 1, 0);
      const k2 = Math.min(k + 1, N - 1);
      const k3 = Math.min(k + 2, N - 1);
      const s2 = s * s;
      const s3 = s2 * s;
      for (let c = 0; c < 3; ++c) {
        const p0 = coord(array, stride, k0, index, c);
        const p1 = coord(array, stride, k, index, c);
        const p2 = coord(array, stride, k2, index, c);
        const p3 = coord(array, stride, k3, index, c);
        out.setComponent(
          c,
          0.5 * (2 * p1 + (-p0 + p2) * s + (2 * p0 - 5 * p1 + 4 * p2 - p3) * s2 +
            (-p0 + 3 * p1 - 3 * p2 + p3) * s3));
      }
      return out;
    }
    // The control step whose pose was recorded at or before `time` (rays and metrics are per step).
    function stepAt(time) {
      return Math.min(Math.max(Math.floor(time / DT + 1e-9), 0), N - 1);
    }

    // ---- The scene -------------------------------------------------------------------------
    const view = document.getElementById('view');
    let renderer;
    try {
      renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (e) {
      throw new Error('WebGL is not available in this browser (' + e.message + ')');
    }
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    // The view fills the window, unless the address fixes its size (#size=1000x600: screenshots
    // of a known size whatever the browser's window).
    let fixedSize = null;
    function viewWidth() { return fixedSize ? fixedSize[0] : window.innerWidth; }
    function viewHeight() { return fixedSize ? fixedSize[1] : window.innerHeight; }
    renderer.setSize(viewWidth(), viewHeight());
    renderer.setClearColor(0x20242a);
    view.appendChild(renderer.domElement);
    phases.context = performance.now();

    const scene = new THREE.Scene();
    scene.add(new THREE.HemisphereLight(0xffffff, 0x404850, 0.75));
    const sun = new THREE.DirectionalLight(0xffffff, 0.8);
    sun.position.set(-3, -4, 8);
    scene.add(sun);

    // Bounds of everything drawn: every recorded segment centre and every box.
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (let i = 0; i < F.segments.length; i += 3) {
      x0 = Math.min(x0, F.segments[i] * U);
      x1 = Math.max(x1, F.segments[i] * U);
      y0 = Math.min(y0, F.segments[i + 1] * U);
      y1 = Math.max(y1, F.segments[i + 1] * U);
    }
    for (const b of scn.boxes) {
      const reach = 0.5 * Math.hypot(b.size[0], b.size[1]);
      x0 = Math.min(x0, b.centre[0] - reach);
      x1 = Math.max(x1, b.centre[0] + reach);
      y0 = Math.min(y0, b.centre[1] - reach);
      y1 = Math.max(y1, b.centre[1] + reach);
    }
    // The overview frames these; the floor reaches a margin beyond them.
    const tight = [x0, x1, y0, y1];
    const MARGIN = 1.0;
    x0 -= MARGIN; x1 += MARGIN; y0 -= MARGIN; y1 += MARGIN;

    const floor = new THREE.Mesh(
      new THREE.PlaneBufferGeometry(x1 - x0, y1 - y0),
      new THREE.MeshStandardMaterial({ color: 0x59616b, roughness: 1 }));
    floor.position.set(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0);
    scene.add(floor);
    // A 1 m grid on the floor (GridHelper lies in x-z: turned into x-y).
    const gridSize = Math.ceil(Math.max(x1 - x0, y1 - y0));
    const grid = new THREE.GridHelper(gridSize, gridSize, 0x7b848f, 0x6b737d);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(Math.round(0.5 * (x0 + x1)), Math.round(0.5 * (y0 + y1)), 0.0005);
    scene.add(grid);

    const boxColours = { wall: 0x9aa0a8, tall_box: 0x4a78c8, rough: 0x8a6a45 };
    const boxOpacity = { wall: 0.3, tall_box: 0.8, rough: 1.0 };
    // One material per kind: 90 rough boxes share theirs.
    const boxMaterials = {};
    for (const kind of Object.keys(boxColours)) {
      const opacity = boxOpacity[kind];
      boxMaterials[kind] = new THREE.MeshStandardMaterial({ color: boxColours[kind],
        roughness: 0.9, transparent: opacity < 1, opacity: opacity, depthWrite: opacity >= 1 });
    }
    for (const b of scn.boxes) {
      check(boxMaterials[b.kind] !== undefined, 'a box of unknown kind ' + b.kind);
      const mesh = new THREE.Mesh(
        new THREE.BoxBufferGeometry(b.size[0], b.size[1], b.size[2]), boxMaterials[b.kind]);
      mesh.position.set(b.centre[0], b.centre[1], b.centre[2]);
      mesh.rotation.z = b.yaw_rad;
      scene.add(mesh);
    }
    if (scn.lid_height_m > 0) {
      const lid = new THREE.Mesh(
        new THREE.PlaneBufferGeometry(scn.exit_x_m, scn.width_m),
        new THREE.MeshBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.06,
          side: THREE.DoubleSide, depthWrite: false }));
      lid.position.set(0.5 * scn.exit_x_m, 0, scn.lid_height_m);
      scene.add(lid);
    }
    // Fitness 100 (past the last tall boxes) and 120 (the exit), across the corridor or the bounds.
    const lineWidthY = scn.width_m > 0 ? scn.width_m : y1 - y0;
    const lineCentreY = scn.width_m > 0 ? 0 : 0.5 * (y0 + y1);
    function floorLine(x, colour) {
      const line = new THREE.Mesh(new THREE.PlaneBufferGeometry(0.025, lineWidthY),
        new THREE.MeshBasicMaterial({ color: colour }));
      line.position.set(x, lineCentreY, 0.001);
      scene.add(line);
    }
    floorLine(scn.start_x_m + scn.way_m * 100 / 120, 0x3cc060);
    floorLine(scn.exit_x_m, 0xd04040);

    // The snake: spheres of the real radius, and a blob shadow under each.
    const spheres = [];
    const shadows = [];
    const sphereGeometry = new THREE.SphereBufferGeometry(R, 24, 16);
    const shadowGeometry = new THREE.CircleBufferGeometry(R, 20);
    const shadowMaterial = new THREE.MeshBasicMaterial({ color: 0x000000, transparent: true,
      opacity: 0.3, depthWrite: false });
    for (let i = 0; i < S; ++i) {
      const colour = i === 0 ? 0xff8c2a : (i % 2 ? 0x2ab0a0 : 0x5fd0c0);
      const sphere = new THREE.Mesh(sphereGeometry,
        new THREE.MeshStandardMaterial({ color: colour, roughness: 0.5 }));
      scene.add(sphere);
      spheres.push(sphere);
      const shadow = new THREE.Mesh(shadowGeometry, shadowMaterial);
      scene.add(shadow);
      shadows.push(shadow);
    }

    // The centre of mass's trace up to now: recorded points, then the current one.
    const tracePositions = new Float32Array((N + 1) * 3);
    const traceGeometry = new THREE.BufferGeometry();
    traceGeometry.setAttribute('position', new THREE.BufferAttribute(tracePositions, 3));
    const trace = new THREE.Line(traceGeometry, new THREE.LineBasicMaterial({ color: 0xffffff }));
    trace.frustumCulled = false;
    scene.add(trace);

    // Rays: one line per segment, coloured by vertex, and a dot where it hits.
    const rayPositions = new Float32Array(S * 2 * 3);
    const rayColours = new Float32Array(S * 2 * 3);
    const rayGeometry = new THREE.BufferGeometry();
    rayGeometry.setAttribute('position', new THREE.BufferAttribute(rayPositions, 3));
    rayGeometry.setAttribute('color', new THREE.BufferAttribute(rayColours, 3));
    const vertexColours = THREE.VertexColors !== undefined ? THREE.VertexColors : true;
    const rays = new THREE.LineSegments(rayGeometry,
      new THREE.LineBasicMaterial({ vertexColors: vertexColours }));
    rays.frustumCulled = false;
    scene.add(rays);
    const hitGeometry = new THREE.SphereBufferGeometry(0.012, 10, 8);
    const hitMaterial = new THREE.MeshBasicMaterial({ color: 0xff3030 });
    const hits = [];
    for (let i = 0; i < S; ++i) {
      const dot = new THREE.Mesh(hitGeometry, hitMaterial);
      dot.visible = false;
      scene.add(dot);
      hits.push(dot);
    }
    const CLEAR = new THREE.Color(0xffe040);
    const HIT = new THREE.Color(0xff3030);

    // ---- Camera ----------------------------------------------------------------------------
    const camera = new THREE.PerspectiveCamera(45, viewWidth() / viewHeight(), 0.01, 500);
    camera.up.set(0, 0, 1);
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.enableKeys = false;  // the arrow keys step through time
    controls.addEventListener('change', function () { dirty = true; });
    const com = new THREE.Vector3();
    const FOLLOW_OFFSET = new THREE.Vector3(-0.9, -1.7, 1.3);

    // The whole scene from the side of the start, looking along +x.
    function overview() {
      const cx = 0.5 * (tight[0] + tight[1]);
      const cy = 0.5 * (tight[2] + tight[3]);
      const span = Math.max(tight[1] - tight[0], 2 * (tight[3] - tight[2]), 1);
      controls.target.set(cx, cy, 0);
      camera.position.set(cx - 0.05 * span, cy - 0.4 * span, 0.45 * span);
      controls.update();
    }
    function placeFollowCamera() {
      smooth(F.com, 1, 0, t, com);
      controls.target.copy(com);
      camera.position.copy(com).add(FOLLOW_OFFSET);
      controls.update();
    }
    // Right drag (or ctrl/shift + left drag) pans: the target leaves the snake.
    renderer.domElement.addEventListener('mousedown', function (e) {
      if (e.button === 2 || (e.button === 0 && (e.ctrlKey || e.metaKey || e.shiftKey)))
        setFollow(false);
    });

    // ---- Drawing one moment ----------------------------------------------------------------
    const p = new THREE.Vector3();
    const hud = {
      time: document.getElementById('hud-time'),
      progress: document.getElementById('hud-progress'),
      fitness: document.getElementById('hud-fitness'),
      sensors: document.getElementById('hud-sensors'),
    };
    function update() {
      for (let i = 0; i < S; ++i) {
        smooth(F.segments, S, i, t, p);
        spheres[i].position.copy(p);
        shadows[i].position.set(p.x, p.y, 0.0008);
      }
      const k = stepAt(t);
      smooth(F.com, 1, 0, t, com);
      for (let j = 0; j <= k; ++j)
        for (let c = 0; c < 3; ++c) tracePositions[j * 3 + c] = coord(F.com, 1, j, 0, c);
      tracePositions[(k + 1) * 3] = com.x;
      tracePositions[(k + 1) * 3 + 1] = com.y;
      tracePositions[(k + 1) * 3 + 2] = com.z;
      traceGeometry.setDrawRange(0, k + 2);
      traceGeometry.attributes.position.needsUpdate = true;

      // The rays cast at the start of step k, from that step's pose, held for the step.
      let active = 0;
      let seeing = 0;
      for (let i = 0; i < S; ++i) {
        const r = (k * S + i) * 4;
        const state = F.rays[r];
        const a = i * 6;
        for (let c = 0; c < 3; ++c) {
          rayPositions[a + c] = coord(F.segments, S, k, i, c);
          rayPositions[a + 3 + c] = state === 0 ? rayPositions[a + c] : F.rays[r + 1 + c] * U;
        }
        const colour = state === 2 ? HIT : CLEAR;
        for (let v = 0; v < 2; ++v) {
          rayColours[a + v * 3] = colour.r;
          rayColours[a + v * 3 + 1] = colour.g;
          rayColours[a + v * 3 + 2] = colour.b;
        }
        hits[i].visible = state === 2;
        if (state === 2) hits[i].position.set(rayPositions[a + 3], rayPositions[a + 4],
          rayPositions[a + 5]);
        active += state === 0 ? 0 : 1;
        seeing += state === 2 ? 1 : 0;
      }
      rayGeometry.attributes.position.needsUpdate = true;
      rayGeometry.attributes.color.needsUpdate = true;

      if (follow) {
        const delta = com.clone().sub(controls.target);
        controls.target.add(delta);
        camera.position.add(delta);
        controls.update();
      }

      hud.time.textContent = t.toFixed(2) + ' s of ' + DURATION.toFixed(2) + ' s (control step ' +
        k + ' of ' + (N - 1) + ')';
      hud.progress.textContent = F.progress_m[k].toFixed(3) + ' m of the way\'s ' +
        scn.way_m.toFixed(3) + ' m';
      hud.fitness.textContent = F.fitness[k].toFixed(2);
      hud.sensors.textContent = !trial.sensing ? 'none (the trees do not read lrf)'
        : k === N - 1 ? 'no ray (the trial ends here)'
        : active + ' of ' + S + ' rays cast, ' + seeing + ' see something';
      slider.value = String(t);
    }

    // ---- Controls --------------------------------------------------------------------------
    const playButton = document.getElementById('play');
    const slider = document.getElementById('slider');
    const speedSelect = document.getElementById('speed');
    const followBox = document.getElementById('follow');
    const help = document.getElementById('help');
    slider.max = String(DURATION);
    slider.step = String(DT / 4);

    function setPlaying(on) {
      if (on && t >= DURATION) t = 0;  // play at the end starts again
      playing = on;
      playButton.textContent = on ? 'pause' : 'play';
      dirty = true;
    }
    function seek(time) {
      t = Math.min(Math.max(time, 0), DURATION);
      dirty = true;
    }
    function setSpeed(value) {
      speed = value;
      speedSelect.value = String(value);
    }
    function stepSpeed(direction) {
      const i = SPEEDS.indexOf(speed) + direction;
      if (i >= 0 && i < SPEEDS.length) setSpeed(SPEEDS[i]);
    }
    function setFollow(on) {
      follow = on;
      followBox.checked = on;
      if (on) placeFollowCamera();
      dirty = true;
    }
    function toggleHelp(show) {
      help.hidden = show === undefined ? !help.hidden : !show;
    }

    playButton.addEventListener('click', function () {
      setPlaying(!playing);
      playButton.blur();
    });
    slider.addEventListener('input', function () { seek(Number(slider.value)); });
    speedSelect.addEventListener('change', function () {
      setSpeed(Number(speedSelect.value));
      speedSelect.blur();
    });
    followBox.addEventListener('change', function () {
      setFollow(followBox.checked);
      followBox.blur();
    });
    document.getElementById('help-button').addEventListener('click', function (e) {
      toggleHelp();
      e.currentTarget.blur();
    });
    window.addEventListener('keydown', function (e) {
      if (e.ctrlKey || e.metaKey || e.altKey) return;
      const snap = function (time) { return Math.round(time / DT) * DT; };
      const stride = e.shiftKey ? 1.0 : DT;
      let handled = true;
      switch (e.key) {
        case ' ': setPlaying(!playing); break;
        case 'ArrowRight': setPlaying(false); seek(snap(t) + stride); break;
        case 'ArrowLeft': setPlaying(false); seek(snap(t) - stride); break;
        case 'Home': seek(0); break;
        case 'End': setPlaying(false); seek(DURATION); break;
        case '+': case '=': stepSpeed(1); break;
        case '-': case '_': stepSpeed(-1); break;
        case 'f': case 'F': setFollow(!follow); break;
        case 'h': case 'H': case '?': toggleHelp(); break;
        case 'Escape': toggleHelp(false); break;
        default: handled = false;
      }
      if (handled) e.preventDefault();
    });
    function resize() {
      camera.aspect = viewWidth() / viewHeight();
      camera.updateProjectionMatrix();
      renderer.setSize(viewWidth(), viewHeight());
      dirty = true;
    }
    window.addEventListener('resize', resize);

    // ---- Sheets: many moments in one image -----------------------------------------------
    // #sheet=6x11&times=0,0.0667,...&size=640x360&label=corner draws the moments `times` (s), in
    // rows of 6 tiles of 640 x 360 pixels, into one canvas that replaces the view: one browser
    // run and one screenshot make many video frames (report/video.cpp cuts the tiles apart) or a
    // filmstrip (label=below: the time under each tile). Each tile is the page opened paused at
    // that time (#t=...&hud=0), so a frame never depends on the ones drawn before it.
    let sheet = null;
    const LABEL_BELOW_PX = 24;
    function parseSheet(params) {
      const grid = /^(\d+)x(\d+)$/.exec(params.sheet || '');
      if (!grid) return null;
      check(fixedSize !== null, '#sheet needs #size=WxH (the size of one tile)');
      const times = (params.times || '').split(',').filter(function (v) { return v !== ''; })
        .map(Number);
      const cols = Number(grid[1]);
      const rows = Number(grid[2]);
      check(times.length >= 1 && times.length <= cols * rows && times.every(Number.isFinite),
        '#sheet=' + params.sheet + ' needs 1 to ' + cols * rows + ' numbers in #times');
      const label = params.label || 'none';
      check(['none', 'corner', 'below'].indexOf(label) >= 0, '#label=' + label +
        ' is not none, corner or below');
      return { cols: cols, rows: rows, times: times, label: label };
    }
    function drawSheet() {
      const began = performance.now();
      const w = fixedSize[0];
      const h = fixedSize[1];
      const band = sheet.label === 'below' ? LABEL_BELOW_PX : 0;
      const canvas = document.getElementById('sheet');
      canvas.width = sheet.cols * w;
      canvas.height = sheet.rows * (h + band);
      const ctx = canvas.getContext('2d');
      ctx.fillStyle = '#20242a';
      ctx.fillRect(0, 0, canvas.width, canvas.height);
      ctx.textBaseline = 'middle';
      for (let i = 0; i < sheet.times.length; ++i) {
        seek(sheet.times[i]);
        if (follow) placeFollowCamera();
        update();
        renderer.render(scene, camera);
        const x = (i % sheet.cols) * w;
        const y = Math.floor(i / sheet.cols) * (h + band);
        ctx.drawImage(renderer.domElement, x, y, w, h);
        const k = stepAt(t);
        if (sheet.label === 'below') {
          ctx.font = '15px sans-serif';
          ctx.fillStyle = '#e8e8e8';
          ctx.textAlign = 'center';
          ctx.fillText(t.toFixed(2) + ' s', x + w / 2, y + h + band / 2);
        } else if (sheet.label === 'corner') {
          const text = t.toFixed(2) + ' s   fitness ' + F.fitness[k].toFixed(1);
          const px = Math.max(10, Math.round(h / 24));
          ctx.font = px + 'px sans-serif';
          ctx.textAlign = 'left';
          ctx.fillStyle = 'rgba(20, 22, 26, 0.7)';
          ctx.fillRect(x + px / 2, y + px / 2, ctx.measureText(text).width + px, 1.6 * px);
          ctx.fillStyle = '#e8e8e8';
          ctx.fillText(text, x + px, y + 1.3 * px);
        }
      }
      body.dataset.sheet = String(sheet.times.length);
      body.dataset.sheetMs = String(Math.round(performance.now() - began));
      dirty = false;  // seek() above marked it: the sheet is drawn once, not at every frame
    }

    // #t=12&follow=0&speed=2&hud=0: open paused at 12 s, camera fixed, 2x, no panels.
    function applyHash() {
      const params = {};
      for (const part of window.location.hash.replace(/^#/, '').split('&')) {
        const eq = part.indexOf('=');
        if (eq > 0) params[decodeURIComponent(part.slice(0, eq))] = decodeURIComponent(
          part.slice(eq + 1));
      }
      if (params.follow !== undefined) setFollow(params.follow !== '0');
      if (params.speed !== undefined && SPEEDS.indexOf(Number(params.speed)) >= 0)
        setSpeed(Number(params.speed));
      body.classList.toggle('bare', params.hud === '0');
      const size = /^(\d+)x(\d+)$/.exec(params.size || '');
      fixedSize = size ? [Number(size[1]), Number(size[2])] : null;
      resize();
      if (params.t !== undefined && Number.isFinite(Number(params.t))) {
        setPlaying(false);
        seek(Number(params.t));
      }
      sheet = parseSheet(params);
      body.classList.toggle('sheet', sheet !== null);
      if (sheet !== null) setPlaying(false);
      dirty = true;
    }
    window.addEventListener('hashchange', applyHash);

    // The snake's bounding box on the screen, CSS pixels "left,top,right,bottom" (the test
    // compares two moments' screenshots there).
    function snakeBox() {
      let l = Infinity, tp = Infinity, r = -Infinity, b = -Infinity;
      const q = new THREE.Vector3();
      const offsets = [[R, 0, 0], [-R, 0, 0], [0, R, 0], [0, -R, 0], [0, 0, R], [0, 0, -R]];
      for (const s of spheres)
        for (const o of offsets) {
          q.set(s.position.x + o[0], s.position.y + o[1], s.position.z + o[2]).project(camera);
          const x = (q.x + 1) / 2 * viewWidth();
          const y = (1 - q.y) / 2 * viewHeight();
          l = Math.min(l, x); r = Math.max(r, x); tp = Math.min(tp, y); b = Math.max(b, y);
        }
      return [l, tp, r, b].map(function (v) { return Math.round(v); }).join(',');
    }

    // ---- Start -----------------------------------------------------------------------------
    document.getElementById('title').textContent = data.title;
    document.getElementById('subtitle').textContent = data.subtitle;
    document.title = data.title + ' - snakebot replay';
    const ended = trial.status === 'ok' ? ''
      : ', ' + trial.status + (trial.message ? ': ' + trial.message : '');
    document.getElementById('hud-result').textContent = 'fitness ' + trial.fitness.toFixed(2) +
      ' after ' + DURATION.toFixed(2) + ' s' + ended;

    // The whole scene, or (the default) close to the snake at the time the address asks for.
    overview();
    applyHash();
    if (follow) placeFollowCamera();
    phases.scene = performance.now();
    // Every shader program before the first frame: three.js otherwise compiles each one when its
    // first object is drawn, and with software WebGL that made the first frame 3 times slower
    // (docs/manual.md, "Load time").
    renderer.compile(scene, camera);
    phases.shaders = performance.now();
    let last = null;
    let first = true;
    function tick(now) {
      requestAnimationFrame(tick);
      if (playing) {
        if (last !== null) {
          seek(t + (now - last) / 1000 * speed);
          if (t >= DURATION) setPlaying(false);
        }
        last = now;
      } else {
        last = null;
      }
      if (!dirty) return;
      dirty = false;
      if (sheet !== null) {
        drawSheet();
      } else {
        update();
        renderer.render(scene, camera);
      }
      if (first) {
        first = false;
        // The frame is drawn, not only queued (software WebGL draws when the queue is flushed).
        renderer.getContext().finish();
        phases.frame = performance.now();
        // Milliseconds from navigation to the first drawn frame (the load time docs/manual.md
        // gives; under a headless browser's virtual time it is virtual too).
        body.dataset.firstFrameMs = String(Math.round(phases.frame));
        body.dataset.phaseMs = Object.keys(phases).map(function (k) {
          return k + '=' + Math.round(phases[k]);
        }).join(',');
        body.dataset.snakeBox = snakeBox();
        body.dataset.viewSize = viewWidth() + ',' + viewHeight();
        if (body.dataset.replayStatus !== 'error') body.dataset.replayStatus = 'ready';
      }
    }
    requestAnimationFrame(tick);
  }

  try {
    start();
  } catch (e) {
    fail(e.message);
  }
})();
