// The ground console page: draws what acs-ground streams and sends commands to it. Every
// number it shows comes ready from the bridge (angles in degrees, names, reasons): the page
// does no rotation or unit arithmetic of its own except the degree form of an angle the
// operator types, which it sends with its unit for the bridge to convert, and the drawing's
// own projections (the FDAI ball and the jets, placed by the quads' angles).

const $ = (id) => document.getElementById(id);

// Optional parts: without WebGL the attitude is drawn in 2D; without uPlot, numbers only.
let THREE = null;
let uPlot = null;
try { THREE = await import('./vendor/three.module.js'); } catch { THREE = null; }
try { uPlot = (await import('./vendor/uPlot.esm.js')).default; } catch { uPlot = null; }

const FAULTS = ['state rejected', 'state missing', 'state ignored', 'target rejected',
  'gimbal warning', 'gimbal alarm', 'not configured', 'cycle slip'];
const MAX_POINTS = 12000;   // per plot series: 2 min of 50 Hz with room
const MAX_ROWS = 500;       // event and response rows kept
const MAX_LATENCIES = 20000;

const view = {
  replay: false, latest: null, telemetry: null, commanded: null, t0: null,
  latencies: [], messages: 0, dirty: true,
  imu: null, jets: null, lit: new Set(), jetsSeenLit: new Set(), mgaLast: null,
};
window.acsConsole = view;   // for the tests: latencies, message count, render mode
view.lastMga = () => view.mgaLast;   // the MGA of the last valid IMU sample [deg]

// The csm's jets A1 … D4 (fsw/README.md, "The CSM vehicle: jets"): quads at these angles about
// +x from +y toward +z, 2.05 m out; jets 1/2 push along +x/-x, 3/4 along ± the tangent.
const QUAD_DEG = { A: 97.25, B: 7.25, C: 277.25, D: 187.25 };
const JETS = Object.entries(QUAD_DEG).flatMap(([quad, deg]) => {
  const a = (deg * Math.PI) / 180;
  const radial = [0, Math.cos(a), Math.sin(a)];
  const tangent = [0, -Math.sin(a), Math.cos(a)];
  const at = radial.map((v) => 2.05 * v);
  const neg = (v) => v.map((x) => -x);
  return [[1, [-1, 0, 0]], [2, [1, 0, 0]], [3, neg(tangent)], [4, tangent]]
    .map(([n, exhaust]) => ({ name: `${quad}${n}`, at, exhaust }));
});

// ---- The attitude view: three.js when WebGL works, else a 2D drawing ----------------------

// A WebGL renderer on the canvas and an empty scene; null without WebGL.
function makeRenderer(canvas, antialias) {
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ canvas, antialias });
  } catch {
    return null;
  }
  renderer.setSize(canvas.width, canvas.height, false);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x10141a);
  return { renderer, scene };
}

function makeScene(canvas) {
  const made = makeRenderer(canvas, true);
  if (made === null) {
    return null;
  }
  const { renderer, scene } = made;
  const camera = new THREE.PerspectiveCamera(40, canvas.width / canvas.height, 0.1, 200);
  camera.up.set(0, 0, -1);   // inertial z down, as the body's
  camera.position.set(-16, 12, -8);
  camera.lookAt(0, 0, 0);
  scene.add(new THREE.AmbientLight(0xffffff, 0.5));
  const sun = new THREE.DirectionalLight(0xffffff, 1.2);
  sun.position.set(-10, 5, -10);
  scene.add(sun);
  scene.add(new THREE.AxesHelper(9));   // inertial axes x red, y green, z blue
  const csm = new THREE.Group();
  const metal = new THREE.MeshStandardMaterial({ color: 0xc8ccd2, metalness: 0.6, roughness: 0.4 });
  // Service module, command module and engine bell along the body's +x (sizes in metres).
  const sm = new THREE.Mesh(new THREE.CylinderGeometry(1.96, 1.96, 7.5, 32), metal);
  sm.rotation.z = -Math.PI / 2;
  sm.position.x = -1.5;
  const cm = new THREE.Mesh(new THREE.ConeGeometry(1.96, 3.5, 32), metal);
  cm.rotation.z = -Math.PI / 2;
  cm.position.x = 4.0;
  const bell = new THREE.Mesh(new THREE.ConeGeometry(1.2, 2.8, 24, 1, true), metal);
  bell.rotation.z = -Math.PI / 2;
  bell.position.x = -6.5;
  csm.add(sm, cm, bell, new THREE.AxesHelper(5));
  // The 16 jets: a nozzle each at its quad, its plume shown while it fires.
  const plumes = {};
  JETS.forEach((jet) => {
    const nozzle = new THREE.Mesh(new THREE.SphereGeometry(0.18, 8, 8),
      new THREE.MeshStandardMaterial({ color: 0x555a60 }));
    nozzle.position.set(...jet.at);
    const plume = new THREE.Mesh(new THREE.ConeGeometry(0.3, 1.6, 12),
      new THREE.MeshBasicMaterial({ color: 0xff8c1a, transparent: true, opacity: 0.85 }));
    // ConeGeometry points along +y: turn it to point along the exhaust.
    plume.quaternion.setFromUnitVectors(new THREE.Vector3(0, -1, 0),
      new THREE.Vector3(...jet.exhaust));
    plume.position.set(...jet.at.map((v, i) => v + 0.8 * jet.exhaust[i]));
    plume.visible = false;
    csm.add(nozzle, plume);
    plumes[jet.name] = plume;
  });
  scene.add(csm);
  return {
    mode: 'webgl',
    draw(q, lit) {
      csm.quaternion.set(q.x, q.y, q.z, q.w);
      Object.entries(plumes).forEach(([name, plume]) => { plume.visible = lit.has(name); });
      renderer.render(scene, camera);
    },
  };
}

function makeFlat(canvas) {
  const g = canvas.getContext('2d');
  const w = canvas.width;
  const h = canvas.height;
  const s = Math.min(w, h) / 2.6;
  return {
    mode: '2d',
    draw(q, lit) {
      g.fillStyle = '#10141a';
      g.fillRect(0, 0, w, h);
      if (THREE === null) {
        g.fillStyle = '#ccc';
        g.fillText('no 3D library: see the numbers', 10, 20);
        return;
      }
      // Body axes seen from the inertial -y side (x right, z down), three.js's math only.
      const quat = new THREE.Quaternion(q.x, q.y, q.z, q.w);
      const axis = (v) => new THREE.Vector3(...v).applyQuaternion(quat);
      const at = (v) => [w / 2 + s * v.x, h / 2 + s * v.z];
      const x = axis([1, 0, 0]);
      g.lineWidth = 14;
      g.strokeStyle = '#9aa3ad';
      g.beginPath();
      g.moveTo(...at(x.clone().multiplyScalar(-0.9)));
      g.lineTo(...at(x.clone().multiplyScalar(0.7)));
      g.stroke();
      [[[1, 0, 0], '#e55'], [[0, 1, 0], '#5c5'], [[0, 0, 1], '#59f']].forEach(([v, color]) => {
        g.lineWidth = 2;
        g.strokeStyle = color;
        g.beginPath();
        g.moveTo(w / 2, h / 2);
        g.lineTo(...at(axis(v)));
        g.stroke();
      });
      JETS.forEach((jet) => {
        const [px, py] = at(new THREE.Vector3(...jet.at).multiplyScalar(0.2).applyQuaternion(quat));
        g.fillStyle = lit.has(jet.name) ? '#ff8c1a' : '#555a60';
        g.beginPath();
        g.arc(px, py, lit.has(jet.name) ? 5 : 3, 0, 2 * Math.PI);
        g.fill();
      });
      g.fillStyle = '#ccc';
      g.fillText('2D view (no WebGL): body axes x red, y green, z blue; jets lit orange', 10, 16);
    },
  };
}

const canvas = $('view');
const attitudeView = (THREE !== null && makeScene(canvas)) || makeFlat(canvas);
view.renderMode = attitudeView.mode;
$('render-mode').textContent = attitudeView.mode === 'webgl' ? '3D (WebGL)' : '2D fallback';


// ---- The FDAI: the body's attitude relative to the platform, q_PB, as a ball -----------------
// The ball is fixed in the platform frame P; the view is the body's, looking along +x with -z
// up. Its pole is the platform's y axis: the latitude of the point under the nose is the MGA,
// the caps beyond 70° amber, beyond 85° red; meridians are the IGA, the rim's pointer the OGA.
const FDAI_FULL_SCALE = 5;   // [deg] and [deg/s]: the needles' full deflection

function ballTexture() {
  const c = document.createElement('canvas');
  c.width = 1024;
  c.height = 512;
  const g = c.getContext('2d');
  const row = (lat) => ((90 - lat) / 180) * c.height;
  const col = (iga) => (((iga + 180) % 360 + 360) % 360 / 360) * c.width;
  g.fillStyle = '#d9d4c3';
  g.fillRect(0, 0, c.width, row(0));
  g.fillStyle = '#2b2f36';
  g.fillRect(0, row(0), c.width, c.height - row(0));
  [[70, 85, '#d99100'], [85, 90, '#d0302a']].forEach(([from, to, color]) => {
    g.fillStyle = color;
    g.fillRect(0, row(to), c.width, row(from) - row(to));
    g.fillRect(0, row(-from), c.width, row(-to) - row(-from));
  });
  g.strokeStyle = '#7c8590';
  g.fillStyle = '#e5e0cf';
  g.font = 'bold 18px monospace';
  for (let lat = -80; lat <= 80; lat += 10) {
    g.lineWidth = lat % 30 === 0 ? 2 : 1;
    g.beginPath();
    g.moveTo(0, row(lat));
    g.lineTo(c.width, row(lat));
    g.stroke();
  }
  for (let iga = -180; iga < 180; iga += 30) {
    g.lineWidth = 2;
    g.beginPath();
    g.moveTo(col(iga), 0);
    g.lineTo(col(iga), c.height);
    g.stroke();
    for (let lat = -60; lat <= 60; lat += 30) {
      g.fillStyle = lat >= 0 ? '#20242a' : '#e5e0cf';
      g.fillText(`${lat === 0 ? iga : lat}`, col(iga) + 4, row(lat) - 4);
    }
  }
  return c;
}

// The overlay both renderers share: the rim's roll scale and pointer, the error and rate
// needles, and the readings as data attributes for a test.
function drawFdaiOverlay(canvas, ball) {
  const g = canvas.getContext('2d');
  const w = canvas.width;
  const r = w * 0.4;
  const cx = w / 2;
  g.clearRect(0, 0, w, w);
  g.strokeStyle = '#9aa3ad';
  g.fillStyle = '#9aa3ad';
  g.font = '10px monospace';
  for (let deg = 0; deg < 360; deg += 10) {
    const a = ((deg - 90) * Math.PI) / 180;
    const inner = r + (deg % 30 === 0 ? 2 : 6);
    g.beginPath();
    g.moveTo(cx + inner * Math.cos(a), cx + inner * Math.sin(a));
    g.lineTo(cx + (r + 12) * Math.cos(a), cx + (r + 12) * Math.sin(a));
    g.stroke();
    if (deg % 90 === 0) {
      g.fillText(String(deg), cx + (r + 15) * Math.cos(a) - 8, cx + (r + 15) * Math.sin(a) + 4);
    }
  }
  if (ball.gimbal) {
    const a = ((ball.gimbal.outer - 90) * Math.PI) / 180;
    g.fillStyle = '#ffd24a';
    g.beginPath();
    g.moveTo(cx + r * Math.cos(a), cx + r * Math.sin(a));
    g.lineTo(cx + (r + 10) * Math.cos(a + 0.05), cx + (r + 10) * Math.sin(a + 0.05));
    g.lineTo(cx + (r + 10) * Math.cos(a - 0.05), cx + (r + 10) * Math.sin(a - 0.05));
    g.fill();
  }
  const clamp = (x) => Math.max(-1, Math.min(1, (x || 0) / FDAI_FULL_SCALE));
  const e = ball.error || {};
  const rate = ball.rate || {};
  g.lineWidth = 3;
  g.strokeStyle = '#ffd24a';
  // Error needles: yaw moves the vertical needle, pitch the horizontal one, roll the top one.
  g.beginPath();
  g.moveTo(cx + clamp(e.z) * r * 0.8, cx - r * 0.8);
  g.lineTo(cx + clamp(e.z) * r * 0.8, cx + r * 0.8);
  g.moveTo(cx - r * 0.8, cx + clamp(e.y) * r * 0.8);
  g.lineTo(cx + r * 0.8, cx + clamp(e.y) * r * 0.8);
  g.moveTo(cx + clamp(e.x) * r * 0.5, cx - r - 2);
  g.lineTo(cx + clamp(e.x) * r * 0.5, cx - r + 22);
  g.stroke();
  // Rate needles: triangles on the bottom (yaw), right (pitch) and top (roll) scales.
  g.fillStyle = '#f8f8f8';
  const tri = (x, y, dx, dy) => {
    g.beginPath();
    g.moveTo(x, y);
    g.lineTo(x + dx - dy, y + dy - dx);
    g.lineTo(x + dx + dy, y + dy + dx);
    g.fill();
  };
  tri(cx + clamp(rate.z) * r, w - 4, 0, -8);
  tri(w - 4, cx + clamp(rate.y) * r, -8, 0);
  tri(cx + clamp(rate.x) * r, 4, 0, 8);
  g.fillStyle = '#ccc';
  g.fillText(`needles ±${FDAI_FULL_SCALE}° · ±${FDAI_FULL_SCALE}°/s`, 4, w - 4);
}

function makeFdaiScene(canvas) {
  const made = makeRenderer(canvas, false);
  if (made === null) {
    return null;
  }
  const { renderer, scene } = made;
  const camera = new THREE.OrthographicCamera(-1.25, 1.25, 1.25, -1.25, 0.1, 10);
  camera.up.set(0, 0, -1);
  camera.position.set(4, 0, 0);
  camera.lookAt(0, 0, 0);
  const ball = new THREE.Mesh(new THREE.SphereGeometry(1, 48, 24),
    new THREE.MeshBasicMaterial({ map: new THREE.CanvasTexture(ballTexture()) }));
  scene.add(ball);
  return {
    mode: 'webgl',
    draw(q) {
      ball.quaternion.set(q.x, q.y, q.z, q.w).invert();   // P to B
      renderer.render(scene, camera);
    },
  };
}

function makeFdaiFlat(canvas) {
  const g = canvas.getContext('2d');
  const w = canvas.width;
  const r = w * 0.4;
  const cx = w / 2;
  // A point of latitude lat (about P's y) and IGA iga, in P.
  const point = (lat, iga) => {
    const m = (lat * Math.PI) / 180;
    const i = (iga * Math.PI) / 180;
    return new THREE.Vector3(Math.cos(i) * Math.cos(m), Math.sin(m), -Math.sin(i) * Math.cos(m));
  };
  return {
    mode: '2d',
    draw(q) {
      g.fillStyle = '#10141a';
      g.fillRect(0, 0, w, w);
      g.fillStyle = '#20242a';
      g.beginPath();
      g.arc(cx, cx, r, 0, 2 * Math.PI);
      g.fill();
      const toB = new THREE.Quaternion(q.x, q.y, q.z, q.w).invert();
      // Screen right is the body's -y, down its +z: as the WebGL camera sees it.
      const line = (pts, color, width) => {
        g.strokeStyle = color;
        g.lineWidth = width;
        g.beginPath();
        let pen = false;
        pts.forEach((p) => {
          const b = p.clone().applyQuaternion(toB);
          if (b.x <= 0) {
            pen = false;
            return;
          }
          const x = cx - r * b.y;
          const y = cx + r * b.z;
          if (pen) { g.lineTo(x, y); } else { g.moveTo(x, y); }
          pen = true;
        });
        g.stroke();
      };
      const parallel = (lat) => Array.from({ length: 73 }, (_, k) => point(lat, k * 5 - 180));
      [[70, '#d99100'], [85, '#d0302a']].forEach(([lat, color]) => {
        for (let l = lat; l < (lat === 70 ? 85 : 90); l += 1.5) {
          line(parallel(l), color, 3);
          line(parallel(-l), color, 3);
        }
      });
      for (let lat = -60; lat <= 60; lat += 10) {
        line(parallel(lat), lat === 0 ? '#e5e0cf' : '#7c8590', lat % 30 === 0 ? 2 : 1);
      }
      for (let iga = -180; iga < 180; iga += 30) {
        line(Array.from({ length: 37 }, (_, k) => point(k * 5 - 90, iga)), '#7c8590', 1);
      }
    },
  };
}

const fdaiCanvas = $('fdai');
let fdaiBall;   // made with the first IMU sample: the ideal vehicle's page never needs it

// Draws the ball and says what it drew: q_PB, the point under the nose in P, the gimbal angles.
function drawFdai(ball) {
  if (fdaiBall === undefined) {
    fdaiBall = (THREE !== null && makeFdaiScene($('fdai-ball')))
      || (THREE !== null && makeFdaiFlat($('fdai-ball'))) || null;
    $('fdai-mode').textContent = fdaiBall === null ? 'no 3D library: numbers only'
      : `q_PB, ${fdaiBall.mode === 'webgl' ? '3D (WebGL)' : '2D fallback'}`;
    fdaiCanvas.dataset.mode = fdaiBall === null ? 'none' : fdaiBall.mode;
  }
  if (ball.q && fdaiBall !== null) {
    fdaiBall.draw(ball.q);
    const nose = new THREE.Vector3(1, 0, 0)
      .applyQuaternion(new THREE.Quaternion(ball.q.x, ball.q.y, ball.q.z, ball.q.w));
    Object.assign(fdaiCanvas.dataset, {
      qW: String(ball.q.w), qX: String(ball.q.x), qY: String(ball.q.y), qZ: String(ball.q.z),
      noseX: String(nose.x), noseY: String(nose.y), noseZ: String(nose.z),
    });
  }
  fdaiCanvas.dataset.valid = String(ball.valid === true);
  if (ball.gimbal) {
    fdaiCanvas.dataset.mga = String(ball.gimbal.middle);
  }
  drawFdaiOverlay(fdaiCanvas, ball);
}

// ---- Plots --------------------------------------------------------------------------------

function series(label, color, dash) {
  return { label, stroke: color, width: 1.5, dash, spanGaps: true };
}
function makePlot(id, title, labels, extraAxes) {
  if (uPlot === null) {
    return null;
  }
  const el = $(id);
  const data = [[], ...labels.map(() => [])];
  const plot = new uPlot({
    title, width: el.clientWidth || 700, height: 170,
    series: [{ label: 't [s]' }, ...labels],
    axes: [{}, { size: 64 }, ...(extraAxes || [])],   // room for "-5,000"
    scales: { x: { time: false } },
  }, data, el);
  return { plot, data };
}
const plots = {
  euler: makePlot('plot-euler', 'Euler 3-2-1 [deg]: actual (solid), commanded (dashed)', [
    series('roll', '#e55'), series('pitch', '#5c5'), series('yaw', '#59f'),
    series('roll cmd', '#e55', [6, 4]), series('pitch cmd', '#5c5', [6, 4]),
    series('yaw cmd', '#59f', [6, 4])]),
  error: makePlot('plot-error', 'error angle [deg]', [series('error', '#fc3')]),
  torque: makePlot('plot-torque', 'torque [N·m] and jets on', [
    series('x', '#e55'), series('y', '#5c5'), series('z', '#59f'),
    { label: 'jets on', stroke: '#f8f', scale: 'jets', show: false, paths: uPlot && uPlot.paths.stepped({ align: 1 }) }],
  [{ scale: 'jets', side: 1, grid: { show: false } }]),
  mga: makePlot('plot-mga', 'middle gimbal angle [deg] against 70° and 85°', [
    series('MGA', '#fc3'), series('70°', '#d99100', [6, 4]), series('85°', '#d0302a', [6, 4]),
    series('-70°', '#d99100', [6, 4]), series('-85°', '#d0302a', [6, 4])]),
};
$('plots-missing').hidden = uPlot !== null;
view.points = () => Object.fromEntries(Object.entries(plots).map(([k, p]) => [k, p ? p.data[0].length : 0]));
let jetsShown = false;

function push(p, values) {
  if (p === null) {
    return;
  }
  p.data.forEach((column, i) => column.push(values[i]));
  if (p.data[0].length > MAX_POINTS) {
    p.data.forEach((column) => column.splice(0, p.data[0].length - MAX_POINTS));
  }
}
function clearPlots() {
  Object.values(plots).forEach((p) => p && p.data.forEach((c) => { c.length = 0; }));
}

// ---- Messages -----------------------------------------------------------------------------

const nowMs = () => performance.timeOrigin + performance.now();
const fixed = (x, n) => (typeof x === 'number' ? x.toFixed(n) : '–');

function seconds(m) {
  if (view.t0 === null) {
    view.t0 = m.t;
  }
  return (m.t - view.t0) / 1000;
}

function onState(m) {
  view.latest = m;
  const e = m.data.page && m.data.page.euler321_deg;
  const c = view.commanded;
  if (e) {
    push(plots.euler, [seconds(m), e.roll, e.pitch, e.yaw,
      c ? c.roll : null, c ? c.pitch : null, c ? c.yaw : null]);
  }
}

function onTelemetry(m) {
  view.telemetry = m;
  const d = m.data;
  const t = seconds(m);
  push(plots.error, [t, d.page ? d.page.error_angle_deg : null]);
  push(plots.torque, [t, d.torque_B.x, d.torque_B.y, d.torque_B.z, d.jets_on]);
  if (d.jets_on > 0 && !jetsShown && plots.torque) {
    jetsShown = true;
    plots.torque.plot.setSeries(4, { show: true });
  }
}

function showCsm() {
  if ($('csm-panel').hidden) {
    $('csm-panel').hidden = false;
    $('plot-mga').hidden = false;
    if (plots.mga) {
      plots.mga.plot.setSize({ width: $('plot-euler').clientWidth || 700, height: 170 });
    }
  }
}

function onImu(m) {
  view.imu = m;
  showCsm();
  const g = m.data.page && m.data.page.gimbal_deg;
  push(plots.mga, [seconds(m), g ? g.middle : null, 70, 85, -70, -85]);
  if (g) {
    view.mgaLast = g.middle;
  }
}

function onJets(m) {
  view.jets = m;
  showCsm();
  view.lit = new Set((m.data.page && m.data.page.lit) || []);
  view.lit.forEach((name) => view.jetsSeenLit.add(name));
}

function prependRow(tbody, cells, status) {
  const tr = document.createElement('tr');
  cells.forEach((text) => {
    const td = document.createElement('td');
    td.textContent = text;
    tr.appendChild(td);
  });
  if (status) {
    tr.dataset.status = status;
  }
  tbody.insertBefore(tr, tbody.firstChild);
  while (tbody.rows.length > MAX_ROWS) {
    tbody.deleteRow(tbody.rows.length - 1);
  }
}

function onEvent(m) {
  const d = m.data;
  const p = d.page || {};
  prependRow($('events'), [`${d.run}/${d.step}`, p.severity_name || d.severity,
    p.name || `event ${d.id}`, d.values.map((v) => fixed(v, 4)).join(', ')], p.severity_name);
}

function onResponse(m) {
  const p = m.data.page || {};
  if (p.target_euler321_deg) {
    view.commanded = p.target_euler321_deg;
  }
  prependRow($('responses'), [String(m.data.seq), p.name || `opcode ${m.data.opcode}`,
    p.status || String(m.data.status), p.reason || ''], p.status);
  // The answer to the command shown with an unknown outcome, come late.
  const result = $('cmd-result');
  if (result.dataset.status === 'OUTCOME_UNKNOWN' && result.dataset.seq === String(m.data.seq)) {
    result.dataset.status = p.status || 'ERROR';
    result.textContent = `${p.name || m.data.opcode} seq ${m.data.seq}: ${p.status}, answered late${p.reason ? ` (${p.reason})` : ''}`;
  }
}

function onMessage(m) {
  view.messages += 1;
  switch (m.topic) {
    case 'acs/state': onState(m); break;
    case 'acs/telemetry': onTelemetry(m); break;
    case 'acs/imu': onImu(m); break;
    case 'acs/jets': onJets(m); break;
    case 'acs/target':
      if (m.data.page && m.data.page.euler321_deg) {
        view.commanded = m.data.page.euler321_deg;
      }
      break;
    case 'acs/event': onEvent(m); break;
    case 'acs/command_response': onResponse(m); break;
    default: break;
  }
}

function setText(id, text) {
  const el = $(id);
  if (el.textContent !== text) {
    el.textContent = text;
  }
}

function showNumbers() {
  const s = view.latest && view.latest.data;
  if (s) {
    const p = s.page || {};
    setText('run', String(s.run));
    setText('step', String(s.step));
    setText('time', fixed(s.t_s, 2));
    ['w', 'x', 'y', 'z'].forEach((k) => setText(`q-${k}`, fixed(s.q_NB[k], 6)));
    if (p.euler321_deg) {
      ['roll', 'pitch', 'yaw'].forEach((k) => setText(`att-${k}`, fixed(p.euler321_deg[k], 3)));
    }
    if (p.omega_deg_s) {
      ['x', 'y', 'z'].forEach((k) => setText(`omega-${k}`, fixed(p.omega_deg_s[k], 4)));
    }
  }
  const c = view.commanded;
  ['roll', 'pitch', 'yaw'].forEach((k) => setText(`cmd-${k}`, c ? fixed(c[k], 3) : '–'));
  const tm = view.telemetry && view.telemetry.data;
  if (tm) {
    const p = tm.page || {};
    setText('error-angle', fixed(p.error_angle_deg, 4));
    ['x', 'y', 'z'].forEach((k) => setText(`torque-${k}`, fixed(tm.torque_B[k], 1)));
    setText('mode', p.mode_name || String(tm.mode));
    ['standby', 'track', 'safe'].forEach((name) => {
      $(`mode-${name}`).dataset.on = String((p.mode_name || '').toLowerCase() === name);
    });
    setText('faults', `0x${tm.faults.toString(16).padStart(2, '0')}`);
    FAULTS.forEach((_, bit) => { $(`fault-${bit}`).dataset.on = String(((tm.faults >> bit) & 1) === 1); });
    $('lamp-gimbal-warning').dataset.on = String(((tm.faults >> 4) & 1) === 1);
    $('lamp-gimbal-alarm').dataset.on = String(((tm.faults >> 5) & 1) === 1);
    setText('cnt-rejected-states', String(tm.rejected_states));
    setText('cnt-rejected-targets', String(tm.rejected_targets));
    setText('cnt-stale-steps', String(tm.stale_steps));
    setText('cnt-jets-on', String(tm.jets_on));
    setText('cnt-jet-firings', String(tm.jet_firings));
    setText('cnt-commands', `${tm.commands_accepted} / ${tm.commands_rejected}`);
    setText('csm-firings', String(tm.jet_firings));
    if (p.omega_est_deg_s) {
      ['x', 'y', 'z'].forEach((k) => setText(`rate-est-${k}`, fixed(p.omega_est_deg_s[k], 3)));
    }
  }
  if (s && s.page && s.page.omega_deg_s) {
    ['x', 'y', 'z'].forEach((k) => setText(`rate-true-${k}`, fixed(s.page.omega_deg_s[k], 3)));
  }
  const imu = view.imu && view.imu.data.page;
  if (imu) {
    const g = imu.gimbal_deg;
    ['outer', 'inner', 'middle'].forEach((k) => setText(`gimbal-${k}`, g ? fixed(g[k], 2) : '–'));
    $('lamp-imu-valid').dataset.on = String(imu.imu_valid === true);
    $('lamp-imu-lost').dataset.on = String(imu.imu_valid === false);
    $('mga-needle').style.left = g ? `${(Math.min(Math.abs(g.middle), 90) / 90) * 100}%` : '100%';
  }
  const jets = view.jets && view.jets.data.page;
  if (jets) {
    JETS.forEach(({ name }) => { $(`jet-${name}`).dataset.on = String(view.lit.has(name)); });
    setText('csm-propellant', fixed(jets.propellant_used_kg, 3));
  }
}

function onBatch(messages, history) {
  messages.forEach(onMessage);
  showNumbers();
  if (!history && !view.replay) {
    // The latency of each state of the batch: its writer's stamp to its value in the DOM.
    const shown = nowMs();
    messages.forEach((m) => {
      if (m.topic === 'acs/state' && typeof m.src_t === 'number') {
        view.latencies.push(shown - m.src_t);
      }
    });
    if (view.latencies.length > MAX_LATENCIES) {
      view.latencies.splice(0, view.latencies.length - MAX_LATENCIES);
    }
  }
  view.dirty = true;
}

// ---- Connection: reconnects by itself --------------------------------------------------------

let retryMs = 500;
function setConn(state, text) {
  const el = $('conn');
  el.dataset.state = state;
  el.textContent = text;
}

function onHello(h) {
  view.replay = h.replay;
  view.latest = null;
  view.telemetry = null;
  view.commanded = null;
  view.t0 = null;
  view.imu = null;
  view.jets = null;
  view.lit = new Set();
  clearPlots();
  $('events').replaceChildren();
  $('responses').replaceChildren();
  $('replay-badge').hidden = !h.replay;
  $('token-row').hidden = !h.token_required;
  setText('source', h.source);
  setConn(h.replay ? 'replay' : 'live', h.replay ? (h.replay_ended ? 'replay ended' : 'replay') : 'live');
}

// Off loopback the stream needs the token too; a browser sets no headers on a WebSocket, so
// the page offers it as the subprotocol acs-token.HEX (interfaces/ICD.md, "Ground console: HTTP").
let streamNeedsToken = false;
let waitingForToken = false;
const hexOf = (text) => [...new TextEncoder().encode(text)]
  .map((b) => b.toString(16).padStart(2, '0')).join('');

function connect() {
  waitingForToken = streamNeedsToken && !$('token').value;
  if (waitingForToken) {
    setConn('disconnected', 'the stream needs the token: enter it');
    return;
  }
  setConn('connecting', 'connecting');
  const ws = new WebSocket(`ws://${location.host}/ws`,
    streamNeedsToken ? [`acs-token.${hexOf($('token').value)}`] : []);
  ws.onmessage = (event) => {
    const m = JSON.parse(event.data);
    if (m.type === 'hello') {
      retryMs = 500;
      onHello(m);
    } else if (m.type === 'batch') {
      onBatch(m.messages, m.history);
    } else if (m.type === 'replay_end') {
      setConn('replay', 'replay ended');
    }
  };
  ws.onclose = () => {
    setConn('disconnected', `disconnected: retrying in ${(retryMs / 1000).toFixed(1)} s`);
    setTimeout(connect, retryMs);
    retryMs = Math.min(retryMs * 2, 4000);
  };
}

// ---- Commands, from the dictionary ---------------------------------------------------------

let dictionary = { commands: [] };

function argInput(arg) {
  const wrap = document.createElement('label');
  const isAngle = (arg.unit || '').startsWith('rad');
  const shownUnit = isAngle ? `deg${arg.unit.slice(3)}` : arg.unit;
  let input;
  // acs-dictionary names an argument's enumeration; its values are listed once, by name.
  const choices = arg.enumeration
    && (dictionary.enumerations || []).find((e) => e.name === arg.enumeration);
  if (choices) {
    input = document.createElement('select');
    choices.values.forEach((v) => { input.add(new Option(v.name, String(v.value))); });
  } else {
    input = document.createElement('input');
    input.type = 'number';
    input.step = 'any';
    input.required = true;
  }
  input.id = `arg-${arg.name}`;
  input.dataset.name = arg.name;
  input.dataset.unit = isAngle ? shownUnit : '';
  wrap.append(`${arg.name} `, input, ` ${shownUnit || ''}`);
  return wrap;
}

function showArgs() {
  const spec = dictionary.commands.find((c) => c.name === $('cmd-name').value);
  $('cmd-args').replaceChildren(...((spec && spec.arguments) || []).map(argInput));
}

async function loadDictionary() {
  const res = await fetch('/dictionary');
  dictionary = await res.json();
  $('cmd-name').replaceChildren(...dictionary.commands.map((c) => new Option(c.name, c.name)));
  showArgs();
}

async function sendCommand(event) {
  event.preventDefault();
  const args = {};
  document.querySelectorAll('#cmd-args [data-name]').forEach((el) => {
    const value = Number(el.value);
    args[el.dataset.name] = el.dataset.unit ? { value, unit: el.dataset.unit } : value;
  });
  const headers = { 'Content-Type': 'application/json' };
  if (!$('token-row').hidden && $('token').value) {
    headers.Authorization = `Bearer ${$('token').value}`;
  }
  const result = $('cmd-result');
  result.dataset.status = 'pending';
  result.textContent = `${$('cmd-name').value}: sent…`;
  try {
    const res = await fetch('/command', {
      method: 'POST', headers, body: JSON.stringify({ opcode: $('cmd-name').value, args }),
    });
    const body = await res.json();
    const status = body.status || 'ERROR';
    result.dataset.status = status;
    result.dataset.seq = String(body.seq);
    result.textContent = body.error
      ? `${$('cmd-name').value}: ${body.error}`
      : `${body.name || body.opcode} seq ${body.seq}: ${status}${body.reason ? ` (${body.reason})` : ''}`;
  } catch (e) {
    result.dataset.status = 'ERROR';
    result.textContent = `no answer from the bridge: ${e.message}`;
  }
}

// ---- Start -----------------------------------------------------------------------------------

FAULTS.forEach((name, bit) => {
  const lamp = document.createElement('span');
  lamp.className = 'lamp';
  lamp.id = `fault-${bit}`;
  lamp.textContent = name;
  $('fault-lamps').appendChild(lamp);
});
Object.keys(QUAD_DEG).forEach((quad) => {
  const row = document.createElement('span');
  row.className = 'quad';
  const label = document.createElement('b');
  label.textContent = quad;
  row.appendChild(label);
  [1, 2, 3, 4].forEach((n) => {
    const lamp = document.createElement('span');
    lamp.className = 'lamp';
    lamp.id = `jet-${quad}${n}`;
    lamp.textContent = `${quad}${n}`;
    row.appendChild(lamp);
  });
  $('jets').appendChild(row);
});
$('cmd-name').addEventListener('change', showArgs);
$('cmd-form').addEventListener('submit', sendCommand);
loadDictionary().catch((e) => { $('dictionary-note').textContent = `no dictionary: ${e.message}`; });
$('token').addEventListener('change', () => { if (waitingForToken) { connect(); } });
fetch('/status').then((res) => res.json()).then((s) => {
  streamNeedsToken = s.stream_token_required === true;
  $('token-row').hidden = !s.token_required;
}).catch(() => { /* the stream's retries say it */ }).finally(connect);

// Redraws at a bounded rate, whatever the data rate: the attitude at 20 Hz, the plots and
// the latency figure at 5 Hz (each plot redraw walks every point).
const last = { attitude: 0, plots: 0 };
function frame(time) {
  if (view.dirty && time - last.attitude >= 50) {
    const q = view.latest && view.latest.data.q_NB;
    if (q && typeof q.w === 'number') {
      attitudeView.draw(q, view.lit);
    }
    const imu = view.imu && view.imu.data.page;
    const tm = view.telemetry && view.telemetry.data.page;
    if (imu) {
      drawFdai({ q: imu.q_PB, gimbal: imu.gimbal_deg, valid: imu.imu_valid,
        error: tm && tm.attitude_error_deg, rate: tm && tm.omega_est_deg_s });
    }
    last.attitude = time;
  }
  if (view.dirty && time - last.plots >= 200) {
    Object.values(plots).forEach((p) => p && p.plot.setData(p.data));
    const recent = view.latencies.slice(-500).sort((a, b) => a - b);
    setText('latency', recent.length ? fixed(recent[Math.floor(recent.length / 2)], 1) : '–');
    setText('latency-n', String(recent.length));
    last.plots = time;
    view.dirty = false;
  }
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
