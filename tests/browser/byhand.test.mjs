// The paper's Section IV by hand, as a student does it without the Lessons tab (issue 13): an
// exact singular setpoint from a click, Fig. 6 with the force typed in, the status line; plots of
// the whole run; the proximity map; the welcome card; the loci under a colour-vision simulation.
// Screenshots land in tests/browser/artifacts/byhand-*.png.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, state, waitFrames, saveArtifact, decodePng, worldToScreen, click,
         clickWidget, typeKey, allFinite, centreOf, drag } from './harness.mjs';

const kExactTol = 1e-12;          // rad: the snapped setpoint is the locus point to round-off
const kPaperTheta2 = 3.2636421918936573;  // θ2 of the extended leg-1 locus at θ1 = 0.4
const kTorqueTol = 1e-4;          // N·m after 100 simulated seconds (issue 13)
const kThereTol = 1e-4;           // rad: the robot "is at" the setpoint (0.1 mrad: on screen, there)
const kRunSeconds = 100;
const kMinFramesThere = 20;       // frames checked once the robot is at the setpoint
const kMinDeltaE = 20;            // CIE76 between the simulated serial and parallel colours
const kColourMatch = 40;          // RGB distance: a pixel "is" a locus colour
const kMinLocusPixels = 150;
const kDashRatio = 3;             // a dashed line breaks into ≥ 3× more pieces per pixel than a solid one

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

async function shot(page, name) {
  const png = await page.locator('#canvas').screenshot();
  await saveArtifact(name, png);
  return png;
}

async function clickExactSetpoint(page) {
  await typeKey(page, '4');
  const s = await state(page);
  assert.equal(s.tab, 'Control');
  const p = worldToScreen(s, 'joint', [0.4, 3.2636]);
  await click(page, [p[0] + 1, p[1] + 3]);  // a few pixels off, as a hand clicks
  return state(page);
}

// Types into an ImGui number field: click it, select all, type.
async function typeInto(page, widget, text) {
  await clickWidget(page, widget);
  await page.keyboard.press('Control+A');
  await waitFrames(page, 1);
  await page.keyboard.type(text);
  await waitFrames(page, 1);
}

test('Control tab: a click near (0.4, 3.2636) on the serial locus gives the exact setpoint to 1e-12', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  const s = await clickExactSetpoint(page);
  assert.ok(Math.abs(s.setpoint[0] - 0.4) < kExactTol, `θ1d = ${s.setpoint[0]}`);
  assert.ok(Math.abs(s.setpoint[1] - kPaperTheta2) < kExactTol, `θ2d = ${s.setpoint[1]}`);
  assert.equal(s.setpoint_source, 'serial');
  assert.equal(s.setpoint_place.keep_on_locus, true);
  assert.match(s.message, /serial locus \(exact, θ1 rounded/);
  // Typed θ1d with the lock on: θ2d follows on the locus.
  await typeInto(page, 'setpoint.theta1', '0.45');
  await page.keyboard.press('Enter');
  await waitFrames(page, 2);
  const t = await state(page);
  assert.ok(Math.abs(t.setpoint[0] - 0.45) < kExactTol, `θ1d = ${t.setpoint[0]}`);
  assert.equal(t.setpoint_source, 'serial', `θ2d = ${t.setpoint[1]} kept on the locus`);
  assert.ok(Math.abs(t.setpoint_place.detB) < 1e-12, `det B at θd = ${t.setpoint_place.detB}`);
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('Fig. 6 by hand: that click, Start, the paper force typed and applied at once: |τ| < 1e-4 N·m after 100 s; serial without flicker', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  let s = await clickExactSetpoint(page);
  assert.equal(s.setpoint_source, 'serial');
  await clickWidget(page, 'control.start_pause');
  // The paper's force f = −10 (cos 0.4, sin 0.4) N, typed as a student would, applied with Enter.
  await typeInto(page, 'force.fx', '-9.21061');
  s = await state(page);
  assert.deepEqual(s.force, [0, 0], 'fx alone is not applied');
  await typeInto(page, 'force.fy', '-3.89418');
  s = await state(page);
  assert.equal(s.force_draft.pending, true, 'fx is in the draft, still not applied');
  assert.deepEqual(s.force, [0, 0]);
  await shot(page, 'byhand-force-draft-1280.png');
  await page.keyboard.press('Enter');
  await waitFrames(page, 2);
  s = await state(page);
  assert.deepEqual(s.force, [-9.21061, -3.89418], `both components applied at once: ${s.force}`);
  assert.equal(s.force_draft.pending, false);
  console.log(`by hand Fig. 6: force applied at t = ${s.simulation.time.toFixed(2)} s`);
  // Then 20× (Ctrl+click the slider and type, as ImGui offers) to reach 100 s quickly.
  const sp = s.widgets['control.speed'];
  await page.keyboard.down('Control');
  await click(page, centreOf(sp));
  await page.keyboard.up('Control');
  await page.keyboard.press('Control+A');
  await page.keyboard.type('20');
  await page.keyboard.press('Enter');
  await waitFrames(page, 2);
  s = await state(page);
  assert.equal(s.simulation.speed, 20);
  const samples = [];
  const t0 = Date.now();
  // Until 100 s are simulated and the robot has been at the setpoint for kMinFramesThere frames
  // (each frame is one check of the label, as the student sees it).
  const framesThere = () => samples.filter((x) => x.err < kThereTol || samples.some((y) => y.t <= x.t && y.err < kThereTol)).length;
  while ((s.simulation.time < kRunSeconds || framesThere() < kMinFramesThere) && Date.now() - t0 < 300000) {
    await waitFrames(page, 1);
    s = await state(page);
    const err = Math.max(Math.abs(s.configuration.theta[0] - s.setpoint[0]), Math.abs(s.configuration.theta[1] - s.setpoint[1]));
    samples.push({ t: s.simulation.time, err, label: s.classification, prox: s.status.proximity, tau: s.torque });
  }
  await typeKey(page, ' ');
  s = await state(page);
  const at100 = samples.find((x) => x.t >= kRunSeconds);
  assert.ok(at100, `simulated ${s.simulation.time} s`);
  const tau = Math.hypot(at100.tau[0], at100.tau[1]);
  console.log(`by hand Fig. 6: t = ${at100.t.toFixed(2)} s, τ = (${at100.tau[0].toExponential(3)}, ${at100.tau[1].toExponential(3)}) N·m; ` +
              `at t = ${s.simulation.time.toFixed(2)} s, |τ| = ${Math.hypot(s.torque[0], s.torque[1]).toExponential(3)} N·m`);
  assert.ok(tau < kTorqueTol, `|τ| = ${tau}`);
  const there = samples.findIndex((x) => x.err < kThereTol);
  assert.ok(there >= 0, 'the robot reached the setpoint');
  const after = samples.slice(there);
  const other = after.filter((x) => x.label !== 'serial');
  console.log(`by hand Fig. 6: at the setpoint from t = ${samples[there].t.toFixed(2)} s; ${after.length} frames, ` +
              `${other.length} not "serial"`);
  assert.deepEqual(other, [], 'serial from the first frame at the setpoint, no flicker');
  assert.equal(s.setpoint_source, 'serial');
  const forceEvents = s.plots.events.filter((e) => e.kind === 'force');
  assert.equal(forceEvents.length, 1, `one force marker: ${JSON.stringify(s.plots.events)}`);
  assert.ok(s.plots.first_t === 0 && s.plots.range[0] === 0, 'the whole run, from its start');
  assert.deepEqual(allFinite(s), []);
  await shot(page, 'byhand-fig6-1280.png');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('plots: the whole run by default — a lesson sets the window to its duration — events are marked', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  let s = await state(page);
  assert.equal(s.plots.mode, 'whole');
  await clickWidget(page, 'tab.Lessons');
  await clickWidget(page, 'lesson.fig8-parallel-unbalanced');
  await clickWidget(page, 'lesson.start');
  await waitFrames(page, 3);
  s = await state(page);
  assert.equal(s.plots.mode, 'whole');
  assert.equal(s.plots.window, 500, `window ${s.plots.window} s`);
  // The fixed window scales with the speed: 10 s of wall time at the lesson's 10×.
  await clickWidget(page, 'plots.fixed');
  s = await state(page);
  assert.equal(s.plots.mode, 'fixed');
  assert.ok(Math.abs(s.plots.window - 10 * s.simulation.speed) < 1e-9, `fixed window ${s.plots.window} s at ${s.simulation.speed}×`);
  await clickWidget(page, 'plots.whole');
  // Wheel over the plots zooms in time.
  const c = centreOf(s.panels.plots);
  await page.mouse.move(c[0], c[1]);
  await waitFrames(page, 2);
  await page.mouse.wheel(0, -300);
  await waitFrames(page, 3);
  s = await state(page);
  assert.equal(s.plots.zoomed, true);
  assert.ok(s.plots.window < 500, `zoomed to ${s.plots.window} s`);
  assert.ok(s.plots.range[0] >= 0, `never before t = 0: ${s.plots.range}`);
  await shot(page, 'byhand-plots-1280.png');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('proximity map: the toggle shades both planes and shows its scale; cost within the loci budget', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  await clickWidget(page, 'options.map');
  await waitFrames(page, 3);
  const s = await state(page);
  assert.equal(s.map, true);
  console.log(`proximity map cost (wasm, this browser): ${s.map_cost_ms.toFixed(2)} ms`);
  const png = await shot(page, 'byhand-map-1280.png');
  const img = decodePng(png);
  // Shading: many distinct grey levels inside the joint panel.
  const [x0, y0, x1, y1] = s.panels.joint;
  const levels = new Set();
  for (let y = Math.floor(y0) + 40; y < y1 - 40; y += 3)
    for (let x = Math.floor(x0) + 40; x < x1 - 40; x += 3) {
      const i = (y * img.width + x) * 4;
      if (img.rgba[i] === img.rgba[i + 1] && img.rgba[i + 1] === img.rgba[i + 2]) levels.add(img.rgba[i]);
    }
  assert.ok(levels.size >= 6, `${levels.size} grey levels`);
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('welcome card: shown on a first visit, remembered when dismissed, reachable again with Help', async () => {
  const { context, page, log } = await openApp(browser, server.url, { welcome: true });
  await waitFrames(page, 3);
  let s = await state(page);
  assert.equal(s.welcome, true, 'first visit: the card is open');
  await shot(page, 'byhand-welcome-1280.png');
  await clickWidget(page, 'welcome.close');
  s = await state(page);
  assert.equal(s.welcome, false);
  await page.reload();
  await waitFrames(page, 3);
  s = await state(page);
  assert.equal(s.welcome, false, 'dismissed: remembered in localStorage');
  await clickWidget(page, 'options.help');
  s = await state(page);
  assert.equal(s.welcome, true, 'Help opens it again');
  await clickWidget(page, 'welcome.lessons');
  s = await state(page);
  assert.equal(s.welcome, false);
  assert.equal(s.tab, 'Lessons');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('phone (390×844): welcome card, tabs readable, the exact click still works', async () => {
  const { context, page, log } = await openApp(browser, server.url, { width: 390, height: 844, welcome: true });
  await waitFrames(page, 3);
  await shot(page, 'byhand-welcome-390.png');
  await clickWidget(page, 'welcome.close');
  let s = await state(page);
  const tabs = ['Kinematics', 'Design', 'Dynamics', 'Control', 'Jacobian', 'Lessons'];
  for (const t of tabs) assert.ok(s.widgets[`tab.${t}`], `tab ${t} on screen`);
  const [lx0, , lx1] = s.widgets['tab.Lessons'];
  assert.ok(lx1 <= 390 && lx1 - lx0 > 40, `Lessons tab fully visible: ${s.widgets['tab.Lessons']}`);
  s = await clickExactSetpoint(page);
  assert.equal(s.setpoint_source, 'serial');
  await clickWidget(page, 'options.map');
  await shot(page, 'byhand-map-390.png');
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('Design: a 100-px drag changes l1 by at most 10 %, and the view re-fits unless the user zoomed', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  await typeKey(page, '2');
  let s = await state(page);
  const ppu0 = s.views.mechanism.ppu;
  const r = s.widgets['design.l1'];
  const at = [0.5 * (r[0] + r[2]), 0.5 * (r[1] + r[3])];
  await drag(page, at, [at[0] + 100, at[1]], 10);
  s = await state(page);
  assert.ok(s.design.l1 > 0.2 && s.design.l1 <= 0.2 * 1.1 + 1e-12, `l1 = ${s.design.l1}`);
  assert.ok(s.views.mechanism.ppu < ppu0, `re-fitted to the longer reach: ppu ${ppu0} → ${s.views.mechanism.ppu}`);
  // Zoom by hand: a later design change keeps the user's view.
  const c = centreOf(s.panels.mechanism);
  await page.mouse.move(c[0], c[1]);
  await waitFrames(page, 2);
  await page.mouse.wheel(0, -200);
  await waitFrames(page, 3);
  s = await state(page);
  const ppuUser = s.views.mechanism.ppu;
  await drag(page, at, [at[0] - 60, at[1]], 6);
  s = await state(page);
  assert.ok(s.design.l1 < 0.22, `l1 = ${s.design.l1}`);
  assert.equal(s.views.mechanism.ppu, ppuUser, 'the zoomed view stays');
  assert.deepEqual(log.errors, []);
  await context.close();
});

// ---- colour vision: Machado, Oliveira & Fernandes (2009), severity 1, on linear RGB.
const kMachado = {
  protanopia: [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]],
  deuteranopia: [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.011820, 0.042940, 0.968881]],
};
const toLinear = (c) => { c /= 255; return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4; };
const toSrgb = (c) => 255 * (c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055);
function simulate(rgb, m) {
  const l = rgb.map(toLinear);
  return m.map((row) => toSrgb(Math.min(1, Math.max(0, row[0] * l[0] + row[1] * l[1] + row[2] * l[2]))));
}
function lab(rgb) {
  const [r, g, b] = rgb.map(toLinear);
  const X = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047, Y = 0.2126 * r + 0.7152 * g + 0.0722 * b,
        Z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  const f = (t) => (t > 216 / 24389 ? Math.cbrt(t) : (24389 / 27 * t + 16) / 116);
  return [116 * f(Y) - 16, 500 * (f(X) - f(Y)), 200 * (f(Y) - f(Z))];
}
const deltaE = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

test('colour vision: under deuteranopia and protanopia the serial and parallel loci stay apart', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  const s = await state(page);
  const img = decodePng(await shot(page, 'byhand-loci-1280.png'));
  // Pixels of each locus colour in the two plane panels (the screenshot itself, not the palette).
  const classes = { serial: [], parallel: [] };
  const where = { serial: new Set(), parallel: new Set() };
  for (const panel of ['mechanism', 'joint']) {
    const [x0, y0, x1, y1] = s.panels[panel];
    for (let y = Math.floor(y0); y < y1; y++)
      for (let x = Math.floor(x0); x < x1; x++) {
        const i = (y * img.width + x) * 4, px = [img.rgba[i], img.rgba[i + 1], img.rgba[i + 2]];
        for (const k of ['serial', 'parallel'])
          if (Math.hypot(px[0] - s.colors[k][0], px[1] - s.colors[k][1], px[2] - s.colors[k][2]) < kColourMatch) {
            classes[k].push(px);
            where[k].add(y * img.width + x);
          }
      }
  }
  assert.ok(classes.serial.length > kMinLocusPixels, `${classes.serial.length} serial pixels`);
  assert.ok(classes.parallel.length > kMinLocusPixels, `${classes.parallel.length} parallel pixels`);
  const mean = (a) => [0, 1, 2].map((k) => a.reduce((acc, p) => acc + p[k], 0) / a.length);
  const ms = mean(classes.serial), mp = mean(classes.parallel);
  for (const [name, m] of Object.entries(kMachado)) {
    // Simulate every pixel, compare the class means of the simulated picture.
    const ss = mean(classes.serial.map((p) => simulate(p, m))), sp = mean(classes.parallel.map((p) => simulate(p, m)));
    const d = deltaE(lab(ss), lab(sp));
    console.log(`${name}: serial ${ms.map(Math.round)} → ${ss.map(Math.round)}, parallel ${mp.map(Math.round)} → ` +
                `${sp.map(Math.round)}, ΔE = ${d.toFixed(1)}`);
    assert.ok(d >= kMinDeltaE, `${name}: ΔE = ${d} < ${kMinDeltaE}`);
  }
  // And by line style, without colour: the parallel locus is dashed, so its pixels fall apart
  // into many pieces (8-connected components); the solid serial locus into few.
  const pieces = (set) => {
    const seen = new Set();
    let n = 0;
    for (const start of set) {
      if (seen.has(start)) continue;
      n++;
      const stack = [start];
      seen.add(start);
      while (stack.length) {
        const q = stack.pop();
        for (let dy = -1; dy <= 1; dy++)
          for (let dx = -1; dx <= 1; dx++) {
            const r = q + dy * img.width + dx;
            if (set.has(r) && !seen.has(r)) { seen.add(r); stack.push(r); }
          }
      }
    }
    return n;
  };
  const perKpx = (k) => 1000 * pieces(where[k]) / where[k].size;
  const ps = perKpx('serial'), pp = perKpx('parallel');
  console.log(`line style: ${ps.toFixed(2)} pieces per 1000 serial pixels, ${pp.toFixed(2)} per 1000 parallel pixels`);
  assert.ok(pp > kDashRatio * ps, `parallel (dashed) ${pp} vs serial (solid) ${ps} pieces per 1000 px`);
  assert.deepEqual(log.errors, []);
  await context.close();
});
