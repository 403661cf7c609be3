// A quick tap or click whose press and release fall in the same frame is never lost
// (issue 12, part 2). Each click is dispatched in one synchronous page.evaluate — the pointer
// move, pointerdown/mousedown and pointerup/mouseup with no frame between them, as a browser
// delivers them at ~15 fps — on a tab of the control panel, six tabs in a row; each must switch
// the tab (state JSON "tab"). With a mouse at 1280x800 and with one finger at 390x844 DPR 3.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, state, waitFrames, centreOf } from './harness.mjs';

const kTabs = ['Design', 'Dynamics', 'Control', 'Jacobian', 'Lessons', 'Kinematics'];
const kFramesAfterClick = 4;  // frames the queue needs: move, press, release, then the drawn tab

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

// One click (mouse) or tap (touch) with no frame between its events, at canvas px `at`.
async function instantClick(page, at, touch) {
  await page.evaluate(({ at, touch }) => {
    const c = document.getElementById('canvas');
    const r = c.getBoundingClientRect();
    const x = r.left + at[0] / window.devicePixelRatio, y = r.top + at[1] / window.devicePixelRatio;
    const common = { clientX: x, clientY: y, bubbles: true, cancelable: true, view: window };
    if (touch) {
      const t = new Touch({ identifier: 7, target: c, clientX: x, clientY: y, pageX: x, pageY: y });
      c.dispatchEvent(new PointerEvent('pointerdown', { ...common, pointerType: 'touch', isPrimary: true }));
      c.dispatchEvent(new TouchEvent('touchstart', { ...common, touches: [t], targetTouches: [t], changedTouches: [t] }));
      c.dispatchEvent(new PointerEvent('pointerup', { ...common, pointerType: 'touch', isPrimary: true }));
      c.dispatchEvent(new TouchEvent('touchend', { ...common, touches: [], targetTouches: [], changedTouches: [t] }));
    } else {
      c.dispatchEvent(new MouseEvent('mousemove', common));
      c.dispatchEvent(new PointerEvent('pointerdown', { ...common, button: 0, buttons: 1, pointerType: 'mouse' }));
      c.dispatchEvent(new MouseEvent('mousedown', { ...common, button: 0, buttons: 1 }));
      c.dispatchEvent(new PointerEvent('pointerup', { ...common, button: 0, buttons: 0, pointerType: 'mouse' }));
      c.dispatchEvent(new MouseEvent('mouseup', { ...common, button: 0, buttons: 0 }));
    }
  }, { at, touch });
}

for (const v of [{ name: 'mouse 1280x800', width: 1280, height: 800, dpr: 1, touch: false },
                 { name: 'touch 390x844 DPR 3', width: 390, height: 844, dpr: 3, touch: true }])
  test(`${v.name}: six tab clicks with press and release in one frame all switch the tab`, async () => {
    const { context, page, log } = await openApp(browser, server.url, v);
    const registered = [];
    for (const tab of kTabs) {
      const s = await state(page);
      const r = s.widgets[`tab.${tab}`];
      assert.ok(r, `tab.${tab} is on screen`);
      await instantClick(page, centreOf(r), v.touch);
      await waitFrames(page, kFramesAfterClick);
      if ((await state(page)).tab === tab) registered.push(tab);
    }
    console.log(`${v.name}: ${registered.length} of ${kTabs.length} instant clicks registered`);
    assert.deepEqual(registered, kTabs, `registered: ${registered.join(', ')}`);
    assert.deepEqual(log.errors, []);
    await context.close();
  });
