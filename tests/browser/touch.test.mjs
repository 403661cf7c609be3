// Touch as a first-class input (issue 12, part 2) on a phone, 390x844 touch DPR 3, in English
// and Spanish: a one-finger swipe up on the control panel scrolls it (the widgets' rects move
// up; a swipe that starts on a button does not press it); a tap-and-hold on the menu button shows
// its tooltip and does not press it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, state, waitFrames, centreOf, touchSession } from './harness.mjs';

const kPhone = { width: 390, height: 844, dpr: 3, touch: true };
const kSwipeCss = 150;           // CSS px the finger travels up
const kMinScrollCss = 60;        // CSS px the panel must follow (it stops at its end)
const kSwipeSteps = 5;           // touch moves of the flick
const kHoldMs = 700;             // > the app's 500 ms tap-and-hold
const kHoldFrames = 12;          // > its 10 frames (kHoldMinFrames)

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

const css = (px) => px / kPhone.dpr;

for (const lang of ['en', 'es'])
  test(`phone ${lang}: a swipe scrolls the control panel, a tap-and-hold shows a tooltip`, async () => {
    const { context, page, log } = await openApp(browser, server.url, { ...kPhone, query: `?lang=${lang}` });
    const cdp = await touchSession(page);
    let s = await state(page);
    assert.equal(s.ui.touch, true, 'the app knows the screen is a touch screen');
    // A swipe up that starts on the "inverse" button scrolls the tab and presses nothing.
    const before = s.widgets['field.theta1'];
    const from = centreOf(s.widgets['mode.inverse']);
    // A quick flick: the finger moves at once (a slow page must not take it for a hold, which
    // is 0.5 s of real time without moving); the app's queue gives ImGui the press, then the move.
    const a = [css(from[0]), css(from[1])];
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: a[0], y: a[1] }] });
    for (let i = 1; i <= kSwipeSteps; i++)
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: a[0], y: a[1] - kSwipeCss * i / kSwipeSteps }] });
    await waitFrames(page, 4);
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await waitFrames(page, 3);
    s = await state(page);
    assert.equal(s.mode, 'forward', 'the swipe did not press the button it started on');
    const moved = css(before[1] - s.widgets['field.theta1'][1]);
    assert.ok(moved >= kMinScrollCss, `the panel scrolled up ${moved.toFixed(1)} CSS px`);

    // Tap-and-hold on the header's menu button: its tooltip while the finger stays, and the
    // release presses nothing.
    const at = centreOf(s.widgets['menu.open'] || assert.fail('no menu button'));
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: css(at[0]), y: css(at[1]) }] });
    await waitFrames(page, 2);
    await page.waitForTimeout(kHoldMs);
    await waitFrames(page, kHoldFrames);
    assert.equal((await state(page)).ui.tooltip, true, 'the held finger shows the tooltip');
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await waitFrames(page, 4);
    s = await state(page);
    assert.equal(s.ui.menu_open, false, 'a tap-and-hold does not press the button');
    assert.equal(s.ui.tooltip, false, 'the tooltip goes with the finger');
    assert.deepEqual(log.errors, []);
    await context.close();
  });
