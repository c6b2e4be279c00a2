// The operator's slew, end to end, on the real FSW and a free-flying real-time plant: from
// the command panel, SLEW_TO (30, 20, -40) deg is answered OK, the error angle falls below
// 0.1 deg, the mode lamp and the event log change, and an out-of-range gain is answered
// BAD_ARGUMENT with its reason. The FSW runs in lockstep (it answers each state as it comes,
// so every torque is within the plant's half-period), as tools/console starts it.
import assert from 'node:assert/strict';
import path from 'node:path';
import { after, before, test } from 'node:test';

import {
  artifacts, bin, domain, launchBrowser, numberOf, openConsole, sendFromPanel, start,
  startBridge, stopAll, textOf, waitForStates, waitUntil,
} from './lib.mjs';

const target = { roll: 30, pitch: 20, yaw: -40 };
// Eigenaxis angle of (30, 20, -40) deg from the identity is about 55 deg: at 2 deg/s with
// 0.5 deg/s^2 the profile takes 55 / 2 + 2 / 0.5 = 31.5 s; the rest is margin.
const slew = { rate: 2, accel: 0.5 };
const settleMs = 120000;
let fsw;
let plant;
let bridge;
let browser;

before(async () => {
  fsw = start('acs-fsw', [`${bin}/acs-fsw`, '--domain', domain, '--error', 'manifold']);
  plant = start('acs-plant', [`${bin}/acs-plant`, '--domain', domain, '--mode', 'realtime',
    '--free-flight']);
  bridge = await startBridge(['--domain', domain]);
  await waitForStates(bridge);
  browser = await launchBrowser();
});

after(async () => {
  if (browser) {
    await browser.close();
  }
  await stopAll([bridge, plant, fsw]);
});

const send = sendFromPanel;

const rowsOf = (page) => page.$$eval('#events tr', (trs) => trs.map((tr) => tr.textContent));
const modeOf = (page) => textOf(page, 'mode');

test('a slew commanded from the panel is flown, seen in the lamps and the event log', async () => {
  const page = await openConsole(browser, bridge.url);
  await waitUntil(async () => (await textOf(page, 'conn')) === 'live', 15000, 'live');
  await waitUntil(async () => (await page.$$('#cmd-name option')).length > 0, 5000, 'the dictionary');
  await waitUntil(async () => (await modeOf(page)) !== '–', 10000, 'telemetry');
  const modeBefore = await modeOf(page);
  const eventsBefore = (await rowsOf(page)).length;

  const answer = await send(page, 'SLEW_TO', { ...target, ...slew });
  assert.equal(answer.status, 'OK', answer.text);
  // The commanded attitude comes with the response on the stream (its next 50 ms batch), after
  // the POST's answer.
  const commanded = async () => {
    for (const k of ['roll', 'pitch', 'yaw']) {
      if (!(Math.abs((await numberOf(page, `cmd-${k}`)) - target[k]) <= 0.0006)) {
        return false;
      }
    }
    return true;
  };
  await waitUntil(commanded, 5000, 'the commanded attitude shown');
  // The error angle is to the slew's moving reference: small all along a well-tracked
  // slew, so the attitude must also have reached the target.
  const arrived = async () => {
    for (const k of ['roll', 'pitch', 'yaw']) {
      if (!(Math.abs((await numberOf(page, `att-${k}`)) - target[k]) < 0.1)) {
        return false;
      }
    }
    return (await numberOf(page, 'error-angle')) < 0.1;
  };
  await waitUntil(arrived, settleMs, 'the attitude at the target, error angle below 0.1 deg');
  assert.equal(await modeOf(page), 'TRACK');
  assert.equal(await page.getAttribute('#mode-track', 'data-on'), 'true');
  const events = await rowsOf(page);
  assert.ok(events.length > eventsBefore, `events ${eventsBefore} -> ${events.length}`);
  if (modeBefore !== 'TRACK') {
    assert.notEqual(modeBefore, await modeOf(page), 'the mode lamp changed');
  }

  const bad = await send(page, 'SET_GAINS', { k_q: -1, k_w: 1 });
  assert.equal(bad.status, 'BAD_ARGUMENT', bad.text);
  assert.match(bad.text, /k_q/);
  assert.deepEqual(page.errors, []);
  await page.screenshot({ path: path.join(artifacts, 'console-e2e-slew.png'), fullPage: true });
});
