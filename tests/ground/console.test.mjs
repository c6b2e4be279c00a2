// The console live on a real SIL pair (acs-fsw and acs-plant in real time, on the test's own
// domain) in a real headless Chromium: live steps and attitude, events a late bridge still
// gets, the history a late page draws, a lagging page dropped while the bus goes on, the
// recording read back by @mcap/core, the page reconnecting to a restarted bridge, and
// replays of our recording and of one written by @mcap/core itself.
import assert from 'node:assert/strict';
import { mkdirSync, rmSync } from 'node:fs';
import { open } from 'node:fs/promises';
import net from 'node:net';
import path from 'node:path';
import { after, before, test } from 'node:test';

import { McapWriter } from '@mcap/core';

import {
  artifacts, bin, canvasColours, domain, euler321Deg, launchBrowser, numberOf, openConsole,
  postCommand, readMcap, sleep, start, startBridge, statusOf, stopAll, textOf, upgradeRequest,
  waitForStates, waitUntil,
} from './lib.mjs';

const work = path.join(artifacts, 'console');
const recording = path.join(work, 'live.mcap');
const target = { roll: 30, pitch: 20, yaw: -40 };
let fsw;
let plant;
let probe;
let bridge;
let browser;
let page;

before(async () => {
  rmSync(work, { recursive: true, force: true });
  mkdirSync(work, { recursive: true });
  // Events written before any bridge exists: acs/event is transient-local, so a bridge that
  // starts later must still get them.
  probe = start('ground_probe', [`${bin}/ground_probe`, '--domain', domain, '--events', '3']);
  await probe.waitFor(/ready/);
  fsw = start('acs-fsw', [`${bin}/acs-fsw`, '--domain', domain, '--error', 'manifold', '--quiet']);
  plant = start('acs-plant', [`${bin}/acs-plant`, '--domain', domain, '--mode', 'realtime',
    '--duration', '3600', '--error', 'manifold',
    '--target-euler-deg', `${target.roll},${target.pitch},${target.yaw}`]);
  bridge = await startBridge(['--domain', domain, '--record', recording, '--history-s', '60']);
  await waitForStates(bridge);
  // The plant wrote its target before this bridge existed: transient-local, it must still come
  // (the recording's replay below draws it).
  await waitUntil(async () => (await statusOf(bridge)).messages['acs/target'] >= 1, 15000,
    'the transient-local target at the bridge');
  browser = await launchBrowser();
});

after(async () => {
  if (browser) {
    await browser.close();
  }
  await stopAll([bridge, plant, fsw, probe]);
});

//! Waits until the page is live and shows a step; returns it.
async function liveStep(p) {
  await waitUntil(async () => (await textOf(p, 'conn')) === 'live', 15000, 'the page live');
  return waitUntil(async () => {
    const step = await numberOf(p, 'step');
    return Number.isInteger(step) && step;
  }, 15000, 'a step on the page');
}

test('the page shows live steps and the attitude the plant flies to', async () => {
  page = await openConsole(browser, bridge.url);
  const first = await liveStep(page);
  await sleep(2000);
  const second = await numberOf(page, 'step');
  // 50 Hz for 2 s is 100 steps; at least a fifth of that on a loaded machine.
  assert.ok(second - first >= 20, `steps ${first} -> ${second} in 2 s`);
  // The ideal vehicle settles on the target within seconds (the study's trial 3 figures):
  // the attitude shown is the target's, to the display's 0.001 deg, as is the commanded one.
  await waitUntil(async () => (await numberOf(page, 'error-angle')) < 0.002, 60000,
    'the error angle below 0.002 deg');
  for (const k of ['roll', 'pitch', 'yaw']) {
    assert.ok(Math.abs((await numberOf(page, `att-${k}`)) - target[k]) < 0.01, k);
    assert.equal(await numberOf(page, `cmd-${k}`), target[k], `commanded ${k}`);
  }
  assert.equal(await page.getAttribute('#mode-track', 'data-on'), 'true');
  assert.equal(await page.getAttribute('#lamp-gimbal-alarm', 'data-on'), 'false');
  assert.match(await textOf(page, 'render-mode'), /3D \(WebGL\)|2D fallback/);
  assert.deepEqual(page.errors, []);
  assert.deepEqual(page.consoleErrors, [], 'no resource refused, no policy violated');
  await page.screenshot({ path: path.join(artifacts, 'console-live.png'), fullPage: true });
});

test('without WebGL the page draws the attitude in 2D and shows the same numbers', async () => {
  const flat = await launchBrowser(['--disable-webgl']);
  try {
    const p = await openConsole(flat, bridge.url);
    await liveStep(p);
    assert.equal(await textOf(p, 'render-mode'), '2D fallback');
    // The drawing is there: the canvas holds more than its background colour.
    const colours = await canvasColours(p, 'view', 97);
    assert.ok(colours > 3, `${colours} colours on the canvas`);
    for (const k of ['roll', 'pitch', 'yaw']) {
      assert.ok(Math.abs((await numberOf(p, `att-${k}`)) - target[k]) < 0.01, k);
    }
    await p.screenshot({ path: path.join(artifacts, 'console-2d.png') });
  } finally {
    await flat.close();
  }
});

test('events written before the bridge started are in the event log', async () => {
  const rows = await page.$$eval('#events tr', (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
  // The probe's (run 1, id 7, named by the flight dictionary); the FSW raises its own too.
  const probeEvents = rows.filter((r) => /^1\/[0-9]+$/.test(r[0]) && r[2] === 'GIMBAL_ALARM_ON');
  assert.equal(probeEvents.length, 3, JSON.stringify(rows));
  // Newest first: k = 3, 2, 1 with values k, 2k, 3k, 4k.
  probeEvents.forEach((r, i) => {
    const k = 3 - i;
    assert.equal(r[1], 'WARNING_LO');
    assert.equal(r[3], [k, 2 * k, 3 * k, 4 * k].map((v) => v.toFixed(4)).join(', '));
  });
});

test('a page opened later draws the history first', async () => {
  await sleep(3000);
  const late = await openConsole(browser, bridge.url);
  await liveStep(late);
  const points = await late.evaluate(() => window.acsConsole.points());
  const shown = await late.evaluate(() => window.acsConsole.latest.t - window.acsConsole.t0);
  // It was live for more than 5 s before this page opened: at 50 Hz that is > 250 points,
  // which no page that started from its own opening could have had at once.
  assert.ok(points.euler > 250 && points.error > 250, JSON.stringify(points));
  assert.ok(shown > 5000, `history spans ${shown} ms`);
  await late.close();
});

test('a page that stops reading is dropped; the bus and the other pages go on', async () => {
  const socket = net.connect(bridge.port, '127.0.0.1');
  await new Promise((resolve) => socket.on('connect', resolve));
  socket.write(upgradeRequest(bridge, bridge.origin));
  socket.pause();   // never reads again: the kernel buffers fill, then the bridge's queue
  const dropped = await waitUntil(async () => {
    const s = await statusOf(bridge);
    return s.pages_dropped >= 1 && s;
  }, 90000, 'the lagging page dropped');
  socket.destroy();
  assert.ok(dropped.pages_served >= 3);
  const before = await numberOf(page, 'step');
  await sleep(1000);
  assert.ok((await numberOf(page, 'step')) > before, 'the first page still live');
  assert.equal(plant.code, undefined, 'the plant still running');
});

test('SIGTERM ends the bridge with a summary; the recording reads back with @mcap/core', async () => {
  await sleep(1000);
  const { code } = await bridge.stop('SIGTERM');
  assert.equal(code, 0, bridge.err);
  const summary = bridge.out.trim().split('\n').pop();
  assert.match(summary, /^acs-ground: stopped; [0-9]+ messages \(acs\/state [0-9]+, acs\/torque/);
  const mcap = await readMcap(recording);
  const stats = mcap.indexed.statistics;
  assert.equal(Number(stats.messageCount), mcap.messages.length);
  assert.equal(mcap.dataEnd.dataSectionCrc, mcap.dataCrc, 'data section CRC');
  const topics = [...mcap.indexed.channelsById.values()].map((c) => c.topic).sort();
  assert.deepEqual(topics, ['acs/command', 'acs/command_response', 'acs/event', 'acs/imu',
    'acs/jets', 'acs/state', 'acs/target', 'acs/telemetry', 'acs/torque']);
  const recorded = Number(summary.match(/^acs-ground: stopped; ([0-9]+) messages/)[1]);
  assert.equal(mcap.messages.length, recorded);
  // Each message has every field its schema requires, and no page annotations.
  const schemaOf = new Map();
  for (const c of mcap.indexed.channelsById.values()) {
    schemaOf.set(c.topic, JSON.parse(new TextDecoder().decode(mcap.indexed.schemasById.get(c.schemaId).data)));
  }
  for (const m of mcap.messages) {
    for (const field of schemaOf.get(m.topic).required) {
      assert.ok(field in m.data, `${m.topic} lacks ${field}`);
    }
    assert.ok(!('page' in m.data));
  }
  const states = mcap.messages.filter((m) => m.topic === 'acs/state');
  for (let i = 1; i < states.length; i += 1) {
    assert.ok(states[i].data.step > states[i - 1].data.step || states[i].data.run !== states[i - 1].data.run);
    assert.ok(states[i].logTime >= states[i - 1].logTime);
  }
  // The probe's three (run 1) and the FSW's own (its run is the plant's, never 1 here).
  const events = mcap.messages.filter((m) => m.topic === 'acs/event');
  assert.equal(events.filter((m) => m.data.run === 1).length, 3);
  assert.ok(events.every((m) => m.data.run === 1 || m.data.run === states[0].data.run));
  const minutes = Number(states[states.length - 1].logTime - states[0].logTime) / 60e9;
  console.log(`recording: ${mcap.size} bytes, ${mcap.messages.length} messages over ${minutes.toFixed(2)} min: ${(mcap.size / minutes / 1e6).toFixed(2)} MB/min`);
});

test('the page reconnects by itself to a restarted bridge, also after a kill -9', async () => {
  await waitUntil(async () => (await page.getAttribute('#conn', 'data-state')) === 'disconnected',
    10000, 'the page seeing the bridge gone');
  for (const signal of ['SIGKILL', null]) {
    bridge = await startBridge(['--domain', domain, '--port', String(bridge.port)]);
    const first = await liveStep(page);
    await waitUntil(async () => (await numberOf(page, 'step')) > first + 10, 10000, 'steps again');
    if (signal) {
      await bridge.stop(signal);
      await waitUntil(async () => (await page.getAttribute('#conn', 'data-state')) === 'disconnected',
        10000, 'the page seeing the killed bridge gone');
    }
  }
  assert.deepEqual(page.errors, []);
});

test('a recording replays into the page, which shows it as a replay', async () => {
  await bridge.stop('SIGTERM');
  const mcap = await readMcap(recording);
  const states = mcap.messages.filter((m) => m.topic === 'acs/state');
  const last = states[states.length - 1].data;
  const lastTarget = mcap.messages.filter((m) => m.topic === 'acs/target').pop().data;
  const replay = await startBridge(['--replay', recording, '--replay-speed', '8']);
  try {
    const p = await openConsole(browser, replay.url);
    // 'replay', or already 'replay ended' when the page took longer than the replay to connect.
    await waitUntil(async () => /^replay/.test(await textOf(p, 'conn')), 10000, 'replay shown');
    assert.equal(await p.isVisible('#replay-badge'), true);
    const seen = await waitUntil(async () => numberOf(p, 'step'), 10000, 'a replayed step');
    assert.ok(states.some((m) => m.data.step === seen), `step ${seen} is a recorded one`);
    await waitUntil(async () => (await textOf(p, 'conn')) === 'replay ended', 120000, 'the end');
    // The last recorded state, drawn as it was: its step, and its attitude by the closed form.
    // A page that connected after the end draws it from the history, batch after batch.
    await waitUntil(async () => (await numberOf(p, 'step')) === last.step, 30000,
      `the last recorded step ${last.step} drawn`);
    const e = euler321Deg(last.q_NB);
    const c = euler321Deg(lastTarget.q_ND);
    for (const k of ['roll', 'pitch', 'yaw']) {
      assert.ok(Math.abs((await numberOf(p, `att-${k}`)) - e[k]) <= 0.0006, `replayed ${k}`);
      assert.ok(Math.abs((await numberOf(p, `cmd-${k}`)) - c[k]) <= 0.0006, `commanded ${k}`);
    }
    const recorded = (await readMcap(recording)).messages.filter((m) => m.topic === 'acs/event');
    await waitUntil(async () => (await p.$$('#events tr')).length === recorded.length, 10000,
      `the ${recorded.length} recorded events listed`);
    const refused = await postCommand(replay, { opcode: 'NOOP' });
    assert.equal(refused.status, 503);
    assert.match(refused.json.error, /replay has no bus/);
    await p.screenshot({ path: path.join(artifacts, 'console-replay.png'), fullPage: true });
    await p.close();
  } finally {
    await replay.stop();
  }
});

test('a chunked recording written by @mcap/core itself replays too', async () => {
  // 200 states turning about z by 0.5 deg a step: the last one has yaw 99.5 deg.
  const file = path.join(work, 'foreign.mcap');
  const fh = await open(file, 'w');
  let position = 0n;
  const writable = {
    position: () => position,
    write: async (buffer) => { await fh.write(buffer); position += BigInt(buffer.byteLength); },
  };
  const writer = new McapWriter({ writable, chunkSize: 4096 });
  await writer.start({ profile: '', library: 'test' });
  const schemaId = await writer.registerSchema({ name: 'acs::AttitudeState', encoding: 'jsonschema', data: new TextEncoder().encode('{}') });
  const channelId = await writer.registerChannel({ topic: 'acs/state', schemaId, messageEncoding: 'json', metadata: new Map() });
  const t0 = 1700000000000000000n;
  for (let k = 0; k < 200; k += 1) {
    const half = (0.5 * k * Math.PI) / 360;
    const data = { run: 1, step: k, t_s: k * 0.02, q_NB: { w: Math.cos(half), x: 0, y: 0, z: Math.sin(half) }, omega_BN_B: { x: 0, y: 0, z: 0 } };
    await writer.addMessage({ channelId, sequence: k, logTime: t0 + BigInt(k) * 20000000n, publishTime: 0n, data: new TextEncoder().encode(JSON.stringify(data)) });
  }
  await writer.end();
  await fh.close();
  const replay = await startBridge(['--replay', file, '--replay-speed', '50']);
  try {
    const p = await openConsole(browser, replay.url);
    await waitUntil(async () => (await textOf(p, 'conn')) === 'replay ended', 30000, 'the end');
    // Played in 80 ms, maybe before the page connected: then it comes as the history.
    await waitUntil(async () => (await numberOf(p, 'step')) === 199, 10000, 'the last step');
    assert.ok(Math.abs((await numberOf(p, 'att-yaw')) - 99.5) <= 0.0006);
    assert.ok(Math.abs(await numberOf(p, 'att-roll')) <= 0.0006);
    await p.close();
  } finally {
    await replay.stop();
  }
});
