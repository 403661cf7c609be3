// The single-file lab (build/web/five-bar-lab.html, scripts/make_single_html.py): opened from
// file:// with the network off, it makes no request but data: / blob: (the page itself aside),
// registers no service worker, violates no CSP, runs (finite state), loads a lesson, and its
// link (the same file + #v2= fragment) opens to the same state; Save, Load, CSV, PNG and SVG work.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFile, stat, writeFile, mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { repo, launchBrowser, openApp, state, waitFrames, clickWidget, typeKey, allFinite } from './harness.mjs';

const kMaxBytes = 1572864;            // 1.5 MiB raw: the bound
const kLessonAdvanceS = 0.5;          // simulated seconds a started lesson must run past
const file = process.env.FIVEBAR_SINGLE || join(repo, 'build/web/five-bar-lab.html');
const fileUrl = pathToFileURL(file).href;
let browser;
before(async () => { browser = await launchBrowser(); });
after(async () => { await browser?.close(); });

// Opens the file with the context offline and every non-file request aborted; `log.requests`
// still records what the page asked for.
async function openOffline(url) {
  const { context, page, log } = await openApp(browser, url, { offline: true });
  return { context, page, log };
}

function foreignRequests(log) {
  return log.requests.filter((u) => !(u.startsWith('data:') || u.startsWith('blob:') || u === log.documentUrl.replace(/#.*$/, '')));
}

async function download(page, widget) {
  const [d] = await Promise.all([page.waitForEvent('download'), clickWidget(page, widget)]);
  const body = Buffer.concat(await (await d.createReadStream()).toArray());
  return { name: d.suggestedFilename(), body };
}

test('the single file exists, fits 1.5 MiB and its CSP allows only its own inline code', async () => {
  const size = (await stat(file)).size;
  console.log(`# five-bar-lab.html: ${size} bytes (${(size / 1048576).toFixed(3)} MiB)`);
  assert.ok(size <= kMaxBytes, `${size} bytes > ${kMaxBytes}`);
  const html = await readFile(file, 'utf8');
  const csp = /http-equiv="Content-Security-Policy"\s+content="([^"]*)"/.exec(html)?.[1];
  assert.ok(csp, 'a CSP meta tag');
  assert.doesNotMatch(csp, /'unsafe-inline'|'unsafe-eval'|(^|\s)\*(\s|;|$)/);
  assert.match(csp, /default-src 'none'/);
  assert.match(csp, /connect-src 'none'/);
  // The page's own scripts (fileio, textproxy, a11y, boot, …: each an inline <script>), fivebar.js
  // (run by boot.js from its data block) and the one style, each allowed by its hash.
  const inlineScripts = (html.match(/<script>/g) || []).length;
  assert.ok(inlineScripts >= 4, `${inlineScripts} inline scripts: fileio, textproxy, a11y, boot`);
  for (const fn of ['fivebarProxyTake', 'fivebarAnnounce', 'fivebarDescribe']) assert.match(html, new RegExp(`window\\.${fn} =`));
  assert.equal((csp.match(/'sha256-/g) || []).length, inlineScripts + 2, 'every inline script, fivebar.js and one style by hash');
  assert.doesNotMatch(html, /<(script|link|img)[^>]+(src|href)="(?!data:)/, 'no external src or href');
  assert.doesNotMatch(html, /rel="manifest"/, 'no manifest (it cannot load from file://)');
});

test('from file:// with the network off: no request, no worker, the lab runs, a lesson loads, a link opens', { timeout: 180000 },
     async () => {
  const { context, page, log } = await openOffline(fileUrl);
  assert.equal(await page.evaluate(() => location.protocol), 'file:');
  let s = await state(page);
  assert.deepEqual(allFinite(s), []);
  assert.equal(s.design.l5, 0.48);
  assert.ok(Number.isFinite(s.configuration.P[0]) && Number.isFinite(s.configuration.P[1]));
  const workers = await page.evaluate(async () =>
    navigator.serviceWorker ? (await navigator.serviceWorker.getRegistrations().catch(() => [])).length : 0);
  assert.equal(workers, 0, 'no service worker from file://');

  // a lesson starts and runs
  await typeKey(page, '6');
  await clickWidget(page, 'lesson.fig6-serial-force');
  await clickWidget(page, 'lesson.start');
  await page.waitForFunction((t) => JSON.parse(Module.ccall('fivebar_state_json', 'string', [], [])).time > t,
                             kLessonAdvanceS, { timeout: 60000 });
  s = await state(page);
  assert.equal(s.lesson.id, 'fig6-serial-force');
  assert.deepEqual(allFinite(s), []);
  await typeKey(page, ' ');  // pause

  // a link: the same file with its fragment
  await clickWidget(page, 'file.link');
  s = await state(page);
  const link = await page.evaluate(() => location.href);
  assert.ok(link.startsWith(fileUrl + '#v2='), `link ${link.slice(0, 80)}…`);
  const other = await openOffline(link);
  const t = await state(other.page);
  assert.equal(t.lesson.id, 'fig6-serial-force');
  assert.deepEqual(t.design, s.design);
  assert.deepEqual(t.configuration.theta, s.configuration.theta);
  assert.equal(t.time, s.time);
  assert.deepEqual(foreignRequests(other.log), []);
  assert.deepEqual(other.log.errors, []);
  await other.context.close();

  assert.deepEqual(foreignRequests(log), [], 'every request is data: or blob:');
  assert.deepEqual(log.errors, []);
  assert.ok(!log.messages.some((m) => /offline cache|Content Security Policy|Refused/.test(m)),
            log.messages.filter((m) => /offline cache|Content Security Policy|Refused/.test(m)).join('\n'));
  await context.close();
});

test('from file://: Save, Load, CSV, PNG and SVG work offline', { timeout: 120000 }, async () => {
  const { context, page, log } = await openOffline(fileUrl);
  await typeKey(page, '4');
  await clickWidget(page, 'force.along_Ef');
  const s0 = await state(page);
  const saved = await download(page, 'file.save');
  assert.match(saved.name, /\.json$/);
  const scenario = JSON.parse(saved.body.toString('utf8'));
  assert.deepEqual(scenario.design, s0.design);
  const csv = await download(page, 'file.csv');
  assert.match(csv.body.toString('utf8').split('\n')[0], /^t,theta1,theta2,/);
  const png = await download(page, 'file.png');
  assert.deepEqual([...png.body.subarray(1, 4)].map((c) => String.fromCharCode(c)).join(''), 'PNG');
  // SVG (issue 17): the three panels as a vector figure, print colours, the robot's labels
  const svg = await download(page, 'file.svg');
  assert.match(svg.name, /\.svg$/);
  const text = svg.body.toString('utf8');
  console.log(`# SVG from the app (file://, 1280×800, print theme): ${svg.body.length} bytes`);
  assert.match(text, /^<\?xml[^>]*>\n<svg xmlns="http:\/\/www.w3.org\/2000\/svg"/);
  for (const g of ['mechanism', 'joint', 'plots']) assert.ok(text.includes(`<g id="${g}">`), g);
  for (const label of ['A1', 'A2', 'B1', 'B2', 'P', 'ROBOT']) assert.ok(text.includes(`>${label}</text>`), label);
  assert.match((await state(page)).message, /vector figure exported/);

  // Load: a fresh page, the saved file through the picker, the same design and force.
  const dir = await mkdtemp(join(tmpdir(), 'fivebar-single-'));
  const path = join(dir, 'saved.json');
  await writeFile(path, saved.body);
  const other = await openOffline(fileUrl);
  const [chooser] = await Promise.all([other.page.waitForEvent('filechooser'), clickWidget(other.page, 'file.load')]);
  await chooser.setFiles(path);
  await other.page.waitForFunction((f) => JSON.stringify(JSON.parse(Module.ccall('fivebar_state_json', 'string', [], [])).force) === f,
                                   JSON.stringify(s0.force), { timeout: 10000 });
  await waitFrames(other.page, 2);
  assert.deepEqual((await state(other.page)).design, s0.design);
  assert.deepEqual(foreignRequests(other.log), []);
  assert.deepEqual(other.log.errors, []);
  await other.context.close();
  await rm(dir, { recursive: true, force: true });

  assert.deepEqual(foreignRequests(log), []);
  assert.deepEqual(log.errors, []);
  await context.close();
});
