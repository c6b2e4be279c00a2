// The bridge cannot be locked out: 300 idle connections and a flood of streams from other
// clients (other loopback addresses stand for other hosts), and still the operator's page
// loads, its stream opens and a command is answered; a client's own caps; a connection that
// brings no whole request gives its place up within the request timeout. Loopback only,
// with ground_probe answering commands.
import assert from 'node:assert/strict';
import net from 'node:net';
import { after, before, test } from 'node:test';

import {
  bin, domain, postCommand, rawExchange, request, start, startBridge, statusOf, stopAll,
  upgradeRequest, waitUntil,
} from './lib.mjs';

let probe;
let bridge;
const sockets = [];

before(async () => {
  probe = start('ground_probe', [`${bin}/ground_probe`, '--domain', domain, '--respond']);
  await probe.waitFor(/ready/);
  bridge = await startBridge(['--domain', domain]);
  await waitUntil(async () => (await postCommand(bridge, { opcode: 'NOOP' })).status === 200,
    15000, 'the probe answering');
});

after(async () => {
  sockets.forEach((s) => s.destroy());
  await stopAll([bridge, probe]);
});

//! A connection from the address given that sends what it is told and never reads; it
//! records when the bridge closed it.
function hold(from, bytes = '') {
  return new Promise((resolve) => {
    const socket = net.connect({ port: bridge.port, host: '127.0.0.1', localAddress: from });
    sockets.push(socket);
    socket.answer = '';
    socket.on('data', (d) => { socket.answer += d.toString('latin1'); });
    socket.on('close', () => { socket.closedAt = Date.now(); });
    socket.on('error', () => {});
    socket.on('connect', () => { if (bytes) { socket.write(bytes); } resolve(socket); });
  });
}

test('300 idle connections and a flood of streams leave the page, the stream and commands to the operator', async () => {
  // 300 from ten other hosts, 30 each: more than the bridge's 256 connections in all.
  const idle = [];
  for (let i = 0; i < 300; i += 1) {
    idle.push(await hold(`127.0.0.${2 + (i % 10)}`));
  }
  // Streams with the page's Origin (a script can send any), 12 from each of two hosts: a
  // host may hold 8 pages, and is told so.
  const streams = [];
  for (const from of ['127.0.0.20', '127.0.0.21']) {
    for (let i = 0; i < 12; i += 1) {
      streams.push(await hold(from, upgradeRequest(bridge, bridge.origin)));
    }
  }
  await waitUntil(() => streams.every((s) => s.answer.startsWith('HTTP/1.1 ')), 5000, 'every upgrade answered');
  for (let h = 0; h < 2; h += 1) {
    const mine = streams.slice(12 * h, 12 * h + 12);
    assert.equal(mine.filter((s) => s.answer.startsWith('HTTP/1.1 101')).length, 8);
    const refused = mine.filter((s) => s.answer.startsWith('HTTP/1.1 503'));
    assert.equal(refused.length, 4);
    assert.match(refused[0].answer, /has 8 pages open, the most one address may/);
  }
  // The operator, from 127.0.0.1, while all that is held: the page, its stream, a command.
  const t0 = Date.now();
  for (const file of ['/', '/console.js', '/console.css', '/dictionary']) {
    const r = await request(`${bridge.origin}${file}`, { headers: { Host: `127.0.0.1:${bridge.port}` } });
    assert.equal(r.status, 200, file);
  }
  const own = await rawExchange(bridge.port, upgradeRequest(bridge, bridge.origin), { read: false });
  assert.match(own, /^HTTP\/1\.1 101/);
  const answered = await postCommand(bridge, { opcode: 'NOOP' });
  assert.equal(answered.json.status, 'OK');
  assert.ok(Date.now() - t0 < 4000, `the operator served in ${Date.now() - t0} ms`);
  // The idle ones gave their places up, oldest first: at least the 44 beyond 256.
  const status = await statusOf(bridge);
  assert.ok(status.evicted >= 44, JSON.stringify(status));
  assert.ok(idle.slice(0, 44).every((s) => s.closedAt !== undefined), 'the oldest idle ones closed');
  [...idle, ...streams].forEach((s) => s.destroy());
});

test('one host holds at most 32 connections: its oldest idle one gives way to its newest', async () => {
  const held = [];
  for (let i = 0; i < 40; i += 1) {
    held.push(await hold('127.0.0.30'));
  }
  await waitUntil(() => held.slice(0, 8).every((s) => s.closedAt !== undefined), 2000, 'the 8 oldest closed');
  assert.ok(held.slice(8).every((s) => s.closedAt === undefined), 'the 32 newest open');
  // Its next request is served: a new connection of that host pushes an idle one out.
  const r = await request(`${bridge.origin}/status`, { from: '127.0.0.30', headers: { Host: `127.0.0.1:${bridge.port}` } });
  assert.equal(r.status, 200);
  held.forEach((s) => s.destroy());
});

test('a connection that brings no whole request within 5 s is closed', async () => {
  const slow = await hold('127.0.0.40', `GET / HTTP/1.1\r\nHost: 127.0.0.1:${bridge.port}\r\n`);
  const t0 = Date.now();
  await waitUntil(() => slow.closedAt !== undefined, 10000, 'the slow connection closed');
  const waited = slow.closedAt - t0;
  assert.ok(waited >= 4500 && waited < 8000, `closed after ${waited} ms`);
});
