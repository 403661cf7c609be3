// The page loads, renders the ImGui UI into a WebGL2 canvas, follows resizes, renders at
// devicePixelRatio 2, logs no console error and requests nothing outside 127.0.0.1.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, state, waitFrames, offOrigin, saveArtifact, decodePng,
         nonBackgroundFraction } from './harness.mjs';

const kMinDrawnFraction = 0.05;  // of canvas pixels that must differ from the background

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

test('the UI renders into a WebGL2 canvas with no console error and no off-origin request', async () => {
  const { context, page, log } = await openApp(browser, server.url);
  console.log(`# first frame after ${log.firstFrameMs} ms`);
  const hasGl2 = await page.evaluate(() => !!document.getElementById('canvas').getContext('webgl2'));
  assert.ok(hasGl2, 'canvas has a WebGL2 context');
  const overlayHidden = await page.evaluate(() => document.getElementById('overlay').classList.contains('hidden'));
  assert.ok(overlayHidden, 'the loading overlay is gone');
  const png = await page.locator('#canvas').screenshot();
  await saveArtifact('smoke-1280x800.png', png);
  const img = decodePng(png);
  const drawn = nonBackgroundFraction(img);
  assert.ok(drawn > kMinDrawnFraction, `drawn pixels ${(100 * drawn).toFixed(1)} %`);
  const s = await state(page);
  assert.equal(s.design.l5, 0.48);
  assert.equal(s.tab, 'Kinematics');
  assert.ok(Number.isFinite(s.configuration.P[0]));
  assert.deepEqual(log.errors, []);
  assert.deepEqual(offOrigin(log.requests), []);
  await context.close();
});

test('the canvas and the UI follow a window resize', async () => {
  const { context, page, log } = await openApp(browser, server.url, { width: 1280, height: 800 });
  assert.deepEqual((await state(page)).display, [1280, 800]);
  await page.setViewportSize({ width: 900, height: 640 });
  await waitFrames(page, 3);
  const s = await state(page);
  assert.deepEqual(s.display, [900, 640]);
  const size = await page.evaluate(() => [canvas.width, canvas.height]);
  assert.deepEqual(size, [900, 640]);
  const img = decodePng(await page.locator('#canvas').screenshot());
  assert.equal(img.width, 900);
  assert.ok(nonBackgroundFraction(img) > kMinDrawnFraction);
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('at devicePixelRatio 2 the canvas backing store is doubled and the UI scaled', async () => {
  const { context, page, log } = await openApp(browser, server.url, { width: 800, height: 600, dpr: 2 });
  const size = await page.evaluate(() => [canvas.width, canvas.height, canvas.clientWidth]);
  assert.deepEqual(size, [1600, 1200, 800]);
  const s = await state(page);
  assert.equal(s.ui_scale, 2);
  assert.deepEqual(s.display, [1600, 1200]);
  const png = await page.locator('#canvas').screenshot({ scale: 'device' });
  await saveArtifact('smoke-dpr2.png', png);
  const img = decodePng(png);
  assert.equal(img.width, 1600);
  assert.ok(nonBackgroundFraction(img) > kMinDrawnFraction);
  assert.deepEqual(log.errors, []);
  await context.close();
});
