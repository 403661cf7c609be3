// Browser part of scripts/bench.sh: the web app in headless Chromium (Debian's, through the
// browser tests' harness: same static server, same flags).
//   node tests/bench/browser_bench.mjs OUT.json [--site DIR] [--runs N] [--frames N]
// Figures:
//   web.first_frame_ms      navigation start → end of the first frame the app drew (median
//                           of N fresh contexts): performance.now() (origin = navigation
//                           start) read right after the requestAnimationFrame callback in
//                           which the app's frame counter went 0 → 1
//   web.app_ready_ms        navigation start → Module.onAppReady (the page shows the canvas)
//   web.frame_cpu_median_ms, web.frame_cpu_p95_ms
//                           the app's own CPU time per frame (App::frame, last 240 frames,
//                           fivebar_frame_stats_json) with the simulation running (space) in
//                           the Control tab ('4'), loci visible; also the default tab idle
//   web.fps                 frames per second seen meanwhile (swiftshader, informative)
//   web.frame_cpu_median_20x_ms, web.frame_cpu_p95_20x_ms
//                           the same with the simulation at 20x speed (opened from a link)
//   web.wasm_bytes, web.js_bytes, *_gzip_bytes, web.wasm_js_gzip_kb
import { readFile, writeFile } from 'node:fs/promises';
import { gzipSync } from 'node:zlib';
import { execFileSync } from 'node:child_process';
import { join, resolve } from 'node:path';

const args = process.argv.slice(2);
const out = args[0];
const opt = (name, dflt) => { const i = args.indexOf(name); return i > 0 ? args[i + 1] : dflt; };
if (!out) { console.error('usage: browser_bench.mjs OUT.json [--site DIR] [--runs N]'); process.exit(2); }
if (opt('--site')) process.env.FIVEBAR_SITE = resolve(opt('--site'));
const runs = Number(opt('--runs', 5));
const { serveSite, launchBrowser, siteDir } = await import('../browser/harness.mjs');

// Installed before any page script: wraps requestAnimationFrame so that the moment the app
// has finished its first frame is known to within one callback, and hooks onAppReady.
const initScript = () => {
  const fb = (window.__fivebarBench = { firstFrameMs: null, firstFrameStartMs: null, appReadyMs: null,
                                        runtimeMs: null });
  const raf = window.requestAnimationFrame.bind(window);
  const frames = () => {
    const M = window.Module;
    if (!M || !M.calledRun || typeof M.ccall !== 'function') return 0;
    try { return JSON.parse(M.ccall('fivebar_frame_stats_json', 'string', [], [])).frames || 0; } catch { return 0; }
  };
  window.requestAnimationFrame = (cb) => raf((t) => {
    const start = performance.now();
    cb(t);
    if (fb.firstFrameMs === null && frames() >= 1) { fb.firstFrameMs = performance.now(); fb.firstFrameStartMs = start; }
  });
  let mod;
  Object.defineProperty(window, 'Module', {
    configurable: true,
    get() { return mod; },
    set(m) {
      mod = m;
      if (m && typeof m.onAppReady === 'function' && !m.__benchWrapped) {
        const ready = m.onAppReady;
        m.onAppReady = function () { fb.appReadyMs = performance.now(); return ready.apply(this, arguments); };
        const init = m.onRuntimeInitialized;
        m.onRuntimeInitialized = function () { fb.runtimeMs = performance.now(); if (init) return init.apply(this, arguments); };
        m.__benchWrapped = true;
      }
    },
  });
};

const median = (v) => { const s = [...v].sort((a, b) => a - b); return s.length ? s[Math.floor((s.length - 1) / 2)] : NaN; };
const stats = (page) => page.evaluate(() => JSON.parse(Module.ccall('fivebar_frame_stats_json', 'string', [], [])));
const labState = (page) => page.evaluate(() => JSON.parse(Module.ccall('fivebar_state_json', 'string', [], [])));
async function framesAtLeast(page, n, timeout = 180000) {
  await page.waitForFunction((t) => typeof Module !== 'undefined' && Module.calledRun &&
    JSON.parse(Module.ccall('fivebar_frame_stats_json', 'string', [], [])).frames >= t, n, { timeout, polling: 100 });
}

const figures = [];
const fig = (name, value, unit, extra = {}) => figures.push({ name, value, unit, ...extra });

const server = await serveSite();
const browser = await launchBrowser();
try {
  // ---- first frame, fresh context each time (empty cache)
  const first = [], ready = [], phases = {};
  for (let i = 0; i < runs; i++) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
    await context.addInitScript(initScript);
    const page = await context.newPage();
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(server.url);
    await page.waitForFunction(() => window.__fivebarBench && window.__fivebarBench.firstFrameMs !== null, null,
                               { timeout: 60000 }).catch((e) => {
      throw new Error(`the app drew no frame: ${errors.join('; ') || e.message}`);
    });
    const r = await page.evaluate(() => {
      const res = performance.getEntriesByType('resource').find((e) => e.name.endsWith('fivebar.wasm'));
      return { ...window.__fivebarBench, wasmFetchedMs: res ? res.responseEnd : null };
    });
    first.push(r.firstFrameMs);
    if (r.appReadyMs !== null) ready.push(r.appReadyMs);
    for (const k of ['wasmFetchedMs', 'runtimeMs', 'appReadyMs', 'firstFrameStartMs', 'firstFrameMs'])
      (phases[k] ||= []).push(r[k]);
    await context.close();
  }
  fig('web.first_frame_ms', median(first), 'ms', { samples: first });
  fig('web.app_ready_ms', median(ready), 'ms', { samples: ready });
  // Where the time goes (medians, ms since navigation): wasm fetched, runtime initialised
  // (compiled + instantiated), main done (onAppReady), first frame callback start and end.
  fig('web.first_frame_phases', median(phases.firstFrameMs || []), 'ms',
      { phases: Object.fromEntries(Object.entries(phases).map(([k, v]) => [k, median(v)])) });

  // ---- CPU per frame: default tab idle, then the Control tab with the simulation running
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  await page.goto(server.url);
  await framesAtLeast(page, 10);
  const f0 = (await stats(page)).frames;
  await framesAtLeast(page, f0 + 250);
  const idle = await stats(page);
  fig('web.frame_cpu_median_idle_ms', idle.median_cpu_ms, 'ms');
  fig('web.frame_cpu_p95_idle_ms', idle.p95_cpu_ms, 'ms');
  await page.locator('#canvas').focus();
  await page.keyboard.press('4');
  await framesAtLeast(page, (await stats(page)).frames + 3);
  await page.keyboard.press('Space');
  await framesAtLeast(page, (await stats(page)).frames + 3);
  const s = await labState(page);
  const running = !!(s.simulation && s.simulation.running);
  const f1 = (await stats(page)).frames;
  const t1 = Date.now();
  await framesAtLeast(page, f1 + 250);
  const busy = await stats(page);
  const fps = (busy.frames - f1) / ((Date.now() - t1) / 1000);
  const s2 = await labState(page);
  fig('web.frame_cpu_median_ms', busy.median_cpu_ms, 'ms', { running, tab: s2.tab, loci_points: s2.loci?.points });
  fig('web.frame_cpu_p95_ms', busy.p95_cpu_ms, 'ms');
  fig('web.fps', fps, 'fps');
  await context.close();

  // ---- CPU per frame with the simulation at 20x speed (issue 14): a link whose lab object
  // starts the default scenario running at speed 20 in the Control tab (~330 steps a frame)
  {
    const scenario = { version: 1, events: [{ t: 0, setpoint: [1.3508, 3.688379128] }], duration: 10000,
                       lab: { tab: 'Control', running: true, speed: 20 } };
    const link = Buffer.from(JSON.stringify(scenario)).toString('base64url');
    const ctx = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
    const pg = await ctx.newPage();
    await pg.goto(`${server.url}#v1=${link}`);
    await framesAtLeast(pg, 30);
    const g0 = (await stats(pg)).frames;
    const st0 = await labState(pg);
    await framesAtLeast(pg, g0 + 250);
    const fast = await stats(pg);
    const st1 = await labState(pg);
    fig('web.frame_cpu_median_20x_ms', fast.median_cpu_ms, 'ms',
        { running: !!(st1.simulation && st1.simulation.running), sim_t0: st0.simulation?.t, sim_t1: st1.simulation?.t });
    fig('web.frame_cpu_p95_20x_ms', fast.p95_cpu_ms, 'ms');
    await ctx.close();
  }
} finally {
  await browser.close();
  await server.close();
}

// ---- sizes: GNU gzip -9, as the test command's budget check (scripts/test-all.sh) measures;
// node's zlib (Chromium's fork) compresses the app 0.9 % less well, Python's 0.2 % better
// (450,830 and 445,870 bytes against gzip's 446,764).
function gzipBytes(path, body) {
  try {
    return execFileSync('gzip', ['-9c', path], { maxBuffer: 1 << 26 }).length;
  } catch {
    return gzipSync(body, { level: 9 }).length;  // no gzip on PATH
  }
}
let gz = 0;
for (const f of ['fivebar.wasm', 'fivebar.js']) {
  const body = await readFile(join(siteDir, f));
  const g = gzipBytes(join(siteDir, f), body);
  const key = f.replace('fivebar.', '');
  fig(`web.${key}_kb`, body.length / 1024, 'KB');
  fig(`web.${key}_gzip_kb`, g / 1024, 'KB');
  gz += g;
}
fig('web.wasm_js_gzip_kb', gz / 1024, 'KB');

await writeFile(out, JSON.stringify({ platform: 'chromium', figures }, null, 1) + '\n');
for (const f of figures) console.log(`${f.name.padEnd(30)} ${f.value.toFixed(3).padStart(12)} ${f.unit}`);
