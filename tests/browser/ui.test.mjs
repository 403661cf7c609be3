// The lab as a student uses it: real mouse and keyboard events on the canvas, the result
// read back through fivebar_state_json(). Screenshots land in tests/browser/artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, state, waitFrames, offOrigin, saveArtifact, decodePng,
         worldToScreen, drag, click, clickWidget, typeKey, allFinite, centreOf, touchSession, touchDrag,
         pinch } from './harness.mjs';

const kClosureTol = 1e-9;     // m: |P − B1| = l2 and |P − B2| = l3 after any drag
const kDragTolWorld = 0.01;   // m: P follows the pointer to within this in inverse mode

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

function closure(s) {
  const c = s.configuration, d = s.design;
  const e1 = Math.abs(Math.hypot(c.P[0] - c.B1[0], c.P[1] - c.B1[1]) - d.l2);
  const e2 = Math.abs(Math.hypot(c.P[0] - c.B2[0], c.P[1] - c.B2[1]) - d.l3);
  return Math.max(e1, e2);
}

async function shot(page, name) { await saveArtifact(name, await page.locator('#canvas').screenshot()); }

test('inverse mode: dragging P moves x, y and θ consistently on the same branch', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  await clickWidget(page, 'mode.inverse');
  let s = await state(page);
  assert.equal(s.mode, 'inverse');
  const before = s.configuration;
  const from = worldToScreen(s, 'mechanism', before.P);
  const targetW = [before.P[0] + 0.04, before.P[1] - 0.05];
  await drag(page, from, worldToScreen(s, 'mechanism', targetW));
  s = await state(page);
  const after = s.configuration;
  assert.ok(Math.hypot(after.P[0] - targetW[0], after.P[1] - targetW[1]) < kDragTolWorld,
            `P ${after.P} should be near ${targetW}`);
  assert.ok(Math.abs(after.theta[0] - before.theta[0]) > 1e-3, 'θ1 changed');
  assert.ok(closure(s) < kClosureTol, `loop closed (${closure(s)})`);
  assert.deepEqual(after.working, before.working, 'same working modes');
  assert.deepEqual(allFinite(s), []);
  await shot(page, 'ui-drag-P.png');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('inverse mode: a drag out of the workspace stops at its edge and says why', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  await clickWidget(page, 'mode.inverse');
  let s = await state(page);
  await drag(page, worldToScreen(s, 'mechanism', s.configuration.P), worldToScreen(s, 'mechanism', [0.23, 0.9]), 16);
  s = await state(page);
  assert.match(s.message, /edge|unreachable/);
  assert.ok(s.configuration.P[1] < 0.41 && s.configuration.P[1] > 0.3, `P stopped at the edge: ${s.configuration.P}`);
  assert.ok(closure(s) < kClosureTol);
  assert.deepEqual(allFinite(s), []);
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('forward mode: dragging ROBOT in the joint plane changes θ, and P follows', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  let s = await state(page);
  assert.equal(s.mode, 'forward');
  const q0 = s.configuration.theta, p0 = s.configuration.P;
  await drag(page, worldToScreen(s, 'joint', q0), worldToScreen(s, 'joint', [q0[0] + 0.15, q0[1] - 0.1]));
  s = await state(page);
  const q1 = s.configuration.theta;
  assert.ok(Math.abs(q1[0] - (q0[0] + 0.15)) < 0.03 && Math.abs(q1[1] - (q0[1] - 0.1)) < 0.03, `θ = ${q1}`);
  assert.ok(Math.hypot(s.configuration.P[0] - p0[0], s.configuration.P[1] - p0[1]) > 1e-3, 'P moved');
  assert.equal(s.configuration.assembly, '+', 'same assembly mode');
  assert.ok(closure(s) < kClosureTol);
  await shot(page, 'ui-drag-robot.png');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('forward mode: dragging the bar l1 turns θ1 only', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  let s = await state(page);
  const q0 = s.configuration.theta, b1 = s.configuration.B1;
  const grab = [0.7 * b1[0], 0.7 * b1[1]];
  const t = q0[0] + 0.12;
  await drag(page, worldToScreen(s, 'mechanism', grab), worldToScreen(s, 'mechanism', [0.14 * Math.cos(t), 0.14 * Math.sin(t)]));
  s = await state(page);
  assert.ok(Math.abs(s.configuration.theta[0] - t) < 0.02, `θ1 = ${s.configuration.theta[0]}, wanted ${t}`);
  assert.ok(Math.abs(s.configuration.theta[1] - q0[1]) < 1e-12, 'θ2 unchanged');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('Design tab: dragging the l5 value changes the design (at most 10 % per 100 px) and the loci', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  await typeKey(page, '2');
  let s = await state(page);
  assert.equal(s.tab, 'Design');
  const v0 = s.loci.version, l50 = s.design.l5;
  const r = s.widgets['design.l5'];
  const y = 0.5 * (r[1] + r[3]), x0 = 0.5 * (r[0] + r[2]);
  const dragPx = 80;
  await drag(page, [x0, y], [x0 - dragPx, y], 8);
  s = await state(page);
  assert.ok(s.design.l5 < l50 - 0.02, `l5 = ${s.design.l5}`);
  assert.ok(l50 - s.design.l5 <= 0.1 * l50 * dragPx / 100 + 1e-9, `a ${dragPx}-px drag changed l5 by ${l50 - s.design.l5}`);
  assert.ok(s.loci.version > v0, 'loci recomputed');
  assert.ok(s.loci.joint_parallel > 0 && s.loci.joint_serial > 0);
  await shot(page, 'ui-design.png');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('Control tab: start, click a setpoint, apply a force: torques act and the plot is drawn', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  await typeKey(page, '4');
  let s = await state(page);
  assert.equal(s.tab, 'Control');
  await clickWidget(page, 'control.start_pause');
  s = await state(page);
  assert.equal(s.simulation.running, true);
  const target = [s.configuration.theta[0] + 0.25, s.configuration.theta[1] + 0.2];
  await click(page, worldToScreen(s, 'joint', target));
  s = await state(page);
  // θ1 is where the click was; θ2 too, unless the click snapped onto a locus (then it says so).
  assert.ok(Math.abs(s.setpoint[0] - target[0]) < 0.03, `setpoint ${s.setpoint}`);
  assert.ok(Math.abs(s.setpoint[1] - target[1]) < 0.03 || /locus/.test(s.message), `setpoint ${s.setpoint}`);
  await clickWidget(page, 'force.along_Ef');
  s = await state(page);
  assert.ok(Math.abs(Math.hypot(s.force[0], s.force[1]) - 10) < 1e-9, `|f| = 10 N: ${s.force}`);
  await page.waitForTimeout(1500);
  s = await state(page);
  assert.ok(s.simulation.time > 0.5, `simulated ${s.simulation.time} s`);
  assert.ok(Math.hypot(s.torque[0], s.torque[1]) > 1e-3, `torques act: ${s.torque}`);
  assert.ok(s.plots.samples > 20, `${s.plots.samples} plot samples`);
  assert.ok(s.simulation.constraint_error < 1e-10);
  // The plot region shows the τ curves (not only the empty frame).
  const png = await page.locator('#canvas').screenshot();
  await saveArtifact('ui-control.png', png);
  const img = decodePng(png);
  const [x0, y0, x1, y1] = s.panels.plots;
  const colours = new Set();
  for (let y = Math.floor(y0); y < y1; y += 2)
    for (let x = Math.floor(x0); x < x1; x += 2) {
      const i = (y * img.width + x) * 4;
      colours.add((img.rgba[i] >> 4) * 256 + (img.rgba[i + 1] >> 4) * 16 + (img.rgba[i + 2] >> 4));
    }
  assert.ok(colours.size > 12, `plot has ${colours.size} colours`);
  await typeKey(page, ' ');
  assert.equal((await state(page)).simulation.running, false, 'space pauses');
  assert.deepEqual(allFinite(s), []);
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('every tab opens by keyboard and by click, with no console error', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  const names = ['Kinematics', 'Design', 'Dynamics', 'Control', 'Jacobian'];
  for (let i = 0; i < names.length; i++) {
    await typeKey(page, String(i + 1));
    assert.equal((await state(page)).tab, names[i]);
    await shot(page, `ui-tab-${names[i]}.png`);
  }
  for (const n of names) {
    await clickWidget(page, `tab.${n}`);
    assert.equal((await state(page)).tab, n);
  }
  assert.deepEqual(log.errors, []);
  assert.deepEqual(offOrigin(log.requests), []);
  await context.close();
});

test('wheel zooms the mechanism panel about the pointer and F fits it again', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  let s = await state(page);
  const ppu0 = s.views.mechanism.ppu;
  const c = centreOf(s.panels.mechanism);
  await page.mouse.move(c[0], c[1]);
  await waitFrames(page, 2);
  await page.mouse.wheel(0, -300);
  await waitFrames(page, 3);
  s = await state(page);
  assert.ok(s.views.mechanism.ppu > ppu0 * 1.05, `zoomed in: ${s.views.mechanism.ppu} vs ${ppu0}`);
  await typeKey(page, 'f');
  await waitFrames(page, 2);
  s = await state(page);
  assert.ok(Math.abs(s.views.mechanism.ppu - ppu0) < 1e-6 * ppu0, 'fit restores the view');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('a setpoint click near the serial locus snaps to the exact singular point (experiment A)', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  await typeKey(page, '4');
  let s = await state(page);
  const exact = [0.4, 3.2636421918936573];  // θ1 = 0.4: chain A1B1P fully extended
  const p = worldToScreen(s, 'joint', exact);
  await click(page, [p[0] + 1, p[1] + 4]);
  s = await state(page);
  assert.match(s.message, /serial locus/);
  assert.ok(Math.abs(s.setpoint[0] - exact[0]) < 0.03, `θ1d = ${s.setpoint[0]}`);
  // the exact θ2 of the locus at the clicked θ1: check it is singular (leg 1 extended)
  const t1 = s.setpoint[0], t2 = s.setpoint[1];
  const P = [0.4 * Math.cos(t1), 0.4 * Math.sin(t1)];
  const B2 = [0.48 + 0.2 * Math.cos(t2), 0.2 * Math.sin(t2)];
  assert.ok(Math.abs(Math.hypot(P[0] - B2[0], P[1] - B2[1]) - 0.2) < 1e-9, 'setpoint lies on the serial locus');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('touch: a tap selects a tab, one finger drags ROBOT, two fingers pinch-zoom the joint plane', async () => {
  const { context, page, log } = await openApp(browser, server.url, { touch: true });
  const cdp = await touchSession(page);
  let s = await state(page);
  await page.touchscreen.tap(...centreOf(s.widgets['tab.Jacobian']));
  await waitFrames(page, 3);
  s = await state(page);
  assert.equal(s.tab, 'Jacobian');
  const q0 = s.configuration.theta;
  await touchDrag(page, cdp, worldToScreen(s, 'joint', q0), worldToScreen(s, 'joint', [q0[0] + 0.12, q0[1] + 0.1]));
  s = await state(page);
  assert.ok(Math.abs(s.configuration.theta[0] - (q0[0] + 0.12)) < 0.03, `θ1 ${s.configuration.theta[0]}`);
  const ppu0 = s.views.joint.ppu;
  await pinch(page, cdp, centreOf(s.panels.joint), 80, 200);
  s = await state(page);
  assert.ok(s.views.joint.ppu > 1.8 * ppu0, `pinch zoomed ${ppu0} → ${s.views.joint.ppu}`);
  assert.ok(Math.abs(s.configuration.theta[0] - (q0[0] + 0.12)) < 0.03, 'the pinch did not drag the robot');
  assert.deepEqual(log.errors, []);
  await context.close();
});
