// ?fuzz: the app drives itself with random pointers, wheel, keys and two-finger gestures
// every frame while the test resizes the window at random. For the whole run: no console
// error, and the exported state is always valid JSON holding only finite numbers.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, waitFrames, offOrigin, allFinite, saveArtifact } from './harness.mjs';

const kFuzzSeconds = Number(process.env.FIVEBAR_UI_FUZZ_SECONDS || 60);

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

test(`UI fuzz for ${kFuzzSeconds} s with random resizes: no error, state always finite JSON`, { timeout: (kFuzzSeconds + 90) * 1000 }, async () => {
  const { context, page, log } = await openApp(browser, server.url, { query: '?fuzz=7' });
  let seed = 12345;
  const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  const t0 = Date.now();
  let checks = 0, framesStart = null, frames = 0;
  while (Date.now() - t0 < kFuzzSeconds * 1000) {
    if (rnd() < 0.25) await page.setViewportSize({ width: 320 + Math.floor(rnd() * 1400), height: 240 + Math.floor(rnd() * 900) });
    await page.waitForTimeout(700);
    const text = await page.evaluate(() => Module.ccall('fivebar_state_json', 'string', [], []));
    const s = JSON.parse(text);  // throws (fails the test) on invalid JSON
    assert.deepEqual(allFinite(s), [], `non-finite numbers in the state: ${text.slice(0, 300)}`);
    framesStart ??= s.frames;
    frames = s.frames - framesStart;
    checks++;
  }
  await waitFrames(page, 2);
  await saveArtifact('fuzz-end.png', await page.locator('#canvas').screenshot());
  console.log(`# UI fuzz: ${frames} frames, ${checks} state checks`);
  assert.ok(frames > 100, `the app kept drawing (${frames} frames)`);
  assert.deepEqual(log.errors, []);
  assert.deepEqual(offOrigin(log.requests), []);
  await context.close();
});
