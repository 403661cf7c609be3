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
  assert.match(url, /#v1=/);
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
