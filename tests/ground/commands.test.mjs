// Commands and the bridge's guards, with ground_probe standing in for the FSW's command
// handling (tests/ground/ground_probe.cpp says its rule): the answers and their reasons, the
// command panel, the Origin and Host guards, the token, bad and oversized input, junk on the
// socket, the start-up refusal of a non-loopback listener without a token, and (as root) a
// listener on a veth address in a network namespace that takes commands only with its token.
import assert from 'node:assert/strict';
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import {
  addNetns, artifacts, bin, domain, launchBrowser, openConsole, postCommand, rawExchange, request, sleep,
  start, startBridge, statusOf, stopAll, textOf, upgradeRequest, waitUntil,
} from './lib.mjs';

const work = path.join(artifacts, 'commands');
const token = 'acs-test-token-0123456789abcdef';
const tokenFile = path.join(work, 'token');
let probe;
let bridge;
let guarded;
let browser;

before(async () => {
  mkdirSync(work, { recursive: true });
  writeFileSync(tokenFile, `${token}\n`);
  probe = start('ground_probe', [`${bin}/ground_probe`, '--domain', domain, '--respond']);
  await probe.waitFor(/ready/);
  bridge = await startBridge(['--domain', domain, '--command-timeout-s', '1']);
  guarded = await startBridge(['--domain', domain, '--token-file', tokenFile], 'acs-ground-token');
  browser = await launchBrowser();
  // The probe's command reader must be matched before the first command counts.
  await waitUntil(async () => (await postCommand(bridge, { opcode: 'NOOP' })).status === 200,
    15000, 'the probe answering');
});

after(async () => {
  if (browser) {
    await browser.close();
  }
  await stopAll([bridge, guarded, probe]);
});

//! The arguments the probe received for command seq, as IEEE-754 bit patterns (its line
//! may come through its pipe after the answer came through the bridge).
function receivedBits(seq) {
  return waitUntil(() => {
    const line = probe.out.split('\n').find((l) => l.startsWith(`command ${seq} `));
    return line && line.split(' ').slice(3);
  }, 5000, `the probe's line for command ${seq}`);
}
function bitsOf(x) {
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, x);
  return view.getBigUint64(0).toString(16).padStart(16, '0');
}

test('each command gets its one answer: OK, BAD_ARGUMENT with its reason, UNKNOWN_OPCODE, OUTCOME_UNKNOWN', async () => {
  const ok = await postCommand(bridge, { opcode: 'SET_GAINS', args: { k_q: 2e4, k_w: 5e4 } });
  assert.equal(ok.status, 200);
  assert.equal(ok.json.status, 'OK');
  assert.equal(ok.json.name, 'SET_GAINS');
  assert.deepEqual(await receivedBits(ok.json.seq), [2e4, 5e4, 0, 0, 0, 0].map(bitsOf));

  const bad = await postCommand(bridge, { opcode: 'SET_GAINS', args: { k_q: -1, k_w: 5e4 } });
  assert.equal(bad.json.status, 'BAD_ARGUMENT');
  assert.equal(bad.json.argument, 'k_q');
  assert.match(bad.json.reason, /rejected k_q \(index 0, value -1 N·m\/rad or 1\/s²\).*allows \(0, 1e\+12\]/);
  assert.equal(bad.json.seq, ok.json.seq + 1, 'the next sequence number');

  const unknown = await postCommand(bridge, { opcode: 77, args: [1, 2] });
  assert.equal(unknown.json.status, 'UNKNOWN_OPCODE');
  assert.match(unknown.json.reason, /does not know opcode 77/);

  // Not answered in time: the FSW may have applied it, so its outcome is unknown, not lost.
  const before = await statusOf(bridge);
  const t0 = Date.now();
  const silent = await postCommand(bridge, { opcode: 65535, args: [] });
  const waited = Date.now() - t0;
  assert.equal(silent.status, 504);
  assert.equal(silent.json.status, 'OUTCOME_UNKNOWN');
  assert.match(silent.json.reason, /no answer within 1 s: the FSW may have applied it or not; not re-sent/);
  assert.ok(waited >= 1000 && waited < 3000, `answered OUTCOME_UNKNOWN after ${waited} ms`);
  // The probe answers this one 2 s after it came: after its OUTCOME_UNKNOWN, counted late.
  const late = await postCommand(bridge, { opcode: 65534, args: [] });
  assert.equal(late.json.status, 'OUTCOME_UNKNOWN');
  const after = await waitUntil(async () => {
    const s = await statusOf(bridge);
    return s.commands_late === before.commands_late + 1 && s;
  }, 5000, 'the late answer counted');
  assert.equal(after.commands_unknown, before.commands_unknown + 1, 'the silent one still unknown');
  assert.equal(after.commands_answered, before.commands_answered, 'neither answered in time');
  const sent = probe.out.split('\n').filter((l) => l.startsWith(`command ${silent.json.seq} `));
  assert.equal(sent.length, 1, 'sent once, never again');
});

test('the command panel sends a slew in degrees and shows its answer, event and commanded attitude', async () => {
  const page = await openConsole(browser, bridge.url);
  await waitUntil(async () => (await textOf(page, 'conn')) === 'live', 15000, 'live');
  await waitUntil(async () => (await page.$$('#cmd-name option')).length === 7, 5000, 'the dictionary');
  await page.selectOption('#cmd-name', 'SLEW_TO');
  const typed = { roll: 30, pitch: 20, yaw: -40, rate: 0.5, accel: 0.05 };
  for (const [name, value] of Object.entries(typed)) {
    await page.fill(`#arg-${name}`, String(value));
  }
  await page.click('#cmd-send');
  await waitUntil(async () => (await page.getAttribute('#cmd-result', 'data-status')) === 'OK',
    5000, 'the answer OK');
  const result = await textOf(page, 'cmd-result');
  const seq = Number(result.match(/SLEW_TO seq ([0-9]+): OK/)[1]);
  // The bridge converted each degree value once, to x * pi / 180 (computed here).
  assert.deepEqual(await receivedBits(seq),
    [...Object.values(typed).map((v) => v * (Math.PI / 180)), 0].map(bitsOf));
  // The stream brings the response and the probe's event to every page.
  await waitUntil(async () => (await page.$$eval('#responses tr', (r) => r.map((tr) => tr.textContent)))
    .some((t) => t.startsWith(`${seq}SLEW_TOOK`)), 5000, 'the response row');
  await waitUntil(async () => (await page.$$eval('#events tr td:nth-child(3)', (c) => c.map((td) => td.textContent)))
    .includes('event 102'), 5000, 'the event row');
  for (const [k, v] of [['roll', 30], ['pitch', 20], ['yaw', -40]]) {
    assert.ok(Math.abs(Number(await textOf(page, `cmd-${k}`)) - v) <= 0.0006, `commanded ${k}`);
  }
  await page.selectOption('#cmd-name', 'SET_GAINS');
  await page.fill('#arg-k_q', '-1');
  await page.fill('#arg-k_w', '1');
  await page.click('#cmd-send');
  await waitUntil(async () => (await page.getAttribute('#cmd-result', 'data-status')) === 'BAD_ARGUMENT',
    5000, 'BAD_ARGUMENT');
  assert.match(await textOf(page, 'cmd-result'), /rejected k_q .*allows \(0, 1e\+12\]/);
  assert.deepEqual(page.errors, []);
  await page.screenshot({ path: path.join(artifacts, 'console-commands.png'), fullPage: true });
  await page.close();
});

test('a foreign Origin is refused for the WebSocket and for commands; a foreign Host for everything', async () => {
  // Foreign ones, and the page's own with something after it (a check of prefixes takes those).
  const foreign = ['http://evil.example', `http://127.0.0.1:${bridge.port + 1}`, 'null',
    `${bridge.origin}.evil.example`, `${bridge.origin}/x`, `${bridge.origin}@evil`];
  for (const origin of foreign) {
    const refusedWs = await rawExchange(bridge.port, upgradeRequest(bridge, origin));
    assert.match(refusedWs, /^HTTP\/1\.1 403/, origin);
    assert.match(refusedWs, /is not this bridge's page/, origin);
  }
  const noOriginWs = await rawExchange(bridge.port, upgradeRequest(bridge, null));
  assert.match(noOriginWs, /^HTTP\/1\.1 403/);
  const acceptedWs = await rawExchange(bridge.port, upgradeRequest(bridge, bridge.origin), { read: false });
  assert.match(acceptedWs, /^HTTP\/1\.1 101/);

  for (const origin of foreign) {
    const r = await postCommand(bridge, { opcode: 'NOOP' }, { Origin: origin });
    assert.equal(r.status, 403, origin);
  }
  const noOrigin = await request(`${bridge.origin}/command`, {
    method: 'POST', headers: { 'Content-Type': 'application/json' }, body: '{"opcode":"NOOP"}',
  });
  assert.equal(noOrigin.status, 403);
  // DNS rebinding: a page of evil.example resolved to 127.0.0.1 sends its own Host.
  for (const target of ['/', '/status', '/dictionary']) {
    for (const host of [`evil.example:${bridge.port}`, `127.0.0.1:${bridge.port}.evil.example`,
      `127.0.0.1:${bridge.port}@evil`]) {
      const r = await request(`${bridge.origin}${target}`, { headers: { Host: host } });
      assert.equal(r.status, 403, `${target} ${host}`);
      assert.match(r.json.error, /DNS rebinding guard/);
    }
  }
  const local = await request(`${bridge.origin}/status`, { headers: { Host: `localhost:${bridge.port}` } });
  assert.equal(local.status, 200);
});

test('bad and oversized JSON get a clear error, and the bridge keeps serving', async () => {
  const cases = [
    [{ opcode: 'NOOP', args: [' '.repeat(5000)] }, 413, /at most 4096 bytes/],
    ['{"opcode":', 400, /^not JSON: parse error/],
    ['\u00ff\u00fe garbage', 400, /^not JSON/],
    ['{"opcode":"NOOP","extra":1}', 400, /unknown field "extra"/],
    ['{"opcode":"SLEW_TO","args":{"roll":1e999}}', 400, /^not JSON: number overflow/],
    ['{"opcode":"FLY"}', 400, /"FLY" is not in the dictionary/],
    // A key given twice: which value a reader takes is a guess, so neither is taken.
    ['{"opcode":"SET_MODE","opcode":"NOOP"}', 400, /key "opcode" given twice in one object/],
  ];
  for (const [body, status, error] of cases) {
    const r = await postCommand(bridge, body);
    assert.equal(r.status, status, String(body).slice(0, 60));
    assert.match(r.json.error, error);
  }
  // The media type exactly, parameters aside.
  for (const type of ['text/plain', 'application/jsonp', 'application/json-seq', 'application/jsonx; charset=utf-8']) {
    const r = await postCommand(bridge, '{"opcode":"NOOP"}', { 'Content-Type': type });
    assert.equal(r.status, 415, type);
  }
  const charset = await postCommand(bridge, '{"opcode":"NOOP"}', { 'Content-Type': 'Application/JSON; charset=utf-8' });
  assert.equal(charset.json.status, 'OK');
  const put = await request(`${bridge.origin}/command`, { method: 'PUT', headers: { Origin: bridge.origin } });
  assert.equal(put.status, 405);
  assert.equal((await postCommand(bridge, { opcode: 'NOOP' })).json.status, 'OK');
});

test('a header the bridge judges by, given twice, is a bad request', async () => {
  const host = `Host: 127.0.0.1:${bridge.port}\r\n`;
  const cases = [
    `GET /status HTTP/1.1\r\n${host}Host: evil.example\r\n\r\n`,
    `GET /status HTTP/1.1\r\nHost: evil.example\r\n${host}\r\n`,
    `POST /command HTTP/1.1\r\n${host}Origin: ${bridge.origin}\r\nOrigin: http://evil.example\r\n`
      + 'Content-Type: application/json\r\nContent-Length: 17\r\n\r\n{"opcode":"NOOP"}',
  ];
  for (const bytes of cases) {
    const answer = await rawExchange(bridge.port, bytes);
    assert.match(answer, /^HTTP\/1\.1 400/, bytes);
    assert.match(answer, /is given twice: give it once/, bytes);
  }
});

test('a full command queue is 503, counted as unavailable and not as a bad request', async () => {
  const before = await statusOf(bridge);
  // Sixteen commands the probe never answers fill the queue for the 1 s of the timeout.
  const silent = Array.from({ length: 16 }, () => postCommand(bridge, { opcode: 65535, args: [] }));
  await waitUntil(async () => (await statusOf(bridge)).commands_pending === 16, 5000, '16 pending');
  const full = await postCommand(bridge, { opcode: 'NOOP' });
  assert.equal(full.status, 503);
  assert.match(full.json.error, /16 commands await their answers; retry later/);
  const during = await statusOf(bridge);
  assert.equal(during.bad_requests, before.bad_requests);
  assert.equal(during.unavailable, before.unavailable + 1);
  for (const r of await Promise.all(silent)) {
    assert.equal(r.json.status, 'OUTCOME_UNKNOWN');
  }
});

test('junk on the socket cannot crash the bridge', async () => {
  const junk = [
    'NOT HTTP AT ALL\r\n\r\n',
    `GET / HTTP/1.1\r\nHost: 127.0.0.1:${bridge.port}\r\nX-Big: ${'a'.repeat(10000)}\r\n\r\n`,
    `POST /command HTTP/1.1\r\nHost: 127.0.0.1:${bridge.port}\r\nContent-Length: 99999999\r\n\r\n{`,
    `POST /command HTTP/1.1\r\nHost: 127.0.0.1:${bridge.port}\r\nTransfer-Encoding: chunked\r\n\r\nZZ\r\n`,
    `GET /../../etc/passwd HTTP/1.1\r\nHost: 127.0.0.1:${bridge.port}\r\n\r\n`,
    `GET /%2e%2e/secret HTTP/1.1\r\nHost: 127.0.0.1:${bridge.port}\r\n\r\n`,
    Buffer.from(Array.from({ length: 4096 }, (_, i) => (i * 7919) % 256)),
  ];
  const answers = [];
  for (const bytes of junk) {
    answers.push((await rawExchange(bridge.port, bytes)).split('\r\n')[0]);
  }
  assert.equal(answers[0], 'HTTP/1.1 400 Bad Request');
  assert.equal(answers[1], 'HTTP/1.1 431 Request Header Fields Too Large');
  assert.equal(answers[2], 'HTTP/1.1 413 Payload Too Large');
  assert.equal(answers[3], 'HTTP/1.1 400 Bad Request');
  assert.equal(answers[4], 'HTTP/1.1 404 Not Found');
  assert.equal(answers[5], 'HTTP/1.1 404 Not Found');
  // A page that sends a message larger than the bridge reads is closed; the bridge stays.
  const ws = await rawExchange(bridge.port, Buffer.concat([
    Buffer.from(upgradeRequest(bridge, bridge.origin)),
    Buffer.from([0x81, 0xFE, 0x08, 0x00, 1, 2, 3, 4]), Buffer.alloc(2048, 0x41)]), { ms: 5000 });
  assert.match(ws, /^HTTP\/1\.1 101/);
  const status = await request(`${bridge.origin}/status`, { headers: { Host: `127.0.0.1:${bridge.port}` } });
  assert.equal(status.status, 200);
  assert.ok(status.json.bad_requests >= 4);
  assert.equal((await postCommand(bridge, { opcode: 'NOOP' })).json.status, 'OK');
  assert.equal(bridge.code, undefined);
});

test('with --token-file every command carries the token', async () => {
  const none = await postCommand(guarded, { opcode: 'NOOP' });
  assert.equal(none.status, 401);
  assert.match(none.json.error, /only with its token/);
  const wrong = await postCommand(guarded, { opcode: 'NOOP' }, { Authorization: `Bearer ${token}x` });
  assert.equal(wrong.status, 401);
  const right = await postCommand(guarded, { opcode: 'NOOP' }, { Authorization: `Bearer ${token}` });
  assert.equal(right.status, 200);
  assert.equal(right.json.status, 'OK');
  // The page asks for the token and sends it.
  const page = await openConsole(browser, guarded.url);
  await waitUntil(async () => page.isVisible('#token'), 10000, 'the token field');
  await waitUntil(async () => (await page.$$('#cmd-name option')).length === 7, 5000, 'the dictionary');
  await page.click('#cmd-send');
  await waitUntil(async () => /only with its token/.test(await textOf(page, 'cmd-result')), 5000, 'refused');
  await page.fill('#token', token);
  await page.click('#cmd-send');
  await waitUntil(async () => (await page.getAttribute('#cmd-result', 'data-status')) === 'OK', 5000, 'OK');
  await page.close();
});

test('bad flags and a non-loopback listener without a token are refused at start (exit 2)', async () => {
  writeFileSync(path.join(work, 'short'), 'abc\n');
  const cases = [
    [['--listen', '198.18.7.2'], /--listen 198\.18\.7\.2 is not a loopback address: give --token-file FILE/],
    [['--listen', '0.0.0.0'], /is not a loopback address/],
    [['--listen', 'localhost'], /'localhost' is not an IPv4 address/],
    [['--token-file', path.join(work, 'short')], /16-256 printable characters/],
    [['--port', '70000'], /--port.*'70000' is not a whole number in \[0, 65535\]/],
    [['--replay-speed', '0x10'], /--replay-speed.*not a decimal number in \[0\.1, 100\]/],
    [['--mode', 'realtime'], /--mode/],
    [['--origin', 'https://x/y'], /is not http:\/\/HOST\[:PORT\]/],
    [['--record', path.join(work, 'a.mcap'), '--replay', tokenFile], /exclude each other/],
    [['--replay', tokenFile], /not an MCAP file/],
    [['--dictionary', tokenFile], /dictionary: not JSON/],
  ];
  for (const [args, message] of cases) {
    const p = start('acs-ground', [`${bin}/acs-ground`, '--domain', domain, '--port', '0', ...args]);
    const t0 = Date.now();
    const { code } = await p.exited;
    assert.equal(code, 2, `${args.join(' ')}: ${p.err}`);
    assert.ok(Date.now() - t0 < 5000);
    const lines = p.err.trim().split('\n');
    assert.equal(lines.length, 1, p.err);
    assert.match(lines[0], message);
  }
});

test('SIGTERM ends the bridge with its summary of the commands', async () => {
  const last = await statusOf(bridge);
  const { code } = await bridge.stop('SIGTERM');
  assert.equal(code, 0, bridge.err);
  const summary = bridge.out.trim().split('\n').pop();
  const m = summary.match(/([0-9]+) commands sent, ([0-9]+) answered, ([0-9]+) answered late, ([0-9]+) outcome unknown, ([0-9]+) not sent;.* ([0-9]+) bad requests, ([0-9]+) unavailable \(503\)/);
  assert.ok(m, summary);
  assert.deepEqual(m.slice(1).map(Number), [last.commands_sent, last.commands_answered,
    last.commands_late, last.commands_unknown, last.commands_unsent, last.bad_requests,
    last.unavailable]);
  assert.ok(last.commands_late >= 1 && last.commands_unknown >= 17, JSON.stringify(last));
});

const netnsReason = process.getuid && process.getuid() !== 0 ? 'needs root (network namespaces)' : false;
test('a listener on a veth address in a network namespace serves, and takes commands only with its token', { skip: netnsReason }, async () => {
  const ns = `acsg-${process.pid}`;
  const removeNetns = addNetns(ns, '198.18.7.1', '198.18.7.2');
  let inside = [];
  try {
    // The probe and the bridge inside (DDS on the namespace's own loopback); this test's
    // clients outside, as a browser on another host.
    const nsProbe = start('ground_probe-ns', ['ip', 'netns', 'exec', ns, `${bin}/ground_probe`, '--domain', domain, '--respond']);
    inside.push(nsProbe);
    await nsProbe.waitFor(/ready/);
    const nsBridge = start('acs-ground-ns', ['ip', 'netns', 'exec', ns, `${bin}/acs-ground`, '--domain', domain,
      '--listen', '198.18.7.2', '--port', '8088', '--token-file', tokenFile]);
    inside.push(nsBridge);
    await nsBridge.waitFor(/serving http:\/\/198\.18\.7\.2:8088\//);
    const remote = { origin: 'http://198.18.7.2:8088', port: 8088 };
    const pageFile = await request(`${remote.origin}/`);
    assert.equal(pageFile.status, 200);
    assert.match(pageFile.text, /ACS ground console/);
    assert.equal((await postCommand(remote, { opcode: 'NOOP' })).status, 401);
    const answer = await waitUntil(async () => {
      const r = await postCommand(remote, { opcode: 'NOOP' }, { Authorization: `Bearer ${token}` });
      return r.status === 200 && r;
    }, 15000, 'the namespace\'s probe answering');
    assert.equal(answer.json.status, 'OK');
    assert.equal((await postCommand(remote, { opcode: 'NOOP' }, { Origin: 'http://127.0.0.1:8088', Authorization: `Bearer ${token}` })).status, 403);
    // Off loopback the stream too is for token holders: offered as the subprotocol
    // acs-token.HEX (a browser sets no headers on a WebSocket).
    const hex = Buffer.from(token).toString('hex');
    const upgrade = (protocol, read = true) => rawExchange(8088, upgradeRequest(remote,
      remote.origin, { host: '198.18.7.2:8088', protocol }), { host: '198.18.7.2', read });
    assert.match(await upgrade(undefined), /^HTTP\/1\.1 401[^]*needs this bridge's token/);
    assert.match(await upgrade(`acs-token.${hex}00`), /^HTTP\/1\.1 401/);
    const accepted = await upgrade(`acs-token.${hex}`, false);
    assert.match(accepted, /^HTTP\/1\.1 101/);
    assert.match(accepted, new RegExp(`Sec-WebSocket-Protocol: acs-token\\.${hex}\r\n`, 'i'));
    // The page asks for the token before it opens the stream, then goes live.
    const page = await openConsole(browser, `${remote.origin}/`);
    await waitUntil(async () => /needs the token/.test(await textOf(page, 'conn')), 10000, 'asked for the token');
    await page.fill('#token', token);
    await page.dispatchEvent('#token', 'change');
    await waitUntil(async () => (await textOf(page, 'conn')) === 'live', 10000, 'live with the token');
    assert.deepEqual(page.errors, []);
    await page.close();
  } finally {
    await stopAll(inside);
    inside = [];
    removeNetns();
  }
});
