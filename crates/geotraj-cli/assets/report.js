// The geotraj report page: a three.js view of the arm, uPlot charts sharing its time cursor,
// and the summary. The data object is the JSON element `geotraj-data`, written by the CLI
// (crates/geotraj-cli/src/report/data.rs): for each method, world frames of the chain at
// evenly spread samples (`frames`) and chart series (`charts`).
//
// `window.geotraj` exposes the state for tests: `ready`, `duration`, `frames`, `setTime(t)`,
// `time()`, `setMethod(i)`, `method()`, `toolPositionDrawn()` (the drawn tool frame's world
// position, read from the scene graph), `toolPositionData(i)` (frame i's FK position) and
// `frameTime(i)`; for a robot with visuals, `visualPointsDrawn()` (each visual mesh's surface
// point, taken from its geometry's bounding box, in world coordinates from the scene graph) and
// `visualPointsData(end)` (the same points computed by FK in the CLI, at the first frame for
// end = 0 and the last for end = 1), and `showVisuals(on)`.
(function () {
  'use strict';
  const data = JSON.parse(document.getElementById('geotraj-data').textContent);
  const api = { ready: false, duration: data.duration, frames: 0, errors: [] };
  window.geotraj = api;

  const $ = (id) => document.getElementById(id);
  const fmt = (x, digits) => (x === null || x === undefined ? '-' : Number(x).toFixed(digits));
  const methods = data.methods;
  const drawable = methods.map((m, i) => i).filter((i) => m(i).frames.length > 0);
  function m(i) { return methods[i]; }
  let current = drawable.length > 0 ? drawable[0] : -1;
  let time = 0;

  // ---------- Page text: title, facts, summary, joint table, legend ----------
  $('title').textContent = data.title;
  const visuals = data.robot.visuals || [];
  const undrawn = data.robot.undrawn_visuals || 0;
  function visualsFact() {
    if (visuals.length === 0 && undrawn === 0) return null;
    const drawn = visuals.length + ' drawn (boxes, cylinders, spheres)';
    return undrawn > 0 ? drawn + '; ' + undrawn + ' mesh visuals not drawn' : drawn;
  }
  const facts = [
    ['robot', data.robot.name + ' (' + data.robot.joints.length + ' joints; ' + data.robot.source + ')'],
    ['metric', data.metric],
    ['limits', data.limits],
    ['duration', fmt(data.duration, 3) + ' s'],
    ['visuals', visualsFact()],
    ['methods', methods.map((x) => x.name).join(', ')],
  ];
  for (const [k, v] of facts) {
    if (v === null) continue;
    const span = document.createElement('span');
    const b = document.createElement('b');
    b.textContent = k + ': ';
    span.append(b, document.createTextNode(v));
    $('facts').append(span);
  }
  $('summary').textContent = data.summary;
  {
    const table = $('joints');
    const head = table.insertRow();
    for (const h of ['joint', 'kind', 'lower', 'upper', 'velocity', 'effort']) {
      const th = document.createElement('th');
      th.textContent = h;
      head.append(th);
    }
    for (const j of data.robot.joints) {
      const row = table.insertRow();
      const u = j.revolute ? ['rad', 'rad/s', 'N m'] : ['m', 'm/s', 'N'];
      const cells = [
        j.name,
        j.revolute ? 'revolute' : 'prismatic',
        j.lower === null ? 'none' : fmt(j.lower, 4) + ' ' + u[0],
        j.upper === null ? 'none' : fmt(j.upper, 4) + ' ' + u[0],
        j.velocity === null ? 'none' : fmt(j.velocity, 3) + ' ' + u[1],
        j.effort === null ? 'none' : fmt(j.effort, 1) + ' ' + u[2],
      ];
      for (const c of cells) row.insertCell().textContent = c;
    }
  }
  const failed = methods.filter((x) => x.error !== null);
  $('errors').textContent = failed.map((x) => x.name + ' failed: ' + x.error).join('; ');

  function legendItem(colour, text, extraClass) {
    const item = document.createElement('span');
    item.className = 'item';
    const sw = document.createElement('span');
    sw.className = 'swatch' + (extraClass ? ' ' + extraClass : '');
    if (colour) sw.style.background = colour;
    item.append(sw, document.createTextNode(text));
    $('legend').append(item);
    return item;
  }
  for (const x of methods) {
    const item = legendItem(x.colour, x.name + ' tool path' + (x.error !== null ? ' (failed)' : ''));
    if (x.error !== null) item.classList.add('failed');
  }
  legendItem(null, 'straight line between the end positions', 'dashed');
  legendItem('#e8a33d', 'joint axes');
  legendItem('linear-gradient(90deg, #e33 0 33%, #3b3 33% 66%, #36e 66%)', 'tool frame x, y, z');
  if (visuals.length > 0) legendItem('#b8c2d6', 'URDF visuals (' + visuals.length + ' boxes, cylinders, spheres)');
  if (undrawn > 0) legendItem(null, undrawn + ' mesh visual' + (undrawn === 1 ? ' is' : 's are') + ' not drawn', 'note');

  for (const i of drawable) {
    const opt = document.createElement('option');
    opt.value = String(i);
    opt.textContent = m(i).name;
    $('method').append(opt);
  }

  // ---------- Interpolation of a method's frames at time t ----------
  /** Index k and weight w with t between frames k and k + 1 (w = 0 exactly at a frame). */
  function locate(frames, t) {
    const last = frames.length - 1;
    if (t <= frames[0].t) return [0, 0];
    if (t >= frames[last].t) return [last, 0];
    let lo = 0;
    let hi = last;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (frames[mid].t <= t) lo = mid; else hi = mid;
    }
    const w = (t - frames[lo].t) / (frames[hi].t - frames[lo].t);
    return [lo, w];
  }
  const lerp3 = (a, b, w) => (w === 0 ? a.slice() : [a[0] + (b[0] - a[0]) * w, a[1] + (b[1] - a[1]) * w, a[2] + (b[2] - a[2]) * w]);

  // ---------- The 3D view ----------
  const view = $('view');
  let renderer = null;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    const msg = document.createElement('div');
    msg.className = 'message';
    msg.textContent = 'This browser cannot draw WebGL, so the 3D view is off: ' + e.message;
    view.append(msg);
  }

  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  const camera = new THREE.PerspectiveCamera(45, 1, 0.001, 100);
  camera.up.set(0, 0, 1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(2, -3, 4);
  scene.add(sun);

  // Extent of everything drawn: every frame's points of every method.
  const box = new THREE.Box3();
  for (const i of drawable) {
    for (const f of m(i).frames) for (const p of f.points) box.expandByPoint(new THREE.Vector3(p[0], p[1], p[2]));
  }
  for (const v of visuals) for (const c of v.check) if (c) for (const p of c) box.expandByPoint(new THREE.Vector3(p[0], p[1], p[2]));
  if (box.isEmpty()) box.set(new THREE.Vector3(-0.5, -0.5, 0), new THREE.Vector3(0.5, 0.5, 1));
  const centre = box.getCenter(new THREE.Vector3());
  const size = Math.max(box.getSize(new THREE.Vector3()).length(), 0.1);
  const radius = size * 0.02;

  {
    const grid = new THREE.GridHelper(Math.ceil(size * 2 * 10) / 10, 20, 0xbbbbbb, 0xe0e0e0);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(centre.x, centre.y, Math.min(box.min.z, 0));
    scene.add(grid);
  }

  const linkMaterial = new THREE.MeshStandardMaterial({ color: 0x8a94a6, metalness: 0.2, roughness: 0.6 });
  const jointMaterial = new THREE.MeshStandardMaterial({ color: 0x4a5568, metalness: 0.2, roughness: 0.5 });
  const axisMaterial = new THREE.MeshStandardMaterial({ color: 0xe8a33d, metalness: 0.1, roughness: 0.5 });
  const unitCylinder = new THREE.CylinderGeometry(1, 1, 1, 20);
  const unitSphere = new THREE.SphereGeometry(1, 20, 14);
  const yAxis = new THREE.Vector3(0, 1, 0);

  /** A cylinder of radius r from a to b (hidden when a = b). */
  function placeCylinder(mesh, a, b, r) {
    const d = new THREE.Vector3(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
    const len = d.length();
    mesh.visible = len > 1e-9;
    if (!mesh.visible) return;
    mesh.position.set((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2);
    mesh.quaternion.setFromUnitVectors(yAxis, d.divideScalar(len));
    mesh.scale.set(r, len, r);
  }

  // The arm: links as capsules (a cylinder per segment between consecutive chain points and a
  // sphere at each point), a short cylinder along each joint axis, and the tool frame.
  const arm = new THREE.Group();
  scene.add(arm);
  const pointCount = drawable.length > 0 ? m(drawable[0]).frames[0].points.length : 0;
  const dof = data.robot.joints.length;
  const links = [];
  const spheres = [];
  for (let k = 0; k + 1 < pointCount; k++) {
    const mesh = new THREE.Mesh(unitCylinder, linkMaterial);
    arm.add(mesh);
    links.push(mesh);
  }
  for (let k = 0; k < pointCount; k++) {
    const s = new THREE.Mesh(unitSphere, k === 0 || k === pointCount - 1 ? jointMaterial : linkMaterial);
    s.scale.setScalar(radius);
    arm.add(s);
    spheres.push(s);
  }
  const axes = [];
  for (let j = 0; j < dof; j++) {
    const can = new THREE.Mesh(unitCylinder, axisMaterial);
    arm.add(can);
    axes.push(can);
  }
  const base = new THREE.Mesh(new THREE.CylinderGeometry(radius * 4, radius * 4, radius, 32), jointMaterial);
  base.rotation.x = Math.PI / 2;
  arm.add(base);

  // URDF visuals: a group per link, posed at each frame from `frame.links`, holding that link's
  // shapes at their origins. A URDF cylinder's axis is its z; three.js builds cylinders about y.
  const linkGroups = [];
  const visualMeshes = [];
  if (visuals.length > 0) {
    for (let k = 0; k <= dof; k++) {
      const g = new THREE.Group();
      scene.add(g);
      linkGroups.push(g);
    }
    for (const v of visuals) {
      let geometry;
      if (v.shape === 'box') geometry = new THREE.BoxGeometry(v.size[0], v.size[1], v.size[2]);
      else if (v.shape === 'cylinder') geometry = new THREE.CylinderGeometry(v.size[0], v.size[1], v.size[2], 32).rotateX(Math.PI / 2);
      else geometry = new THREE.SphereGeometry(v.size[0], 32, 20);
      geometry.computeBoundingBox();
      const material = new THREE.MeshStandardMaterial({
        color: v.colour || '#b8c2d6', metalness: 0.1, roughness: 0.6,
        transparent: v.opacity < 1, opacity: v.opacity,
      });
      const mesh = new THREE.Mesh(geometry, material);
      mesh.name = v.name;
      mesh.position.set(...v.origin.p);
      mesh.quaternion.set(v.origin.q[1], v.origin.q[2], v.origin.q[3], v.origin.q[0]);
      linkGroups[v.link].add(mesh);
      visualMeshes.push({ mesh, shape: v.shape });
    }
  }

  const tool = new THREE.Group();
  tool.name = 'tool';
  {
    const len = size * 0.08;
    const colours = [0xdd3333, 0x33bb33, 0x3366ee];
    const dirs = [[len, 0, 0], [0, len, 0], [0, 0, len]];
    for (let k = 0; k < 3; k++) {
      const c = new THREE.Mesh(unitCylinder, new THREE.MeshStandardMaterial({ color: colours[k] }));
      placeCylinder(c, [0, 0, 0], dirs[k], radius * 0.35);
      tool.add(c);
    }
  }
  scene.add(tool);

  // Tool paths, the straight line, and a marker on each path at the current time.
  const markers = [];
  for (const x of methods) {
    if (!x.charts) { markers.push(null); continue; }
    const c = x.charts;
    const pts = c.t.map((_, k) => new THREE.Vector3(c.tool_p[0][k], c.tool_p[1][k], c.tool_p[2][k]));
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: x.colour }));
    scene.add(line);
    const marker = new THREE.Mesh(unitSphere, new THREE.MeshBasicMaterial({ color: x.colour }));
    marker.scale.setScalar(radius * 0.6);
    scene.add(marker);
    markers.push(marker);
  }
  if (drawable.length > 0) {
    const f = m(drawable[0]).frames;
    const a = f[0].tool_p;
    const b = f[f.length - 1].tool_p;
    const line = new THREE.Line(
      new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(...a), new THREE.Vector3(...b)]),
      new THREE.LineDashedMaterial({ color: 0x888888, dashSize: size * 0.01, gapSize: size * 0.01 }),
    );
    line.computeLineDistances();
    scene.add(line);
  }

  camera.position.set(centre.x + size * 1.1, centre.y - size * 1.3, centre.z + size * 0.8);
  camera.near = size * 0.005;
  camera.far = size * 50;
  let controls = null;
  if (renderer) {
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    view.append(renderer.domElement);
    controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(centre);
    controls.update();
    controls.addEventListener('change', render);
  }

  function resize() {
    const w = view.clientWidth;
    const h = view.clientHeight;
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    if (renderer) renderer.setSize(w, h);
    render();
  }

  function render() {
    if (renderer) renderer.render(scene, camera);
  }

  /** Poses the arm, the tool frame and the path markers at time t. */
  function poseArm(t) {
    if (current >= 0) {
      const frames = m(current).frames;
      const [k, w] = locate(frames, t);
      const f0 = frames[k];
      const f1 = frames[Math.min(k + 1, frames.length - 1)];
      const pts = f0.points.map((p, n) => lerp3(p, f1.points[n], w));
      for (let n = 0; n < links.length; n++) placeCylinder(links[n], pts[n], pts[n + 1], radius);
      for (let n = 0; n < spheres.length; n++) spheres[n].position.set(...pts[n]);
      base.position.set(pts[0][0], pts[0][1], pts[0][2] - radius / 2);
      for (let j = 0; j < axes.length; j++) {
        // The joint origin is point 1 + 2 j (after the base origin, origin and link per joint).
        const o = pts[1 + 2 * j];
        const ax = lerp3(f0.axes[j], f1.axes[j], w);
        const half = radius * 1.6;
        placeCylinder(axes[j], [o[0] - ax[0] * half, o[1] - ax[1] * half, o[2] - ax[2] * half],
          [o[0] + ax[0] * half, o[1] + ax[1] * half, o[2] + ax[2] * half], radius * 1.25);
      }
      if (f0.links) {
        for (let n = 0; n < linkGroups.length; n++) {
          const a = f0.links[n];
          const b = f1.links[n];
          linkGroups[n].position.set(...lerp3(a.p, b.p, w));
          const qa = new THREE.Quaternion(a.q[1], a.q[2], a.q[3], a.q[0]);
          if (w !== 0) qa.slerp(new THREE.Quaternion(b.q[1], b.q[2], b.q[3], b.q[0]), w);
          linkGroups[n].quaternion.copy(qa);
          linkGroups[n].updateMatrixWorld(true);
        }
      }
      tool.position.set(...lerp3(f0.tool_p, f1.tool_p, w));
      const q0 = quaternionOf(f0.tool_r);
      tool.quaternion.copy(w === 0 ? q0 : q0.slerp(quaternionOf(f1.tool_r), w));
    }
    methods.forEach((x, i) => {
      const marker = markers[i];
      if (!marker) return;
      const [k, w] = locate(x.frames, t);
      const f1 = x.frames[Math.min(k + 1, x.frames.length - 1)];
      marker.position.set(...lerp3(x.frames[k].tool_p, f1.tool_p, w));
    });
    arm.updateMatrixWorld(true);
    tool.updateMatrixWorld(true);
  }

  function quaternionOf(r) {
    const mat = new THREE.Matrix4().set(r[0], r[1], r[2], 0, r[3], r[4], r[5], 0, r[6], r[7], r[8], 0, 0, 0, 0, 1);
    return new THREE.Quaternion().setFromRotationMatrix(mat);
  }

  // ---------- Charts ----------
  const charts = [];
  const chartBox = $('charts');
  const cursorPlugin = {
    hooks: {
      draw: [(u) => {
        const x = u.valToPos(time, 'x', true);
        if (!(x >= u.bbox.left && x <= u.bbox.left + u.bbox.width)) return;
        const ctx = u.ctx;
        ctx.save();
        ctx.strokeStyle = '#333';
        ctx.setLineDash([4, 3]);
        ctx.lineWidth = 1.5 * (window.devicePixelRatio || 1);
        ctx.beginPath();
        ctx.moveTo(x, u.bbox.top);
        ctx.lineTo(x, u.bbox.top + u.bbox.height);
        ctx.stroke();
        ctx.restore();
      }],
    },
  };
  const sync = uPlot.sync('geotraj');
  const palette = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f', '#bcbd22', '#17becf'];

  /** One chart: series [{label, colour, t, y}] against t, aligned with uPlot.join. */
  function addChart(title, unit, series) {
    if (series.length === 0) return;
    const joined = uPlot.join(series.map((s) => [s.t, s.y]));
    const div = document.createElement('div');
    div.className = 'chart';
    chartBox.append(div);
    const opts = {
      title,
      width: Math.max(chartBox.clientWidth - 12, 300),
      height: 200,
      plugins: [cursorPlugin],
      pxAlign: 0,
      cursor: { sync: { key: sync.key }, drag: { x: true, y: false } },
      scales: { x: { time: false } },
      axes: [{ label: 't (s)' }, { label: unit, size: 70 }],
      series: [{ label: 't (s)', value: (u, v) => (v === null ? '-' : v.toFixed(3)) }].concat(series.map((s) => ({
        label: s.label,
        stroke: s.colour,
        width: s.width || 1.5,
        value: (u, v) => (v === null ? '-' : Number(v).toPrecision(6)),
      }))),
    };
    const u = new uPlot(opts, joined, div);
    // A click (not a drag) on the plot moves the time cursor there.
    let down = null;
    u.over.addEventListener('mousedown', (e) => { down = [e.clientX, e.clientY]; });
    u.over.addEventListener('mouseup', (e) => {
      if (down && Math.abs(e.clientX - down[0]) < 3 && Math.abs(e.clientY - down[1]) < 3) {
        setTime(u.posToVal(u.cursor.left, 'x'));
      }
      down = null;
    });
    charts.push(u);
  }

  function buildCharts() {
    for (const u of charts) u.destroy();
    charts.length = 0;
    chartBox.textContent = '';
    const ok = methods.filter((x) => x.charts);
    // The first method (the geodesic) drawn wider: later ones that coincide with it stay visible.
    const all = (title, unit, key) => addChart(title, unit, ok.map((x, i) => ({ label: x.name, colour: x.colour, t: x.charts.t, y: x.charts[key], width: ok.length > 1 && i === 0 ? 4 : 1.5 })));
    all('Tool distance from the straight line', 'distance (mm)', 'line_mm');
    all('Tool path speed', '|v| (m/s)', 'speed');
    if (current < 0) return;
    const c = m(current).charts;
    const name = m(current).name;
    const xyz = (title, unit, key) => addChart(title + ' (' + name + ')', unit,
      ['x', 'y', 'z'].map((a, k) => ({ label: a, colour: palette[k], t: c.t, y: c[key][k] })));
    xyz('Tool position', 'position (m)', 'tool_p');
    xyz('Tool velocity', 'velocity (m/s)', 'tool_v');
    xyz('Tool acceleration', 'acceleration (m/s²)', 'tool_a');
    xyz('Tool jerk', 'jerk (m/s³)', 'tool_j');
    // Figure 5's n, o, a (the columns of R) from the frames' rotations.
    const frames = m(current).frames;
    const ft = frames.map((f) => f.t);
    const columns = [];
    ['n', 'o', 'a'].forEach((v, col) => ['x', 'y', 'z'].forEach((a, row) => columns.push({
      label: v + a, colour: palette[3 * col + row], t: ft, y: frames.map((f) => f.tool_r[3 * row + col]),
    })));
    addChart('Tool orientation n, o, a (' + name + ')', 'component (1)', columns);
    const joints = (title, unit, key) => addChart(title + ' (' + name + ')', unit,
      data.robot.joints.map((j, k) => ({ label: j.name, colour: palette[k % palette.length], t: c.t, y: c[key][k] })));
    joints('Joint positions', 'q (rad)', 'q');
    joints('Joint velocities', 'dq/dt (rad/s)', 'qd');
    joints('Joint accelerations', 'd²q/dt² (rad/s²)', 'qdd');
    joints('Joint jerks', 'd³q/dt³ (rad/s³)', 'qddd');
  }

  // ---------- Time, playback, keyboard ----------
  const slider = $('slider');
  slider.max = String(data.duration);
  slider.step = 'any';
  let playing = false;
  let last = null;
  let chartsDirty = false;

  function setTime(t) {
    time = Math.min(Math.max(Number(t) || 0, 0), data.duration);
    slider.value = String(time);
    $('time-label').textContent = 't = ' + time.toFixed(3) + ' s';
    poseArm(time);
    render();
    if (!chartsDirty) {
      chartsDirty = true;
      requestAnimationFrame(() => { chartsDirty = false; for (const u of charts) u.redraw(false, false); });
    }
  }

  function setPlaying(on) {
    playing = on;
    $('play').innerHTML = on ? '&#10073;&#10073;' : '&#9654;';
    if (on) {
      if (time >= data.duration) setTime(0);
      last = null;
      requestAnimationFrame(tick);
    }
  }

  function tick(now) {
    if (!playing) return;
    if (last !== null) {
      const speed = Number($('speed').value);
      const t = time + ((now - last) / 1000) * speed;
      setTime(t);
      if (t >= data.duration) { setPlaying(false); return; }
    }
    last = now;
    requestAnimationFrame(tick);
  }

  /** Moves to the next (dir = 1) or previous (dir = -1) frame of the drawn method. */
  function step(dir) {
    if (current < 0) return;
    const frames = m(current).frames;
    const [k, w] = locate(frames, time);
    const target = dir > 0 ? Math.min(k + 1, frames.length - 1) : (w > 0 ? k : Math.max(k - 1, 0));
    setTime(frames[target].t);
  }

  function setMethod(i) {
    if (!drawable.includes(i)) return;
    current = i;
    $('method').value = String(i);
    api.frames = m(i).frames.length;
    buildCharts();
    setTime(time);
  }

  slider.addEventListener('input', () => { setPlaying(false); setTime(Number(slider.value)); });
  $('play').addEventListener('click', () => setPlaying(!playing));
  $('method').addEventListener('change', () => setMethod(Number($('method').value)));
  document.addEventListener('keydown', (e) => {
    if (e.target && e.target.tagName === 'SELECT') return;
    // A focused button is pressed by its own space key (its click toggles play).
    if (e.target && e.target.tagName === 'BUTTON' && (e.code === 'Space' || e.key === ' ')) return;
    if (e.code === 'Space' || e.key === ' ') {
      e.preventDefault();
      setPlaying(!playing);
    } else if (e.key === 'ArrowRight' || e.key === 'ArrowUp') {
      e.preventDefault();
      setPlaying(false);
      step(1);
    } else if (e.key === 'ArrowLeft' || e.key === 'ArrowDown') {
      e.preventDefault();
      setPlaying(false);
      step(-1);
    }
  });
  window.addEventListener('resize', () => {
    resize();
    for (const u of charts) u.setSize({ width: Math.max(chartBox.clientWidth - 12, 300), height: 200 });
  });

  // ---------- Test hooks ----------
  api.setTime = setTime;
  api.time = () => time;
  api.setMethod = setMethod;
  api.method = () => current;
  api.methods = methods.map((x) => x.name);
  api.toolPositionDrawn = () => {
    tool.updateMatrixWorld(true);
    const p = tool.getWorldPosition(new THREE.Vector3());
    return [p.x, p.y, p.z];
  };
  api.toolPositionData = (i) => (current < 0 ? null : m(current).frames[i].tool_p.slice());
  api.visualCount = visualMeshes.length;
  api.visualPointsDrawn = () => visualMeshes.map(({ mesh, shape }) => {
    // The surface point of data.rs `surface_point`, read off the drawn geometry: a box's
    // (+x, -y, +z) corner, a cylinder's top rim at +y, a sphere's point on +x.
    mesh.updateWorldMatrix(true, false);
    const bb = mesh.geometry.boundingBox;
    const p = shape === 'box' ? new THREE.Vector3(bb.max.x, bb.min.y, bb.max.z)
      : shape === 'cylinder' ? new THREE.Vector3(0, bb.max.y, bb.max.z)
        : new THREE.Vector3(bb.max.x, 0, 0);
    mesh.localToWorld(p);
    return [p.x, p.y, p.z];
  });
  api.showVisuals = (on) => { for (const g of linkGroups) g.visible = on; render(); };
  api.visualPointsData = (end) => visuals.map((v) => (v.check[current] ? v.check[current][end].slice() : null));
  api.frameTime = (i) => (current < 0 ? null : m(current).frames[i].t);

  if (current >= 0) setMethod(current);
  else buildCharts();
  resize();
  setTime(0);
  api.ready = renderer !== null && current >= 0;
})();
