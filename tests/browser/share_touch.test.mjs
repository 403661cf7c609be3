// Issue 17 part 5: the recording and export controls on a touch screen, in Spanish. On a phone
// (390×844, DPR 3, touch) a tap on CSV, PNG and SVG downloads the file, a tap on Rec starts a
// recording and a second tap ends it with a WebM; where MediaRecorder is missing, a tap on Rec
// says why on the status line (a touch screen has no hover for the tooltip) and records nothing.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { serveSite, launchBrowser, openApp, state, waitFrames, centreOf, revealWidget } from './harness.mjs';

let server, browser;
before(async () => { server = await serveSite(); browser = await launchBrowser(); });
after(async () => { await browser?.close(); await server?.close(); });

const phone = { width: 390, height: 844, dpr: 3, touch: true, query: '?lang=es' };

// A tap at a point in canvas px (CSS px × DPR).
async function tapAt(page, [x, y]) {
  await page.touchscreen.tap(x / phone.dpr, y / phone.dpr);
  await waitFrames(page, 3);
}
// A tap at the centre of a widget, through the header's menu for the exports and the file row.
async function tap(page, name) {
  await page.touchscreen.tap(...centreOf(await revealWidget(page, name, tapAt)).map((v) => v / phone.dpr));
}

test('phone, Spanish: a tap on CSV, PNG and SVG downloads each file; Rec records a WebM', { timeout: 180000 }, async () => {
  const { context, page, log } = await openApp(browser, server.url, phone);
  assert.equal((await state(page)).lang, 'es');
  for (const [name, ext] of [['file.csv', '.csv'], ['file.png', '.png'], ['file.svg', '.svg']]) {
    const [download] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), tap(page, name)]);
    assert.ok(download.suggestedFilename().endsWith(ext), `${name}: ${download.suggestedFilename()}`);
    const body = Buffer.concat(await (await download.createReadStream()).toArray());
    assert.ok(body.length > 100, `${name}: ${body.length} bytes`);
    await waitFrames(page, 2);
    assert.equal((await state(page)).ui.menu_open, false, `${name}: the tap closed the header's menu`);
  }
  await tap(page, 'record.toggle');
  await waitFrames(page, 8);
  assert.equal((await state(page)).recording.active, true, 'a tap on Rec starts the recording');
  const [video] = await Promise.all([page.waitForEvent('download', { timeout: 30000 }), tap(page, 'record.toggle')]);
  assert.match(video.suggestedFilename(), /\.webm$/);
  const body = Buffer.concat(await (await video.createReadStream()).toArray());
  assert.deepEqual([...body.subarray(0, 4)], [0x1a, 0x45, 0xdf, 0xa3], 'EBML (WebM) header');
  await waitFrames(page, 2);
  assert.equal((await state(page)).recording.active, false);
  assert.deepEqual(log.errors, []);
  await context.close();
});

test('phone, Spanish, no MediaRecorder: a tap on Rec says why on the status line and records nothing', async () => {
  const context = await browser.newContext({ viewport: { width: phone.width, height: phone.height },
                                             deviceScaleFactor: phone.dpr, hasTouch: true });
  await context.addInitScript(() => {
    try { localStorage.setItem('fivebar.welcome', 'dismissed'); } catch (e) {}
    delete window.MediaRecorder;
  });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(server.url + phone.query);
  await waitFrames(page, 3);
  await tap(page, 'record.toggle');
  await waitFrames(page, 3);
  const s = await state(page);
  assert.equal(s.lang, 'es');
  assert.equal(s.recording.active, false);
  assert.match(s.recording.unsupported || '', /MediaRecorder/);
  assert.match(s.message || '', /MediaRecorder/, `status line: ${s.message}`);
  assert.deepEqual(errors, []);
  await context.close();
});
