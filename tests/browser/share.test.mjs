// Sharing the lab: a permalink restores the state exactly, a malformed or hostile fragment
// gives a clear message and the defaults, Save downloads the scenario the command line runs,
// a lesson starts in one click and its live check turns true.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, state, waitFrames, clickWidget, typeKey, drag, worldToScreen,
         allFinite } from './harness.mjs';

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

// What a link must restore.
function essentials(s) {
  return { design: s.design, mode: s.mode, tab: s.tab, theta: s.configuration.theta, P: s.configuration.P,
           assembly: s.configuration.assembly, setpoint: s.setpoint, force: s.force, views: s.views,
           degrees: s.degrees, theme: s.theme };
}

test('Link puts the whole state in the URL fragment and opening it restores it exactly', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  await clickWidget(page, 'mode.inverse');
  let s = await state(page);
  await drag(page, worldToScreen(s, 'mechanism', s.configuration.P),
             worldToScreen(s, 'mechanism', [s.configuration.P[0] - 0.03, s.configuration.P[1] - 0.04]));
  await typeKey(page, '4');
  await clickWidget(page, 'force.along_Ef');
  await clickWidget(page, 'file.link');
  s = await state(page);
  const url = await page.evaluate(() => location.href);
  assert.match(url, /#v2=/);
  const want = essentials(s);
  const other = await openApp(browser, url.replace(server.url, server.url));
  const got = essentials(await state(other.page));
  assert.deepEqual(got, want);
  assert.deepEqual(other.log.errors, []);
  assert.deepEqual(log.errors, []);
  await other.context.close();
  await context.close();
});

test('a malformed or hostile fragment gives a clear message and the defaults', async () => {
  const hostile = ['#v1=%%%', '#v1=' + 'A'.repeat(70000), '#v1=eyJkZXNpZ24iOnsibDEiOi0xfX0', '#v9=abc',
                   '#v1=PHNjcmlwdD5hbGVydCgxKTwvc2NyaXB0Pg', '#<img src=x onerror=alert(1)>'];
  for (const h of hostile) {
    const { context, page, log } = await openApp(browser, server.url + h);
    const s = await state(page);
    assert.equal(s.design.l5, 0.48, `defaults kept for ${h.slice(0, 30)}`);
    assert.match(s.message, /link not opened/, `message for ${h.slice(0, 30)}: ${s.message}`);
    assert.equal(s.message_severity, 'error');
    assert.deepEqual(allFinite(s), []);
    assert.deepEqual(log.errors, []);
    await context.close();
  }
});

test('Save downloads a scenario file that the lab loads back to the same state', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  await typeKey(page, '4');
  await clickWidget(page, 'force.along_Ef');
  const s0 = await state(page);
  const [download] = await Promise.all([page.waitForEvent('download'), clickWidget(page, 'file.save')]);
  assert.match(download.suggestedFilename(), /\.json$/);
  const text = await (await download.createReadStream()).toArray().then((b) => Buffer.concat(b).toString('utf8'));
  const scenario = JSON.parse(text);
  assert.deepEqual(scenario.design, s0.design);
  assert.deepEqual(scenario.events[0].force, s0.force);
  const [csv] = await Promise.all([page.waitForEvent('download'), clickWidget(page, 'file.csv')]);
  const csvText = await (await csv.createReadStream()).toArray().then((b) => Buffer.concat(b).toString('utf8'));
  assert.equal(csvText.split('\n')[0],
               't,theta1,theta2,theta1_d,theta2_d,omega1,omega2,x,y,tau1,tau2,fx,fy,detA,detB,energy,constraint_error,control_limited');
  const [png] = await Promise.all([page.waitForEvent('download'), clickWidget(page, 'file.png')]);
  assert.match(png.suggestedFilename(), /\.png$/);
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('a lesson starts in one click and its live check turns true (Fig. 6: τ → 0)', { timeout: 120000 }, async () => {
  const { context, page, log } = await openApp(browser, server.url);
  await typeKey(page, '6');
  assert.equal((await state(page)).tab, 'Lessons');
  await clickWidget(page, 'lesson.fig6-serial-force');
  await clickWidget(page, 'lesson.start');
  let s = await state(page);
  assert.equal(s.lesson.id, 'fig6-serial-force');
  assert.equal(s.simulation.running, true);
  await page.waitForFunction(() => {
    const j = JSON.parse(Module.ccall('fivebar_state_json', 'string', [], []));
    return j.lesson && j.lesson.holds && j.time > 70;
  }, null, { timeout: 100000 });
  s = await state(page);
  assert.match(s.lesson.check, /τ/);
  assert.ok(Math.hypot(...s.torque) < 1e-4, `|τ| = ${Math.hypot(...s.torque)}`);
  assert.deepEqual(log.errors, []);
  await context.close();
});

// The fragment's scenario, decoded as the lab does (base64url of compact JSON).
function decodeFragment(url) {
  const body = url.slice(url.indexOf('#') + 1).replace(/^v[12]=/, '');
  return JSON.parse(Buffer.from(body, 'base64url').toString('utf8'));
}

async function pressChord(page, chord) {  // down, a frame, up: ImGui 1.86 has no input queue
  const keys = chord.split('+');
  for (const k of keys) await page.keyboard.down(k);
  await waitFrames(page, 2);
  for (const k of keys.reverse()) await page.keyboard.up(k);
  await waitFrames(page, 2);
}

test('a link made at t ≈ 30 s of Fig. 6 continues in a new page: the force fires at 60 s and τ → 0; M, Ctrl+Z, Ctrl+Shift+Z',
     { timeout: 200000 }, async () => {
  const { context, page, log } = await openApp(browser, server.url);
  await typeKey(page, '6');
  await clickWidget(page, 'lesson.fig6-serial-force');
  await clickWidget(page, 'lesson.start');
  await page.waitForFunction(() => JSON.parse(Module.ccall('fivebar_state_json', 'string', [], [])).time > 30,
                             null, { timeout: 60000 });
  await typeKey(page, ' ');  // pause at t ≈ 30 s (at 10× a slow machine would run past 60 s while clicking)
  assert.equal((await state(page)).simulation.running, false);
  await clickWidget(page, 'file.link');
  const url = await page.evaluate(() => location.href);
  assert.match(url, /#v2=/);
  const linked = decodeFragment(url);
  assert.equal(linked.version, 2);
  assert.ok(linked.run.t >= 30 && linked.run.t < 60, `run.t = ${linked.run.t}`);
  assert.equal(linked.run.next_event, 1, 'the force at 60 s is still pending');
  assert.deepEqual(linked.events[1].force.length, 2);
  assert.equal(linked.lab.lesson, 'fig6-serial-force');
  await context.close();

  const other = await openApp(browser, url);
  let s = await state(other.page);
  assert.equal(s.lesson.id, 'fig6-serial-force');
  assert.equal(s.lesson.attached, true);
  assert.equal(s.time, linked.run.t, 'the same t');
  assert.deepEqual(s.setpoint, linked.run.setpoint);
  assert.deepEqual(s.force, [0, 0], 'the force is still to come');
  assert.equal(s.link, url.slice(url.indexOf('#')), 'the link of the opened page is the one it was opened with');
  await typeKey(other.page, ' ');  // go on
  await other.page.waitForFunction(() => {
    const j = JSON.parse(Module.ccall('fivebar_state_json', 'string', [], []));
    return j.time > 75 && j.lesson && j.lesson.holds;
  }, null, { timeout: 120000 });
  s = await state(other.page);
  assert.deepEqual(s.force, linked.events[1].force);
  assert.ok(Math.hypot(...s.torque) < 1e-4, `|τ| = ${Math.hypot(...s.torque)}`);

  // Undo and redo from the keyboard: M, then Ctrl+Z restores the mode, Ctrl+Shift+Z redoes it.
  const mode0 = s.mode;
  await typeKey(other.page, 'm');
  s = await state(other.page);
  assert.notEqual(s.mode, mode0);
  assert.ok(s.undo.undo >= 1);
  await pressChord(other.page, 'Control+z');
  s = await state(other.page);
  assert.equal(s.mode, mode0);
  assert.ok(s.undo.redo >= 1);
  await pressChord(other.page, 'Control+Shift+Z');
  assert.notEqual((await state(other.page)).mode, mode0);
  assert.deepEqual(other.log.errors, []);
  assert.deepEqual(log.errors, []);
  await other.context.close();
});

test('a version-1 link (#v1=) still opens', async () => {
  const v1 = { version: 1, design: { l1: 0.2, l2: 0.2, l3: 0.2, l4: 0.21, l5: 0.48 },
               initial: { theta: [1.2, 2.0], assembly: '+' }, lab: { mode: 'inverse' } };
  const frag = '#v1=' + Buffer.from(JSON.stringify(v1)).toString('base64url');
  const { context, page, log } = await openApp(browser, server.url + frag);
  const s = await state(page);
  assert.equal(s.design.l4, 0.21);
  assert.equal(s.mode, 'inverse');
  assert.deepEqual(log.errors, []);
  await context.close();
});
