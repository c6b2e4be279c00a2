// The ground console page: draws what acs-ground streams and sends commands to it. Every
// number it shows comes ready from the bridge (angles in degrees, names, reasons): the page
// does no rotation or unit arithmetic of its own except the degree form of an angle the
// operator types, which it sends with its unit for the bridge to convert.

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
};
window.acsConsole = view;   // for the tests: latencies, message count, render mode

// ---- The attitude view: three.js when WebGL works, else a 2D drawing ----------------------

function makeScene(canvas) {
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
  } catch {
    return null;
  }
  renderer.setSize(canvas.width, canvas.height, false);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x10141a);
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
  scene.add(csm);
  return {
    mode: 'webgl',
    draw(q) {
      csm.quaternion.set(q.x, q.y, q.z, q.w);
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
    draw(q) {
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
      g.fillStyle = '#ccc';
      g.fillText('2D view (no WebGL): body axes x red, y green, z blue', 10, 16);
    },
  };
}

const canvas = $('view');
const attitudeView = (THREE !== null && makeScene(canvas)) || makeFlat(canvas);
view.renderMode = attitudeView.mode;
$('render-mode').textContent = attitudeView.mode === 'webgl' ? '3D (WebGL)' : '2D fallback';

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
      attitudeView.draw(q);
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
