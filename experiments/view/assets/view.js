// The regrasp viewer: draws the data that `regrasp view` inlined (#regrasp-data) on canvases and in
// tables. Plain JavaScript, no library, nothing loaded from the network. window.regraspView exposes
// the state for tests and the console: time, layers, state(), setTime(t), setLayer(name, on),
// setCauses(list), toPixel(x, y).
(async function () {
  'use strict';
  const data = JSON.parse(document.getElementById('regrasp-data').textContent);
  const $ = (id) => document.getElementById(id);
  const el = (tag, attrs, text) => {
    const e = document.createElement(tag);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  };
  const fmt = (v, d) => (typeof v === 'number' ? v.toFixed(d === undefined ? 3 : d) : String(v));

  // Colours. AGENT is what the browser test looks for in a screenshot: keep it distinct.
  const AGENT = '#f2c500', TARGET = '#2f6fd6', MOVABLE = '#8a8a8a', HELD = '#2fa84f', WALL = '#7a4a22';
  const GOAL = 'rgba(220, 40, 40, 0.28)';
  const CAUSE_COLOURS = {
    none: '#2fa84f', no_placement: '#9c27b0', no_path_seed: '#e91e63', pose_bound: '#3f51b5',
    keyframe_bound: '#00838f', nlp_infeasible: '#d32f2f', nlp_budget: '#ff9800', densified_check: '#795548',
    deadline: '#607d8b', replay_rejected: '#000000', no_progress: '#9e9d24',
  };
  function palette(i) {
    const h = (i * 137.508) % 360, l = 55 + 15 * ((i >> 3) % 2);
    return 'hsl(' + h.toFixed(1) + ',65%,' + l + '%)';
  }
  function heat(v) {  // 0..1 -> dark blue .. yellow (viridis-like), as [r, g, b]
    const stops = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
    const x = Math.max(0, Math.min(1, v)) * (stops.length - 1), i = Math.min(stops.length - 2, Math.floor(x));
    const f = x - i;
    return stops[i].map((c, k) => Math.round(c + f * (stops[i + 1][k] - c)));
  }

  // A packed array ({type, length, deflated_base64}, view_data.h) as a typed array.
  async function inflate(p) {
    const bin = atob(p.deflated_base64), bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
    const buffer = await new Response(stream).arrayBuffer();
    const out = p.type === 'int32' ? new Int32Array(buffer) : p.type === 'uint32' ? new Uint32Array(buffer) : new Uint8Array(buffer);
    if (out.length !== p.length) throw new Error('packed array: ' + out.length + ' values, expected ' + p.length);
    return out;
  }
  const scene = data.scene, map = data.map, planFile = data.plan, replay = data.replay;
  if (map) for (const key of ['cell_area', 'phi', 'area_signature', 'area_goal']) map[key] = await inflate(map[key]);
  const attempts = data.attempts || [];
  const view = {
    data: data, time: 0, t0: 0, t1: 0, playing: false,
    layers: {}, causes: null, grasp: -1, selected: -1, zoom: { z: 1, x: 0, y: 0 },
  };
  window.regraspView = view;

  // ---- the plan as functions of time --------------------------------------------------------------
  const phases = planFile ? planFile.phases : [];
  const waypoints = [];  // [t, x, y, phase, yaw]: the yaw (rad) of [t, x, y, yaw] waypoints, else 0
  phases.forEach((ph, k) => ph.path.forEach((w) => waypoints.push([w[0], w[1], w[2], k, w.length > 3 ? w[3] : 0])));
  if (waypoints.length) { view.t0 = waypoints[0][0]; view.t1 = waypoints[waypoints.length - 1][0]; }
  function lastAtOrBefore(arr, t, key) {  // largest i with key(arr[i]) <= t, or 0
    let lo = 0, hi = arr.length - 1;
    if (hi < 0 || key(arr[0]) > t) return 0;
    while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (key(arr[mid]) <= t) lo = mid; else hi = mid - 1; }
    return lo;
  }
  function agentAt(t) {  // planned agent centre and yaw [x, y, yaw]: linear interpolation of the waypoints
    if (!waypoints.length) return scene.agent_start.concat([0]);
    if (t <= waypoints[0][0]) return [waypoints[0][1], waypoints[0][2], waypoints[0][4]];
    const i = lastAtOrBefore(waypoints, t, (w) => w[0]);
    if (i >= waypoints.length - 1) return [waypoints[i][1], waypoints[i][2], waypoints[i][4]];
    const a = waypoints[i], b = waypoints[i + 1], f = (t - a[0]) / (b[0] - a[0]);
    return [a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]), a[4] + f * (b[4] - a[4])];
  }
  function phaseAt(t) {
    if (!waypoints.length) return -1;
    return waypoints[lastAtOrBefore(waypoints, t, (w) => w[0])][3];
  }
  function nearestAnchor(g) {  // index of the map anchor within 5 cm of a grasp p_OA, or -1
    if (!map || !g) return -1;
    let best = -1, bestD = 0.05;
    map.anchors.forEach((a, k) => { const d = Math.hypot(a[0] - g[0], a[1] - g[1]); if (d < bestD) { bestD = d; best = k; } });
    return best;
  }
  // Each object's pose [x, y, yaw] (yaw relative to its shape at the start, rad): a transfer carries
  // it turned by the agent's turn since the pick, its centre at agent - R(yaw) grasp (the grasp in the
  // object's frame, as the planner's check and the replay read PLAN.json).
  function planState(t) {
    const agent = agentAt(t), k = phaseAt(t);
    const objects = {};
    scene.movables.forEach((m) => { objects[m.name] = m.start.concat([0]); });
    let held = null, grasp = null;
    phases.forEach((ph, i) => {
      if (ph.kind !== 'transfer' || i > k) return;
      const name = ph.object || scene.movables[0].name;
      const end = ph.path[ph.path.length - 1][0];
      const a = agentAt(Math.min(t, end)), pickYaw = ph.path[0].length > 3 ? ph.path[0][3] : 0;
      const yaw = objects[name][2] + a[2] - pickYaw, c = Math.cos(yaw), s = Math.sin(yaw);
      objects[name] = [a[0] - (c * ph.grasp[0] - s * ph.grasp[1]), a[1] - (s * ph.grasp[0] + c * ph.grasp[1]), yaw];
      if (i === k && t <= end + 1e-9) { held = name; grasp = ph.grasp; }
    });
    return { t: t, phase: k, agent: agent, objects: objects, held: held, grasp: grasp, grasp_index: nearestAnchor(grasp) };
  }
  function replayState(t) {
    if (!replay || !replay.frames.length) return null;
    const i = lastAtOrBefore(replay.frames, t, (f) => f[0]), f = replay.frames[i];
    const objects = {};
    const n = scene.movables.length, turned = f.length >= 7 + 3 * n;  // yaws after the positions, if any turned
    scene.movables.forEach((m, j) => { objects[m.name] = [f[7 + 2 * j], f[8 + 2 * j], turned ? f[7 + 2 * n + j] : 0]; });
    return { frame: i, plan_t: f[0], sim_t: f[1], phase: f[2], agent: [f[3], f[4], replay.agent_yaw ? replay.agent_yaw[i] : 0], planned: [f[5], f[6]],
             objects: objects, tracking_error_m: replay.tracking_error_m[i] };
  }
  view.state = function () {
    return { t: view.time, plan: planState(view.time), replay: replayState(view.time), layers: Object.assign({}, view.layers) };
  };

  // ---- drawing -----------------------------------------------------------------------------------
  function makeView(canvas) {
    const b = scene.bounds, pad = 8;
    // The canvas takes the scene's aspect (at most as tall as it is wide, at least a third of that).
    canvas.height = Math.round(Math.max(canvas.width / 3, Math.min(canvas.width, canvas.width * (b[3] - b[1]) / (b[2] - b[0]))));
    const s = Math.min((canvas.width - 2 * pad) / (b[2] - b[0]), (canvas.height - 2 * pad) / (b[3] - b[1]));
    const ox = (canvas.width - s * (b[2] - b[0])) / 2, oy = (canvas.height - s * (b[3] - b[1])) / 2;
    const cx = canvas.width / 2, cy = canvas.height / 2, z = view.zoom;  // zoom and pan shared by both views
    return { canvas: canvas, ctx: canvas.getContext('2d'),
             get s() { return s * z.z; },
             px: (x, y) => [cx + (ox + s * (x - b[0]) - cx) * z.z + z.x,
                            cy + (canvas.height - oy - s * (y - b[1]) - cy) * z.z + z.y] };
  }
  // Zoom with the mouse wheel about the pointer, pan by dragging, double-click for the whole scene.
  function zoomable(canvas) {
    const z = view.zoom, at = (e) => {  // canvas pixel under the pointer (inside the border)
      const r = canvas.getBoundingClientRect();
      return [(e.clientX - r.left - canvas.clientLeft) * canvas.width / canvas.clientWidth,
              (e.clientY - r.top - canvas.clientTop) * canvas.height / canvas.clientHeight];
    };
    canvas.addEventListener('wheel', (e) => {
      e.preventDefault();
      const [mx, my] = at(e), f = Math.exp(-e.deltaY / 500), nz = Math.max(1, Math.min(64, z.z * f));
      const cx = canvas.width / 2, cy = canvas.height / 2;
      z.x = mx - cx - (mx - cx - z.x) * nz / z.z;
      z.y = my - cy - (my - cy - z.y) * nz / z.z;
      z.z = nz;
      if (nz === 1) { z.x = 0; z.y = 0; }
      draw();
    }, { passive: false });
    let drag = null;
    canvas.addEventListener('mousedown', (e) => { drag = at(e); });
    window.addEventListener('mouseup', () => { drag = null; });
    canvas.addEventListener('mousemove', (e) => {
      if (!drag || z.z === 1) return;
      const p = at(e);
      z.x += p[0] - drag[0]; z.y += p[1] - drag[1]; drag = p;
      draw();
    });
    canvas.addEventListener('dblclick', () => { z.z = 1; z.x = 0; z.y = 0; draw(); });
  }
  function pathOf(v, pts, close) {
    const c = v.ctx;
    c.beginPath();
    pts.forEach((p, i) => { const q = v.px(p[0], p[1]); if (i) c.lineTo(q[0], q[1]); else c.moveTo(q[0], q[1]); });
    if (close) c.closePath();
  }
  function fillFootprint(v, fp, at, colour, stroke) {  // at: [x, y] or [x, y, yaw] (the shape turned by yaw)
    const c = v.ctx, dx = at ? at[0] : 0, dy = at ? at[1] : 0, yaw = at && at.length > 2 ? at[2] : 0;
    const cs = Math.cos(yaw), sn = Math.sin(yaw), place = (p) => [cs * p[0] - sn * p[1] + dx, sn * p[0] + cs * p[1] + dy];
    c.fillStyle = colour;
    fp.polygons.forEach((poly) => {
      pathOf(v, poly.map(place), true);
      c.fill();
      if (stroke) { c.strokeStyle = stroke; c.lineWidth = 1; c.stroke(); }
    });
    fp.discs.forEach((d) => {
      const q = v.px.apply(null, place(d));
      c.beginPath(); c.arc(q[0], q[1], d[2] * v.s, 0, 2 * Math.PI); c.fill();
      if (stroke) { c.strokeStyle = stroke; c.lineWidth = 1; c.stroke(); }
    });
  }
  function disc(v, p, r, fill, stroke, width) {
    const c = v.ctx, q = v.px(p[0], p[1]);
    c.beginPath(); c.arc(q[0], q[1], Math.max(1, r * v.s), 0, 2 * Math.PI);
    if (fill) { c.fillStyle = fill; c.fill(); }
    if (stroke) { c.strokeStyle = stroke; c.lineWidth = width || 1.5; c.stroke(); }
  }
  let gridImages = {};
  function gridImage(key, colourOf) {  // an nx x ny image of the map's cells, cached per key
    if (gridImages[key]) return gridImages[key];
    const img = document.createElement('canvas');
    img.width = map.nx; img.height = map.ny;
    const ctx = img.getContext('2d'), pix = ctx.createImageData(map.nx, map.ny);
    for (let j = 0; j < map.ny; ++j) {
      for (let i = 0; i < map.nx; ++i) {
        const rgba = colourOf(j * map.nx + i), o = ((map.ny - 1 - j) * map.nx + i) * 4;
        if (!rgba) continue;
        pix.data[o] = rgba[0]; pix.data[o + 1] = rgba[1]; pix.data[o + 2] = rgba[2]; pix.data[o + 3] = rgba[3];
      }
    }
    ctx.putImageData(pix, 0, 0);
    return (gridImages[key] = img);
  }
  function areaColour(a) {  // palette(a) as [r, g, b] (HSL to RGB)
    const h = (a * 137.508) % 360, s = 0.65, l = (55 + 15 * ((a >> 3) % 2)) / 100;
    const c = (1 - Math.abs(2 * l - 1)) * s, x = c * (1 - Math.abs(((h / 60) % 2) - 1)), m = l - c / 2;
    const [r, g, b] = h < 60 ? [c, x, 0] : h < 120 ? [x, c, 0] : h < 180 ? [0, c, x] : h < 240 ? [0, x, c] : h < 300 ? [x, 0, c] : [c, 0, x];
    return [Math.round(255 * (r + m)), Math.round(255 * (g + m)), Math.round(255 * (b + m))];
  }
  function phiAt(cell, k) { return map.phi[cell * map.grasps + k] / 255; }
  function drawGrid(v, img) {
    const c = v.ctx, lo = v.px(map.origin[0], map.origin[1] + map.voxel * map.ny);
    c.imageSmoothingEnabled = false;
    c.drawImage(img, lo[0], lo[1], map.nx * map.voxel * v.s, map.ny * map.voxel * v.s);
  }
  function drawStatic(v) {
    const c = v.ctx, b = scene.bounds;
    c.fillStyle = '#fff'; c.fillRect(0, 0, v.canvas.width, v.canvas.height);
    if (map && view.layers.areas) {
      drawGrid(v, gridImage('areas', (cell) => {
        const a = map.cell_area[cell];
        if (a >= 0) return areaColour(a).concat([110]);
        return a === -2 ? [225, 225, 225, 255] : null;
      }));
    }
    if (map && view.layers.phi && view.grasp >= 0) {
      const k = view.grasp;
      drawGrid(v, gridImage('phi' + k, (cell) => {
        if (map.cell_area[cell] === -1) return null;
        const p = phiAt(cell, k);
        return p > 0 ? heat(p).concat([p >= map.alpha ? 230 : 120]) : [200, 200, 200, 120];
      }));
    }
    pathOf(v, [[b[0], b[1]], [b[2], b[1]], [b[2], b[3]], [b[0], b[3]]], true);
    c.strokeStyle = '#333'; c.lineWidth = 1; c.stroke();
    if (view.layers.goal) {
      const g = scene.goal;
      pathOf(v, [[g[0], g[1]], [g[2], g[1]], [g[2], g[3]], [g[0], g[3]]], true);
      c.fillStyle = GOAL; c.fill(); c.strokeStyle = '#c62828'; c.stroke();
    }
    if (view.layers.walls) scene.obstacles.forEach((o) => fillFootprint(v, o.shape, null, WALL));
    if (map && view.layers.grasps && view.grasp >= 0) {  // the anchor p_OA around the target's start
      const m = scene.movables[0], a = map.anchors[view.grasp];
      disc(v, [m.start[0] + a[0], m.start[1] + a[1]], scene.agent_radius, null, '#6a1b9a', 1.5);
    }
  }
  function drawPath(v) {
    const c = v.ctx;
    phases.forEach((ph) => {
      pathOf(v, ph.path.map((w) => [w[1], w[2]]), false);
      c.setLineDash(ph.kind === 'transfer' ? [] : [5, 4]);
      c.strokeStyle = ph.kind === 'transfer' ? '#1b5e20' : '#666'; c.lineWidth = 1.5; c.stroke();
    });
    c.setLineDash([]);
  }
  function drawAttempts(v) {
    const c = v.ctx;
    attempts.forEach((a, i) => {
      if (!causeShown(a.cause)) return;
      const p = v.px(a.from[0], a.from[1]), q = v.px(a.to[0], a.to[1]);
      c.strokeStyle = CAUSE_COLOURS[a.cause] || '#000'; c.lineWidth = i === view.selected ? 3 : 1;
      c.globalAlpha = i === view.selected ? 1 : 0.6;
      c.beginPath(); c.moveTo(p[0], p[1]); c.lineTo(q[0], q[1]); c.stroke();
      c.beginPath(); c.arc(q[0], q[1], i === view.selected ? 5 : 3, 0, 2 * Math.PI); c.fillStyle = c.strokeStyle; c.fill();
      c.globalAlpha = 1;
    });
  }
  function drawBodies(v, objects, agent, held, label, planned) {
    const c = v.ctx;
    if (view.layers.movables) {
      scene.movables.forEach((m) => {
        const colour = m.name === held ? HELD : (m.target ? TARGET : MOVABLE);
        fillFootprint(v, m.shape, objects[m.name], colour, '#0006');
      });
    }
    if (scene.agent_shape) {  // a box or several-shape agent, turned by its yaw (agent[2])
      fillFootprint(v, scene.agent_shape, agent, AGENT, '#6d5800');
    } else {
      if (planned) disc(v, planned, scene.agent_radius, null, '#000', 1);
      disc(v, agent, scene.agent_radius, AGENT, '#6d5800', 1.5);
    }
    if (label) {
      const q = v.px(agent[0], agent[1]);
      c.font = '12px sans-serif'; c.fillStyle = '#000';
      c.fillText(label, q[0] + scene.agent_radius * v.s + 3, q[1] - 3);
    }
  }
  const planView = scene ? makeView($('plan-canvas')) : null, replayView = scene ? makeView($('replay-canvas')) : null;
  if (scene) { zoomable(planView.canvas); zoomable(replayView.canvas); }
  function graspLabel(st) {
    if (!st.held) return '';
    return st.grasp_index >= 0 ? 'grasp ' + st.grasp_index : 'grasp (' + fmt(st.grasp[0], 2) + ', ' + fmt(st.grasp[1], 2) + ')';
  }
  function drawTracking() {
    if (!replay) return;
    const cv = $('tracking-canvas'), c = cv.getContext('2d'), W = cv.width, H = cv.height, pad = 30;
    const err = replay.tracking_error_m, frames = replay.frames;
    const tol = 0.02, top = Math.max(tol * 1.2, Math.max.apply(null, err.concat([0])) * 1.05);
    const x = (t) => pad + (W - 2 * pad) * (view.t1 > view.t0 ? (t - view.t0) / (view.t1 - view.t0) : 0);
    const y = (e) => H - pad / 2 - (H - pad) * e / top;
    c.fillStyle = '#fff'; c.fillRect(0, 0, W, H);
    c.strokeStyle = '#999'; c.setLineDash([4, 4]); c.beginPath(); c.moveTo(pad, y(tol)); c.lineTo(W - pad, y(tol)); c.stroke();
    c.setLineDash([]); c.strokeStyle = '#1565c0'; c.lineWidth = 1.2; c.beginPath();
    frames.forEach((f, i) => { if (i) c.lineTo(x(f[0]), y(err[i])); else c.moveTo(x(f[0]), y(err[i])); });
    c.stroke();
    c.fillStyle = '#333'; c.font = '11px sans-serif';
    c.fillText(fmt(top * 1000, 1) + ' mm', 2, 12); c.fillText('0', 2, H - pad / 2);
    c.fillText(fmt(view.t0, 1) + ' s', pad, H - 2); c.fillText(fmt(view.t1, 1) + ' s', W - pad - 30, H - 2);
    c.strokeStyle = '#d32f2f'; c.beginPath(); c.moveTo(x(view.time), 0); c.lineTo(x(view.time), H); c.stroke();
  }
  function draw() {
    drawStatic(planView);
    if (view.layers.path) drawPath(planView);
    if (view.layers.attempts) drawAttempts(planView);
    const st = planState(view.time);
    drawBodies(planView, st.objects, st.agent, st.held, view.layers.labels ? graspLabel(st) : '', null);
    const rs = replayState(view.time);
    if (rs) {
      drawStatic(replayView);
      if (view.layers.path) {  // the replayed agent path up to now against the planned one
        drawPath(replayView);
        const c = replayView.ctx;
        pathOf(replayView, replay.frames.slice(0, rs.frame + 1).map((f) => [f[3], f[4]]), false);
        c.strokeStyle = '#e65100'; c.lineWidth = 1.5; c.stroke();
      }
      drawBodies(replayView, rs.objects, rs.agent, st.held, '', rs.planned);
      drawTracking();
    }
    $('time-label').textContent = 't = ' + fmt(view.time, 2) + ' s of ' + fmt(view.t1, 2) + ' s' +
      (rs ? ', replay error ' + fmt(rs.tracking_error_m * 1000, 1) + ' mm' : '');
    const ph = phases[st.phase];
    $('phase-label').textContent = ph ? 'phase ' + (st.phase + 1) + ' of ' + phases.length + ': ' + ph.kind +
      (ph.kind === 'transfer' ? ' of ' + (ph.object || scene.movables[0].name) + ', ' + graspLabel(st) : '') : '';
  }
  view.toPixel = function (x, y) {  // viewport pixel (CSS px) of a world point on the plan canvas
    const c = planView.canvas, r = c.getBoundingClientRect(), q = planView.px(x, y);
    return [r.left + c.clientLeft + q[0] * c.clientWidth / c.width, r.top + c.clientTop + q[1] * c.clientHeight / c.height];
  };

  // ---- controls ----------------------------------------------------------------------------------
  const slider = $('slider');
  view.setTime = function (t) {
    view.time = Math.max(view.t0, Math.min(view.t1, t));
    if (view.t1 > view.t0) slider.value = String(Math.round(1000 * (view.time - view.t0) / (view.t1 - view.t0)));
    if (scene) draw();
    return view.state();
  };
  slider.addEventListener('input', () => {
    view.time = view.t0 + (view.t1 - view.t0) * Number(slider.value) / 1000;
    draw();
  });
  const stepOf = () => Math.max(0.01, (view.t1 - view.t0) / 200);
  $('step-back').addEventListener('click', () => view.setTime(view.time - stepOf()));
  $('step-forward').addEventListener('click', () => view.setTime(view.time + stepOf()));
  let last = null;
  function tick(now) {
    if (!view.playing) return;
    if (last !== null) {
      const speed = Math.max(1, (view.t1 - view.t0) / 30);  // a long plan plays in about 30 s
      view.setTime(view.time + speed * (now - last) / 1000);
      if (view.time >= view.t1) { view.playing = false; $('play').textContent = 'play'; }
    }
    last = now;
    if (view.playing) requestAnimationFrame(tick);
  }
  $('play').addEventListener('click', () => {
    view.playing = !view.playing;
    $('play').textContent = view.playing ? 'pause' : 'play';
    if (view.playing && view.time >= view.t1) view.setTime(view.t0);
    last = null;
    if (view.playing) requestAnimationFrame(tick);
  });

  const layerNames = [['walls', 'walls'], ['movables', 'movables'], ['goal', 'goal']];
  if (map) layerNames.push(['areas', 'map areas'], ['phi', 'phi of grasp'], ['grasps', 'anchor at start']);
  if (phases.length) layerNames.push(['path', 'planned path'], ['labels', 'grasp numbers']);
  if (attempts.length) layerNames.push(['attempts', 'attempts']);
  layerNames.forEach(([name, text]) => {
    const box = el('input', { type: 'checkbox', id: 'layer-' + name });
    view.layers[name] = name !== 'phi' && name !== 'grasps';
    box.checked = view.layers[name];
    box.addEventListener('change', () => { view.layers[name] = box.checked; draw(); });
    const label = el('label', { for: 'layer-' + name });
    label.append(box, ' ' + text);
    $('layers').append(label);
  });
  view.setLayer = function (name, on) {
    const box = $('layer-' + name);
    if (!box) throw new Error('no layer ' + name);
    box.checked = !!on; view.layers[name] = !!on; draw();
    return view.state();
  };
  if (map) {
    const select = el('select', { id: 'grasp-select', title: 'grasp k for phi(q, u_k)' });
    select.append(el('option', { value: '-1' }, 'grasp: none'));
    map.anchors.forEach((a, k) => select.append(el('option', { value: String(k) },
      'grasp ' + k + ' (' + fmt(a[0], 2) + ', ' + fmt(a[1], 2) + ')')));
    select.addEventListener('change', () => { view.grasp = Number(select.value); draw(); });
    $('layers').append(select);
  }

  // ---- attempts ----------------------------------------------------------------------------------
  function causeShown(c) { return view.causes === null || view.causes.indexOf(c) >= 0; }
  function fillAttempts() {
    const body = $('attempts-table').tBodies[0];
    body.textContent = '';
    attempts.forEach((a, i) => {
      if (!causeShown(a.cause)) return;
      const tr = el('tr', { 'data-index': String(i), 'data-cause': a.cause });
      if (i === view.selected) tr.className = 'selected';
      [i, a.call, a.object, a.node, a.area, a.grasp, a.cause, fmt(a.from[0], 2) + ', ' + fmt(a.from[1], 2),
       fmt(a.to[0], 2) + ', ' + fmt(a.to[1], 2), a.nlp_solves, fmt(a.time_s, 2)].forEach((v, k) => {
        tr.append(el('td', (k === 1 || k === 2 || k === 6) ? { class: 'text' } : {}, String(v)));
      });
      tr.addEventListener('click', () => { view.selected = i; fillAttempts(); draw(); });
      body.append(tr);
    });
  }
  view.setCauses = function (list) {  // null: every cause
    view.causes = list;
    document.querySelectorAll('#cause-filter input').forEach((b) => { b.checked = causeShown(b.value); });
    fillAttempts(); draw();
    return view.visibleAttempts();
  };
  view.visibleAttempts = () => Array.from(document.querySelectorAll('#attempts-table tbody tr')).map((r) => Number(r.dataset.index));
  if (attempts.length || (planFile && planFile.failures)) {
    $('attempts-panel').hidden = false;
    const counts = planFile && planFile.failures ? planFile.failures : {};
    const fc = $('failure-counts');
    const names = Object.keys(counts);
    fc.textContent = 'Failed refinement calls by cause (PLAN.json): ' +
      (names.length ? names.map((k) => k + ' ' + counts[k]).join(', ') : 'none');
    const byCause = {};
    attempts.forEach((a) => { byCause[a.cause] = (byCause[a.cause] || 0) + 1; });
    Object.keys(byCause).sort().forEach((cause) => {
      const box = el('input', { type: 'checkbox', value: cause, id: 'cause-' + cause });
      box.checked = true;
      box.addEventListener('change', () => {
        const on = Array.from(document.querySelectorAll('#cause-filter input')).filter((b) => b.checked).map((b) => b.value);
        view.setCauses(on);
      });
      const label = el('label', { for: 'cause-' + cause, class: 'cause', 'data-cause': cause, 'data-count': String(byCause[cause]) });
      const sw = el('span', { class: 'swatch' });
      sw.style.background = CAUSE_COLOURS[cause] || '#000';
      label.append(box, sw, cause + ' (' + byCause[cause] + ')');
      $('cause-filter').append(label);
    });
    const head = el('tr');
    ['#', 'call', 'object', 'node', 'area', 'grasp', 'cause', 'from', 'to', 'NLPs', 't (s)'].forEach((h) => head.append(el('th', {}, h)));
    $('attempts-table').tHead.append(head);
    if (!attempts.length) $('cause-filter').textContent = 'No attempts recorded: this plan file was written before PLAN.json kept them; run `regrasp plan -o` again.';
    fillAttempts();
  }

  // ---- bench -------------------------------------------------------------------------------------
  function sortableTable(table, columns, rows) {
    let key = null, dir = 1;
    const head = el('tr');
    columns.forEach((c) => {
      const th = el('th', { 'data-column': c }, c);
      th.addEventListener('click', () => { dir = key === c ? -dir : 1; key = c; fill(); });
      head.append(th);
    });
    table.tHead.append(head);
    function fill() {
      const sorted = rows.slice();
      if (key !== null) {
        sorted.sort((a, b) => {
          const x = a[key], y = b[key];
          if (typeof x === 'number' && typeof y === 'number') return dir * (x - y);
          return dir * String(x).localeCompare(String(y));
        });
      }
      const body = table.tBodies[0];
      body.textContent = '';
      sorted.forEach((r) => {
        const tr = el('tr');
        columns.forEach((c) => tr.append(el('td', typeof r[c] === 'number' ? {} : { class: 'text' }, r[c] === null ? '' : String(r[c]))));
        body.append(tr);
      });
    }
    fill();
  }
  function markdown(text) {  // pipe tables as tables, the rest as preformatted text
    const out = el('div'), lines = text.split('\n');
    let pre = [];
    const flush = () => { if (pre.join('').trim()) out.append(el('pre', {}, pre.join('\n'))); pre = []; };
    for (let i = 0; i < lines.length; ++i) {
      if (/^\s*\|/.test(lines[i]) && i + 1 < lines.length && /^\s*\|[\s:|-]+\|\s*$/.test(lines[i + 1])) {
        flush();
        const cells = (l) => l.trim().replace(/^\||\|$/g, '').split('|').map((s) => s.trim());
        const t = el('table'), h = el('tr');
        cells(lines[i]).forEach((c) => h.append(el('th', { class: 'text' }, c)));
        t.append(el('thead'), el('tbody')); t.tHead.append(h);
        for (i += 2; i < lines.length && /^\s*\|/.test(lines[i]); ++i) {
          const tr = el('tr');
          cells(lines[i]).forEach((c) => tr.append(el('td', {}, c)));
          t.tBodies[0].append(tr);
        }
        --i;
        out.append(t);
      } else {
        pre.push(lines[i]);
      }
    }
    flush();
    return out;
  }
  function benchPlot(rows) {
    const svg = $('bench-plot'), W = 760, H = 360, L = 60, B = 40, NS = 'http://www.w3.org/2000/svg';
    const solved = rows.filter((r) => r.solved === true && typeof r.time_s === 'number' && typeof r.regrasps === 'number');
    const methods = Array.from(new Set(solved.map((r) => String(r.method)))).sort();
    const node = (tag, attrs, text) => {
      const e = document.createElementNS(NS, tag);
      for (const k in attrs) e.setAttribute(k, attrs[k]);
      if (text !== undefined) e.textContent = text;
      svg.append(e);
      return e;
    };
    if (!solved.length) { node('text', { x: 20, y: 30 }, 'no solved run'); return; }
    const maxR = Math.max(1, Math.max.apply(null, solved.map((r) => r.regrasps)));
    const times = solved.map((r) => Math.max(1e-3, r.time_s));
    const lo = Math.floor(Math.log10(Math.min.apply(null, times))), hi = Math.ceil(Math.log10(Math.max.apply(null, times)) + 1e-9);
    const x = (r) => L + (W - L - 120) * r / maxR;
    const y = (t) => H - B - (H - B - 10) * (Math.log10(Math.max(1e-3, t)) - lo) / Math.max(1, hi - lo);
    node('line', { x1: L, y1: H - B, x2: W - 120, y2: H - B, stroke: '#333' });
    node('line', { x1: L, y1: 10, x2: L, y2: H - B, stroke: '#333' });
    for (let e = lo; e <= hi; ++e) node('text', { x: 4, y: y(Math.pow(10, e)) + 4, 'font-size': 11 }, Math.pow(10, e) + ' s');
    for (let r = 0; r <= maxR; r += Math.max(1, Math.ceil(maxR / 10))) node('text', { x: x(r) - 3, y: H - B + 15, 'font-size': 11 }, String(r));
    node('text', { x: (W - 120) / 2, y: H - 6, 'font-size': 12 }, 'regrasps');
    methods.forEach((m, i) => {
      const colour = palette(i);
      solved.filter((r) => String(r.method) === m).forEach((r) => {
        const c = node('circle', { cx: x(r.regrasps), cy: y(r.time_s), r: 3, fill: colour, 'fill-opacity': 0.7 });
        const title = document.createElementNS(NS, 'title');
        title.textContent = r.scene + ' ' + m + ' seed ' + r.seed + ': ' + r.time_s + ' s, ' + r.regrasps + ' regrasps';
        c.append(title);
      });
      node('circle', { cx: W - 110, cy: 20 + 16 * i, r: 4, fill: colour });
      node('text', { x: W - 100, y: 24 + 16 * i, 'font-size': 12 }, m);
    });
  }

  // ---- the page ----------------------------------------------------------------------------------
  $('title').textContent = data.title || 'regrasp view';
  const summary = $('summary');
  const item = (text, cls) => summary.append(el('span', cls ? { class: cls } : {}, text));
  if (scene) item('scene ' + scene.name + ' (' + scene.movables.length + ' movable' + (scene.movables.length > 1 ? 's' : '') + ')');
  if (map) item('map' + (scene.movables.length > 1 ? ' (the other movables fixed where they start)' : '') + ': voxel ' +
                map.voxel + ' m, ' + map.areas + ' areas, ' + map.grasps + ' grasps, min_regrasps ' + map.min_regrasps);
  if (planFile) {
    item('method ' + planFile.method + ', seed ' + planFile.seed);
    item('status ' + planFile.status, planFile.solved ? 'good' : 'bad');
    item(planFile.regrasps + ' regrasps, ' + phases.length + ' phases, ' + planFile.nlp_solves + ' NLP solves, ' + fmt(planFile.time_s, 2) + ' s');
  }
  if (replay) {
    const v = replay.verdict;
    item('replay: ' + (v.validated ? 'validated' : 'not validated' + (v.failure_reason ? ' (' + v.failure_reason + ')' : '')), v.validated ? 'good' : 'bad');
    item('max tracking error ' + fmt(v.max_tracking_error_m * 1000, 1) + ' mm');
  }
  if (scene) {
    $('world-panel').hidden = false;
    if (phases.length) { $('timeline').hidden = false; $('plan-caption').textContent = 'plan (agent yellow, held object green)'; }
    else $('plan-caption').textContent = map ? 'scene and regrasp map' : 'scene';
    if (replay) { $('replay-figure').hidden = false; $('tracking-figure').hidden = false; }
    view.setTime(view.t0);
  }
  if (data.bench) {
    $('bench-panel').hidden = false;
    const b = data.bench;
    item(b.rows.length + ' runs in ' + b.dir);
    sortableTable($('bench-table'), b.columns, b.rows);
    benchPlot(b.rows);
    b.tables.forEach((t) => { $('bench-tables').append(el('h3', {}, t.file), markdown(t.text)); });
  }
  view.readyMs = performance.now();  // since the navigation began (ms): parse, data, first drawing
  view.ready = true;
})().catch((e) => {
  window.regraspViewError = String(e);
  console.error('regrasp view: ' + (e && e.stack ? e.stack : e));
});
