// The replay page (docs/output.md, replay.html): draws the run's bodies with three.js as the trace
// places them, interpolating between its 100 Hz samples, and shows at the current time the action,
// its SEC column and primitive, the SEC table with the column highlighted, the flags, and the
// run's events. From disk the data is in the page; under `lamrun view --live` it streams in.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('lam-data').textContent);
  const $ = (id) => document.getElementById(id);

  // ---- The model: samples, bodies and their poses, tracks as change-lists.
  const model = {
    t: [],        // seconds, per sample
    ee: [],       // x, y, z per sample
    bodies: [],   // {info, first, last, frames: [x, y, z, qw, qx, qy, qz, …] from `first` on, node}
    byId: new Map(),
    tracks: data.tracks || {action: [], column: [], primitive: [], grasped: [], contact_z: [], goal: []},
    actions: data.actions || [],
    markers: data.markers || [],
    done: !data.live,
  };

  /// The value of a change-list [[sample, value], …] at sample i.
  function at(list, i, fallback) {
    let lo = 0, hi = list.length - 1, found = -1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (list[mid][0] <= i) { found = mid; lo = mid + 1; } else hi = mid - 1;
    }
    return found < 0 ? fallback : list[found][1];
  }
  function appendChange(list, i, value) {
    const last = list.length ? list[list.length - 1][1] : undefined;
    if (!list.length || JSON.stringify(last) !== JSON.stringify(value)) list.push([i, value]);
  }

  async function inflate(b64) {
    const raw = atob(b64);
    const bytes = new Uint8Array(raw.length);
    for (let k = 0; k < raw.length; ++k) bytes[k] = raw.charCodeAt(k);
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
    return new Uint8Array(await new Response(stream).arrayBuffer());
  }

  /// The packed samples (tools/lamrun/replay.hpp): zigzag varint deltas.
  function unpack(bytes) {
    let pos = 0;
    function next() {
      let z = 0, scale = 1, b;
      do { b = bytes[pos++]; z += (b & 0x7f) * scale; scale *= 128; } while (b & 0x80);
      return z % 2 === 0 ? z / 2 : -(z + 1) / 2;
    }
    const u = data.units;
    let t = 0;
    const ee = [0, 0, 0];
    const last = model.bodies.map(() => [0, 0, 0, 0, 0, 0, 0]);
    for (let i = 0; i < data.samples; ++i) {
      t += next();
      model.t.push(t * u.time);
      for (let k = 0; k < 3; ++k) { ee[k] += next(); model.ee.push(ee[k] * u.position); }
      model.bodies.forEach((b, j) => {
        if (i < b.first || i > b.last) return;
        const v = last[j];
        for (let k = 0; k < 7; ++k) {
          v[k] += next();
          b.frames.push(v[k] * (k < 3 ? u.position : u.quaternion));
        }
      });
    }
  }

  // ---- The scene.
  const canvas = $('view');
  const renderer = new THREE.WebGLRenderer({canvas, antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xe9ecf1);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 50);
  camera.up.set(0, 0, 1);  // the world's z is up
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 0.75));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(1.5, -1.0, 3.0);
  scene.add(sun);
  const grid = new THREE.GridHelper(4, 40, 0xb8bdc7, 0xd3d7de);
  grid.rotation.x = Math.PI / 2;  // in the xy plane
  scene.add(grid);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.enableDamping = false;
  controls.addEventListener('change', () => { needsRender = true; });

  const partColor = {arm: 0xc9ced6, hand: 0x4a5160, object: 0x9e9e9e, drop: 0xf9a825, table: 0xd9c4a3};
  const materials = new Map();
  function material(body) {
    const key = body.color || body.part;
    if (!materials.has(key)) {
      const color = body.color ? new THREE.Color(body.color) : new THREE.Color(partColor[body.part] || 0x9e9e9e);
      materials.set(key, new THREE.MeshLambertMaterial({color}));
    }
    return materials.get(key);
  }
  function shapeNode(shape, mat) {
    const [a, b, c] = shape.size;
    let node;
    if (shape.kind === 'box') node = new THREE.Mesh(new THREE.BoxBufferGeometry(a, b, c), mat);
    else if (shape.kind === 'sphere') node = new THREE.Mesh(new THREE.SphereBufferGeometry(a, 20, 14), mat);
    else if (shape.kind === 'cylinder') {
      const g = new THREE.CylinderBufferGeometry(a, a, b, 28);
      g.rotateX(Math.PI / 2);  // three.js's cylinders run along y, the simulation's along z
      node = new THREE.Mesh(g, mat);
    } else {  // capsule: a cylinder with a ball at each end, along z
      node = new THREE.Group();
      const g = new THREE.CylinderBufferGeometry(a, a, b, 24);
      g.rotateX(Math.PI / 2);
      node.add(new THREE.Mesh(g, mat));
      for (const s of [-1, 1]) {
        const ball = new THREE.Mesh(new THREE.SphereBufferGeometry(a, 20, 14), mat);
        ball.position.z = s * b / 2;
        node.add(ball);
      }
    }
    node.position.fromArray(shape.position);
    const [w, x, y, z] = shape.orientation;
    node.quaternion.set(x, y, z, w);
    return node;
  }
  function addBody(info, first, last) {
    const node = new THREE.Group();
    const mat = material(info);
    for (const shape of info.shapes) node.add(shapeNode(shape, mat));
    node.visible = false;
    scene.add(node);
    const b = {info, first, last, frames: [], node};
    model.bodies.push(b);
    model.byId.set(info.id, b);
    return b;
  }

  const goalMarker = new THREE.Mesh(new THREE.SphereBufferGeometry(0.008, 12, 8),
                                    new THREE.MeshBasicMaterial({color: 0xd81b60, wireframe: true}));
  scene.add(goalMarker);
  let path = null;
  function drawPath() {
    if (path) scene.remove(path);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(model.ee, 3));
    path = new THREE.Line(g, new THREE.LineBasicMaterial({color: 0x1f5fbf, transparent: true, opacity: 0.35}));
    scene.add(path);
  }

  function frameCamera() {
    // Look at what is on the table and the robot, from the front right, a little above.
    const box = new THREE.Box3();
    for (const b of model.bodies) {
      if (b.info.part === 'table' || model.t.length === 0) continue;
      b.node.updateMatrixWorld(true);
      box.expandByObject(b.node);
    }
    if (box.isEmpty()) box.set(new THREE.Vector3(-0.5, -0.5, 0), new THREE.Vector3(0.5, 0.5, 1));
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3()).length();
    controls.target.copy(centre);
    camera.position.set(centre.x + 0.75 * size, centre.y - 0.9 * size, centre.z + 0.5 * size);
    camera.near = size / 100;
    camera.far = size * 20;
    camera.updateProjectionMatrix();
    controls.update();
  }

  // ---- Time.
  let now = 0, playing = false, speed = 1, needsRender = true, lastWall = null, shownSample = -1;
  let following = !!data.live;  // a live page shows the newest sample until the user looks elsewhere
  const qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
  const duration = () => (model.t.length ? model.t[model.t.length - 1] : 0);
  /// The sample at or before time `time`, and how far towards the next one it is.
  function locate(time) {
    const t = model.t;
    if (!t.length) return [0, 0];
    let lo = 0, hi = t.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (t[mid] <= time) lo = mid; else hi = mid - 1;
    }
    const alpha = lo + 1 < t.length && t[lo + 1] > t[lo] ? Math.min(1, Math.max(0, (time - t[lo]) / (t[lo + 1] - t[lo]))) : 0;
    return [lo, alpha];
  }
  function place(i, alpha) {
    for (const b of model.bodies) {
      const k = i - b.first;
      const count = b.frames.length / 7;
      b.node.visible = k >= 0 && k < count && i <= b.last;
      if (!b.node.visible) continue;
      const f = b.frames, o = 7 * k, n = k + 1 < count ? o + 7 : o;
      b.node.position.set(f[o] + (f[n] - f[o]) * alpha, f[o + 1] + (f[n + 1] - f[o + 1]) * alpha,
                          f[o + 2] + (f[n + 2] - f[o + 2]) * alpha);
      qa.set(f[o + 4], f[o + 5], f[o + 6], f[o + 3]);
      qb.set(f[n + 4], f[n + 5], f[n + 6], f[n + 3]);
      THREE.Quaternion.slerp(qa, qb, b.node.quaternion, alpha);
      b.node.quaternion.normalize();
    }
    const goal = at(model.tracks.goal, i, null);
    goalMarker.visible = !!goal;
    if (goal) goalMarker.position.fromArray(goal);
  }

  // ---- The side panel.
  function fmtTime(t) { return t.toFixed(2) + ' s'; }
  function rel(r) { return `<span class="rel ${r === 'T' || r === 'N' ? r : 'A'}">${r}</span>`; }
  function escape(s) { return String(s).replace(/[&<>"]/g, (c) => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'}[c])); }
  function renderSummary() {
    $('title').textContent = `${data.task}`;
    const outcome = model.done ? (data.outcome || '') : 'running';
    $('summary').innerHTML = `${escape(data.file || '')} · robot ${escape(data.robot || '?')} · ${escape(data.backend || '')}` +
      ` · seed ${data.seed}<br><span class="outcome-${escape(outcome)}">${escape(outcome)}</span>` +
      (data.reason ? ` — ${escape(data.reason)}` : '');
  }
  function renderEvents() {
    const list = $('events');
    list.innerHTML = '';
    model.markers.forEach((m, k) => {
      const li = document.createElement('li');
      li.textContent = `${fmtTime(m.t)} ${m.label}`;
      li.dataset.t = m.t;
      li.dataset.k = k;
      li.addEventListener('click', () => seek(m.t, true));
      list.appendChild(li);
    });
    const track = $('markers');
    track.innerHTML = '';
    const d = duration() || 1;
    for (const m of model.markers) {
      const div = document.createElement('div');
      div.className = `marker ${m.kind}`;
      div.style.left = `${(100 * m.t) / d}%`;
      div.title = `${fmtTime(m.t)} ${m.label}`;
      track.appendChild(div);
    }
  }
  function renderPanel(i) {
    const t = model.t[i] || 0;
    $('time').textContent = fmtTime(t);
    const index = at(model.tracks.action, i, 0);
    const column = at(model.tracks.column, i, 0);
    const action = model.actions.find((a) => a.index === index);
    $('action').textContent = index ? `${index}/${model.actions.length} ${action ? action.action : ''}` : '— (between actions)';
    $('column').textContent = index && action ? `${column} of ${action.columns}` : '—';
    $('primitive').textContent = at(model.tracks.primitive, i, '') || '—';
    const grasped = at(model.tracks.grasped, i, false), contact = at(model.tracks.contact_z, i, false);
    $('flags').innerHTML = `<span class="flag${grasped ? ' on' : ''}">grasped</span><span class="flag${contact ? ' on' : ''}">contact_z</span>`;
    let html = '';
    if (action) {
      html += '<table class="sec"><tr><th></th>';
      for (let c = 1; c <= action.columns; ++c) html += `<th class="${c === column ? 'current' : ''}">${c}</th>`;
      html += '<th>now</th></tr>';
      for (const row of action.rows) {
        const name = `${row.roles} (${row.objects.join(', ')})`;
        html += `<tr class="${row.dont_care ? 'dontcare' : ''}"><th class="rowname" title="${escape(name)}">${escape(name)}</th>`;
        row.expected.forEach((r, c) => { html += `<td class="${c + 1 === column ? 'current' : ''}">${rel(r)}</td>`; });
        html += `<td>${rel(row.dont_care ? '*' : at(row.observed, i, 'A'))}</td></tr>`;
      }
      html += '</table>';
      if (action.outcome !== 'success' && action.reason) html += `<div class="outcome-failure">${escape(action.reason)}</div>`;
    } else {
      html = '<div class="legend">no action runs now</div>';
    }
    $('sec').innerHTML = html;
    for (const li of $('events').children) li.classList.toggle('past', Number(li.dataset.t) > t);
  }

  // ---- The loop, the controls and the state tests read.
  function resize() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) || canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / Math.max(1, h);
      camera.updateProjectionMatrix();
      needsRender = true;
    }
  }
  function publish(i) {
    // For tests and scripts: what the page shows now (docs/output.md).
    const hand = model.bodies.find((b) => b.info.part === 'hand' && b.node.visible);
    const palm = hand ? hand.node.getWorldPosition(new THREE.Vector3()).toArray() : null;
    const objects = {};
    for (const b of model.bodies)
      if (b.node.visible && b.info.part === 'object') objects[b.info.name] = b.node.getWorldPosition(new THREE.Vector3()).toArray();
    const state = {
      ready: true, live: !!data.live, done: model.done, t: now, sample: i, samples: model.t.length,
      action: at(model.tracks.action, i, 0), column: at(model.tracks.column, i, 0),
      primitive: at(model.tracks.primitive, i, ''), grasped: at(model.tracks.grasped, i, false),
      ee: model.ee.slice(3 * i, 3 * i + 3), hand: palm, objects,
      bodies: model.bodies.filter((b) => b.node.visible).length, errors: window.lamErrors,
    };
    $('lam-state').textContent = JSON.stringify(state);
    window.lamReplay.state = state;
  }
  function seek(t, pause) {
    now = Math.max(0, Math.min(duration(), t));
    following = !!data.live && !model.done && t >= duration();  // at the live end: stay there
    if (pause) setPlaying(false);
    needsRender = true;
  }
  function setPlaying(p) {
    playing = p && model.t.length > 0;
    if (playing && now >= duration() && model.done) now = 0;
    $('play').textContent = playing ? '❚❚' : '▶';
    lastWall = null;
  }
  function frame(wall) {
    resize();
    if (playing) {
      if (lastWall !== null) now += ((wall - lastWall) / 1000) * speed;
      lastWall = wall;
      if (now >= duration()) { now = duration(); if (model.done) setPlaying(false); }
      needsRender = true;
    }
    if (needsRender) {
      const [i, alpha] = locate(now);
      place(i, alpha);
      renderer.render(scene, camera);
      if (i !== shownSample) { renderPanel(i); shownSample = i; }
      const slider = $('slider');
      slider.max = duration();
      slider.value = now;
      $('clock').textContent = `${now.toFixed(2)} / ${duration().toFixed(2)} s`;
      publish(i);
      needsRender = false;
    }
    requestAnimationFrame(frame);
  }
  const speeds = [...$('speed').options].map((o) => Number(o.value));
  function setSpeed(s) { speed = s; $('speed').value = String(s); }
  $('play').addEventListener('click', () => setPlaying(!playing));
  $('speed').addEventListener('change', (e) => setSpeed(Number(e.target.value)));
  $('slider').addEventListener('input', (e) => seek(Number(e.target.value), true));
  window.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'SELECT' || e.target.tagName === 'INPUT' && e.target.type !== 'range') return;
    const step = e.shiftKey ? 1 : 0.1;
    if (e.key === ' ') { setPlaying(!playing); e.preventDefault(); }
    else if (e.key === 'ArrowRight') { seek(now + step, true); e.preventDefault(); }
    else if (e.key === 'ArrowLeft') { seek(now - step, true); e.preventDefault(); }
    else if (e.key === 'ArrowUp') { setSpeed(speeds[Math.min(speeds.length - 1, speeds.indexOf(speed) + 1)]); e.preventDefault(); }
    else if (e.key === 'ArrowDown') { setSpeed(speeds[Math.max(0, speeds.indexOf(speed) - 1)]); e.preventDefault(); }
  });
  /// #t=12.5 shows the run at 12.5 s, paused; #t=12.5&play plays from there.
  let wanted = null;  // a time asked for that a live run has not reached yet
  function fromHash() {
    const params = new URLSearchParams(location.hash.slice(1));
    const t = Number(params.get('t')) || 0;
    if (params.has('t') && !model.done && t > duration()) wanted = t;
    if (params.has('t')) seek(t, !params.has('play'));
    if (params.has('play')) setPlaying(true);
  }
  window.addEventListener('hashchange', fromHash);
  window.lamReplay = {seek, play: () => setPlaying(true), pause: () => setPlaying(false), state: null, model};

  // ---- Live: `lamrun view --live` streams bodies, actions and samples as server-sent events.
  function live() {
    const events = new EventSource('events');
    events.addEventListener('body', (e) => { const b = JSON.parse(e.data); addBody(b, b.first, 1e12); });
    events.addEventListener('action', (e) => {
      const a = JSON.parse(e.data);
      const k = model.actions.findIndex((x) => x.index === a.index);
      if (k >= 0) { a.rows.forEach((r, j) => { r.observed = model.actions[k].rows[j] ? model.actions[k].rows[j].observed : []; }); model.actions[k] = a; }
      else model.actions.push(a);
      shownSample = -1;
      needsRender = true;
    });
    events.addEventListener('sample', (e) => {
      const s = JSON.parse(e.data);
      const i = model.t.length;
      model.t.push(s.t);
      model.ee.push(...s.ee);
      for (const p of s.poses) {
        const b = model.byId.get(p[0]);
        if (!b) continue;
        b.frames.push(p[1], p[2], p[3], p[4], p[5], p[6], p[7]);
        b.last = i;
      }
      for (const key of ['action', 'column', 'primitive', 'grasped', 'contact_z', 'goal']) appendChange(model.tracks[key], i, s[key]);
      const action = model.actions.find((a) => a.index === s.action);
      if (action && s.rows) s.rows.forEach((r, j) => { if (action.rows[j]) appendChange(action.rows[j].observed, i, r); });
      for (const m of s.markers || []) model.markers.push(m);
      if (s.markers && s.markers.length) renderEvents();
      if (i === 0) { place(0, 0); frameCamera(); }
      if (wanted !== null && s.t >= wanted) { now = wanted; wanted = null; following = false; }
      else if (following && wanted === null) now = s.t;
      needsRender = true;
    });
    events.addEventListener('end', (e) => {
      const r = JSON.parse(e.data);
      Object.assign(data, {outcome: r.outcome, reason: r.reason, sim_time: r.sim_time});
      model.actions = r.actions;
      model.markers = r.markers;
      model.done = true;
      shownSample = -1;
      renderSummary();
      renderEvents();
      drawPath();
      events.close();
      needsRender = true;
    });
  }

  async function start() {
    renderSummary();
    if (data.live) {
      live();
    } else {
      for (const b of data.bodies) addBody(b, b.first, b.last);
      unpack(await inflate(data.packed));
      drawPath();
      place(0, 0);
      frameCamera();
      renderEvents();
    }
    fromHash();
    requestAnimationFrame(frame);
  }
  start().catch((e) => window.lamErrors.push(String(e && e.stack || e)));
})();
