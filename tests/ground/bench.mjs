// The console's figures, reported and not judged: the latency from the plant's write of a
// state (its DDS source timestamp) to its value in the page's DOM, median and p99 at 50 Hz;
// the bus part of it (write to the bridge's receipt, from the recording); the bridge's CPU
// and memory with 1 page open, with 1 page and the Open MCT view (the error angle's plot,
// live), and with 4 pages; the recording's size per minute. With `csm` the csm vehicle at
// 10 Hz flies free, a slow slew commanded (the plant's true state is its acs/state).
//   ACS_GROUND_DOMAIN=N node build/tests/ground/node/bench.mjs [SECONDS per phase, default 60] [csm]
import { mkdirSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';

import {
  artifacts, bin, domain, launchBrowser, openConsole, postCommand, readMcap, sleep, start,
  startBridge, stopAll, textOf, waitForStates, waitUntil,
} from './lib.mjs';

const seconds = Number(process.argv[2] || 60);
const csm = process.argv[3] === 'csm';
if (process.argv[3] !== undefined && !csm) {
  throw new Error(`bench.mjs: the vehicle is csm or left out (the ideal one), not '${process.argv[3]}'`);
}
const ticksPerSecond = 100;   // Linux USER_HZ, the unit of /proc/PID/stat's times
const recording = path.join(artifacts, 'bench.mcap');

function cpuTicks(pid) {
  const fields = readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
  return Number(fields[11]) + Number(fields[12]);   // utime + stime
}
function rssMiB(pid) {
  const line = readFileSync(`/proc/${pid}/status`, 'utf8').split('\n').find((l) => l.startsWith('VmRSS:'));
  return Number(line.split(/\s+/)[1]) / 1024;
}
function spread(values) {
  const v = [...values].sort((a, b) => a - b);
  const at = (f) => v[Math.min(v.length - 1, Math.floor(f * (v.length - 1)))];
  return { n: v.length, median: at(0.5), p99: at(0.99), max: v[v.length - 1] };
}

async function phase(bridge, pages) {
  await sleep(10000);   // warm-up: history sent and drawn
  await Promise.all(pages.map((p) => p.evaluate(() => { window.acsConsole.latencies.length = 0; })));
  const pid = bridge.proc.pid;
  const t0 = Date.now();
  const c0 = cpuTicks(pid);
  let rss = 0;
  while (Date.now() - t0 < seconds * 1000) {
    rss = Math.max(rss, rssMiB(pid));
    await sleep(1000);
  }
  const cpu = (cpuTicks(pid) - c0) / ticksPerSecond / ((Date.now() - t0) / 1000);
  const latencies = (await Promise.all(pages.map((p) => p.evaluate(() => window.acsConsole.latencies)))).flat();
  return { latency: spread(latencies), cpu, rss };
}

mkdirSync(artifacts, { recursive: true });
rmSync(recording, { force: true });
const vehicle = csm ? ['--vehicle', 'csm'] : [];
const fsw = start('acs-fsw', [`${bin}/acs-fsw`, '--domain', domain, '--error', 'manifold', '--quiet',
  ...vehicle]);
const plant = start('acs-plant', [`${bin}/acs-plant`, '--domain', domain, '--mode', 'realtime',
  '--error', 'manifold', ...vehicle, ...(csm ? ['--free-flight']
    : ['--duration', String(6 * seconds + 180), '--target-euler-deg', '30,20,-40'])]);
const bridge = await startBridge(['--domain', domain, '--record', recording]);
await waitForStates(bridge);
if (csm) {
  // 0.5 deg/s, KALCMANU's rate: the jets fire through both phases.
  const deg = Math.PI / 180;
  const slew = await postCommand(bridge, { opcode: 'SLEW_TO',
    args: { roll: 30 * deg, pitch: 20 * deg, yaw: -40 * deg, rate: 0.5 * deg, accel: 0.05 * deg } });
  if (slew.json.status !== 'OK') {
    throw new Error(`SLEW_TO not accepted: ${slew.text}`);
  }
}
const browser = await launchBrowser();
try {
  const pages = [await openConsole(browser, bridge.url)];
  await waitUntil(async () => (await textOf(pages[0], 'conn')) === 'live', 15000, 'live');
  const one = await phase(bridge, pages);
  const view = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  await view.goto(`${bridge.url}openmct/#/browse/acs:telemetry/acs:error_angle`, { timeout: 90000 });
  await view.waitForSelector('.gl-plot canvas', { timeout: 60000 });
  const openmct = await phase(bridge, pages);
  await view.close();
  for (let i = 0; i < 3; i += 1) {
    pages.push(await openConsole(browser, bridge.url));
  }
  const four = await phase(bridge, pages);
  await bridge.stop('SIGTERM');
  const mcap = await readMcap(recording);
  const states = mcap.messages.filter((m) => m.topic === 'acs/state');
  const bus = spread(states.filter((m) => m.publishTime > 0n).map((m) => Number(m.logTime - m.publishTime) / 1e6));
  const minutes = Number(states[states.length - 1].logTime - states[0].logTime) / 60e9;
  const f = (x) => x.toFixed(1);
  console.log(`phases of ${seconds} s, ${csm ? 'csm, 10' : '50'} Hz states; latency = plant's write -> value in the page's DOM; load average at the end ${os.loadavg().map((l) => l.toFixed(1)).join(' ')} on ${os.cpus().length} cores`);
  for (const [name, r] of [['1 page ', one], ['1 page and Open MCT', openmct], ['4 pages', four]]) {
    console.log(`${name}: latency median ${f(r.latency.median)} ms p99 ${f(r.latency.p99)} ms max ${f(r.latency.max)} ms (${r.latency.n} states); bridge CPU ${f(100 * r.cpu)} % of a core, RSS max ${f(r.rss)} MiB`);
  }
  console.log(`bus part (plant's write -> bridge's receipt): median ${bus.median.toFixed(2)} ms p99 ${bus.p99.toFixed(2)} ms (${bus.n} states)`);
  console.log(`recording: ${mcap.size} bytes over ${minutes.toFixed(2)} min = ${(mcap.size / minutes / 1e6).toFixed(2)} MB/min (${mcap.messages.length} messages)`);
} finally {
  await browser.close();
  await stopAll([bridge, plant, fsw]);
}
