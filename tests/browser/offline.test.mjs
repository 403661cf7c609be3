// Offline and install: the service worker (web/sw.js) caches the app shell on the first visit;
// with the network off (context offline AND the server refusing connections) a reload still
// loads and renders the lab; a second build (a different BUILD in sw.js) replaces the cache:
// after the update only the new cache name is left. Served from a temporary copy of the site,
// so the test can change sw.js and take the server down without touching build/web/site.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { cp, mkdtemp, readFile, writeFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { siteDir, serveSite, launchBrowser, openApp, state, waitFrames, decodePng, nonBackgroundFraction,
         saveArtifact } from './harness.mjs';

const kMinDrawnFraction = 0.05;   // of canvas pixels that differ from the background
const kWorkerTimeoutMs = 60000;   // install = download of the whole shell (wasm included)
const kPrefix = 'fivebar-shell-';
let dir, server, url, browser, down = false, served = 0;

before(async () => {
  dir = await mkdtemp(join(tmpdir(), 'fivebar-offline-'));
  await cp(siteDir, dir, { recursive: true });
  server = await serveSite({ root: dir, isDown: () => down, onServe: () => { served++; } });
  url = server.url;
  browser = await launchBrowser();
});
after(async () => {
  const tc = Date.now();
  await browser?.close();
  console.log(`# browser closed in ${Date.now() - tc} ms`);
  await server?.close();
  if (dir) await rm(dir, { recursive: true, force: true });
});

const cacheNames = (page) => page.evaluate(() => caches.keys());
const workerBuild = (page) => page.evaluate(() => new Promise((ok) => {
  const ch = new MessageChannel();
  ch.port1.onmessage = (e) => ok(e.data);
  navigator.serviceWorker.controller.postMessage('fivebar-build', [ch.port2]);
}));

async function expectRendered(page, log, name) {
  const png = await page.locator('#canvas').screenshot();
  await saveArtifact(name, png);
  const drawn = nonBackgroundFraction(decodePng(png));
  assert.ok(drawn > kMinDrawnFraction, `drawn pixels ${(100 * drawn).toFixed(1)} %`);
  const s = await state(page);
  assert.equal(s.design.l5, 0.48);
  assert.ok(Number.isFinite(s.configuration.P[0]));
  assert.deepEqual(log.errors, []);
}

test('first visit installs the worker; offline reload loads and renders; a new build replaces the cache', async () => {
  const version = (await readFile(join(dir, 'version.txt'), 'utf8')).trim();
  assert.match(version, /^[0-9a-f]{16}$/);
  const sw = await readFile(join(dir, 'sw.js'), 'utf8');
  assert.ok(sw.includes(`const BUILD = '${version}';`), 'sw.js is stamped with the build version');
  const manifest = JSON.parse(await readFile(join(dir, 'manifest.webmanifest'), 'utf8'));
  for (const size of [192, 512]) {
    const icon = manifest.icons.find((i) => i.sizes === `${size}x${size}`);
    assert.ok(icon, `manifest icon ${size}`);
    const img = decodePng(await readFile(join(dir, icon.src)));
    assert.deepEqual([img.width, img.height], [size, size]);
  }

  const t0 = Date.now();
  const { context, page, log } = await openApp(browser, url);
  await page.waitForFunction(() => !!navigator.serviceWorker.controller, null, { timeout: kWorkerTimeoutMs });
  console.log(`# controlled by the service worker after ${Date.now() - t0} ms`);
  assert.deepEqual(await cacheNames(page), [kPrefix + version]);
  assert.equal(await workerBuild(page), version);
  const cached = await page.evaluate(async (name) =>
    (await (await caches.open(name)).keys()).map((r) => new URL(r.url).pathname), kPrefix + version);
  for (const f of ['/', '/index.html', '/fivebar.js', '/fivebar.wasm', '/fileio.js', '/icon-512.png'])
    assert.ok(cached.includes(f), `${f} cached (have ${cached.join(' ')})`);

  // offline: the browser context and the server both refuse the network
  await context.setOffline(true);
  down = true;
  const before = served;
  log.errors.length = 0;
  let tr = Date.now();
  await page.reload();
  console.log(`# offline reload ${Date.now() - tr} ms`);
  tr = Date.now();
  await waitFrames(page, 3);
  console.log(`# offline frames ${Date.now() - tr} ms`);
  assert.equal(served, before, 'nothing reached the server while offline');
  assert.ok(await page.evaluate(() => !!navigator.serviceWorker.controller));
  tr = Date.now();
  await expectRendered(page, log, 'offline-reload.png');
  console.log(`# offline screenshot ${Date.now() - tr} ms`);

  // a second build: a different version in sw.js; the update activates it and only its cache stays
  down = false;
  await context.setOffline(false);
  const next = 'test-second-build';
  await writeFile(join(dir, 'sw.js'), sw.replace(`const BUILD = '${version}';`, `const BUILD = '${next}';`));
  await page.evaluate(async () => (await navigator.serviceWorker.getRegistration()).update());
  const t1 = Date.now();
  let names = await cacheNames(page);
  while (!(names.length === 1 && names[0] === kPrefix + next) && Date.now() - t1 < kWorkerTimeoutMs) {
    await new Promise((ok) => setTimeout(ok, 250));
    names = await cacheNames(page);
  }
  console.log(`# new build active after ${Date.now() - t1} ms: caches ${names.join(', ')}`);
  assert.deepEqual(await cacheNames(page), [kPrefix + next]);
  assert.equal(await workerBuild(page), next);

  // and the new cache serves an offline reload too
  await context.setOffline(true);
  down = true;
  log.errors.length = 0;
  tr = Date.now();
  await page.reload();
  await waitFrames(page, 3);
  console.log(`# second offline reload ${Date.now() - tr} ms`);
  await expectRendered(page, log, 'offline-reload-second-build.png');
  tr = Date.now();
  await context.close();
  console.log(`# context closed in ${Date.now() - tr} ms`);
});
