// A command sent while the FSW restarts has an unknown outcome and is never applied later: acs/command
// is volatile (interfaces/ICD.md, "Commands, responses and events"), so the restarted FSW does
// not get it, and the bridge does not re-send it. The real acs-fsw (kill -9, then started
// again) and a free-flying real-time plant; the FSW's own count, commands_accepted in its
// telemetry (recorded to MCAP by the bridge), is the witness.
import assert from 'node:assert/strict';
import { mkdirSync, rmSync } from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';

import {
  artifacts, bin, domain, postCommand, readMcap, sleep, start, startBridge, stopAll, waitUntil,
} from './lib.mjs';

const work = path.join(artifacts, 'restart');
const recording = path.join(work, 'restart.mcap');
const timeoutS = 1;
let fsw;
let plant;
let bridge;

const startFsw = () => start('acs-fsw', [`${bin}/acs-fsw`, '--domain', domain, '--error', 'manifold']);

before(async () => {
  // A recording never replaces a file: the last run's goes first.
  rmSync(work, { recursive: true, force: true });
  mkdirSync(work, { recursive: true });
  fsw = startFsw();
  plant = start('acs-plant', [`${bin}/acs-plant`, '--domain', domain, '--mode', 'realtime',
    '--free-flight']);
  bridge = await startBridge(['--domain', domain, '--record', recording,
    '--command-timeout-s', String(timeoutS)]);
});

after(async () => {
  await stopAll([bridge, plant, fsw]);
});

// The FSW's command reader is matched once a NOOP is answered.
const answered = () => waitUntil(async () => (await postCommand(bridge, { opcode: 'NOOP' })).status === 200,
  20000, 'the FSW answering a NOOP');

test('a command sent while the FSW is down is answered OUTCOME_UNKNOWN and not applied by the restarted FSW', async () => {
  const first = await answered();
  assert.ok(first);
  await fsw.stop('SIGKILL');
  const lost = await postCommand(bridge, { opcode: 'NOOP' });
  assert.equal(lost.status, 504, JSON.stringify(lost.json));
  assert.equal(lost.json.status, 'OUTCOME_UNKNOWN');
  fsw = startFsw();
  const again = await answered();
  assert.ok(again);
  // Long enough for a command kept by the writer to reach the new FSW and be counted.
  await sleep(1500);
  await bridge.stop('SIGTERM');
  const { messages } = await readMcap(recording);
  const responses = messages.filter((m) => m.topic === 'acs/command_response').map((m) => m.data);
  assert.equal(responses.filter((r) => r.seq === lost.json.seq).length, 0, 'no answer to the lost command');
  const counts = messages.filter((m) => m.topic === 'acs/telemetry').map((m) => m.data.commands_accepted);
  // The first FSW counted its NOOPs; the restarted one starts at 0 and counts only the NOOPs
  // answered after it came back (waitUntil may have posted more than one).
  const restart = counts.lastIndexOf(0);
  assert.ok(restart > 0, `a count back at 0 after the restart: ${counts.slice(-5)}`);
  const afterRestart = responses.filter((r) => r.seq > lost.json.seq && r.status === 0).length; // 0: OK
  assert.equal(counts[counts.length - 1], afterRestart,
    `the restarted FSW counted ${counts[counts.length - 1]} commands, ground had ${afterRestart} answered OK`);
});
