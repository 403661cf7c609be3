// Issue 12: every screen a class has, in both languages. At the phone (390×844, touch, DPR 3),
// the tablet (820×1180, touch, DPR 2), 1280×800 and 1920×1080, and at the ends of the range the
// layout is built for (360×640, touch, DPR 3; a 2560×1440 projector), in English and Spanish, every
// tab of both robots is visited by a click on it: the app's own counts of texts cut off by their box and of
// legends over a marker and of labels over a label are 0 (state JSON "ui"). The language comes from ?lang=, from
// navigator.language, and from a link's lab setting. Screenshots land in artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, state, stateAfterFrames, waitFrames, saveArtifact, clickWidget } from './harness.mjs';

const kViewports = [
  { name: 'phone', width: 390, height: 844, dpr: 3, touch: true },
  { name: 'tablet', width: 820, height: 1180, dpr: 2, touch: true },
  { name: 'laptop', width: 1280, height: 800, dpr: 1, touch: false },
  { name: 'desktop', width: 1920, height: 1080, dpr: 1, touch: false },
  { name: 'small phone', width: 360, height: 640, dpr: 3, touch: true },
  { name: 'projector', width: 2560, height: 1440, dpr: 1, touch: false },
];
const kTabs = ['Kinematics', 'Design', 'Dynamics', 'Control', 'Jacobian', 'Lessons'];

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

for (const v of kViewports)
  for (const lang of ['en', 'es'])
    test(`${v.name} ${v.width}×${v.height} DPR ${v.dpr}, ${lang}: every tab — no text cut off, no legend over a marker`,
         async () => {
      const { context, page, log } = await openApp(browser, server.url, { ...v, query: `?lang=${lang}` });
      let s = await state(page);
      assert.equal(s.lang, lang);
      assert.equal(await page.evaluate(() => document.documentElement.lang), lang);
      const counts = [];
      for (const tab of kTabs) {
        await clickWidget(page, `tab.${tab}`);
        s = await stateAfterFrames(page, 3);
        assert.equal(s.tab, tab, `the click on tab.${tab} switched the tab`);
        counts.push(`${tab}: ${s.ui.clipped_texts}/${s.ui.covered_markers}/${s.ui.overlapping_labels}`);
        assert.equal(s.ui.clipped_texts, 0, `${tab}: texts cut off in ${JSON.stringify(s.ui.clipped_in)}`);
        assert.equal(s.ui.covered_markers, 0, `${tab}: legend over a marker`);
        assert.equal(s.ui.overlapping_labels, 0, `${tab}: a label over a label in ${s.ui.overlapping_in}`);
        if ((v.name === 'phone' || v.name === 'laptop') && (tab === 'Kinematics' || tab === 'Lessons'))
          await saveArtifact(`screens-${v.name}-${lang}-${tab}.png`, await page.locator('#canvas').screenshot());
      }
      // The 3-RRR's tabs and planes too (its own legends, numbers on the planes, 6 and 8 solutions);
      // its record / export row is the same as the five-bar's. The kinematics mode changes the
      // Kinematics tab and the planes only: the other tabs are visited once (in forward mode).
      await clickWidget(page, 'robot.rrr');
      assert.equal((await stateAfterFrames(page, 3)).robot, '3-RRR');
      for (const mode of ['forward', 'inverse'])
        for (const tab of mode === 'forward' ? kTabs : ['Kinematics']) {
          await clickWidget(page, `tab.${tab}`);
          if (tab === 'Kinematics') await clickWidget(page, `mode.${mode}`);
          s = await stateAfterFrames(page, 3);
          assert.equal(s.tab, tab, `3-RRR: the click on tab.${tab} switched the tab`);
          counts.push(`3-RRR ${mode} ${tab}: ${s.ui.clipped_texts}/${s.ui.covered_markers}/${s.ui.overlapping_labels}`);
          assert.equal(s.ui.clipped_texts, 0, `3-RRR ${mode} ${tab}: texts cut off in ${JSON.stringify(s.ui.clipped_in)}`);
          assert.equal(s.ui.covered_markers, 0, `3-RRR ${mode} ${tab}: legend over a marker`);
          assert.equal(s.ui.overlapping_labels, 0, `3-RRR ${mode} ${tab}: a label over a label in ${s.ui.overlapping_in}`);
          if ((v.name === 'phone' || v.name === 'laptop') && mode === 'forward' && (tab === 'Kinematics' || tab === 'Jacobian'))
            await saveArtifact(`screens-${v.name}-${lang}-rrr-${tab}.png`, await page.locator('#canvas').screenshot());
        }
      console.log(`${v.name} ${lang} clipped/covered/overlapping labels: ${counts.join(', ')}`);
      assert.deepEqual(log.errors, []);
      await context.close();
    });

test('the language follows navigator.language (es-ES) and a link keeps it', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, locale: 'es-ES' });
  await context.addInitScript(() => { try { localStorage.setItem('fivebar.welcome', 'dismissed'); } catch (e) {} });
  const page = await context.newPage();
  await page.goto(server.url);
  await waitFrames(page, 3);
  let s = await state(page);
  assert.equal(s.lang, 'es');
  const scenario = JSON.parse(await page.evaluate(() => Module.ccall('fivebar_scenario_json', 'string', [], [])));
  assert.equal(scenario.lab.lang, 'es', 'saved files keep the language');
  await context.close();

  // An English browser opening that link gets the lab in Spanish; ?lang=en beats the link.
  const { context: c2, page: p2 } = await openApp(browser, server.url);
  assert.equal((await state(p2)).lang, 'en');
  const link = s.link;
  await p2.evaluate((l) => Module.ccall('fivebar_open_link', 'number', ['string'], [l]), link);
  await waitFrames(p2, 2);
  assert.equal((await state(p2)).lang, 'es');
  await c2.close();
  const { context: c3, page: p3 } = await openApp(browser, server.url, { query: `?lang=en${link}` });
  assert.equal((await state(p3)).lang, 'en');
  await c3.close();
});

// The on-screen keyboard: a tap on a number field focuses the DOM text proxy (decimal keypad),
// typed digits go into the field and Enter commits them; Escape cancels.
for (const v of [kViewports[0], kViewports[2]])
  test(`${v.name}: a ${v.touch ? 'tap' : 'click'} on θ1 focuses #fivebar-text-proxy — typed digits change θ1`, async () => {
    const { context, page, log } = await openApp(browser, server.url, { ...v, query: '?lang=es' });
    let s = await state(page);
    const r = s.widgets['field.theta1'];
    assert.ok(r, 'the θ1 field is on screen');
    const at = [0.5 * (r[0] + r[2]) / v.dpr, 0.5 * (r[1] + r[3]) / v.dpr];
    if (v.touch) await page.touchscreen.tap(at[0], at[1]);
    else await page.mouse.click(at[0], at[1]);
    await waitFrames(page, 4);
    const focus = await page.evaluate(() => ({ id: document.activeElement && document.activeElement.id,
                                               mode: document.activeElement && document.activeElement.inputMode }));
    assert.deepEqual(focus, { id: 'fivebar-text-proxy', mode: 'decimal' });
    s = await state(page);
    assert.equal(s.ui.text_input, true);
    assert.equal(s.ui.nav_focus, 'field.theta1');
    await page.keyboard.type('1.25');
    await waitFrames(page, 2);
    await page.keyboard.press('Enter');
    await waitFrames(page, 4);
    s = await state(page);
    assert.ok(Math.abs(s.configuration.theta[0] - 1.25) < 1e-12, `θ1 = ${s.configuration.theta[0]}`);
    assert.equal(s.ui.text_input, false);
    assert.notEqual(await page.evaluate(() => document.activeElement && document.activeElement.id), 'fivebar-text-proxy');
    // Escape cancels: the value stays.
    if (v.touch) await page.touchscreen.tap(at[0], at[1]);
    else await page.mouse.click(at[0], at[1]);
    await waitFrames(page, 4);
    await page.keyboard.type('2.5');
    await waitFrames(page, 2);
    await page.keyboard.press('Escape');
    await waitFrames(page, 4);
    s = await state(page);
    assert.ok(Math.abs(s.configuration.theta[0] - 1.25) < 1e-12, `after Escape θ1 = ${s.configuration.theta[0]}`);
    assert.deepEqual(log.errors, []);
    await context.close();
  });

// Screen readers: the live region says the parallel singularity when the Fig. 3 lesson opens,
// and the canvas is described by a text of the state.
test('the live region announces the parallel singularity of the Fig. 3 lesson — in Spanish too', async () => {
  for (const [lang, words] of [['en', 'parallel singularity'], ['es', 'singularidad paralela']]) {
    const { context, page, log } = await openApp(browser, server.url, { query: `?lang=${lang}` });
    await clickWidget(page, 'tab.Lessons');
    await clickWidget(page, 'lesson.fig3-parallel-inverse');
    await clickWidget(page, 'lesson.start');
    await waitFrames(page, 4);
    const live = await page.evaluate(() => {
      const el = document.getElementById('fivebar-live');
      return el && { role: el.getAttribute('role'), live: el.getAttribute('aria-live'), text: el.textContent };
    });
    assert.ok(live, 'the live region exists');
    assert.equal(live.role, 'status');
    assert.equal(live.live, 'polite');
    assert.ok(live.text.includes(words), `live region: "${live.text}"`);
    const described = await page.evaluate(() => document.getElementById('fivebar-description')?.textContent || '');
    assert.ok(/θ1 = .*det A = .*τ1 = /.test(described), `description: "${described}"`);
    assert.ok(await page.evaluate(() => document.getElementById('canvas').getAttribute('aria-label')));
    assert.deepEqual(log.errors, []);
    await context.close();
  }
});
