// The console flying the real CSM: `tools/console --vehicle csm` (the csm FSW and a free-flying
// csm plant in real time) in a headless Chromium. A 60° slew about a skewed axis typed into
// the panel arrives within 0.1°: jets were seen lit, the FDAI's ball shows the attitude the
// plant's truth has (also drawn in 2D without WebGL), the MGA trace and the propellant moved,
// and the events fit their column.
// Then a slew toward yaw 88° crosses the gimbal zone: the warning lamp, and beyond 85° the
// IMU lost with every jet off. ACS_FIGURES=DIR (relative: to the source tree) writes the two
// screenshots there.
import assert from 'node:assert/strict';
import path from 'node:path';
import { after, before, test } from 'node:test';

import {
  artifacts, bin, canvasColours, domain, euler321Deg, launchBrowser, numberOf, openConsole,
  sendFromPanel, sleep, start, stopAll, textOf, waitUntil,
} from './lib.mjs';

const root = process.env.ACS_SOURCE_DIR;
if (!root) {
  throw new Error('ACS_SOURCE_DIR is not set: the test starts tools/console of that tree');
}
const figures = process.env.ACS_FIGURES ? path.resolve(root, process.env.ACS_FIGURES) : '';
// Fast slews for a short test: the FSW's KALCMANU default is 0.5°/s; the jets give the
// vehicle about 2°/s², so 4°/s with 1°/s² keeps the profile within reach.
const slew = { rate: 4, accel: 1 };
const deg = Math.PI / 180;

// The attitude 60° about the skewed axis (1, 1, 1)/√3 from the identity (the platform's zero).
const axis = [1, 1, 1].map((v) => v / Math.sqrt(3));
const half = 30 * deg;
const q1 = { w: Math.cos(half), x: Math.sin(half) * axis[0], y: Math.sin(half) * axis[1],
  z: Math.sin(half) * axis[2] };
const target1 = euler321Deg(q1);
// The body's x axis in the platform frame, R(q) e_x; its y component is sin MGA (the middle
// gimbal turns about the platform's y only through the x axis' latitude).
const noseOf = ({ w, x, y, z }) => [1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)];
const mgaOf = (q) => Math.asin(noseOf(q)[1]) / deg;

let consoleProc;
let browser;
let flat;       // a browser without WebGL: the 2D fallback
let page;
let flatPage;
let origin;

before(async () => {
  consoleProc = start('tools/console', [path.join(root, 'tools/console'), '--vehicle', 'csm',
    '--domain', domain, '--port', '0'], { env: { ...process.env, ACS_BIN: bin } });
  origin = (await consoleProc.waitFor(/serving (http:\/\/[0-9.]+:[0-9]+)\//, 30000))[1];
  [browser, flat] = await Promise.all([launchBrowser(), launchBrowser(['--disable-webgl'])]);
});

after(async () => {
  await Promise.all([browser, flat].filter(Boolean).map((b) => b.close()));
  await stopAll([consoleProc]);
});

const send = sendFromPanel;

const litJets = (p) => p.$$eval('#jets .lamp[data-on="true"]', (els) => els.map((e) => e.id));
const fdaiOf = (p) => p.$eval('#fdai', (c) => ({ ...c.dataset }));
const shownQuat = async (p) => Object.fromEntries(await Promise.all(
  ['w', 'x', 'y', 'z'].map(async (k) => [k, await numberOf(p, `q-${k}`)])));
// The geodesic angle between two attitudes [deg], from their quaternions normalized (the page
// shows six decimals: acos of their dot product would read that rounding as 0.1°): twice the
// angle of the relative rotation, atan2 of its vector and scalar parts.
const angleDeg = (a, b) => {
  const na = Math.hypot(a.w, a.x, a.y, a.z);
  const nb = Math.hypot(b.w, b.x, b.y, b.z);
  const w = (a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z) / (na * nb);
  const v = Math.hypot(a.w * b.x - a.x * b.w - a.y * b.z + a.z * b.y,
    a.w * b.y + a.x * b.z - a.y * b.w - a.z * b.x,
    a.w * b.z - a.x * b.y + a.y * b.x - a.z * b.w) / (na * nb);
  return (2 * Math.atan2(v, Math.abs(w))) / deg;
};

async function screenshot(p, name) {
  await p.screenshot({ path: path.join(artifacts, name), fullPage: true });
  if (figures) {
    await p.screenshot({ path: path.join(figures, name), fullPage: true });
  }
}

test('a 60° slew about a skewed axis flies the jets, the FDAI shows it, the MGA moves', async () => {
  [page, flatPage] = await Promise.all([openConsole(browser, `${origin}/`),
    openConsole(flat, `${origin}/`)]);
  await waitUntil(async () => (await textOf(page, 'conn')) === 'live', 15000, 'live');
  await waitUntil(async () => (await page.getAttribute('#lamp-imu-valid', 'data-on')) === 'true',
    20000, 'the IMU valid on the page');
  await waitUntil(async () => (await page.$$('#cmd-name option')).length > 0, 5000, 'the dictionary');
  await waitUntil(async () => (await textOf(page, 'mode')) !== '–', 10000, 'telemetry');
  // At rest at the platform's zero: the ball at the identity, no propellant used.
  const rest = await fdaiOf(page);
  assert.ok(angleDeg({ w: +rest.qW, x: +rest.qX, y: +rest.qY, z: +rest.qZ },
    { w: 1, x: 0, y: 0, z: 0 }) < 0.05, JSON.stringify(rest));
  const mgaPoints = (await page.evaluate(() => window.acsConsole.points())).mga;

  const answer = await send(page, 'SLEW_TO', { ...target1, ...slew });
  assert.equal(answer.status, 'OK', answer.text);
  const seen = new Set();
  const arrived = async () => {
    (await litJets(page)).forEach((id) => seen.add(id));
    for (const k of ['roll', 'pitch', 'yaw']) {
      if (!(Math.abs((await numberOf(page, `att-${k}`)) - target1[k]) < 0.1)) {
        return false;
      }
    }
    return (await numberOf(page, 'error-angle')) < 0.1;
  };
  await waitUntil(arrived, 70000, `the attitude within 0.1° of ${JSON.stringify(target1)}`);
  // The jets the page saw lit, and the page's own tally of them, name the same quads' jets.
  const tallied = await page.evaluate(() => [...window.acsConsole.jetsSeenLit]);
  assert.ok(seen.size > 0 && tallied.length >= seen.size, `lit: ${[...seen]}; tallied ${tallied}`);

  // The ball's orientation (from the IMU's counts) against the plant's truth (acs/state): a
  // count is 0.011°, and the two topics come at 10 Hz, so they agree to a few hundredths.
  await sleep(500);
  const ball = await fdaiOf(page);
  const qBall = { w: +ball.qW, x: +ball.qX, y: +ball.qY, z: +ball.qZ };
  const qTruth = await shownQuat(page);
  assert.ok(angleDeg(qBall, qTruth) < 0.1, `ball ${JSON.stringify(qBall)} truth ${JSON.stringify(qTruth)}`);
  assert.ok(angleDeg(qBall, q1) < 0.15, `ball ${JSON.stringify(qBall)} target ${JSON.stringify(q1)}`);
  // The point under the nose is the ball's own: its latitude is the MGA the counts say, and
  // the MGA the target's closed form gives.
  assert.ok(Math.abs(Math.asin(+ball.noseY) / deg - +ball.mga) < 0.02, JSON.stringify(ball));
  assert.ok(Math.abs(+ball.mga - mgaOf(q1)) < 0.15, `MGA ${ball.mga} expected ${mgaOf(q1)}`);
  assert.equal(ball.valid, 'true');
  assert.equal(await page.getAttribute('#lamp-gimbal-warning', 'data-on'), 'false');
  assert.ok((await page.evaluate(() => window.acsConsole.points())).mga > mgaPoints + 100,
    'the MGA trace grew');
  assert.ok(await numberOf(page, 'csm-propellant') > 0, 'propellant used');
  assert.ok(await numberOf(page, 'csm-firings') > 0, 'jet firings');
  // The observer's rate beside the truth's, both near rest now.
  for (const k of ['x', 'y', 'z']) {
    assert.ok(Math.abs((await numberOf(page, `rate-est-${k}`)) - (await numberOf(page, `rate-true-${k}`))) < 0.1, k);
  }
  // Every events cell holds its text within its own width at the default viewport.
  const cells = await page.$$eval('#events td', (tds) => tds.map((td) => [td.scrollWidth, td.clientWidth, td.textContent]));
  assert.ok(cells.length > 0, 'events shown');
  cells.forEach(([scroll, client, text]) => assert.ok(scroll <= client + 1, `${text}: ${scroll} > ${client}`));
  assert.deepEqual(page.errors, []);
  await screenshot(page, 'console-csm-slew.png');
});

test('without WebGL the FDAI is drawn in 2D and says the same attitude', async () => {
  const p = flatPage;
  await waitUntil(async () => (await p.getAttribute('#fdai', 'data-mode')) === '2d', 20000,
    'the 2D ball drawn');
  // At rest on the target since the slew: both pages' balls are that attitude.
  const [a, b] = [await fdaiOf(p), await fdaiOf(page)];
  const qa = { w: +a.qW, x: +a.qX, y: +a.qY, z: +a.qZ };
  assert.ok(angleDeg(qa, { w: +b.qW, x: +b.qX, y: +b.qY, z: +b.qZ }) < 0.1, JSON.stringify([a, b]));
  assert.ok(angleDeg(qa, q1) < 0.15, JSON.stringify(a));
  assert.equal(await p.getAttribute('#lamp-imu-valid', 'data-on'), 'true');
  // The ball is drawn: the canvas holds more than its background and the ball's two halves.
  const colours = await canvasColours(p, 'fdai-ball', 31);
  assert.ok(colours > 4, `${colours} colours on the 2D ball`);
  assert.deepEqual(p.errors, []);
  await flatPage.close();
});

test('a slew through the gimbal zone warns, and beyond 85° the IMU is lost with every jet off', async () => {
  // Only the zone matters here, not the arrival: faster still.
  const answer = await send(page, 'SLEW_TO', { roll: 0, pitch: 0, yaw: 88, rate: 6, accel: 1 });
  assert.equal(answer.status, 'OK', answer.text);
  let warned = false;
  await waitUntil(async () => {
    warned = warned || (await page.getAttribute('#lamp-gimbal-warning', 'data-on')) === 'true';
    return (await page.getAttribute('#lamp-imu-lost', 'data-on')) === 'true';
  }, 60000, 'the IMU lost');
  assert.ok(warned, 'the gimbal warning was shown before the loss');
  // Once, at a load of 6, IMU VALID still read lit just after IMU LOST: judge the settled page.
  await waitUntil(async () => (await page.getAttribute('#lamp-imu-valid', 'data-on')) === 'false'
    && (await page.getAttribute('#fdai', 'data-valid')) === 'false', 5000, 'IMU VALID off');
  // The platform was lost at |MGA| 85°: the last MGA the trace holds is beyond 70°.
  const lastMga = await page.evaluate(() => window.acsConsole.lastMga());
  assert.ok(Math.abs(lastMga) > 70, `last MGA ${lastMga}`);
  // No attitude, no law: every jet off, on the lamps and in the telemetry, and it stays so.
  await waitUntil(async () => (await litJets(page)).length === 0
    && (await textOf(page, 'cnt-jets-on')) === '0', 5000, 'every jet off');
  const firings = await numberOf(page, 'csm-firings');
  await sleep(1000);
  assert.deepEqual(await litJets(page), []);
  assert.equal(await numberOf(page, 'csm-firings'), firings, 'no jet started after the loss');
  assert.deepEqual(page.errors, []);
  await screenshot(page, 'console-csm-gimbal-lock.png');
});
