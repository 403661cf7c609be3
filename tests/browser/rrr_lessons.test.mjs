// The 3-RRR's lessons in the browser (issue 16, parts 3 and 5), as a student takes them: from the
// five-bar (the lab starts there), open the Lessons tab, pick each of the four 3-RRR lessons,
// choose 20× and "Play to the end": the lesson switches the lab to the 3-RRR, runs, and its live
// check (fivebar_state_json().lesson) turns true and is said in the live region; the plots show
// the 3-RRR's three joints and its wrench (2 × 4 boxes, the newest θ of the plots is the pose's),
// with no clipped text and no covered marker. Then in Spanish on a phone (390×844, DPR 3,
// touch): the Lessons tab and the plots of a 3-RRR lesson have no clipped text, and its check
// is announced in Spanish: on the phone the lesson list is a short scrolled box, so the student
// swipes it up until the 3-RRR lessons show, then taps one. Screenshots go to artifacts/.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, state, waitFrames, saveArtifact, clickWidget, centreOf, allFinite,
         touchSession } from './harness.mjs';

const kLessons = ['rrr-a-serial-force', 'rrr-b-parallel-held', 'rrr-c-parallel-unbalanced', 'rrr-d-units'];
const kSpeed20 = 6;            // index of 20× in the lesson speed list (panel_record.cpp)
const kPlayTimeoutMs = 25000;  // a 60 s lesson at 20× takes 3 s of wall time (plus slow frames)
const kThetaTol = 1e-12;       // rad: the plots' newest θ is the run's own

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

// Every announcement of the live region, kept in the page (the region holds only the last).
async function recordAnnouncements(page) {
  await page.evaluate(() => {
    window.__said = [];
    const say = window.fivebarAnnounce;
    window.fivebarAnnounce = (text) => { window.__said.push(text); if (say) say(text); };
  });
}

async function tap(page, name, touch) {
  if (!touch) return clickWidget(page, name);
  const s = await state(page);
  if (!s.widgets[name]) throw new Error(`widget ${name} is not on screen (have: ${Object.keys(s.widgets).join(', ')})`);
  const [x, y] = centreOf(s.widgets[name]);
  const dpr = await page.evaluate(() => window.devicePixelRatio);
  await page.touchscreen.tap(x / dpr, y / dpr);
  await waitFrames(page, 3);
}

// Scrolls the control panel back to its top (the wheel over its lower right corner: the panel
// is on the right in landscape, at the bottom in portrait), where its tab bar is.
async function scrollControlTop(page) {
  const s = await state(page);
  const dpr = await page.evaluate(() => window.devicePixelRatio);
  const x = (s.display[0] - 20) / dpr, y = (s.widgets['status.classification'][1] - 20) / dpr;
  await page.mouse.move(x, y);
  await waitFrames(page, 2);
  for (let i = 0; i < 4; i++) { await page.mouse.wheel(0, -2000); await waitFrames(page, 2); }
}

// One-finger swipes up on the lesson list (just above the status line, where the list is)
// until the entry is inside the list's visible box, between the tab bar and the status line.
const kSwipeDevicePx = 250;     // device px the finger travels per swipe
const kListMarginPx = 60;       // the entry must clear the box's edges by this much
const kMaxSwipes = 12;
async function swipeListTo(page, name) {
  const cdp = await touchSession(page);
  const dpr = await page.evaluate(() => window.devicePixelRatio);
  for (let k = 0; ; k++) {
    const s = await state(page);
    const r = s.widgets[name], top = s.widgets['tab.Lessons'][3], bottom = s.widgets['status.classification'][1];
    if (r[1] > top + kListMarginPx && r[3] < bottom - kListMarginPx) return k;
    assert.ok(k < kMaxSwipes, `${name} at ${r} still outside the list (${top}..${bottom}) after ${k} swipes`);
    const x = 0.5 * s.display[0] / dpr, y0 = (bottom - kListMarginPx) / dpr;
    const dy = (r[1] > top ? -kSwipeDevicePx : kSwipeDevicePx) / dpr;
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x, y: y0 }] });
    for (let i = 1; i <= 5; i++)
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x, y: y0 + dy * i / 5 }] });
    await waitFrames(page, 4);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await waitFrames(page, 3);
  }
}

// Picks the lesson, 20×, Play to the end; waits for the end of the playback.
async function playLesson(page, id, touch = false) {
  await scrollControlTop(page);
  await tap(page, 'tab.Lessons', touch);  // a control lesson's file opens the Control tab
  await scrollControlTop(page);
  if (touch) await swipeListTo(page, `lesson.${id}`);
  await tap(page, `lesson.${id}`, touch);
  await waitFrames(page, 3);  // the list scrolls the chosen lesson's buttons into view
  const s0 = await state(page);
  const bottom = s0.widgets['status.classification'][1];
  for (const w of ['lesson.play', 'lesson.record_speed'])
    assert.ok(s0.widgets[w] && s0.widgets[w][3] <= bottom, `${w} on screen: ${s0.widgets[w]} (status line at ${bottom})`);
  await tap(page, 'lesson.record_speed', touch);
  await tap(page, `lesson.record_speed.${kSpeed20}`, touch);
  await tap(page, 'lesson.play', touch);
  let s = await state(page);
  // playing, or already at its end (the units lesson lasts 1 s: 0.05 s of wall time at 20×)
  assert.ok(s.recording.playing === id || (s.recording.playing === '' && s.lesson?.id === id), `playing ${id}`);
  assert.equal(s.robot, '3-RRR', 'the lesson switched the lab to the 3-RRR');
  assert.equal(s.simulation.speed, 20);
  await page.waitForFunction(() => JSON.parse(Module.ccall('fivebar_state_json', 'string', [], [])).recording.playing === '',
                             null, { timeout: kPlayTimeoutMs });
  await waitFrames(page, 3);
  return state(page);
}

test('3-RRR lessons at 1280x800: each played at 20× turns its check true, said aloud, plots of three joints', async () => {
  const { context, page, log } = await openApp(browser, server.url, { width: 1280, height: 800 });
  await recordAnnouncements(page);
  assert.equal((await state(page)).robot, 'five-bar');
  await clickWidget(page, 'tab.Lessons');
  const measured = {};
  for (const id of kLessons) {
    const s = await playLesson(page, id);
    assert.equal(s.lesson.id, id);
    assert.equal(s.lesson.attached, true);
    assert.equal(s.lesson.holds, true, `${id}: ${s.lesson.check}`);
    assert.ok(s.lesson.check.endsWith(' ✓'), s.lesson.check);
    measured[id] = { t: s.simulation.time, check: s.lesson.check };
    // said in the live region when it turned true
    const said = await page.evaluate(() => window.__said.slice());
    assert.ok(said.some((x) => x.includes(' ✓')), `${id}: announced ${JSON.stringify(said)}`);
    await page.evaluate(() => { window.__said = []; });
    // the plots of the 3-RRR: shown, 2 × 4 boxes, the newest θ is the run's
    if (id !== 'rrr-d-units') {  // the units lesson is kinematic: its file hides the plots
      const [x0, y0, x1, y1] = s.panels.plots;
      assert.ok(x1 - x0 > 300 && y1 - y0 > 100, `plots panel ${s.panels.plots}`);
      assert.ok(s.widgets['plots.pause'], 'the plots window is drawn');
      assert.equal(s.plots.robot, '3-RRR');
      assert.equal(s.plots.boxes, 8);
      assert.equal(s.plots.columns, 4);
      assert.ok(s.plots.samples > 100, `${s.plots.samples} samples`);
      assert.ok(s.plots.events.some((e) => e.kind === 'force'), JSON.stringify(s.plots.events));
      for (let j = 0; j < 3; j++)
        assert.ok(Math.abs(s.plots.last[`θ${j + 1}`] - s.rrr.theta[j]) <= kThetaTol,
                  `θ${j + 1}: plots ${s.plots.last[`θ${j + 1}`]} vs run ${s.rrr.theta[j]}`);
      await saveArtifact(`rrr-lesson-${id}-1280x800.png`, await page.locator('#canvas').screenshot());
    }
    assert.equal(s.ui.clipped_texts, 0, `${id}: clipped in ${JSON.stringify(s.ui.clipped_in)}`);
    assert.equal(s.ui.covered_markers, 0);
    assert.deepEqual(allFinite(s), [], `${id}: every number finite`);
  }
  console.log('3-RRR lessons, live checks at the end of each:', JSON.stringify(measured, null, 1));
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('3-RRR lesson on a phone in Spanish: swiped to in the list, tapped, played at 20×, its check said in Spanish', async () => {
  const { context, page, log } = await openApp(browser, server.url,
                                               { width: 390, height: 844, dpr: 3, touch: true, query: '?lang=es' });
  await recordAnnouncements(page);
  const id = 'rrr-b-parallel-held';
  const s = await playLesson(page, id, true);
  assert.equal(s.lang, 'es');
  assert.equal(s.lesson.id, id);
  assert.equal(s.lesson.holds, true, s.lesson.check);
  assert.ok(s.lesson.check.endsWith(' ✓'), s.lesson.check);
  // shown and said in Spanish: the JSON's "check" is the English original, "check_shown" the
  // panel's text; the live region said the check when it turned true (earlier, other numbers)
  assert.notEqual(s.lesson.check_shown, s.lesson.check, 'the check is translated');
  const head = (x) => x.slice(0, x.indexOf(':'));
  const said = await page.evaluate(() => window.__said.slice());
  assert.ok(said.some((x) => x.endsWith(' ✓') && head(x) === head(s.lesson.check_shown)),
            `announced ${JSON.stringify(said)}, shown ${s.lesson.check_shown}`);
  assert.equal(s.plots.robot, '3-RRR');
  assert.equal(s.ui.clipped_texts, 0, `clipped in ${JSON.stringify(s.ui.clipped_in)}`);
  assert.equal(s.ui.covered_markers, 0);
  assert.deepEqual(allFinite(s), []);
  console.log(`phone es: ${id} check "${s.lesson.check_shown}", said ${JSON.stringify(said)}`);
  await saveArtifact(`rrr-lesson-${id}-phone-es.png`, await page.locator('#canvas').screenshot());
  assert.deepEqual(log.errors, []);
  await context.close();
});
