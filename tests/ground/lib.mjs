// Shared by the console's tests: the processes a test starts (and kills, whatever happens),
// plain HTTP with exact headers, the browser, and recordings read back with @mcap/core.
import { execFileSync, spawn } from 'node:child_process';
import { open, readFile } from 'node:fs/promises';
import http from 'node:http';
import net from 'node:net';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { crc32 } from '@foxglove/crc';
import { McapIndexedReader, McapStreamReader } from '@mcap/core';
import { chromium } from 'playwright-core';

const here = path.dirname(fileURLToPath(import.meta.url));
export const bin = process.env.ACS_BIN || path.resolve(here, '../../../bin');
export const artifacts = process.env.ACS_GROUND_ARTIFACTS || path.resolve(here, '../artifacts');
export const chromiumPath = process.env.ACS_CHROMIUM || '/usr/bin/chromium';
if (!process.env.ACS_GROUND_DOMAIN) {
  throw new Error('ACS_GROUND_DOMAIN is not set: every DDS process of a test needs its domain');
}
export const domain = process.env.ACS_GROUND_DOMAIN;

export const sleep = (ms) => new Promise((resolve) => { setTimeout(resolve, ms); });

// ---- Processes ----------------------------------------------------------------------------

const children = new Set();
process.on('exit', () => { children.forEach((c) => { try { c.kill('SIGKILL'); } catch { /* gone */ } }); });

//! Starts argv; out/err accumulate; waitFor(re) resolves with the first match in stdout.
export function start(name, argv, options = {}) {
  const proc = spawn(argv[0], argv.slice(1), { stdio: ['ignore', 'pipe', 'pipe'], ...options });
  const p = { name, proc, out: '', err: '', code: undefined, signal: undefined };
  children.add(proc);
  proc.stdout.on('data', (d) => { p.out += d; });
  proc.stderr.on('data', (d) => { p.err += d; });
  p.exited = new Promise((resolve) => {
    proc.on('exit', (code, signal) => {
      children.delete(proc);
      p.code = code;
      p.signal = signal;
      resolve({ code, signal });
    });
  });
  p.waitFor = async (re, ms = 20000) => {
    const deadline = Date.now() + ms;
    for (;;) {
      const m = p.out.match(re);
      if (m) {
        return m;
      }
      if (p.code !== undefined || p.signal !== undefined || Date.now() > deadline) {
        throw new Error(`${name}: no ${re} in ${ms} ms (exit ${p.code}/${p.signal}); stdout: ${p.out.slice(-800)} stderr: ${p.err.slice(-800)}`);
      }
      await sleep(50);
    }
  };
  p.stop = async (signal = 'SIGTERM', ms = 5000) => {
    if (p.code !== undefined || p.signal !== undefined) {
      return p.exited;
    }
    proc.kill(signal);
    const timer = setTimeout(() => proc.kill('SIGKILL'), ms);
    const r = await p.exited;
    clearTimeout(timer);
    return r;
  };
  return p;
}

export async function stopAll(list) {
  await Promise.all(list.filter(Boolean).map((p) => p.stop('SIGTERM')));
}

//! acs-ground on 127.0.0.1 (unless --listen is given), any free port unless --port is.
export async function startBridge(args, name = 'acs-ground') {
  const argv = [`${bin}/acs-ground`, ...(args.includes('--port') ? [] : ['--port', '0']), ...args];
  const p = start(name, argv);
  const m = await p.waitFor(/serving (http:\/\/[0-9.]+:([0-9]+))\//);
  p.origin = m[1];
  p.url = `${m[1]}/`;
  p.port = Number(m[2]);
  return p;
}

//! The bridge's /status; waits until it has seen at least n states (the plant's stdout is a
//! pipe, so its own lines come only when it ends).
export async function statusOf(bridge) {
  return (await request(`${bridge.origin}/status`, { headers: { Host: `127.0.0.1:${bridge.port}` } })).json;
}
export async function waitForStates(bridge, n = 50, ms = 30000) {
  await waitUntil(async () => (await statusOf(bridge)).messages['acs/state'] >= n, ms,
    `${n} states at the bridge`);
}

export async function waitUntil(fn, ms, what) {
  const deadline = Date.now() + ms;
  let last;
  for (;;) {
    try {
      last = await fn();
      if (last) {
        return last;
      }
    } catch (e) {
      last = e.message;
    }
    if (Date.now() > deadline) {
      throw new Error(`timed out after ${ms} ms waiting for ${what} (last: ${JSON.stringify(last)})`);
    }
    await sleep(100);
  }
}

// ---- Another host: a network namespace ----------------------------------------------------

//! The network namespace `name` (its loopback up) joined to this one by a veth pair, hostIp/30
//! on this side and nsIp/30 inside, as another host on a link; returns what removes both.
export function addNetns(name, hostIp, nsIp) {
  const veth = name.replace(/-/g, '');
  const ip = (...args) => execFileSync('ip', args, { stdio: 'pipe' });
  const remove = () => {
    try { ip('netns', 'del', name); } catch { /* not made */ }
    try { ip('link', 'del', `${veth}a`); } catch { /* went with the namespace */ }
  };
  try {
    ip('netns', 'add', name);
    ip('link', 'add', `${veth}a`, 'type', 'veth', 'peer', 'name', `${veth}b`);
    ip('link', 'set', `${veth}b`, 'netns', name);
    ip('addr', 'add', `${hostIp}/30`, 'dev', `${veth}a`);
    ip('link', 'set', `${veth}a`, 'up');
    ip('-n', name, 'addr', 'add', `${nsIp}/30`, 'dev', `${veth}b`);
    ip('-n', name, 'link', 'set', `${veth}b`, 'up');
    ip('-n', name, 'link', 'set', 'lo', 'up');
  } catch (e) {
    remove();
    throw e;
  }
  return remove;
}

// ---- HTTP with the headers as given (fetch would set Origin and Host itself) ---------------

//! from: the local address to connect from (another 127.x stands for another host).
export function request(url, { method = 'GET', headers = {}, body, from } = {}) {
  return new Promise((resolve, reject) => {
    const req = http.request(url, { method, headers, agent: false, localAddress: from }, (res) => {
      let text = '';
      res.setEncoding('utf8');
      res.on('data', (d) => { text += d; });
      res.on('end', () => {
        let json = null;
        try { json = JSON.parse(text); } catch { json = null; }
        resolve({ status: res.statusCode, headers: res.headers, text, json });
      });
    });
    req.on('error', reject);
    if (body !== undefined) {
      req.write(body);
    }
    req.end();
  });
}

//! A POST /command as the page sends it (its Origin, JSON), with extra headers.
export function postCommand(bridge, command, headers = {}) {
  const body = typeof command === 'string' ? command : JSON.stringify(command);
  return request(`${bridge.origin}/command`, {
    method: 'POST',
    headers: { Origin: bridge.origin, 'Content-Type': 'application/json', ...headers },
    body,
  });
}

//! Sends raw bytes on a fresh connection; resolves with what came back before the close.
export function rawExchange(port, bytes, { host = '127.0.0.1', ms = 3000, read = true, from } = {}) {
  return new Promise((resolve) => {
    const socket = net.connect({ port, host, localAddress: from });
    let text = '';
    const done = () => { socket.destroy(); resolve(text); };
    const timer = setTimeout(done, ms);
    socket.on('connect', () => socket.write(bytes));
    socket.on('data', (d) => { text += d.toString('latin1'); if (!read) { done(); } });
    socket.on('close', () => { clearTimeout(timer); resolve(text); });
    socket.on('error', () => { clearTimeout(timer); resolve(text); });
  });
}

//! A WebSocket upgrade request to /ws with the given Origin (and Host, and subprotocol).
export function upgradeRequest(bridge, origin, { host = `127.0.0.1:${bridge.port}`, protocol } = {}) {
  return `GET /ws HTTP/1.1\r\nHost: ${host}\r\nUpgrade: websocket\r\n`
    + 'Connection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n'
    + `${protocol ? `Sec-WebSocket-Protocol: ${protocol}\r\n` : ''}`
    + `Sec-WebSocket-Version: 13\r\n${origin ? `Origin: ${origin}\r\n` : ''}\r\n`;
}

// ---- The browser -----------------------------------------------------------------------------

export async function launchBrowser(extraArgs = []) {
  return chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-dev-shm-usage', '--disable-extensions', '--disable-component-update',
      '--disable-default-apps', '--disable-sync', '--no-first-run', '--mute-audio',
      ...extraArgs],
  });
}

//! A page of the console, its errors collected (a page error fails the tests that check).
export async function openConsole(browser, url) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 1100 } });
  page.errors = [];
  page.consoleErrors = [];   // a refused resource, a CSP violation, a failed WebSocket …
  page.on('pageerror', (e) => page.errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') { page.consoleErrors.push(m.text()); } });
  await page.goto(url);
  return page;
}

export const textOf = (page, id) => page.textContent(`#${id}`);
export const numberOf = async (page, id) => Number(await textOf(page, id));

//! Types a command into the page's panel and sends it; its answer's status and text.
export async function sendFromPanel(page, name, args) {
  await page.selectOption('#cmd-name', name);
  for (const [k, v] of Object.entries(args)) {
    if (await page.$(`select#arg-${k}`)) {
      await page.selectOption(`#arg-${k}`, String(v));
    } else {
      await page.fill(`#arg-${k}`, String(v));
    }
  }
  await page.click('#cmd-send');
  await waitUntil(async () => !['pending', ''].includes(await page.getAttribute('#cmd-result', 'data-status')),
    5000, `the answer to ${name}`);
  return { status: await page.getAttribute('#cmd-result', 'data-status'), text: await textOf(page, 'cmd-result') };
}

//! How many colours a 2D canvas shows, sampling every stride-th pixel.
export function canvasColours(page, id, stride) {
  return page.evaluate(([canvasId, step]) => {
    const c = document.getElementById(canvasId);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    for (let i = 0; i < d.length; i += 4 * step) { seen.add(`${d[i]},${d[i + 1]},${d[i + 2]}`); }
    return seen.size;
  }, [id, stride]);
}

// ---- Recordings --------------------------------------------------------------------------------

//! Reads an MCAP file with @mcap/core: the indexed reader checks the summary and its CRC,
//! the stream reader gives every message; the data section's CRC is checked here.
export async function readMcap(file) {
  const bytes = await readFile(file);
  const fh = await open(file, 'r');
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => {
      const b = Buffer.alloc(Number(length));
      await fh.read(b, 0, Number(length), Number(offset));
      return new Uint8Array(b.buffer, b.byteOffset, b.byteLength);
    },
  };
  const indexed = await McapIndexedReader.Initialize({ readable });
  await fh.close();
  const stream = new McapStreamReader();
  stream.append(bytes);
  const messages = [];
  let dataEnd = null;
  const channels = new Map();
  for (let r = stream.nextRecord(); r; r = stream.nextRecord()) {
    if (r.type === 'Channel') {
      channels.set(r.id, r);
    } else if (r.type === 'Message') {
      const channel = channels.get(r.channelId);
      messages.push({ topic: channel.topic, logTime: r.logTime, publishTime: r.publishTime,
        sequence: r.sequence, data: JSON.parse(new TextDecoder().decode(r.data)) });
    } else if (r.type === 'DataEnd') {
      dataEnd = r;
    }
  }
  const summaryStart = Number(indexed.footer.summaryStart);
  const dataEndLength = 1 + 8 + 4;
  const dataCrc = crc32(bytes.subarray(0, summaryStart - dataEndLength));
  return { indexed, messages, dataEnd, dataCrc, size: bytes.length };
}

//! 3-2-1 Euler angles [deg] of a unit quaternion, the closed form, for expected values.
export function euler321Deg({ w, x, y, z }) {
  const deg = 180 / Math.PI;
  return {
    roll: Math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)) * deg,
    pitch: Math.asin(Math.max(-1, Math.min(1, 2 * (w * y - z * x)))) * deg,
    yaw: Math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)) * deg,
  };
}
