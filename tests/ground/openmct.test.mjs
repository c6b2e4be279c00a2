// NASA's Open MCT on the bridge (/openmct/) in a real headless Chromium, against a real SIL
// pair: its tree is the dictionary's telemetry channels, a plot of the error angle gets live
// values, a historical request answers what the bridge holds, and under --replay the same
// from the recording; the view's files keep the page's rules (Host, paths) and their policy.
import assert from 'node:assert/strict';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import {
  addNetns, artifacts, bin, domain, launchBrowser, rawExchange, readMcap, request, start,
  startBridge, stopAll, waitForStates, waitUntil,
} from './lib.mjs';

const work = path.join(artifacts, 'openmct');
const recording = path.join(work, 'live.mcap');
const integerMax = { u8: 2 ** 8 - 1, u16: 2 ** 16 - 1, u32: 2 ** 32 - 1, u64: 2 ** 64 - 1 };
let fsw;
let plant;
let bridge;
let replay;
let browser;
let dictionary;
let view;        // the Open MCT view of the live bridge, one load for its tests
let window10s;   // a historical request of Open MCT's, kept for the recording's comparison

before(async () => {
  rmSync(work, { recursive: true, force: true });
  mkdirSync(work, { recursive: true });
  fsw = start('acs-fsw', [`${bin}/acs-fsw`, '--domain', domain, '--error', 'manifold', '--quiet']);
  plant = start('acs-plant', [`${bin}/acs-plant`, '--domain', domain, '--mode', 'realtime',
    '--duration', '3600', '--error', 'manifold', '--target-euler-deg', '30,20,-40']);
  bridge = await startBridge(['--domain', domain, '--record', recording]);
  await waitForStates(bridge);
  dictionary = (await request(`${bridge.origin}/dictionary`,
    { headers: { Host: `127.0.0.1:${bridge.port}` } })).json;
  browser = await launchBrowser();
  view = await openView(bridge);
});

after(async () => {
  if (browser) {
    await browser.close();
  }
  await stopAll([replay, bridge, plant, fsw]);
});

//! The Open MCT view of a bridge, started (its tree shown), its errors collected.
async function openView(b) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  page.errors = [];
  page.on('pageerror', (e) => page.errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') { page.errors.push(m.text()); } });
  // Open MCT is 4.4 MB of script: on a loaded machine its load takes a while.
  await page.goto(`${b.url}openmct/`, { timeout: 90000 });
  await page.waitForSelector('.c-tree__item:has-text("ACS telemetry")', { timeout: 60000 });
  return page;
}

//! Shows the error angle's plot (Open MCT's default view of a channel).
async function plotErrorAngle(page) {
  await page.evaluate(() => { location.hash = '#/browse/acs:telemetry/acs:error_angle'; });
  await page.waitForSelector('.gl-plot canvas', { timeout: 30000 });
}

//! What Open MCT's telemetry API answers for a channel over [start, end], the time conductor
//! set to those fixed bounds (as an operator looking back sets it).
function requestIn(page, channel, start, end) {
  return page.evaluate(async ({ key, start: s, end: e }) => {
    openmct.time.setMode('fixed', { start: s, end: e });
    const o = await openmct.objects.get({ namespace: 'acs', key });
    return openmct.telemetry.request(o, { start: s, end: e });
  }, { key: channel, start, end });
}

//! The bridge's own answer, over plain HTTP.
async function bridgeHistory(b, query) {
  const r = await request(`${b.origin}/history?${new URLSearchParams(query)}`,
    { headers: { Host: `127.0.0.1:${b.port}` } });
  assert.equal(r.status, 200, r.text);
  return r.json;
}

//! Waits until the page's plot subscription got n more live error angles than now.
async function liveErrorAngles(page, n) {
  const count = () => page.evaluate(() => acsOpenMct.delivered.get('error_angle') || 0);
  const first = await count();
  await waitUntil(async () => (await count()) >= first + n, 30000, `${n} live error angles`);
}

test('the tree lists every channel of the dictionary, with its unit, range and enumeration', async () => {
  const page = view;
  await page.click('.c-tree__item:has-text("ACS telemetry") .c-disclosure-triangle');
  const expected = dictionary.telemetry.map((c) => c.name);
  const listed = await waitUntil(async () => {
    const names = await page.$$eval('.c-tree__item__name', (els) => els.map((e) => e.textContent.trim()));
    const from = names.indexOf('ACS telemetry') + 1;
    const under = names.slice(from, from + expected.length);
    return under.every((name, i) => name === expected[i]) && under.length === expected.length && under;
  }, 15000, 'the dictionary\'s channels in the tree, in its order');
  assert.deepEqual(listed, expected);
  const metadata = await page.evaluate(async (names) => Promise.all(names.map(async (key) => {
    const o = await openmct.objects.get({ namespace: 'acs', key });
    return openmct.telemetry.getMetadata(o).valuesForHints(['range']);
  })), expected);
  const enumerations = new Map(dictionary.enumerations.map((e) => [e.name, e.values]));
  dictionary.telemetry.forEach((c, i) => {
    const ranges = metadata[i];
    assert.equal(ranges.length >= (c.type === 'vec3' ? 3 : 1), true, c.name);
    for (const r of ranges.slice(0, c.type === 'vec3' ? 3 : 1)) {
      assert.equal(r.unit, c.unit, `${c.name} unit`);
      if (c.type in integerMax) {
        assert.equal(r.min, 0, `${c.name} min`);
        assert.equal(r.max, integerMax[c.type], `${c.name} max`);
      }
    }
    if (c.enumeration && c.enumeration !== 'fault_bits') {
      assert.deepEqual(ranges[0].enumerations,
        enumerations.get(c.enumeration).map((v) => ({ value: v.value, string: v.name })), c.name);
    }
  });
  assert.deepEqual(page.errors, []);
});

test('a plot of the error angle receives live values, the bridge\'s own', async () => {
  const page = view;
  await plotErrorAngle(page);
  await liveErrorAngles(page, 10);
  // The last value the plot got is the one the bridge holds for that receipt time.
  const last = await page.evaluate(() => acsOpenMct.latest.get('error_angle'));
  const held = await bridgeHistory(bridge, { topic: 'acs/telemetry', start: last.utc, end: last.utc });
  assert.equal(held.messages.length >= 1, true);
  assert.equal(last.value, held.messages[0].data.error_angle);
  await page.screenshot({ path: path.join(artifacts, 'openmct-error-angle.png') });
  assert.deepEqual(page.errors, []);
});

test('a historical request answers the values the bridge holds', async () => {
  const page = view;
  const now = (await bridgeHistory(bridge, { topic: 'acs/telemetry', limit: 1 })).newest;
  const [start, end] = [now - 10000, now - 2000];
  const fromView = await requestIn(page, 'error_angle', start, end);
  const held = await bridgeHistory(bridge, { topic: 'acs/telemetry', start, end });
  // 50 Hz for 8 s is 400; at least a fifth on a loaded machine.
  assert.equal(fromView.length >= 80, true, `${fromView.length} values`);
  assert.deepEqual(fromView.map((d) => [d.utc, d.value]),
    held.messages.map((m) => [m.t, m.data.error_angle]));
  const vectors = await requestIn(page, 'attitude_error', start, end);
  assert.deepEqual(vectors.map((d) => [d.x, d.y, d.z]),
    held.messages.map((m) => [m.data.attitude_error.x, m.data.attitude_error.y, m.data.attitude_error.z]));
  window10s = { start, end, values: fromView };
  assert.deepEqual(page.errors, []);
  await page.close();
  view = null;
});

test('the view\'s files keep the page\'s rules, and only they may evaluate code', async () => {
  const host = { Host: `127.0.0.1:${bridge.port}` };
  const view = await request(`${bridge.origin}/openmct/`, { headers: host });
  assert.equal(view.status, 200);
  assert.match(view.headers['content-security-policy'], /script-src 'self' 'unsafe-eval'/);
  const consolePage = await request(`${bridge.origin}/`, { headers: host });
  assert.doesNotMatch(consolePage.headers['content-security-policy'], /unsafe-eval/);
  assert.equal((await request(`${bridge.origin}/openmct/`, { headers: { Host: 'evil.example:80' } })).status, 403);
  assert.equal((await request(`${bridge.origin}/history?topic=acs/telemetry`, { headers: { Host: 'evil.example:80' } })).status, 403);
  for (const target of ['/openmct/../../etc/passwd', '//etc/x.json', '/openmct//etc/x.json',
    '/openmct/%2e%2e/index.html', '/openmct/./index.html', '/vendor/openmct/../../../etc/hostname']) {
    const raw = await rawExchange(bridge.port,
      `GET ${target} HTTP/1.1\r\nHost: 127.0.0.1:${bridge.port}\r\nConnection: close\r\n\r\n`);
    assert.match(raw, /^HTTP\/1\.1 404/, target);
  }
  const bad = await request(`${bridge.origin}/history?topic=acs/torque`, { headers: host });
  assert.equal(bad.status, 400);
  assert.match(bad.json.error, /not a streamed topic/);
});

test('under --replay the same from the recording', async () => {
  await bridge.stop('SIGTERM');
  const mcap = await readMcap(recording);
  const recorded = mcap.messages.filter((m) => m.topic === 'acs/telemetry')
    .map((m) => ({ t: Number(m.logTime) / 1e6, error_angle: m.data.error_angle }));
  // What the view was answered live is what the recording holds for that window.
  const inWindow = recorded.filter((m) => m.t >= window10s.start && m.t <= window10s.end);
  assert.equal(window10s.values.length, inWindow.length);
  window10s.values.forEach((d, i) => {
    assert.equal(d.value, inWindow[i].error_angle);
    assert.ok(Math.abs(d.utc - inWindow[i].t) < 1e-3);
  });
  // At the recorded pace, so that the view, however long it takes to load, sees it play.
  const replayStarted = Date.now();
  replay = await startBridge(['--replay', recording]);
  const page = await openView(replay);
  await plotErrorAngle(page);
  await liveErrorAngles(page, 5);
  // The clock follows the recording's steps: within its span, and behind the wall clock by
  // about the time between the recording's start and the replay's (the recorded pace), where
  // a clock on the wall's time would not be behind it at all.
  const end = await page.evaluate(() => openmct.time.getBounds().end) - 5000;
  assert.ok(end >= recorded[0].t && end <= recorded[recorded.length - 1].t, `clock at ${end}`);
  const lag = replayStarted - recorded[0].t;
  assert.ok(lag > 2000, `the recording began only ${lag} ms before the replay`);
  assert.ok(Date.now() - end > lag / 2, `clock at ${end}, ${Date.now() - end} ms behind; the replay began ${lag} ms after the recording`);
  // History: what the replay has played so far, exactly as recorded.
  const newest = (await bridgeHistory(replay, { topic: 'acs/telemetry', limit: 1 })).newest;
  const played = recorded.filter((m) => m.t <= newest + 1e-3);
  const fromView = await requestIn(page, 'error_angle', recorded[0].t - 1, newest);
  assert.ok(played.length >= 5, `${played.length} played`);
  assert.equal(fromView.length, played.length);
  fromView.forEach((d, i) => {
    assert.equal(d.value, played[i].error_angle);
    assert.ok(Math.abs(d.utc - played[i].t) < 1e-3);
  });
  await page.screenshot({ path: path.join(artifacts, 'openmct-replay.png') });
  assert.deepEqual(page.errors, []);
  await page.close();
});

// Off loopback with a token the history, like the stream, is for token holders.
const netnsReason = process.getuid && process.getuid() !== 0 ? 'needs root (network namespaces)' : false;
test('off loopback the history needs the token, the view\'s files do not', { skip: netnsReason }, async () => {
  const ns = `acsm-${process.pid}`;
  const token = 'acs-openmct-token-0123456789';
  const tokenFile = path.join(work, 'token');
  writeFileSync(tokenFile, `${token}\n`);
  const removeNetns = addNetns(ns, '198.18.9.1', '198.18.9.2');
  let inside;
  try {
    inside = start('acs-ground-ns', ['ip', 'netns', 'exec', ns, `${bin}/acs-ground`, '--domain', domain,
      '--listen', '198.18.9.2', '--port', '8089', '--token-file', tokenFile]);
    await inside.waitFor(/serving http:\/\/198\.18\.9\.2:8089\//);
    const remote = 'http://198.18.9.2:8089';
    const host = { Host: '198.18.9.2:8089' };
    assert.equal((await request(`${remote}/openmct/`, { headers: host })).status, 200);
    const refused = await request(`${remote}/history?topic=acs/telemetry`, { headers: host });
    assert.equal(refused.status, 401);
    assert.match(refused.json.error, /needs this bridge's token \(Authorization: Bearer/);
    const wrong = await request(`${remote}/history?topic=acs/telemetry`,
      { headers: { ...host, Authorization: `Bearer ${token}x` } });
    assert.equal(wrong.status, 401);
    const answered = await request(`${remote}/history?topic=acs/telemetry`,
      { headers: { ...host, Authorization: `Bearer ${token}` } });
    assert.equal(answered.status, 200);
    assert.equal(answered.json.topic, 'acs/telemetry');
  } finally {
    await stopAll([inside]);
    removeNetns();
  }
});
