// Keyboard access (issue 12, part 4), with the keyboard only, from page load, in English and
// Spanish at 1280x800: the first Tab focuses the canvas, Tab and the arrows move the focus
// ring (state JSON ui.nav_focus), Enter on a tab switches the tab, Space on a focused button
// presses it instead of running the simulation, and ? opens the help overlay of every key (no
// text clipped in it), Esc closes it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, state, waitFrames, clickWidget, saveArtifact } from './harness.mjs';

const kMaxTabs = 60;  // Tab presses allowed to reach a control from the top of the panel

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

// A key pressed and released at once, as a typist does: the app's input queue holds it down for
// exactly one frame (held longer on a slow frame, a key would repeat after ImGui's 0.275 s).
async function key(page, k) {
  await page.keyboard.press(k);
  await waitFrames(page, 2);  // the frame that sees the key, the frame that applies the move
}

async function focused(page) { return page.evaluate(() => document.activeElement && document.activeElement.id); }

// Tab until the focus ring is on `name` (or fail); returns the names visited.
async function tabTo(page, name) {
  const seen = [];
  for (let i = 0; i < kMaxTabs; i++) {
    await key(page, 'Tab');
    const f = (await state(page)).ui.nav_focus;
    seen.push(f);
    if (f === name) return seen;
  }
  assert.fail(`Tab never reached ${name}: ${seen.join(' → ')}`);
}

for (const lang of ['en', 'es'])
  test(`${lang}: Tab focuses the canvas, then every control; Enter switches a tab, Space presses a button, ? lists the keys`, async () => {
    const { context, page, log } = await openApp(browser, server.url, { width: 1280, height: 800, query: `?lang=${lang}` });
    let s = await state(page);
    assert.equal(s.lang, lang);
    // A page whose focus is elsewhere (the canvas takes it at load: take it away, as a click
    // outside the canvas or the browser's own toolbar does).
    await page.evaluate(() => document.activeElement && document.activeElement.blur());
    assert.notEqual(await focused(page), 'canvas', 'the canvas has no focus');
    await key(page, 'Tab');
    assert.equal(await focused(page), 'canvas', 'the first Tab focuses the canvas');
    assert.equal((await state(page)).ui.nav_focus, '', 'that Tab only focused the canvas');

    // Tab walks the control panel: options, buttons, then the tabs of the tab bar.
    const seen = await tabTo(page, 'tab.Kinematics');
    assert.ok(seen.includes('options.map') && seen.includes('options.help') && seen.includes('options.keys'),
              `checkboxes and buttons are reached: ${seen.join(' → ')}`);
    assert.equal(new Set(seen).size, seen.length, `each Tab moves to a new control: ${seen.join(' → ')}`);
    // The arrows move between the tabs; Enter selects one.
    await key(page, 'ArrowRight');
    assert.equal((await state(page)).ui.nav_focus, 'tab.Design');
    await saveArtifact(`keyboard-${lang}-focus-tab.png`, await page.screenshot());  // the focus ring, to look at
    await key(page, 'Enter');
    s = await state(page);
    assert.equal(s.tab, 'Design', 'Enter on the Design tab switches to it');
    await key(page, 'ArrowLeft');
    await key(page, 'Space');
    s = await state(page);
    assert.equal(s.tab, 'Kinematics', 'Space on the Kinematics tab switches back');

    // Into the tab's controls: Space on the "inverse" button presses it, the simulation stays.
    const running = s.simulation.running;
    await tabTo(page, 'mode.inverse');
    await saveArtifact(`keyboard-${lang}-focus-button.png`, await page.screenshot());
    await key(page, 'Space');
    s = await state(page);
    assert.equal(s.mode, 'inverse', 'Space pressed the focused button');
    assert.equal(s.simulation.running, running, 'Space on a button does not run / pause');
    // Esc takes the focus ring away: Space is run / pause again.
    await key(page, 'Escape');
    s = await state(page);
    assert.equal(s.ui.nav_focus, '');
    await key(page, 'Space');
    assert.notEqual((await state(page)).simulation.running, running, 'Space without a focus ring runs / pauses');
    await key(page, 'Space');

    // ? opens the help overlay of the keys; nothing in it is cut off; Esc closes it.
    await page.keyboard.press('?');
    await waitFrames(page, 4);
    s = await state(page);
    assert.equal(s.ui.keys_help, true, '? opens the list of keys');
    assert.ok(s.widgets['keys.window'], 'the list is on screen');
    assert.equal(s.ui.clipped_texts, 0, `no text clipped with the overlay open: ${s.ui.clipped_in}`);
    await key(page, 'Escape');
    assert.equal((await state(page)).ui.keys_help, false, 'Esc closes the list');
    // The "?" button opens it too, and Tab then walks the overlay: its Close button closes it.
    await clickWidget(page, 'options.keys');
    assert.equal((await state(page)).ui.keys_help, true, 'the ? button opens the list');
    await tabTo(page, 'keys.close');
    await key(page, 'Enter');
    assert.equal((await state(page)).ui.keys_help, false, 'Enter on Close closes the list');
    assert.deepEqual(log.errors, []);
    await context.close();
  });
