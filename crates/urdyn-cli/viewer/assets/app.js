// urdyn view: the page. Draws the robot with three.js (world z up, as in URDF), places every
// link where urdyn's forward kinematics put it (/api/dynamics), and shows urdyn's readouts.
// Nothing here computes dynamics: every number shown comes from the server.
import * as THREE from './vendor/three-bundle.js';

const $ = (id) => document.getElementById(id);
const state = { q: [], qd: [], frame: '', seq: 0, pending: false, again: false, dyn: null };
const page = { ready: false, warnings: [], meshesPending: 0, state: () => ({ q: state.q.slice(), qd: state.qd.slice() }) };
window.urdyn = page;

let scene, camera, renderer, controls, model;
const linkGroups = new Map();       // link name → THREE.Group placed in the world
const layers = { visual: [], collision: [], frames: [], axes: [] };
let comGroup, supportGroup, skeletonGroup, ellipsoid;

function fmt(x, digits = 12) {
  if (x === null || x === undefined) return '—';
  if (x === 0) return '0';
  return Number(x.toPrecision(digits)).toString();
}

// Everything the page loads is relative to its <base> (/t/TOKEN/), which carries the token:
// served('/api/model') is BASE + 'api/model'.
function served(path) {
  return new URL(path.replace(/^\//, ''), document.baseURI).href;
}

async function api(path, params = {}) {
  const url = new URL(served(path));
  for (const [k, v] of Object.entries(params)) url.searchParams.set(k, v);
  const r = await fetch(url, { credentials: 'same-origin' });
  const body = await r.json();
  if (!r.ok) throw new Error(body.error || r.statusText);
  return body;
}

function warn(text) {
  page.warnings.push(text);
  $('warnings-box').hidden = false;
  $('warning-count').textContent = page.warnings.length;
  const li = document.createElement('li');
  li.textContent = text;
  $('warnings').appendChild(li);
}

function setupThree() {
  THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
  const canvas = $('canvas');
  renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f5f7);
  camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
  camera.up.set(0, 0, 1);
  controls = new THREE.OrbitControls(camera, canvas);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, -3, 5);
  scene.add(sun);
  const grid = new THREE.GridHelper(4, 40, 0xb0b4bb, 0xd6d8dc);
  grid.rotation.x = Math.PI / 2;  // the ground z = 0
  scene.add(grid);
  const resize = () => {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
  };
  new ResizeObserver(resize).observe(canvas);
  resize();
  const loop = () => { controls.update(); renderer.render(scene, camera); requestAnimationFrame(loop); };
  loop();
}

function material(m, role) {
  if (role === 'collision') return new THREE.MeshStandardMaterial({ color: 0xe07020, transparent: true, opacity: 0.45 });
  const rgba = m && m.rgba ? m.rgba : [0.72, 0.74, 0.78, 1];
  const mat = new THREE.MeshStandardMaterial({ color: new THREE.Color(rgba[0], rgba[1], rgba[2]), metalness: 0.1, roughness: 0.6 });
  if (rgba[3] < 1) { mat.transparent = true; mat.opacity = rgba[3]; }
  if (m && m.texture) new THREE.TextureLoader().load(served(m.texture), (t) => { mat.map = t; mat.color.set(0xffffff); mat.needsUpdate = true; });
  return mat;
}

function primitive(g, mat) {
  let geo;
  if (g.type === 'box') geo = new THREE.BoxGeometry(...g.size);
  else if (g.type === 'sphere') geo = new THREE.SphereGeometry(g.radius, 32, 16);
  else if (g.type === 'cylinder' || g.type === 'capsule') {
    geo = g.type === 'cylinder' ? new THREE.CylinderGeometry(g.radius, g.radius, g.length, 32) : new THREE.CapsuleGeometry(g.radius, g.length, 8, 24);
    geo.rotateX(Math.PI / 2);  // three's are along y, URDF's along z
  } else return null;
  return new THREE.Mesh(geo, mat);
}

function loadMesh(g, mat) {
  return new Promise((resolve, reject) => {
    const fail = (e) => reject(new Error(`${g.filename}: ${e && e.message ? e.message : 'load failed'}`));
    const scaled = (obj) => { obj.scale.set(...g.scale); resolve(obj); };
    if (g.format === 'stl') {
      new THREE.STLLoader().load(served(g.url), (geo) => {
        geo.computeVertexNormals();
        const m = geo.hasColors ? new THREE.MeshStandardMaterial({ vertexColors: true }) : mat;
        scaled(new THREE.Mesh(geo, m));
      }, undefined, fail);
    } else if (g.format === 'obj') {
      new THREE.OBJLoader().load(served(g.url), (obj) => {
        obj.traverse((c) => { if (c.isMesh && (!c.material || !c.material.map)) c.material = mat; });
        scaled(obj);
      }, undefined, fail);
    } else if (g.format === 'dae') {
      new THREE.ColladaLoader().load(served(g.url), (dae) => {
        const s = dae.scene;
        // The loader turns Z_UP files to y up; URDF frames are z up: undo that, and turn
        // Y_UP files to z up instead.
        if (Math.abs(s.rotation.x + Math.PI / 2) < 1e-9) s.rotation.set(0, 0, 0);
        else s.rotation.set(Math.PI / 2, 0, 0);
        const holder = new THREE.Group();
        holder.add(s);
        scaled(holder);
      }, undefined, fail);
    } else fail(new Error('unsupported format'));
  });
}

function placeShape(obj, s) {
  obj.position.set(...s.xyz);
  obj.rotation.copy(new THREE.Euler(s.rpy[0], s.rpy[1], s.rpy[2], 'ZYX'));
  return obj;
}

async function buildRobot() {
  for (const name of model.links) {
    const g = new THREE.Group();
    g.matrixAutoUpdate = false;
    g.name = name;
    linkGroups.set(name, g);
    scene.add(g);
  }
  const byLink = (link, role) => model.shapes.filter((s) => s.link === link && s.role === role);
  const loads = [];
  for (const s of model.shapes) {
    const group = linkGroups.get(s.link);
    const mat = material(s.material, s.role);
    const add = (obj) => { placeShape(obj, s); obj.userData.role = s.role; group.add(obj); layers[s.role].push(obj); obj.visible = $(`show-${s.role}`).checked; };
    const fallback = (why) => {
      // A visual mesh that cannot be drawn: its link's collision shapes, else a box.
      if (why) warn(why);
      if (s.role !== 'visual') return;
      const prims = byLink(s.link, 'collision').map((c) => [c, primitive(c.geometry, material(null, 'visual'))]).filter(([, o]) => o);
      if (prims.length) for (const [c, o] of prims) { placeShape(o, c); group.add(o); layers.visual.push(o); }
      else add(new THREE.Mesh(new THREE.BoxGeometry(0.05, 0.05, 0.05), mat));
    };
    const g = s.geometry;
    if (g.type === 'mesh') {
      page.meshesPending++;
      loads.push(loadMesh(g, mat).then(add, (e) => fallback(`${s.role} mesh of link '${s.link}' failed to load: ${e.message}`))
        .finally(() => { page.meshesPending--; }));
    } else if (g.type === 'missing') fallback(null);
    else { const o = primitive(g, mat); if (o) add(o); }
  }
  await Promise.all(loads);
  // Link frames and joint axes, sized from the robot's extent.
  const box = new THREE.Box3();
  for (const g of linkGroups.values()) box.expandByObject(g);
  const size = box.isEmpty() ? 1 : Math.max(0.2, box.getSize(new THREE.Vector3()).length());
  for (const g of linkGroups.values()) {
    const a = new THREE.AxesHelper(0.06 * size); a.visible = false; g.add(a); layers.frames.push(a);
  }
  for (const j of model.joints) {
    if (!j.axis || !linkGroups.has(j.link)) continue;
    const arrow = new THREE.ArrowHelper(new THREE.Vector3(...j.axis).normalize(), new THREE.Vector3(), 0.12 * size, 0xaa00cc);
    arrow.visible = false; linkGroups.get(j.link).add(arrow); layers.axes.push(arrow);
  }
  page.size = size;
}

function frameCamera() {
  const box = new THREE.Box3();
  for (const g of linkGroups.values()) { g.updateMatrixWorld(true); box.expandByObject(g); }
  if (box.isEmpty()) box.set(new THREE.Vector3(-0.5, -0.5, 0), new THREE.Vector3(0.5, 0.5, 1));
  const c = box.getCenter(new THREE.Vector3());
  const r = Math.max(0.3, box.getSize(new THREE.Vector3()).length());
  camera.position.set(c.x + 0.7 * r, c.y - 0.85 * r, c.z + 0.45 * r);
  camera.near = r / 200; camera.far = r * 50; camera.updateProjectionMatrix();
  controls.target.copy(c);
  controls.update();
}

function buildControls() {
  const sliders = $('sliders');
  state.q = model.neutral.slice();
  state.qd = new Array(model.nv).fill(0);
  for (const j of model.joints) {
    if (j.floating) { floatingSliders(j, sliders); continue; }
    for (let k = 0; k < j.nq; k++) addSlider(sliders, j.labels[k], j.units[k], j.range[k], j.idx_q + k);
  }
  const vel = $('velocities');
  model.velocity_labels.forEach((label, k) => {
    const row = document.createElement('div'); row.className = 'slider';
    row.innerHTML = `<span title="${label}">${label}</span><span></span>`;
    const input = document.createElement('input'); input.type = 'number'; input.step = '0.1'; input.value = '0';
    input.dataset.index = k; input.className = 'qd-input';
    input.addEventListener('input', () => { const x = parseFloat(input.value); state.qd[k] = Number.isFinite(x) ? x : 0; request(); });
    row.appendChild(input); vel.appendChild(row);
  });
  $('reset-q').onclick = () => { state.q = model.neutral.slice(); syncSliders(); request(); };
  $('reset-qd').onclick = () => { state.qd.fill(0); document.querySelectorAll('.qd-input').forEach((i) => { i.value = '0'; }); request(); };
  const sel = $('frame-select');
  for (const f of [...new Set(model.frames)]) { const o = document.createElement('option'); o.value = o.textContent = f; sel.appendChild(o); }
  sel.value = state.frame = model.default_frame;
  sel.onchange = () => { state.frame = sel.value; request(); };
  for (const role of ['visual', 'collision', 'frames', 'axes']) $(`show-${role}`).onchange = (e) => layers[role].forEach((o) => { o.visible = e.target.checked; });
  $('show-com').onchange = (e) => { comGroup.visible = e.target.checked; };
  $('show-support').onchange = (e) => { supportGroup.visible = e.target.checked; };
  $('show-skeleton').onchange = (e) => { skeletonGroup.visible = e.target.checked; };
  $('show-ellipsoid').onchange = (e) => { ellipsoid.visible = e.target.checked; };
  $('ellipsoid-scale').oninput = () => render(state.dyn);
}

function addSlider(parent, label, unit, range, index, onInput) {
  const row = document.createElement('div'); row.className = 'slider';
  const name = document.createElement('span'); name.textContent = `${label} [${unit}]`; name.title = name.textContent;
  const slider = document.createElement('input'); slider.type = 'range';
  slider.min = range[0]; slider.max = range[1]; slider.step = (range[1] - range[0]) / 1000;
  const num = document.createElement('input'); num.type = 'number'; num.step = 'any';
  slider.className = 'q-slider'; slider.dataset.index = index; num.dataset.index = index;
  const set = (x) => { if (onInput) onInput(x); else { state.q[index] = x; } request(); };
  slider.addEventListener('input', () => { num.value = fmt(parseFloat(slider.value), 6); set(parseFloat(slider.value)); });
  num.addEventListener('change', () => { const x = parseFloat(num.value); if (Number.isFinite(x)) { slider.value = x; set(x); } });
  row.append(name, slider, num); parent.appendChild(row);
  row.sync = (x) => { slider.value = x; num.value = fmt(x, 6); };
  row.sync(onInput ? 0 : state.q[index]);
  (parent.rows = parent.rows || []).push({ row, index, onInput });
  return row;
}

// A free joint: position sliders and roll-pitch-yaw sliders, turned into its quaternion.
function floatingSliders(j, parent) {
  const base = j.idx_q, rpy = [0, 0, 0];
  const toQuat = () => {
    const qt = new THREE.Quaternion().setFromEuler(new THREE.Euler(rpy[0], rpy[1], rpy[2], 'ZYX'));
    state.q[base + 3] = qt.x; state.q[base + 4] = qt.y; state.q[base + 5] = qt.z; state.q[base + 6] = qt.w;
  };
  ['x', 'y', 'z'].forEach((a, k) => addSlider(parent, `${j.name}.${a}`, 'm', [-1, 1], base + k));
  ['roll', 'pitch', 'yaw'].forEach((a, k) => addSlider(parent, `${j.name}.${a}`, 'rad', [-Math.PI, Math.PI], -1, (x) => { rpy[k] = x; toQuat(); }));
  page.resetFloating = () => { rpy.fill(0); };
}

function syncSliders() {
  const rows = $('sliders').rows || [];
  if (page.resetFloating) page.resetFloating();
  for (const { row, index, onInput } of rows) row.sync(onInput ? 0 : state.q[index]);
}

// One /api/dynamics request at a time; the latest state wins.
async function request() {
  if (state.pending) { state.again = true; return; }
  state.pending = true;
  document.body.dataset.busy = '1';
  try {
    const q = state.q.slice(), qd = state.qd.slice();
    const dyn = await api('/api/dynamics', { q: q.join(','), qd: qd.join(','), frame: state.frame });
    state.dyn = dyn;
    render(dyn);
    state.seq++;
    document.body.dataset.seq = state.seq;
    $('status').textContent = `q = [${q.map((x) => fmt(x, 4)).join(', ')}]`;
  } catch (e) {
    $('status').innerHTML = `<span class="error">${e.message}</span>`;
  } finally {
    state.pending = false;
    delete document.body.dataset.busy;
    if (state.again) { state.again = false; request(); }
  }
}

function matrix4(p, R) {
  return new THREE.Matrix4().set(R[0][0], R[0][1], R[0][2], p[0], R[1][0], R[1][1], R[1][2], p[1], R[2][0], R[2][1], R[2][2], p[2], 0, 0, 0, 1);
}

function render(dyn) {
  if (!dyn) return;
  for (const [name, g] of linkGroups) {
    const x = dyn.links[name];
    if (x) { g.matrix.copy(matrix4(x.p, x.R)); g.matrixWorldNeedsUpdate = true; }
  }
  $('kinetic-energy').textContent = fmt(dyn.kinetic_energy);
  $('potential-energy').textContent = fmt(dyn.potential_energy);
  $('total-energy').textContent = fmt(dyn.total_energy);
  $('com').textContent = dyn.com ? `[${dyn.com.map((x) => fmt(x, 6)).join(', ')}] m` : '—';
  const tau = $('tau-g');
  tau.innerHTML = '';
  dyn.tau_g.forEach((x, k) => {
    const tr = tau.insertRow(); const th = document.createElement('th'); th.textContent = model.velocity_labels[k]; tr.appendChild(th);
    const td = tr.insertCell(); td.className = 'value'; td.textContent = fmt(x); td.dataset.index = k;
  });
  heatMap(dyn.M);
  renderFrame(dyn.frame);
  renderComs(dyn);
  renderSupport(dyn.support_polygon);
  renderSkeleton(dyn.skeleton);
}

function renderSkeleton(segments) {
  skeletonGroup.clear();
  const pts = segments.flatMap(([a, b]) => [new THREE.Vector3(...a), new THREE.Vector3(...b)]);
  if (pts.length) skeletonGroup.add(new THREE.LineSegments(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: 0x333333 })));
  const r = 0.02 * (page.size || 1);
  for (const p of pts) { const s = new THREE.Mesh(new THREE.SphereGeometry(r, 8, 6), new THREE.MeshBasicMaterial({ color: 0x333333 })); s.position.copy(p); skeletonGroup.add(s); }
}

function heatMap(M) {
  const n = M.length, box = $('mass-matrix');
  let max = 0; for (const r of M) for (const x of r) max = Math.max(max, Math.abs(x));
  const grid = document.createElement('div'); grid.className = 'heat';
  grid.style.gridTemplateColumns = `repeat(${n}, minmax(6px, ${n > 20 ? 12 : 22}px))`;
  M.forEach((r, i) => r.forEach((x, j) => {
    const c = document.createElement('div');
    const t = max > 0 ? x / max : 0;
    // Diverging: blue (negative) – white – red (positive).
    const [R, G, B] = t >= 0 ? [255, 255 * (1 - t), 255 * (1 - t)] : [255 * (1 + t), 255 * (1 + t), 255];
    c.style.background = `rgb(${R | 0},${G | 0},${B | 0})`;
    c.title = `M[${model.velocity_labels[i]}, ${model.velocity_labels[j]}] = ${fmt(x)}`;
    grid.appendChild(c);
  }));
  box.replaceChildren(grid);
  $('m-scale').textContent = `colour scale ±${fmt(max, 4)} (red positive, blue negative; hover a cell for its value)`;
}

function renderFrame(f) {
  if (!f) return;
  const p = f.pose.p;
  $('frame-pose').textContent = `position [${p.map((x) => fmt(x, 6)).join(', ')}] m`;
  $('manipulability').textContent = fmt(f.manipulability, 6);
  const t = document.createElement('table'); t.className = 'matrix';
  const rowNames = ['vx', 'vy', 'vz', 'ωx', 'ωy', 'ωz'];
  f.jacobian.forEach((r, i) => { const tr = t.insertRow(); const th = document.createElement('th'); th.textContent = rowNames[i]; tr.appendChild(th); r.forEach((x) => { tr.insertCell().textContent = fmt(x, 3); }); });
  $('jacobian').replaceChildren(t);
  const k = parseFloat($('ellipsoid-scale').value) || 0;
  const ax = f.ellipsoid.axes, r = f.ellipsoid.radii;
  const m = new THREE.Matrix4().set(
    ax[0][0] * r[0] * k, ax[0][1] * r[1] * k, ax[0][2] * r[2] * k, p[0],
    ax[1][0] * r[0] * k, ax[1][1] * r[1] * k, ax[1][2] * r[2] * k, p[1],
    ax[2][0] * r[0] * k, ax[2][1] * r[1] * k, ax[2][2] * r[2] * k, p[2], 0, 0, 0, 1);
  ellipsoid.matrix.copy(m); ellipsoid.matrixWorldNeedsUpdate = true;
}

function renderComs(dyn) {
  comGroup.clear();
  const maxMass = Math.max(1e-12, ...dyn.bodies.map((b) => b.mass));
  const r0 = 0.035 * (page.size || 1);
  for (const b of dyn.bodies) {
    if (!b.com || b.mass <= 0) continue;
    const s = new THREE.Mesh(new THREE.SphereGeometry(r0 * Math.cbrt(b.mass / maxMass), 16, 12), new THREE.MeshStandardMaterial({ color: 0x1f6feb, depthTest: false, transparent: true, opacity: 0.8 }));
    s.position.set(...b.com); s.renderOrder = 2; comGroup.add(s);
  }
  if (dyn.com) {
    const s = new THREE.Mesh(new THREE.SphereGeometry(r0 * 1.4, 20, 14), new THREE.MeshStandardMaterial({ color: 0xd62728, depthTest: false, transparent: true, opacity: 0.9 }));
    s.position.set(...dyn.com); s.renderOrder = 3; comGroup.add(s);
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(...dyn.com), new THREE.Vector3(dyn.com[0], dyn.com[1], 0)]), new THREE.LineDashedMaterial({ color: 0xd62728, dashSize: 0.02, gapSize: 0.02 }));
    line.computeLineDistances(); comGroup.add(line);
  }
}

function renderSupport(poly) {
  supportGroup.clear();
  if (!poly || poly.length === 0) return;
  const pts = poly.map((p) => new THREE.Vector3(...p));
  supportGroup.add(new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: 0x2ca02c })));
  if (pts.length >= 3) {
    const idx = []; for (let k = 1; k + 1 < pts.length; k++) idx.push(0, k, k + 1);
    const g = new THREE.BufferGeometry().setFromPoints(pts); g.setIndex(idx);
    supportGroup.add(new THREE.Mesh(g, new THREE.MeshBasicMaterial({ color: 0x2ca02c, transparent: true, opacity: 0.25, side: THREE.DoubleSide })));
  }
}

function planar(p) {
  if (!p) return;
  const n = new THREE.Vector3(...p.normal);
  const plane = new THREE.Mesh(new THREE.PlaneGeometry(3, 3), new THREE.MeshBasicMaterial({ color: 0x6a9fd8, transparent: true, opacity: 0.12, side: THREE.DoubleSide, depthWrite: false }));
  plane.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), n);
  plane.position.set(...p.origin);
  scene.add(plane);
  $('planar-box').hidden = false;
  const el = $('equations');
  if (p.latex && window.katex) {
    try { window.katex.render(p.latex, el, { displayMode: true, throwOnError: true }); el.dataset.rendered = '1'; }
    catch (e) { el.textContent = `KaTeX: ${e.message}`; el.className = 'error'; }
  } else el.textContent = p.latex_note || '';
}

// Simulation: a passive RK4 run on the server, or a CSV of `urdyn simulate`.
const sim = { t: [], q: [], e: null, playing: false };
function loadTrajectory(t, q, energies, label) {
  Object.assign(sim, { t, q, e: energies });
  const slider = $('sim-time');
  slider.max = t.length - 1; slider.value = 0; slider.disabled = $('sim-play').disabled = t.length === 0;
  $('sim-status').textContent = `${label}: ${t.length} samples, ${fmt(t[t.length - 1] || 0, 4)} s`;
  plotEnergy(0);
  showSample(0);
}
function showSample(k) {
  if (!sim.q[k]) return;
  state.q = sim.q[k].slice();
  $('sim-t').textContent = `t = ${fmt(sim.t[k], 4)} s`;
  syncSliders();
  plotEnergy(k);
  request();
}
function plotEnergy(k) {
  const c = $('energy-plot'), g = c.getContext('2d');
  g.clearRect(0, 0, c.width, c.height);
  if (!sim.e || sim.t.length < 2) return;
  const series = [['kinetic', '#1f77b4'], ['potential', '#2ca02c'], ['total', '#d62728']];
  let lo = Infinity, hi = -Infinity;
  for (const [s] of series) for (const x of sim.e[s]) { lo = Math.min(lo, x); hi = Math.max(hi, x); }
  if (hi - lo < 1e-12) { hi += 1; lo -= 1; }
  const X = (i) => 30 + (c.width - 36) * (sim.t[i] - sim.t[0]) / (sim.t[sim.t.length - 1] - sim.t[0]);
  const Y = (x) => c.height - 14 - (c.height - 22) * (x - lo) / (hi - lo);
  g.font = '10px sans-serif'; g.fillStyle = '#555';
  g.fillText(`${fmt(hi, 4)} J`, 2, 10); g.fillText(`${fmt(lo, 4)} J`, 2, c.height - 2);
  series.forEach(([s, color], n) => {
    g.strokeStyle = color; g.beginPath();
    sim.e[s].forEach((x, i) => (i ? g.lineTo(X(i), Y(x)) : g.moveTo(X(i), Y(x))));
    g.stroke(); g.fillStyle = color; g.fillText(s, c.width - 150 + 50 * n, c.height - 2);
  });
  g.strokeStyle = '#888'; g.beginPath(); g.moveTo(X(k), 0); g.lineTo(X(k), c.height - 12); g.stroke();
}
function parseCsv(text) {
  const lines = text.split(/\r?\n/).filter((l) => l.trim());
  const head = lines[0].split(',').map((h) => h.trim());
  const qCols = head.map((h, i) => [h, i]).filter(([h]) => h.startsWith('q_')).map(([, i]) => i);
  const col = (name) => head.findIndex((h) => h.startsWith(name));
  if (head[0].split(' ')[0] !== 't' || qCols.length !== model.nq) throw new Error(`not an urdyn simulate CSV of this robot (needs t and ${model.nq} q_ columns, found ${qCols.length})`);
  const [ik, ip, it] = [col('kinetic'), col('potential'), col('total')];
  const t = [], q = [], e = { kinetic: [], potential: [], total: [] };
  for (const line of lines.slice(1)) {
    const v = line.split(',').map(Number);
    if (v.some((x) => !Number.isFinite(x))) throw new Error(`a row that is not numbers: ${line.slice(0, 60)}`);
    t.push(v[0]); q.push(qCols.map((i) => v[i]));
    if (ik >= 0) { e.kinetic.push(v[ik]); e.potential.push(v[ip]); e.total.push(v[it]); }
  }
  return { t, q, e: ik >= 0 ? e : null };
}
function setupSimulation() {
  $('sim-run').onclick = async () => {
    $('sim-status').textContent = 'running…';
    try {
      const r = await api('/api/simulate', { q: state.q.join(','), qd: state.qd.join(','), duration: $('sim-duration').value, dt: $('sim-dt').value });
      loadTrajectory(r.t, r.q, { kinetic: r.kinetic, potential: r.potential, total: r.total }, `passive RK4, dt ${r.dt} s`);
    } catch (e) { $('sim-status').innerHTML = `<span class="error">${e.message}</span>`; }
  };
  $('sim-csv').onchange = async (ev) => {
    const f = ev.target.files[0]; if (!f) return;
    try { const r = parseCsv(await f.text()); loadTrajectory(r.t, r.q, r.e, f.name); }
    catch (e) { $('sim-status').innerHTML = `<span class="error">${e.message}</span>`; }
  };
  $('sim-time').oninput = () => showSample(parseInt($('sim-time').value, 10));
  $('sim-play').onclick = () => {
    sim.playing = !sim.playing; $('sim-play').textContent = sim.playing ? 'pause' : 'play';
    const t0 = performance.now(), k0 = parseInt($('sim-time').value, 10), s0 = sim.t[k0];
    const tick = () => {
      if (!sim.playing) return;
      const now = s0 + (performance.now() - t0) / 1000;
      let k = k0; while (k + 1 < sim.t.length && sim.t[k + 1] <= now) k++;
      if (k !== parseInt($('sim-time').value, 10)) { $('sim-time').value = k; if (!state.pending) showSample(k); }
      if (k + 1 >= sim.t.length) { sim.playing = false; $('sim-play').textContent = 'play'; return; }
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  };
}

async function main() {
  setupThree();
  model = await api('/api/model');
  document.title = `urdyn view: ${model.robot}`;
  $('robot-name').textContent = model.robot;
  $('robot-info').textContent = `${model.urdf}: nq = ${model.nq}, nv = ${model.nv}, ${model.links.length} links${model.floating_base ? ', floating base' : ''}`;
  $('total-mass').textContent = fmt(model.total_mass, 6);
  $('legend').innerHTML = '<span style="background:#1f6feb"></span>body COM (size ∝ ∛mass)<span style="background:#d62728"></span>robot COM<span style="background:#2ca02c"></span>support';
  for (const w of model.warnings) warn(w);
  comGroup = new THREE.Group(); supportGroup = new THREE.Group(); skeletonGroup = new THREE.Group();
  // Without visual shapes the skeleton is what there is to see.
  const anyVisual = model.shapes.some((s) => s.role === 'visual');
  $('show-skeleton').checked = !anyVisual; skeletonGroup.visible = !anyVisual;
  ellipsoid = new THREE.Mesh(new THREE.SphereGeometry(1, 32, 16), new THREE.MeshStandardMaterial({ color: 0xff9900, transparent: true, opacity: 0.3, depthWrite: false }));
  ellipsoid.matrixAutoUpdate = false;
  scene.add(comGroup, supportGroup, skeletonGroup, ellipsoid);
  buildControls();
  setupSimulation();
  await request();
  await buildRobot();
  render(state.dyn);
  frameCamera();
  planar(model.planar);
  // Ready once every mesh has been tried and a frame with the robot has been drawn.
  requestAnimationFrame(() => requestAnimationFrame(() => { page.ready = true; document.body.dataset.ready = '1'; }));
}

main().catch((e) => { $('status').innerHTML = `<span class="error">${e.message}</span>`; warn(`viewer: ${e.message}`); });
