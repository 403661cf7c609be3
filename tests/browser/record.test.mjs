// Recording a run (issue 17): "Record this lesson" plays the lesson from t = 0 to its end at the
// chosen speed with a progress bar and offers a WebM named after the lesson (MediaRecorder on the
// canvas, no library); the blob is a non-empty WebM whose frame rate ffprobe reads. The run does
// not depend on the recording: the same lesson played with the recorder stubbed out (on a touch
// screen, tapped) ends in the same state. Without MediaRecorder the lab says so and records nothing.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtemp, writeFile, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { serveSite, launchBrowser, openApp, state, waitFrames, clickWidget, typeKey, centreOf, saveArtifact } from './harness.mjs';

const kLesson = 'cross-serial';     // 5 s long
const kPlayTimeoutMs = 90000;
const kMinFrames = 5;               // video frames, at least. 30 fps are asked, but the canvas gives a
                                    // frame only when the app draws one: headless swiftshader on a busy
                                    // 2-core machine draws 7–14 fps, so the frame rate is reported, not bound
let server, browser, dir;
before(async () => { server = await serveSite(); browser = await launchBrowser(); dir = await mkdtemp(join(tmpdir(), 'fivebar-rec-')); });
after(async () => { await browser?.close(); await server?.close(); if (dir) await rm(dir, { recursive: true, force: true }); });

// The physics at the end of a run, from the state JSON.
function result(s) {
  return { time: s.time, configuration: s.configuration, torque: s.torque, setpoint: s.setpoint, force: s.force,
           steps: s.simulation.steps, check: s.lesson && s.lesson.check };
}

async function selectLesson(page) {
  await typeKey(page, '6');
  await clickWidget(page, `lesson.${kLesson}`);
}

test('Record this lesson: played to its end with a progress bar, a WebM named after the lesson', { timeout: 180000 }, async () => {
  const { context, page, log } = await openApp(browser, server.url);
  await selectLesson(page);
  const t0 = Date.now();
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: kPlayTimeoutMs }),
                                        (async () => {
                                          await clickWidget(page, 'lesson.record');
                                          const s = await state(page);
                                          assert.equal(s.recording.playing, kLesson);
                                          assert.equal(s.recording.active, true);
                                          assert.ok(s.widgets['record.progress'], 'a progress bar');
                                        })()]);
  const wallS = (Date.now() - t0) / 1000;
  const appFps = await page.evaluate(() => JSON.parse(Module.ccall('fivebar_frame_stats_json', 'string', [], [])).fps);
  assert.equal(download.suggestedFilename(), `${kLesson}.webm`);
  const body = Buffer.concat(await (await download.createReadStream()).toArray());
  await waitFrames(page, 2);
  const s = await state(page);
  assert.equal(s.recording.playing, '');
  assert.equal(s.recording.active, false);
  assert.equal(s.time, 5);
  assert.match(s.message, /video recorded: cross-serial\.webm/);
  assert.ok(body.length > 1000, `${body.length} bytes`);
  assert.deepEqual([...body.subarray(0, 4)], [0x1a, 0x45, 0xdf, 0xa3], 'EBML (WebM) header');
  const meta = await page.evaluate(() => ({ size: window.fivebarLastRecording.size, type: window.fivebarLastRecording.type,
                                           seconds: window.fivebarLastRecording.seconds }));
  assert.equal(meta.size, body.length);
  const file = join(dir, 'lesson.webm');
  await writeFile(file, body);
  await saveArtifact('record-cross-serial.webm', body);
  const probe = execFileSync('ffprobe', ['-v', 'error', '-count_frames', '-select_streams', 'v:0', '-show_entries',
                                         'stream=codec_name,width,height,nb_read_frames', '-of', 'json', file], { encoding: 'utf8' });
  const v = JSON.parse(probe).streams[0];
  const fps = Number(v.nb_read_frames) / meta.seconds;
  console.log(`# recorded ${kLesson} at 1×: ${body.length} bytes, ${v.codec_name} ${v.width}×${v.height}, ` +
              `${v.nb_read_frames} frames in ${meta.seconds.toFixed(2)} s = ${fps.toFixed(1)} fps (wall ${wallS.toFixed(1)} s, the app drew at ${Number(appFps).toFixed(0)} fps)`);
  assert.match(v.codec_name, /^vp[89]$/);
  assert.equal(v.width, 1280);
  assert.ok(Number(v.nb_read_frames) >= kMinFrames && fps > 0, `${v.nb_read_frames} frames, ${fps} fps`);
  await writeFile(join(dir, 'recorded.json'), JSON.stringify(result(s)));
  assert.deepEqual(log.errors, []);
  await context.close();

  // The same lesson, the recorder stubbed out, tapped on a touch screen: the same end state.
  const other = await openApp(browser, server.url, { touch: true });
  await other.page.evaluate(() => {
    window.fivebarStartRecording = () => true;
    window.fivebarStopRecording = () => true;
  });
  await selectLesson(other.page);
  const w = (await state(other.page)).widgets['lesson.record'];
  await other.page.touchscreen.tap(...centreOf(w));
  await waitFrames(other.page, 2);
  assert.equal((await state(other.page)).recording.playing, kLesson);
  await other.page.waitForFunction(() => JSON.parse(Module.ccall('fivebar_state_json', 'string', [], [])).recording.playing === '',
                                   null, { timeout: kPlayTimeoutMs, polling: 200 });
  const s2 = await state(other.page);
  assert.deepEqual(result(s2), result(s), 'the run does not depend on the recording');
  assert.deepEqual(other.log.errors, []);
  await other.context.close();
});

test('without MediaRecorder the lab says so and records nothing', async () => {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
  await context.addInitScript(() => {
    try { localStorage.setItem('fivebar.welcome', 'dismissed'); } catch (e) {}
    delete window.MediaRecorder;
  });
  const page = await context.newPage();
  await page.goto(server.url);
  await waitFrames(page, 3);
  await selectLesson(page);
  await clickWidget(page, 'lesson.record');
  await clickWidget(page, 'record.toggle');
  const s = await state(page);
  assert.match(s.recording.unsupported, /MediaRecorder/);
  assert.equal(s.recording.active, false);
  assert.equal(s.recording.playing, '');
  await context.close();
});
