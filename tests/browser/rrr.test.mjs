// The 3-RRR in the browser (issue 15), as a student uses it: select the robot, drag the
// platform, change the characteristic length L on the Jacobian tab, and read the state JSON
// ("robot" and the "rrr" block): the pose follows the pointer, L changes the singular values
// and not det A, undo brings the pose back, nothing is NaN, no console error. Screenshots at
// 1280×800 and 390×844 go to artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, state, waitFrames, saveArtifact, decodePng, nonBackgroundFraction,
         centreOf, drag, clickWidget, allFinite } from './harness.mjs';

const kMinDrawnFraction = 0.05;
const kDragMetres = [0.02, 0.012];   // platform drag, m
const kPointerTolPx = 1.5;           // the platform follows the pointer to within this, px
const kDetATol = 1e-12;              // det A does not depend on L (relative)

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

function toScreen(s, w) {
  const [x0, y0, x1, y1] = s.panels.mechanism;
  const v = s.rrr.views.mechanism;
  return [0.5 * (x0 + x1) + (w[0] - v.center[0]) * v.ppu, 0.5 * (y0 + y1) - (w[1] - v.center[1]) * v.ppu];
}

for (const [width, height] of [[1280, 800], [390, 844]]) {
  test(`3-RRR at ${width}x${height}: select, drag the platform, change L, undo; the state is finite`, async () => {
    const { context, page, log } = await openApp(browser, server.url, { width, height });
    assert.equal((await state(page)).robot, 'five-bar');
    await clickWidget(page, 'robot.rrr');
    await waitFrames(page, 3);
    let s = await state(page);
    assert.equal(s.robot, '3-RRR');
    assert.equal(s.rrr.ik_count, 8);
    assert.ok(s.rrr.slices.workspace_serial > 0 && s.rrr.slices.joint_parallel > 0, JSON.stringify(s.rrr.slices));
    assert.equal(s.rrr.L, s.rrr.circumradius);
    // drag the platform by its frame origin p
    const p0 = s.rrr.pose.slice();
    const from = toScreen(s, p0);
    const to = toScreen(s, [p0[0] + kDragMetres[0], p0[1] + kDragMetres[1]]);
    await drag(page, from, to, 10);
    s = await state(page);
    const ppu = s.rrr.views.mechanism.ppu;
    assert.ok(Math.abs(s.rrr.pose[0] - (p0[0] + kDragMetres[0])) * ppu < kPointerTolPx, `x ${s.rrr.pose[0]}`);
    assert.ok(Math.abs(s.rrr.pose[1] - (p0[1] + kDragMetres[1])) * ppu < kPointerTolPx, `y ${s.rrr.pose[1]}`);
    assert.equal(s.rrr.pose[2], p0[2], 'a translation keeps φ');
    assert.equal(s.rrr.initial, 'pose');
    await saveArtifact(`rrr-${width}x${height}-kinematics.png`, await page.locator('#canvas').screenshot());
    // L on the Jacobian tab: drag its slider to the right
    await clickWidget(page, 'tab.Jacobian');
    await waitFrames(page, 2);
    s = await state(page);
    const sigma0 = s.rrr.sigma.slice(), detA0 = s.rrr.detA, L0 = s.rrr.L;
    const slider = s.widgets['rrr.L'];
    assert.ok(slider, 'the L slider is on screen');
    const c = centreOf(slider);
    await drag(page, c, [Math.min(slider[2] - 2, c[0] + 0.35 * (slider[2] - slider[0])), c[1]], 6);
    s = await state(page);
    assert.ok(s.rrr.L > L0, `L ${L0} → ${s.rrr.L}`);
    assert.equal(s.rrr.L_default, false);
    assert.ok(Math.abs(s.rrr.detA - detA0) <= kDetATol * Math.abs(detA0), 'det A does not depend on L');
    assert.ok(s.rrr.sigma.some((x, i) => Math.abs(x - sigma0[i]) > 1e-6), 'σ(J_h) changes with L');
    assert.ok(Math.abs(s.rrr.detAh - s.rrr.detA / s.rrr.L) <= 1e-9 * Math.abs(s.rrr.detAh), 'det A_h = det A / L');
    await saveArtifact(`rrr-${width}x${height}-jacobian.png`, await page.locator('#canvas').screenshot());
    const img = decodePng(await page.locator('#canvas').screenshot());
    assert.ok(nonBackgroundFraction(img) > kMinDrawnFraction);
    // undo L, then the drag: back where it started
    await page.keyboard.press('Control+z');
    await waitFrames(page, 2);
    assert.equal((await state(page)).rrr.L, L0);
    await page.keyboard.press('Control+z');
    await waitFrames(page, 2);
    s = await state(page);
    assert.deepEqual(s.rrr.pose, p0);
    // Start (space) runs the 3-RRR's dynamics (issue 16); space pauses it; R resets it to t = 0
    await page.keyboard.press(' ');
    await waitFrames(page, 10);
    s = await state(page);
    assert.equal(s.simulation.running, true);
    assert.ok(s.simulation.time > 0, `the 3-RRR runs: t = ${s.simulation.time} s`);
    await page.keyboard.press(' ');
    await waitFrames(page, 2);
    s = await state(page);
    assert.equal(s.simulation.running, false);
    const paused = s.simulation.time;
    await waitFrames(page, 3);
    assert.equal((await state(page)).simulation.time, paused, 'paused: the time stands');
    await page.keyboard.press('r');
    await waitFrames(page, 2);
    s = await state(page);
    assert.equal(s.simulation.time, 0);
    assert.deepEqual(s.rrr.pose, p0);
    assert.deepEqual(allFinite(s), [], 'no NaN or infinity in the state');
    assert.deepEqual(log.errors, []);
    await context.close();
  });
}
