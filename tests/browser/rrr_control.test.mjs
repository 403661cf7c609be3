// The 3-RRR's Dynamics and Control tabs in the browser (issue 16), as a student uses them, at
// 1280×800 (mouse) and 390×844 (touch, DPR 3) in English and Spanish: select the 3-RRR, open
// Dynamics (a mass typed through the text proxy is applied, a negative one refused and nothing
// changes), open Control, type a setpoint θ1d and a wrench f_x (Enter applies the draft), Start,
// and read the state JSON: the run's torques and pose moved, nothing is NaN; the helper "along
// leg 1" puts the same |f| along that leg; a click in the joint slice sets θd with θ3d the
// robot's θ3. In both tabs the app counts no text cut off and no legend over a marker.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, state, waitFrames, saveArtifact, centreOf, click, clickWidget,
         stableWidget, allFinite } from './harness.mjs';

const kViews = [
  { name: 'laptop', width: 1280, height: 800, dpr: 1, touch: false },
  { name: 'phone', width: 390, height: 844, dpr: 3, touch: true },
];
// The whole student flow (typing, a run, the helpers, a click in the slice) at the laptop in
// English and at the phone in Spanish. The layout of both tabs at every viewport in both
// languages is screens.test.mjs's (a phone frame at DPR 3 costs several laptop frames).
const kFull = new Set(['laptop en', 'phone es']);
const kSetpointStep = 0.1;  // rad added to θ1d
const kForce = 2.0;         // N typed as f_x
const kTypedTol = 1e-12;    // a typed number arrives exactly (as printed with toFixed(6))
const kRunFrames = 20;      // frames of running before the state is read
const kMovedTol = 1e-9;     // rad: the run has moved the joints
const kClickOffset = 0.08;  // rad: the slice click beside ROBOT

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

function inside(r, area) { return r[1] >= area[1] - 0.5 && r[3] <= area[3] + 0.5; }

// Scrolls the control panel's tab (the wheel over its area) until widget `name` lies inside it.
async function scrollTo(page, v, name) {
  for (let i = 0; i < 30; i++) {
    const s = await state(page);
    const r = s.widgets[name], area = s.widgets['control.tab_area'];
    assert.ok(r, `${name} is drawn (have: ${Object.keys(s.widgets).filter((k) => k.includes('rrr')).join(', ')})`);
    if (!area || inside(r, area)) return r;
    const [cx, cy] = centreOf(area);
    await page.mouse.move(cx / v.dpr, cy / v.dpr);
    await page.mouse.wheel(0, (r[1] < area[1] ? -1 : 1) * Math.max(120, Math.abs(r[1] - area[1]) / v.dpr));
    await waitFrames(page, 2);
  }
  assert.fail(`${name} could not be scrolled into the tab`);
}

async function press(page, v, name) {
  await scrollTo(page, v, name);
  // where the field settles once the wheel's scroll is over (it may still move a frame)
  const r = await stableWidget(page, name);
  assert.ok(inside(r, (await state(page)).widgets['control.tab_area']), `${name} stays inside the tab`);
  let [x, y] = centreOf(r);
  // a number field's rectangle holds its label on the right: press in the box, near its left end
  if (name.startsWith('field.')) x = r[0] + Math.min(12 * v.dpr, 0.25 * (r[2] - r[0]));
  if (v.touch) {
    await page.touchscreen.tap(x / v.dpr, y / v.dpr);
    await waitFrames(page, 3);
  } else {
    await click(page, [x, y]);
  }
}

// A tap (click) on a number field opens the text proxy; the typed text and Enter commit it.
async function typeInto(page, v, name, text) {
  await press(page, v, name);
  assert.equal(await page.evaluate(() => document.activeElement && document.activeElement.id), 'fivebar-text-proxy');
  assert.equal((await state(page)).ui.nav_focus, name, 'the tap activated this field');
  await page.keyboard.type(text);
  await waitFrames(page, 2);
  await page.keyboard.press('Enter');
  await waitFrames(page, 3);
  return state(page);
}

// A tab by a click on it (again if the layout was still settling when the rectangle was read).
async function openTab(page, tab) {
  for (let i = 0; i < 3; i++) {
    await clickWidget(page, `tab.${tab}`);
    await waitFrames(page, 3);
    if ((await state(page)).tab === tab) return;
  }
  assert.fail(`the click on tab.${tab} did not open it`);
}

function layoutClean(s, where) {
  assert.equal(s.ui.clipped_texts, 0, `${where}: texts cut off in ${JSON.stringify(s.ui.clipped_in)}`);
  assert.equal(s.ui.covered_markers, 0, `${where}: legend over a marker`);
}

for (const v of kViews)
  for (const lang of ['en', 'es'].filter((l) => kFull.has(`${v.name} ${l}`)))
    test(`3-RRR Dynamics and Control at ${v.name} ${v.width}x${v.height}, ${lang}: type, apply, run`, async () => {
      const { context, page, log } = await openApp(browser, server.url, { ...v, query: `?lang=${lang}` });
      await clickWidget(page, 'robot.rrr');
      await waitFrames(page, 3);
      // ---- Dynamics
      await openTab(page, 'Dynamics');
      let s = await state(page);
      assert.equal(s.robot, '3-RRR');
      assert.equal(s.tab, 'Dynamics');
      layoutClean(s, 'Dynamics');
      for (const w of ['field.rrr_l1_mass1', 'field.rrr_l2_mass3', 'field.rrr_platform_mass', 'field.rrr_inertia_override',
                       'field.rrr_friction_a1', 'field.rrr_friction_c3', 'rrr.energy', 'rrr.constraint_error'])
        assert.ok(s.widgets[w], `${w} is on the Dynamics tab`);
      const full = kFull.has(`${v.name} ${lang}`);
      if (full) {
        s = await typeInto(page, v, 'field.rrr_platform_mass', '0.5');
        assert.equal(s.rrr.dynamics.platform_mass, 0.5);
        s = await typeInto(page, v, 'field.rrr_platform_mass', '-1');
        assert.equal(s.rrr.dynamics.platform_mass, 0.5, 'a negative mass changes nothing');
        assert.equal(s.message_severity, 'error');
        assert.match(s.message, /^dynamics not applied/);
        layoutClean(s, 'Dynamics after a refusal');
      }
      if (full && lang === 'es') await saveArtifact(`rrr-control-${v.name}-es-dynamics.png`, await page.locator('#canvas').screenshot());
      // ---- Control: a setpoint and a wrench typed, then Start
      await openTab(page, 'Control');
      s = await state(page);
      assert.equal(s.tab, 'Control');
      layoutClean(s, 'Control');
      const theta0 = s.rrr.run.theta.slice();
      if (full) {
        const sp = s.rrr.run.setpoint[0] + kSetpointStep;
        s = await typeInto(page, v, 'field.rrr_theta1d', sp.toFixed(6));
        assert.ok(Math.abs(s.rrr.run.setpoint[0] - Number(sp.toFixed(6))) < kTypedTol, `θ1d = ${s.rrr.run.setpoint[0]}`);
        s = await typeInto(page, v, 'field.rrr_fx', String(kForce));
        assert.deepEqual(s.rrr.run.wrench, [kForce, 0, 0], 'Enter applied the draft');
      }
      await press(page, v, 'control.start_pause');
      await waitFrames(page, kRunFrames);
      s = await state(page);
      assert.equal(s.simulation.running, true);
      assert.ok(s.rrr.run.t > 0, `t = ${s.rrr.run.t}`);
      if (full) {
        assert.ok(Math.hypot(...s.rrr.run.tau) > 0, `τ = ${s.rrr.run.tau}`);
        assert.ok(s.rrr.run.theta.some((x, i) => Math.abs(x - theta0[i]) > kMovedTol), `θ ${theta0} → ${s.rrr.run.theta}`);
      }
      assert.ok(s.rrr.run.constraint_error < 1e-9, `loop residual ${s.rrr.run.constraint_error}`);
      assert.deepEqual(allFinite(s), []);
      layoutClean(s, 'Control while running');
      for (const w of ['rrr.wrench.along_leg1', 'rrr.wrench.resisted', 'rrr.wrench.across', 'rrr.torques', 'rrr.resisted',
                       'field.rrr_p1', 'field.rrr_limit3'])
        assert.ok(s.widgets[w], `${w} is on the Control tab`);
      await press(page, v, 'control.start_pause');  // pause
      s = await state(page);
      assert.equal(s.simulation.running, false);
      if (full) {
        // the helper along leg 1 keeps |f| and puts it along the distal bar B1C1 of this pose
        await press(page, v, 'rrr.wrench.along_leg1');
        s = await state(page);
        const f = s.rrr.run.wrench;
        assert.ok(Math.abs(Math.hypot(f[0], f[1]) - kForce) < 1e-9, `|f| = ${Math.hypot(f[0], f[1])}`);
        const bar = [s.rrr.B[0][0] - s.rrr.C[0][0], s.rrr.B[0][1] - s.rrr.C[0][1]];
        assert.ok(Math.abs(f[0] * bar[1] - f[1] * bar[0]) / Math.hypot(...bar) < 1e-9 * kForce, 'along B1C1');
        if (lang === 'es') await saveArtifact(`rrr-control-${v.name}-es-control.png`, await page.locator('#canvas').screenshot());
        // a click in the joint slice sets θd = (θ1, θ2, θ3 of the robot)
        // (a reachable point: just beside ROBOT, at (θ1, θ2) + kClickOffset)
        const [x0, y0, x1, y1] = s.panels.joint;
        const jv = s.rrr.views.joint;
        const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));
        const w = [wrap(s.rrr.theta[0]) + kClickOffset, wrap(s.rrr.theta[1]) - kClickOffset];
        const at = [0.5 * (x0 + x1) + (w[0] - jv.center[0]) * jv.ppu, 0.5 * (y0 + y1) - (w[1] - jv.center[1]) * jv.ppu];
        if (v.touch) {
          await page.touchscreen.tap(at[0] / v.dpr, at[1] / v.dpr);
          await waitFrames(page, 3);
        } else {
          await click(page, at);
        }
        s = await state(page);
        assert.match(s.message, /^setpoint \(/);
        assert.equal(s.rrr.run.setpoint[2], s.rrr.theta[2], 'θ3d is the robot\'s θ3');
        assert.deepEqual(allFinite(s), []);
        layoutClean(s, 'Control after the click');
      }
      assert.deepEqual(log.errors, []);
      await context.close();
    });
