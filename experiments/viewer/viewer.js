// walker replay viewer: draws one recording (experiments/RECORDING.md) embedded in this page.
// Everything is in this file and the page; nothing is fetched. The page's own API,
// window.viewer (seek, play, render, worldToScreen, ...), and the URL hash (#t=3.5&play=1&
// speed=2&joint=r_knee&follow=0&view=side) make it scriptable; window.viewerReady turns true
// after the first frame is drawn.
(function () {
  'use strict';

  const $ = (id) => document.getElementById(id);
  const timings = { script_ms: performance.now() };  // ms from navigation start

  function fail(message) {
    window.viewerError = String(message);
    const box = $('error');
    box.hidden = false;
    box.textContent = 'This replay cannot be shown:\n' + message;
    console.error('walker viewer: ' + message);
  }

  if (typeof THREE === 'undefined') {
    fail('three.js is missing from the page');
    return;
  }

  // --- The recording. ----------------------------------------------------------------------
  let rec;
  try {
    rec = JSON.parse($('walker-recording').textContent);
  } catch (e) {
    fail('the embedded recording is not valid JSON: ' + e.message);
    return;
  }
  timings.parsed_ms = performance.now();
  const F = rec.frames;
  const N = F.count;
  const geometry = rec.geometry;
  const B = geometry.bodies.length;
  const DOFS = geometry.dofs;

  // Fixed-point column -> Float64Array (null -> NaN).
  function column(name) {
    const c = F[name];
    const out = new Float64Array(c.data.length);
    for (let i = 0; i < c.data.length; ++i) out[i] = c.data[i] === null ? NaN : c.data[i] * c.scale;
    return { width: c.width, v: out, at: (frame, k) => out[frame * c.width + k] };
  }
  const col = {};
  for (const name of ['t_s', 'body_position_m', 'body_quaternion_wxyz', 'sole_force_N', 'cop_m', 'lateral_cop_N', 'com_m',
    'torso_position_m', 'tilt_rad', 'torso_yaw_rad', 'alpha_rad', 'theta_rad', 'angle_rad', 'beta_rad']) col[name] = column(name);
  timings.decoded_ms = performance.now();
  const T = col.t_s.v;
  const phase = F.support_phase.data;
  const touching = F.bodies_touching.data;
  const events = rec.events || [];
  const fallEvent = events.find((e) => e.kind === 'fell' || e.kind === 'diverged') || null;
  const landings = events.filter((e) => e.kind === 'landed');
  const t0 = T[0], t1 = T[N - 1];
  const footBody = [geometry.feet.left.body, geometry.feet.right.body];
  const deg = 180 / Math.PI;

  // --- Time: the current time and the frame pair around it. ---------------------------------
  const state = { t: t0, playing: false, speed: 1, follow: true, joint: 0, plotWhat: 'force', window: 0, dirty: true };

  function frameAt(t) {  // last frame with T[i] <= t
    let lo = 0, hi = N - 1;
    if (t <= T[0]) return 0;
    if (t >= T[N - 1]) return N - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (T[mid] <= t) lo = mid; else hi = mid;
    }
    return lo;
  }
  function blend(t) {
    const i = frameAt(t);
    if (i >= N - 1) return { i: N - 1, j: N - 1, a: 0 };
    const a = Math.min(1, Math.max(0, (t - T[i]) / (T[i + 1] - T[i])));
    return { i, j: i + 1, a };
  }
  function lerpAt(c, b, k) {
    const x = c.at(b.i, k), y = c.at(b.j, k);
    return b.a === 0 ? x : x + (y - x) * b.a;
  }

  // --- Scene. ------------------------------------------------------------------------------
  const canvas = $('scene');
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  } catch (e) {
    fail('WebGL is not available in this browser: ' + e.message);
    return;
  }
  timings.renderer_ms = performance.now();
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdfe6ec);
  scene.fog = new THREE.Fog(0xdfe6ec, 6, 16);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
  camera.up.set(0, 0, 1);

  // The simulation's world (ground z = 0, gravity tilted on a slope), turned so that gravity
  // points down on screen: a slope shows as a tilted ground.
  const world = new THREE.Group();
  const g = geometry.gravity_mps2;
  const gLen = Math.hypot(g[0], g[1], g[2]) || 1;
  const down = new THREE.Vector3(g[0] / gLen, g[1] / gLen, g[2] / gLen);
  world.quaternion.setFromUnitVectors(down, new THREE.Vector3(0, 0, -1));
  scene.add(world);
  world.updateMatrixWorld(true);

  scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8a80, 0.65));
  const sun = new THREE.DirectionalLight(0xffffff, 0.75);
  scene.add(sun, sun.target);

  // Ground and grids around the walked path.
  const tx = col.torso_position_m;
  let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
  for (let i = 0; i < N; ++i) {
    const x = tx.at(i, 0), y = tx.at(i, 1);
    if (!isFinite(x) || !isFinite(y)) continue;
    minX = Math.min(minX, x); maxX = Math.max(maxX, x); minY = Math.min(minY, y); maxY = Math.max(maxY, y);
  }
  if (!isFinite(minX)) minX = maxX = minY = maxY = 0;
  const cx = Math.round((minX + maxX) / 2), cy = Math.round((minY + maxY) / 2);
  const size = 2 * Math.ceil(Math.max(4, maxX - minX + 3, maxY - minY + 3) / 2);
  // Few shader programs and render states (Lambert surfaces, opaque lines with colours mixed
  // with the ground's by hand, no shadow map): in a software renderer compiling them is most of
  // the opening time. The grid shows the motion; the CoM's ground point shows the height.
  const groundColor = new THREE.Color(0xcfc9bb);
  const mix = (color, opacity) => new THREE.Color(color).lerp(groundColor, 1 - opacity);
  const ground = new THREE.Mesh(new THREE.PlaneBufferGeometry(size * 3, size * 3),
    new THREE.MeshLambertMaterial({ color: groundColor }));
  ground.position.set(cx, cy, 0);
  world.add(ground);
  function grid(step, color, opacity, z) {
    const n = Math.round(size / step), pts = [];
    for (let k = 0; k <= n; ++k) {
      const u = -size / 2 + k * step;
      pts.push(new THREE.Vector3(cx + u, cy - size / 2, z), new THREE.Vector3(cx + u, cy + size / 2, z));
      pts.push(new THREE.Vector3(cx - size / 2, cy + u, z), new THREE.Vector3(cx + size / 2, cy + u, z));
    }
    world.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(pts),
      new THREE.LineBasicMaterial({ color: mix(color, opacity) })));
  }
  grid(0.1, 0x9aa3ad, 0.35, 0.0004);
  grid(1.0, 0x59636e, 0.8, 0.0008);
  // The start line (x of the torso at t = 0) and the torso's path.
  {
    const x0 = tx.at(0, 0);
    const start = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(x0, cy - size / 2, 0.001), new THREE.Vector3(x0, cy + size / 2, 0.001)]);
    world.add(new THREE.Line(start, new THREE.LineBasicMaterial({ color: 0xb0413e })));
    const pts = [];
    for (let i = 0; i < N; ++i) if (isFinite(tx.at(i, 0))) pts.push(new THREE.Vector3(tx.at(i, 0), tx.at(i, 1), 0.0015));
    if (pts.length > 1) world.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: 0x6d7885 })));
  }

  // The robot: one group per body, its collision shapes at their offsets.
  const robot = new THREE.Group();
  world.add(robot);
  const bodies = [];
  const sideColor = { l: 0x7fa7d9, r: 0xe08f8a, c: 0xb9c0c8 };
  for (let b = 0; b < B; ++b) {
    const gb = geometry.bodies[b];
    const group = new THREE.Group();
    const side = gb.name.startsWith('l_') ? 'l' : gb.name.startsWith('r_') ? 'r' : 'c';
    const material = new THREE.MeshLambertMaterial({ color: sideColor[side] });
    const soleMaterial = new THREE.MeshLambertMaterial({ color: 0x5b4636 });
    const edges = new THREE.LineBasicMaterial({ color: new THREE.Color(0x39424d).lerp(new THREE.Color(sideColor[side]), 0.45) });
    for (const s of gb.shapes) {
      const geo = s.type === 'sphere' ? new THREE.SphereBufferGeometry(s.radius_m, 16, 12)
                                      : new THREE.BoxBufferGeometry(s.size_m[0], s.size_m[1], s.size_m[2]);
      const mesh = new THREE.Mesh(geo, s.role === 'sole' ? soleMaterial : material);
      mesh.position.set(s.offset_m[0], s.offset_m[1], s.offset_m[2]);
      const q = s.rotation_wxyz;
      mesh.quaternion.set(q[1], q[2], q[3], q[0]);
      group.add(mesh);
      if (s.type === 'box') {
        const e = new THREE.LineSegments(new THREE.EdgesGeometry(geo), edges);
        e.position.copy(mesh.position);
        e.quaternion.copy(mesh.quaternion);
        group.add(e);
      }
    }
    if (!gb.shapes.length) {  // a body with mass but no collision shape: its centre of mass
      const dot = new THREE.Mesh(new THREE.SphereBufferGeometry(0.012, 12, 8), new THREE.MeshLambertMaterial({ color: 0x59636e }));
      group.add(dot);
    }
    robot.add(group);
    bodies.push({ group, material, isFoot: footBody.includes(b), name: gb.name });
  }

  // Overlays: sole-force arrows, CoPs, the CoM and its ground projection, the support polygon.
  const overlays = new THREE.Group();
  world.add(overlays);
  const ARROW_M_PER_N = 0.004;
  // A flat colour without a shader program of its own: a black Lambert surface that glows.
  const flat = (color, extra) => new THREE.MeshLambertMaterial(Object.assign({ color: 0x000000, emissive: color }, extra || {}));
  const arrowMaterial = flat(0xf2a900, { depthTest: false });
  const arrowLine = new THREE.LineBasicMaterial({ color: 0xf2a900, depthTest: false });
  const cone = new THREE.ConeBufferGeometry(0.5, 1, 10);
  cone.rotateX(Math.PI / 2);  // along +z, base at z = -0.5
  cone.translate(0, 0, -0.5);  // tip at the origin
  const arrows = [];
  for (let k = 0; k < 8; ++k) {  // shaft and head, drawn through the foot
    const a = new THREE.Group();
    const shaft = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(0, 0, 1)]), arrowLine);
    const head = new THREE.Mesh(cone, arrowMaterial);
    shaft.renderOrder = head.renderOrder = 11;
    a.add(shaft, head);
    a.setLength = (len) => {
      const h = Math.min(0.02, 0.4 * len), w = Math.min(0.012, 0.3 * len);
      shaft.scale.set(1, 1, Math.max(1e-6, len - h));
      head.position.set(0, 0, len);
      head.scale.set(w, w, h);
    };
    a.visible = false;
    overlays.add(a);
    arrows.push(a);
  }
  function marker(color, radius) {
    const m = new THREE.Mesh(new THREE.SphereBufferGeometry(radius, 16, 10), flat(color, { depthTest: false }));
    m.renderOrder = 10;
    overlays.add(m);
    return m;
  }
  const copMarkers = [marker(0x1565c0, 0.009), marker(0xc62828, 0.009)];
  const comMarker = marker(0x111111, 0.011);
  const comShadow = new THREE.Mesh(new THREE.RingBufferGeometry(0.008, 0.016, 24), flat(0x111111, { depthTest: false, side: THREE.DoubleSide }));
  comShadow.renderOrder = 10;
  overlays.add(comShadow);
  const comLine = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]),
    new THREE.LineBasicMaterial({ color: 0x111111, depthTest: false }));
  comLine.renderOrder = 10;
  overlays.add(comLine);
  const polygon = new THREE.LineLoop(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x2e7d32, depthTest: false }));
  polygon.renderOrder = 9;
  polygon.geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * 8), 3));
  overlays.add(polygon);

  // Convex hull of 2D points (monotone chain), for the support polygon.
  function hull(points) {
    const p = points.slice().sort((a, b) => a[0] - b[0] || a[1] - b[1]);
    if (p.length < 3) return p;
    const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
    const lower = [], upper = [];
    for (const q of p) { while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) lower.pop(); lower.push(q); }
    for (let i = p.length - 1; i >= 0; --i) { const q = p[i]; while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) upper.pop(); upper.push(q); }
    return lower.slice(0, -1).concat(upper.slice(0, -1));
  }

  // --- Camera: follows the torso, orbits, pans and zooms. --------------------------------------
  const VIEWS = { '3/4': [35, 24, 1.4], side: [-90, 8, 1.6], front: [0, 8, 1.6], top: [-90, 85, 2.0] };
  const VIEW_ORDER = ['3/4', 'side', 'front', 'top'];
  const cam = { az: 35, el: 24, dist: 1.4, pan: new THREE.Vector3(), view: '3/4' };
  const target = new THREE.Vector3();
  const fixedTarget = new THREE.Vector3();
  function setView(name) {
    const v = VIEWS[name] || VIEWS['3/4'];
    cam.view = VIEWS[name] ? name : '3/4';
    [cam.az, cam.el, cam.dist] = v;
    cam.pan.set(0, 0, 0);
    state.dirty = true;
  }
  function placeCamera(torsoDisplay) {
    if (state.follow) target.copy(torsoDisplay).add(cam.pan);
    else target.copy(fixedTarget).add(cam.pan);
    const az = cam.az / deg, el = cam.el / deg;
    camera.position.set(target.x + cam.dist * Math.cos(el) * Math.cos(az), target.y + cam.dist * Math.cos(el) * Math.sin(az),
      target.z + cam.dist * Math.sin(el));
    camera.lookAt(target);
    camera.updateMatrixWorld(true);
    sun.position.set(target.x + 1.2, target.y - 0.9, target.z + 3);
    sun.target.position.copy(target);
    sun.target.updateMatrixWorld();
  }
  {
    let drag = null;
    canvas.addEventListener('contextmenu', (e) => e.preventDefault());
    canvas.addEventListener('pointerdown', (e) => {
      drag = { x: e.clientX, y: e.clientY, pan: e.button === 2 || e.shiftKey };
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener('pointermove', (e) => {
      if (!drag) return;
      const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
      drag.x = e.clientX; drag.y = e.clientY;
      if (drag.pan) {
        const right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
        const upv = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 1);
        const s = cam.dist * 0.0015;
        cam.pan.addScaledVector(right, -dx * s).addScaledVector(upv, dy * s);
      } else {
        cam.az -= dx * 0.4;
        cam.el = Math.min(89, Math.max(-5, cam.el + dy * 0.4));
      }
      state.dirty = true;
    });
    canvas.addEventListener('pointerup', () => { drag = null; });
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      cam.dist = Math.min(20, Math.max(0.2, cam.dist * Math.exp(e.deltaY * 0.001)));
      state.dirty = true;
    }, { passive: false });
    canvas.addEventListener('dblclick', () => setView(cam.view));
  }

  // --- Drawing one moment. -------------------------------------------------------------------
  const tmpV = new THREE.Vector3(), tmpQ = new THREE.Quaternion(), tmpQ2 = new THREE.Quaternion();
  function bodyPose(b, bl, pos, quat) {
    const P = col.body_position_m, Q = col.body_quaternion_wxyz;
    pos.set(lerpAt(P, bl, 3 * b), lerpAt(P, bl, 3 * b + 1), lerpAt(P, bl, 3 * b + 2));
    const qi = 4 * b;
    quat.set(Q.at(bl.i, qi + 1), Q.at(bl.i, qi + 2), Q.at(bl.i, qi + 3), Q.at(bl.i, qi));
    if (bl.a > 0) {
      tmpQ2.set(Q.at(bl.j, qi + 1), Q.at(bl.j, qi + 2), Q.at(bl.j, qi + 3), Q.at(bl.j, qi));
      quat.slerp(tmpQ2, bl.a);
    }
    quat.normalize();
  }
  const footPos = [new THREE.Vector3(), new THREE.Vector3()], footQuat = [new THREE.Quaternion(), new THREE.Quaternion()];
  const torsoDisplay = new THREE.Vector3();

  function drawScene() {
    const bl = blend(state.t);
    const nearest = bl.a < 0.5 ? bl.i : bl.j;
    const touchingNow = new Set(touching[nearest]);
    for (let b = 0; b < B; ++b) {
      const body = bodies[b];
      bodyPose(b, bl, body.group.position, body.group.quaternion);
      const ok = isFinite(body.group.position.x) && isFinite(body.group.quaternion.x);
      body.group.visible = ok && robot.visible;
      const hit = touchingNow.has(b) && !body.isFoot;
      body.material.emissive.setHex(hit ? 0xd01010 : 0x000000);
    }
    for (let side = 0; side < 2; ++side) bodyPose(footBody[side], bl, footPos[side], footQuat[side]);
    // Sole forces at the eight corners.
    const polyPts = [];
    for (let k = 0; k < 8; ++k) {
      const s = geometry.sole_sensors[k];
      const side = k < 4 ? 0 : 1;
      const c = tmpV.set(s.position_m[0], s.position_m[1], s.position_m[2]).applyQuaternion(footQuat[side]).add(footPos[side]);
      const f = lerpAt(col.sole_force_N, bl, k);
      const a = arrows[k];
      a.visible = f > 0.5;
      if (a.visible) {
        const len = f * ARROW_M_PER_N;
        a.position.copy(c);
        a.setLength(len);
      }
      const footForce = [0, 1, 2, 3].reduce((sum, q) => sum + col.sole_force_N.at(nearest, side * 4 + q), 0);
      if (footForce > 1) polyPts.push([c.x, c.y]);
    }
    // CoPs (hidden for a foot that carries nothing).
    for (let side = 0; side < 2; ++side) {
      const x = col.cop_m.at(nearest, 3 * side), y = col.cop_m.at(nearest, 3 * side + 1), z = col.cop_m.at(nearest, 3 * side + 2);
      copMarkers[side].visible = isFinite(x);
      if (isFinite(x)) copMarkers[side].position.set(x, y, z);
    }
    // CoM and its projection along gravity onto the ground.
    const com = new THREE.Vector3(lerpAt(col.com_m, bl, 0), lerpAt(col.com_m, bl, 1), lerpAt(col.com_m, bl, 2));
    comMarker.position.copy(com);
    const s = com.z / down.z;
    const proj = new THREE.Vector3(com.x - down.x * s, com.y - down.y * s, 0.002);
    comShadow.position.copy(proj);
    comLine.geometry.setFromPoints([com, proj]);
    const h = hull(polyPts);
    const attr = polygon.geometry.getAttribute('position');
    for (let k = 0; k < 8; ++k) {
      const p = h[Math.min(k, h.length - 1)] || [0, 0];
      attr.setXYZ(k, p[0], p[1], 0.0025);
    }
    attr.needsUpdate = true;
    polygon.geometry.setDrawRange(0, h.length);
    polygon.visible = h.length >= 2;
    // The camera follows the torso (its displayed position).
    torsoDisplay.set(lerpAt(tx, bl, 0), lerpAt(tx, bl, 1), lerpAt(tx, bl, 2)).applyMatrix4(world.matrixWorld);
    if (!isFinite(torsoDisplay.x)) torsoDisplay.set(0, 0, 0.25);
    placeCamera(torsoDisplay);
    renderer.render(scene, camera);
  }

  // --- The side panel: setup and result. ------------------------------------------------------
  const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' }[c]));
  const fmt = (v, digits = 3) => (v === null || v === undefined ? '–' : typeof v === 'number' ? (Number.isInteger(v) ? String(v) : v.toPrecision(digits)) : String(v));
  function rows(pairs) {
    return '<table>' + pairs.map(([k, v]) => '<tr><td>' + esc(k) + '</td><td>' + v + '</td></tr>').join('') + '</table>';
  }
  // The setup is the trial's whole setup (sim/trial_setup.hpp): condition, reflexes (switches),
  // variants, gains, readings, scales, controller, physics, each holding what is in effect.
  const section = (name) => ((rec.setup || {})[name]) || {};
  const pairs = (obj, digits) => Object.keys(obj).map((k) => [k, typeof obj[k] === 'number' ? fmt(obj[k], digits) : esc(String(obj[k]))]);
  function panel() {
    const r = rec.result || {}, c = section('condition'), ctx = rec.context || {};
    const refl = section('reflexes'), variants = section('variants'), readings = section('readings');
    const physics = section('physics'), controller = section('controller');
    const on = Object.keys(refl).filter((k) => refl[k] === true);
    let fall = '–';
    if (fallEvent) fall = esc(fallEvent.cause) + ' at ' + fmt(fallEvent.t_s, 4) + ' s' + (fallEvent.links && fallEvent.links.length ? ' (' + esc(fallEvent.links.join(', ')) + ')' : '');
    let html = '<h1>' + esc(ctx.title || 'walker trial') + '</h1>';
    html += '<h2>Result</h2>' + rows([
      ['status', '<span class="status-' + esc(r.status) + '">' + esc(r.status) + '</span>'],
      ['walk time', fmt(r.walk_time_s, 4) + ' s' + (r.status === 'walking' ? ' (whole trial)' : '')],
      ['fall', fall],
      ['distance', fmt(r.distance_m) + ' m (' + fmt(r.mean_speed_mps) + ' m/s), lateral ' + fmt(r.lateral_m) + ' m'],
      ['steps, heading', fmt(r.steps_taken) + ' landings, ' + fmt(r.heading_change_rad) + ' rad'],
      ['tilt RMS', 'roll ' + fmt(r.tilt_roll_rms_rad * deg) + '°, pitch ' + fmt(r.tilt_pitch_rms_rad * deg) + '°'],
      ['CoP variance, energy', fmt(r.cop_variance_N2) + ' N², ' + fmt(r.energy_J) + ' J']]);
    html += '<h2>Setup</h2>' + rows([
      ['condition', 'speed ×' + fmt(c.speed) + (c.backwards ? ' backwards' : '') + ', amplitude ×' + fmt(c.amplitude) +
        ', slope ' + fmt(c.slope_deg) + '°, g ' + fmt(c.gravity_mps2) + ' m/s²'],
      ['trial', fmt(c.duration_s) + ' s, start phase ' + fmt(c.start_phase_rad) + ' rad'],
      ['reflexes on', on.length ? esc(on.join(', ')) : 'none (open loop)'],
      ['variants', Object.keys(variants).length ? Object.keys(variants).map((k) => esc(k + ' ' + variants[k])).join(', ') : '–'],
      ['physics', esc((physics.physics || '') + (physics.dt_s ? ', step ' + fmt(physics.dt_s) + ' s' : '') +
        (controller.control_dt_s ? ', control ' + fmt(controller.control_dt_s) + ' s' : ''))]]);
    html += '<details><summary>gains (thesis units)</summary>' + rows(pairs(section('gains'), 4)) + '</details>';
    html += '<details><summary>readings, scales, controller, physics</summary>' +
      rows(pairs(readings).concat(pairs(section('scales'), 4), pairs(controller, 4), pairs(physics, 4))) + '</details>';
    html += '<details><summary>recording</summary>' + rows([
      ['frames', N + ' at ' + fmt(1 / F.record_dt_s) + ' Hz, t ' + fmt(t0) + '–' + fmt(t1, 4) + ' s'],
      ['made by', esc('walker ' + (ctx.version || '') + ' ' + (ctx.git_commit || '') + ' ' + (ctx.date_utc || ''))]]) + '</details>';
    $('panel').innerHTML = html;
  }

  // --- Plots, synchronised to the timeline. -------------------------------------------------
  const jointDefault = (() => {
    const r = section('reflexes');
    const name = r.hip ? 'r_hip2' : r.knee ? 'r_knee' : r.ankle ? 'r_ankle2' : r.sagittal ? 'r_ankle1' : r.torso ? 'torso' : 'r_hip2';
    return Math.max(0, DOFS.indexOf(name));
  })();
  state.joint = jointDefault;
  const x0 = tx.at(0, 0), y0 = tx.at(0, 1);
  const plots = [
    { title: 'Torso tilt', unit: '°', series: () => [
      { name: 'roll', color: '#1f77b4', y: (i) => col.tilt_rad.at(i, 0) * deg },
      { name: 'pitch', color: '#ff7f0e', y: (i) => col.tilt_rad.at(i, 1) * deg }] },
    { title: 'Walk distance', unit: 'm', series: () => [
      { name: 'forward x', color: '#2ca02c', y: (i) => tx.at(i, 0) - x0 },
      { name: 'lateral y', color: '#8c8c8c', dash: [4, 3], y: (i) => tx.at(i, 1) - y0 }] },
    { title: 'Joint', unit: '°', joint: true, series: () => [
      { name: 'α CPG', color: '#7f7f7f', dash: [4, 3], y: (i) => col.alpha_rad.at(i, state.joint) * deg },
      { name: 'θ desired', color: '#d62728', y: (i) => col.theta_rad.at(i, state.joint) * deg },
      { name: 'real', color: '#1f77b4', y: (i) => col.angle_rad.at(i, state.joint) * deg }] },
    { title: '', unit: '', choice: true, series: () => state.plotWhat === 'force' ? [
      { name: 'left foot', color: '#1565c0', y: (i) => [0, 1, 2, 3].reduce((s, k) => s + col.sole_force_N.at(i, k), 0) },
      { name: 'right foot', color: '#c62828', y: (i) => [4, 5, 6, 7].reduce((s, k) => s + col.sole_force_N.at(i, k), 0) }]
      : state.plotWhat === 'cop' ? [
      { name: 'c left', color: '#1565c0', y: (i) => col.lateral_cop_N.at(i, 0) },
      { name: 'c right', color: '#c62828', y: (i) => col.lateral_cop_N.at(i, 1) }]
      : [{ name: 'β ' + DOFS[state.joint], color: '#2ca02c', y: (i) => col.beta_rad.at(i, state.joint) * deg }] },
  ];
  const plotUnits = { force: 'N', cop: 'N', beta: '°' };
  function buildPlots() {
    const box = $('plots');
    box.innerHTML = '';
    plots.forEach((p, n) => {
      const div = document.createElement('div');
      div.className = 'plot';
      const head = document.createElement('div');
      head.className = 'plot-head';
      if (p.joint) {
        head.innerHTML = '<b>Joint</b><select title="joint (J)">' + DOFS.map((d, i) => '<option value="' + i + '">' + esc(d) + '</option>').join('') + '</select><span class="unit">[°] α, θ, real (thesis Fig. 13–29)</span>';
        const sel = head.querySelector('select');
        sel.value = String(state.joint);
        sel.addEventListener('change', () => { state.joint = Number(sel.value); redrawPlots(); });
        p.select = sel;
      } else if (p.choice) {
        head.innerHTML = '<select><option value="force">Foot force [N]</option><option value="cop">Lateral CoP, eq. 15 [N]</option><option value="beta">Reflex β of the joint [°]</option></select>';
        const sel = head.querySelector('select');
        sel.value = state.plotWhat;
        sel.addEventListener('change', () => { state.plotWhat = sel.value; redrawPlots(); });
      } else {
        head.innerHTML = '<b>' + esc(p.title) + '</b><span class="unit">[' + esc(p.unit) + ']</span>';
      }
      if (n === 0) {
        const w = document.createElement('select');
        w.className = 'window';
        w.title = 'time window of the plots';
        w.innerHTML = '<option value="0">whole trial</option><option value="10">10 s</option><option value="4">4 s</option>';
        w.value = String(state.window);
        w.addEventListener('change', () => { state.window = Number(w.value); redrawPlots(); });
        head.appendChild(w);
      }
      const cv = document.createElement('canvas');
      div.appendChild(head);
      div.appendChild(cv);
      box.appendChild(div);
      p.canvas = cv;
    });
  }
  function niceStep(range, n) {
    const raw = range / n, mag = Math.pow(10, Math.floor(Math.log10(raw || 1)));
    const r = raw / mag;
    return (r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10) * mag;
  }
  function drawPlot(p) {
    const cv = p.canvas, dpr = window.devicePixelRatio || 1;
    const w = Math.max(50, cv.clientWidth), h = Math.max(40, cv.clientHeight);
    if (cv.width !== Math.round(w * dpr) || cv.height !== Math.round(h * dpr)) { cv.width = Math.round(w * dpr); cv.height = Math.round(h * dpr); }
    const ctx = cv.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    const L = 44, R = 6, Tp = 4, Bt = 16;
    let ta = t0, tb = t1;
    if (state.window > 0 && t1 - t0 > state.window) {
      ta = Math.min(Math.max(t0, state.t - state.window / 2), t1 - state.window);
      tb = ta + state.window;
    }
    const ia = Math.max(0, frameAt(ta)), ib = Math.min(N - 1, frameAt(tb) + 1);
    const series = p.series();
    let lo = Infinity, hi = -Infinity;
    for (const s of series) for (let i = ia; i <= ib; ++i) { const v = s.y(i); if (isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); } }
    if (!isFinite(lo)) { lo = -1; hi = 1; }
    if (hi - lo < 1e-9) { lo -= 1; hi += 1; }
    const pad = 0.06 * (hi - lo); lo -= pad; hi += pad;
    const X = (t) => L + (t - ta) / (tb - ta || 1) * (w - L - R);
    const Y = (v) => Tp + (hi - v) / (hi - lo) * (h - Tp - Bt);
    ctx.font = '10px system-ui, sans-serif';
    ctx.strokeStyle = '#e3e7ec'; ctx.fillStyle = '#5b6677'; ctx.lineWidth = 1;
    const ys = niceStep(hi - lo, 4);
    ctx.textAlign = 'right'; ctx.textBaseline = 'middle';
    for (let k = Math.ceil(lo / ys); k * ys <= hi; ++k) {
      const v = k * ys;  // k x step: no 1e-17 for a zero
      ctx.beginPath(); ctx.moveTo(L, Y(v)); ctx.lineTo(w - R, Y(v)); ctx.stroke();
      ctx.fillText(+v.toPrecision(3), L - 4, Y(v));
    }
    const xs = niceStep(tb - ta, 6);
    ctx.textAlign = 'center'; ctx.textBaseline = 'top';
    for (let k = Math.ceil(ta / xs); k * xs <= tb + 1e-9; ++k) {
      const t = k * xs;
      ctx.beginPath(); ctx.moveTo(X(t), Tp); ctx.lineTo(X(t), h - Bt); ctx.stroke();
      ctx.fillText(+t.toPrecision(4) + (t + xs > tb ? ' s' : ''), X(t), h - Bt + 2);
    }
    ctx.save();
    ctx.beginPath(); ctx.rect(L, Tp, w - L - R, h - Tp - Bt); ctx.clip();
    const stride = Math.max(1, Math.floor((ib - ia) / (2 * (w - L - R))));
    for (const s of series) {
      ctx.strokeStyle = s.color; ctx.lineWidth = 1.3; ctx.setLineDash(s.dash || []);
      ctx.beginPath();
      let pen = false;
      for (let i = ia; i <= ib; i += (i + stride > ib && i < ib ? ib - i : stride)) {
        const v = s.y(i);
        if (!isFinite(v)) { pen = false; continue; }
        if (pen) ctx.lineTo(X(T[i]), Y(v)); else ctx.moveTo(X(T[i]), Y(v));
        pen = true;
      }
      ctx.stroke();
    }
    ctx.setLineDash([]);
    if (fallEvent) { ctx.strokeStyle = '#c62828'; ctx.lineWidth = 1.5; ctx.beginPath(); ctx.moveTo(X(fallEvent.t_s), Tp); ctx.lineTo(X(fallEvent.t_s), h - Bt); ctx.stroke(); }
    ctx.strokeStyle = '#111'; ctx.lineWidth = 1; ctx.beginPath(); ctx.moveTo(X(state.t), Tp); ctx.lineTo(X(state.t), h - Bt); ctx.stroke();
    ctx.restore();
    // Legend with the values at the cursor.
    const bl = blend(state.t);
    ctx.textAlign = 'left'; ctx.textBaseline = 'top';
    let lx = L + 4;
    for (const s of series) {
      const v = s.y(bl.i) + (s.y(bl.j) - s.y(bl.i)) * bl.a;
      const label = s.name + ' ' + (isFinite(v) ? v.toFixed(Math.abs(v) >= 100 ? 0 : 2) : '–');
      ctx.fillStyle = 'rgba(255,255,255,0.8)';
      const tw = ctx.measureText(label).width;
      ctx.fillRect(lx - 2, Tp + 1, tw + 4, 12);
      ctx.fillStyle = s.color;
      ctx.fillText(label, lx, Tp + 2);
      lx += tw + 10;
    }
  }
  function redrawPlots() { for (const p of plots) drawPlot(p); if (plots[2].select) plots[2].select.value = String(state.joint); }

  // --- Timeline: stance band, landings, the fall, the cursor. -----------------------------------
  const track = $('track');
  const phaseColor = { none: '#ffffff', left: '#7fa7d9', right: '#e08f8a', double: '#c3c9d1' };
  function drawTrack() {
    const dpr = window.devicePixelRatio || 1, w = Math.max(50, track.clientWidth), h = Math.max(20, track.clientHeight);
    if (track.width !== Math.round(w * dpr) || track.height !== Math.round(h * dpr)) { track.width = Math.round(w * dpr); track.height = Math.round(h * dpr); }
    const ctx = track.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, w, h);
    const X = (t) => 6 + (t - t0) / ((t1 - t0) || 1) * (w - 12);
    const y = 12, bh = 12;
    for (let i = 0; i < N; ++i) {
      ctx.fillStyle = phaseColor[phase[i]] || '#fff';
      const xa = X(T[i]), xb = i + 1 < N ? X(T[i + 1]) : X(t1) + 1;
      ctx.fillRect(xa, y, Math.max(1, xb - xa), bh);
    }
    ctx.strokeStyle = '#8a95a3'; ctx.strokeRect(6, y, w - 12, bh);
    ctx.fillStyle = '#39424d';
    for (const e of landings) ctx.fillRect(X(e.t_s) - 0.5, e.foot === 'left' ? y - 4 : y + bh, 1, 4);
    ctx.font = '10px system-ui, sans-serif'; ctx.textBaseline = 'top';
    if (fallEvent) {
      ctx.fillStyle = '#c62828'; ctx.fillRect(X(fallEvent.t_s) - 1.5, 2, 3, h - 4);
      ctx.textAlign = X(fallEvent.t_s) > w - 40 ? 'right' : 'left';
      ctx.fillText(fallEvent.kind === 'fell' ? 'fall' : 'diverged', X(fallEvent.t_s) + (ctx.textAlign === 'right' ? -4 : 4), y + bh + 2);
    }
    ctx.fillStyle = '#111';
    const cxp = X(state.t);
    ctx.beginPath(); ctx.moveTo(cxp - 5, 0); ctx.lineTo(cxp + 5, 0); ctx.lineTo(cxp, 8); ctx.fill();
    ctx.fillRect(cxp - 1, 6, 2, h - 8);
  }
  {
    let scrubbing = false;
    const seekFromEvent = (e) => {
      const r = track.getBoundingClientRect();
      const f = Math.min(1, Math.max(0, (e.clientX - r.left - 6) / Math.max(1, r.width - 12)));
      const t = t0 + f * (t1 - t0), i = frameAt(t);
      api.seek(i + 1 < N && T[i + 1] - t < t - T[i] ? T[i + 1] : T[i]);  // the nearest frame
    };
    track.addEventListener('pointerdown', (e) => { scrubbing = true; track.setPointerCapture(e.pointerId); state.playing = false; seekFromEvent(e); });
    track.addEventListener('pointermove', (e) => { if (scrubbing) seekFromEvent(e); });
    track.addEventListener('pointerup', () => { scrubbing = false; });
  }

  // --- Labels that follow the time. ------------------------------------------------------------
  const hud = $('hud'), banner = $('banner'), clock = $('clock'), playButton = $('b-play');
  const phaseText = { none: 'no support', left: 'left support', right: 'right support', double: 'double support' };
  function drawLabels() {
    const i = frameAt(state.t + 1e-9);
    hud.textContent = 't = ' + state.t.toFixed(2) + ' s · frame ' + (i + 1) + '/' + N + ' · ' + (phaseText[phase[i]] || phase[i]) +
      ' · ' + state.speed + '×' + (state.follow ? '' : ' · camera fixed');
    clock.textContent = state.t.toFixed(2) + ' / ' + t1.toFixed(2) + ' s';
    const fallen = fallEvent && state.t >= fallEvent.t_s - 1e-9;
    banner.hidden = !fallen;
    if (fallen) banner.textContent = (fallEvent.kind === 'fell' ? 'FELL' : 'DIVERGED') + ' at ' + fallEvent.t_s.toFixed(3) + ' s: ' +
      fallEvent.cause + (fallEvent.links && fallEvent.links.length ? ' (' + fallEvent.links.join(', ') + ')' : '');
    playButton.textContent = state.playing ? '❚❚' : '▶';
  }

  // --- Layout. ------------------------------------------------------------------------------
  function resize() {
    const w = Math.max(1, canvas.clientWidth), h = Math.max(1, canvas.clientHeight);
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    state.dirty = true;
  }
  function renderAll() {
    drawScene();
    redrawPlots();
    drawTrack();
    drawLabels();
    state.dirty = false;
  }

  // --- The page's API. ------------------------------------------------------------------------
  const SPEEDS = [0.25, 0.5, 1, 2, 4];
  const api = {
    format: rec.format, version: rec.version, duration: t1, start: t0, frameCount: N, times: Array.from(T),
    bodyNames: bodies.map((b) => b.name), fall: fallEvent,
    seek(t) { state.t = Math.min(t1, Math.max(t0, Number(t))); state.dirty = true; renderAll(); return state.t; },
    time() { return state.t; },
    frame() { return frameAt(state.t + 1e-9); },
    step(n) { const i = Math.min(N - 1, Math.max(0, frameAt(state.t + 1e-9) + n)); state.playing = false; return api.seek(T[i]); },
    play() { if (state.t >= t1) state.t = t0; state.playing = true; last = performance.now(); state.dirty = true; },
    pause() { state.playing = false; state.dirty = true; },
    isPlaying() { return state.playing; },
    setSpeed(x) { const s = SPEEDS.reduce((a, b) => (Math.abs(b - x) < Math.abs(a - x) ? b : a)); state.speed = s; $('speed').value = String(s); state.dirty = true; return s; },
    speed() { return state.speed; },
    setFollow(on) { state.follow = !!on; if (!on) fixedTarget.copy(target); state.dirty = true; },
    setView(v) { if (typeof v === 'string') setView(v); else { if ('azimuth_deg' in v) cam.az = v.azimuth_deg; if ('elevation_deg' in v) cam.el = v.elevation_deg; if ('distance_m' in v) cam.dist = v.distance_m; } state.dirty = true; },
    setJoint(name) { const i = DOFS.indexOf(name); if (i >= 0) { state.joint = i; state.dirty = true; } return i >= 0; },
    setRobotVisible(on) { robot.visible = !!on; state.dirty = true; },
    setOverlaysVisible(on) { overlays.visible = !!on; state.dirty = true; },
    render() { renderAll(); },
    // A point of the simulation's world (m) -> CSS pixels in the window, through this camera.
    worldToScreen(p) {
      const v = new THREE.Vector3(p[0], p[1], p[2]).applyMatrix4(world.matrixWorld).project(camera);
      const r = canvas.getBoundingClientRect();
      return [r.left + (v.x + 1) / 2 * r.width, r.top + (1 - v.y) / 2 * r.height, v.z];
    },
    // Clip = matrix x [x, y, z, 1] for a point of the simulation's world; column-major.
    viewProjection() {
      const m = new THREE.Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).multiply(world.matrixWorld);
      const r = canvas.getBoundingClientRect();
      return { matrix: Array.from(m.elements), canvas: { left: r.left, top: r.top, width: r.width, height: r.height } };
    },
    readyMs: null, timings,
  };
  window.viewer = api;

  // --- Controls. ------------------------------------------------------------------------------
  $('b-play').addEventListener('click', () => (state.playing ? api.pause() : api.play()));
  $('b-start').addEventListener('click', () => { api.pause(); api.seek(t0); });
  $('b-back').addEventListener('click', () => api.step(-1));
  $('b-fwd').addEventListener('click', () => api.step(1));
  $('b-fall').addEventListener('click', () => { api.pause(); api.seek(fallEvent ? fallEvent.t_s : t1); });
  $('speed').addEventListener('change', (e) => api.setSpeed(Number(e.target.value)));
  window.addEventListener('keydown', (e) => {
    if (e.target && (e.target.tagName === 'SELECT' || e.target.tagName === 'INPUT')) return;
    const k = e.key;
    const dt = e.shiftKey ? 1 : 0;
    if (k === ' ') { state.playing ? api.pause() : api.play(); }
    else if (k === 'ArrowLeft') { if (dt) { api.pause(); api.seek(state.t - 1); } else api.step(-1); }
    else if (k === 'ArrowRight') { if (dt) { api.pause(); api.seek(state.t + 1); } else api.step(1); }
    else if (k === 'Home') { api.pause(); api.seek(t0); }
    else if (k === 'End') { api.pause(); api.seek(t1); }
    else if (k === 'f' || k === 'F') { api.pause(); api.seek(fallEvent ? fallEvent.t_s : t1); }
    else if (k === '[') api.setSpeed(SPEEDS[Math.max(0, SPEEDS.indexOf(state.speed) - 1)]);
    else if (k === ']') api.setSpeed(SPEEDS[Math.min(SPEEDS.length - 1, SPEEDS.indexOf(state.speed) + 1)]);
    else if (k === 'c' || k === 'C') api.setFollow(!state.follow);
    else if (k === 'v' || k === 'V') setView(VIEW_ORDER[(VIEW_ORDER.indexOf(cam.view) + 1) % VIEW_ORDER.length]);
    else if (k === 'r' || k === 'R') setView(cam.view);
    else if (k === 'j') { state.joint = (state.joint + 1) % DOFS.length; state.dirty = true; }
    else if (k === 'J') { state.joint = (state.joint + DOFS.length - 1) % DOFS.length; state.dirty = true; }
    else if (k === 'h' || k === 'H' || k === '?') $('help').hidden = !$('help').hidden;
    else return;
    e.preventDefault();
  });

  // --- Start: the URL hash, then the animation loop. ------------------------------------------
  let last = performance.now();
  function loop(now) {
    if (state.playing) {
      const t = state.t + Math.max(0, now - last) / 1000 * state.speed;
      state.t = Math.min(t1, t);
      if (state.t >= t1) state.playing = false;
      state.dirty = true;
    }
    last = now;
    if (state.dirty) renderAll();
    requestAnimationFrame(loop);
  }
  try {
    timings.scene_ms = performance.now();
    panel();
    buildPlots();
    const hash = new URLSearchParams(location.hash.replace(/^#/, ''));
    if (hash.has('speed')) api.setSpeed(Number(hash.get('speed')));
    if (hash.has('joint')) api.setJoint(hash.get('joint'));
    if (hash.has('view')) setView(hash.get('view'));
    if (hash.get('follow') === '0') state.follow = false;
    resize();
    if (!state.follow) { fixedTarget.set(tx.at(0, 0), tx.at(0, 1), tx.at(0, 2)).applyMatrix4(world.matrixWorld); }
    const t = hash.has('t') ? Number(hash.get('t')) : t0;
    drawScene();
    timings.first_scene_ms = performance.now();
    redrawPlots();
    timings.plots_ms = performance.now();
    api.seek(isFinite(t) ? t : t0);
    if (!hash.has('t') || hash.get('play') === '1') api.play();
    new ResizeObserver(() => { resize(); }).observe($('stage'));
    window.addEventListener('resize', () => { state.dirty = true; });
    api.readyMs = timings.ready_ms = performance.now();
    window.viewerReady = true;
    document.documentElement.dataset.ready = '1';
    requestAnimationFrame(loop);
  } catch (e) {
    fail(e && e.stack ? e.stack : String(e));
  }
})();
