// Shared harness of the browser tests: a static server for build/web/site on 127.0.0.1,
// Debian's chromium through playwright-core (no browser download), console and network
// watchers, a state reader through the exported fivebar_state_json(), and PNG decoding.
import { createServer } from 'node:http';
import { readFile, mkdir, writeFile } from 'node:fs/promises';
import { extname, join, normalize, resolve, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';
import { inflateSync } from 'node:zlib';
import { chromium } from 'playwright-core';

const here = dirname(fileURLToPath(import.meta.url));
export const repo = resolve(here, '../..');
export const siteDir = process.env.FIVEBAR_SITE || join(repo, 'build/web/site');
export const artifactsDir = join(here, 'artifacts');

const mime = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript',
  '.wasm': 'application/wasm', '.css': 'text/css', '.svg': 'image/svg+xml', '.png': 'image/png',
  '.json': 'application/json', '.webmanifest': 'application/manifest+json', '.txt': 'text/plain',
};

// Serves `root` (the built site by default) on an ephemeral 127.0.0.1 port.
// `isDown()` true: connections are dropped, as if the network were gone; `onServe()` counts
// requests that reached the server. Returns { url, close }.
export async function serveSite({ root = siteDir, isDown = () => false, onServe = () => {} } = {}) {
  const server = createServer(async (req, res) => {
    if (isDown()) { req.socket.destroy(); return; }
    onServe();
    try {
      const path = decodeURIComponent(new URL(req.url, 'http://x').pathname);
      const file = normalize(join(root, path.endsWith('/') ? path + 'index.html' : path));
      if (!file.startsWith(root)) throw new Error('outside');
      const body = await readFile(file);
      res.writeHead(200, { 'Content-Type': mime[extname(file)] || 'application/octet-stream',
                           'Cache-Control': 'no-cache' });
      res.end(body);
    } catch {
      res.writeHead(404, { 'Content-Type': 'text/plain' });
      res.end('not found');
    }
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address();
  return {
    url: `http://127.0.0.1:${port}/`,
    close: () => { server.closeAllConnections(); return new Promise((ok) => server.close(ok)); },
  };
}

export const chromiumArgs = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
];

export async function launchBrowser() {
  return chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
                           headless: true, args: chromiumArgs });
}

// Opens the app in a new context and page, recording console errors and every request.
// The welcome card of a first visit is dismissed beforehand (as a returning student has it)
// unless `welcome` is true.
// `offline`: the context is offline and every http(s)/ws request is aborted (the single file).
export async function openApp(browser, siteUrl, { width = 1280, height = 800, dpr = 1, query = '', touch = false,
                                                  welcome = false, offline = false } = {}) {
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: dpr, hasTouch: touch,
                                             acceptDownloads: true });
  if (offline) {
    await context.setOffline(true);
    await context.route(/^(https?|wss?):/, (route) => route.abort('internetdisconnected'));
  }
  if (!welcome) await context.addInitScript(() => { try { localStorage.setItem('fivebar.welcome', 'dismissed'); } catch (e) {} });
  const page = await context.newPage();
  const log = { errors: [], requests: [], messages: [], documentUrl: siteUrl + query };
  page.on('console', (m) => {
    log.messages.push(`${m.type()}: ${m.text()}`);
    if (m.type() === 'error') log.errors.push(m.text());
  });
  page.on('pageerror', (e) => log.errors.push(`pageerror: ${e.message}`));
  page.on('request', (r) => log.requests.push(r.url()));
  const t0 = Date.now();
  await page.goto(siteUrl + query);
  await waitFrames(page, 2);
  log.firstFrameMs = Date.now() - t0;
  return { context, page, log };
}

export async function state(page) {
  const text = await page.evaluate(() => Module.ccall('fivebar_state_json', 'string', [], []));
  return JSON.parse(text);
}

// Waits until the app has drawn at least `n` more frames than now (or n in total at start),
// inside the page; resolves with the state JSON text of that frame when `withState`.
// One round trip: the page counts the frames itself, from its own animation frames. Under
// SwiftShader a page.evaluate waits for the frame in progress (0.2–0.8 s at DPR 3), so the
// harness spends round trips, not frames: three per wait made the browser suite twice as long.
function framesThen(page, n, timeout, withState) {
  return page.evaluate(([n, timeout, withState]) => new Promise((resolve, reject) => {
    const t0 = performance.now();
    let target = -1;
    const tick = () => {
      if (typeof Module !== 'undefined' && Module.calledRun === true && typeof Module.ccall === 'function') {
        const text = Module.ccall('fivebar_state_json', 'string', [], []);
        const frames = JSON.parse(text).frames;
        if (target < 0) target = frames < n ? n : frames + n;
        if (frames >= target) return resolve(withState ? text : null);
      }
      if (performance.now() - t0 > timeout) return reject(new Error(`waitFrames(${n}): no frame for ${timeout} ms`));
      requestAnimationFrame(tick);
    };
    tick();
  }), [n, timeout, withState]);
}

export async function waitFrames(page, n = 2, timeout = 30000) {
  await framesThen(page, n, timeout, false);
}

// waitFrames(page, n) then state(page), in one round trip (the state of the n-th frame on).
export async function stateAfterFrames(page, n = 2, timeout = 30000) {
  return JSON.parse(await framesThen(page, n, timeout, true));
}

export function offOrigin(requests) {
  return requests.filter((u) => {
    const url = new URL(u);
    return !(url.protocol === 'data:' || url.protocol === 'blob:' || url.hostname === '127.0.0.1');
  });
}

export async function saveArtifact(name, buffer) {
  await mkdir(artifactsDir, { recursive: true });
  await writeFile(join(artifactsDir, name), buffer);
}

// Decodes an 8-bit RGB/RGBA PNG (playwright screenshots) → { width, height, rgba }.
export function decodePng(buf) {
  let pos = 8, width = 0, height = 0, ctype = 0;
  const idat = [];
  while (pos < buf.length) {
    const n = buf.readUInt32BE(pos), kind = buf.toString('ascii', pos + 4, pos + 8);
    const body = buf.subarray(pos + 8, pos + 8 + n);
    if (kind === 'IHDR') { width = body.readUInt32BE(0); height = body.readUInt32BE(4); ctype = body[9]; }
    if (kind === 'IDAT') idat.push(body);
    pos += 12 + n;
  }
  const bpp = ctype === 6 ? 4 : 3, stride = width * bpp;
  const raw = inflateSync(Buffer.concat(idat));
  const out = new Uint8Array(width * height * 4);
  let prev = new Uint8Array(stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)];
    const line = Uint8Array.from(raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1)));
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? line[i - bpp] : 0, b = prev[i], c = i >= bpp ? prev[i - bpp] : 0;
      let p = 0;
      if (f === 1) p = a; else if (f === 2) p = b; else if (f === 3) p = (a + b) >> 1;
      else if (f === 4) { const q = a + b - c, pa = Math.abs(q - a), pb = Math.abs(q - b), pc = Math.abs(q - c);
        p = pa <= pb && pa <= pc ? a : pb <= pc ? b : c; }
      line[i] = (line[i] + p) & 255;
    }
    for (let x = 0; x < width; x++) {
      for (let k = 0; k < 3; k++) out[(y * width + x) * 4 + k] = line[x * bpp + k];
      out[(y * width + x) * 4 + 3] = 255;
    }
    prev = line;
  }
  return { width, height, rgba: out };
}

// Fraction of pixels that differ (by > tol in any channel) from the background colour.
export function nonBackgroundFraction(img, bg = [26, 26, 31], tol = 6) {
  let n = 0;
  for (let i = 0; i < img.rgba.length; i += 4) {
    if (Math.abs(img.rgba[i] - bg[0]) > tol || Math.abs(img.rgba[i + 1] - bg[1]) > tol ||
        Math.abs(img.rgba[i + 2] - bg[2]) > tol) n++;
  }
  return n / (img.width * img.height);
}

// ---- acting on the canvas like a student (ImGui 1.86 has no input queue: give it frames)

// Screen px (canvas backing store) of a world point in a panel: "mechanism" or "joint".
export function worldToScreen(s, panel, w) {
  const [x0, y0, x1, y1] = s.panels[panel];
  const v = s.views[panel];
  return [0.5 * (x0 + x1) + (w[0] - v.center[0]) * v.ppu, 0.5 * (y0 + y1) - (w[1] - v.center[1]) * v.ppu];
}

export function screenToWorld(s, panel, p) {
  const [x0, y0, x1, y1] = s.panels[panel];
  const v = s.views[panel];
  return [v.center[0] + (p[0] - 0.5 * (x0 + x1)) / v.ppu, v.center[1] - (p[1] - 0.5 * (y0 + y1)) / v.ppu];
}

export function centreOf(rect) { return [0.5 * (rect[0] + rect[2]), 0.5 * (rect[1] + rect[3])]; }

// Canvas px → page CSS px (they differ at devicePixelRatio ≠ 1).
// The ratio is the context's (fixed for a page's life): asked once per page.
const pageDpr = new WeakMap();
async function toPage(page, p) {
  if (!pageDpr.has(page)) pageDpr.set(page, await page.evaluate(() => window.devicePixelRatio));
  const dpr = pageDpr.get(page);
  return [p[0] / dpr, p[1] / dpr];
}

export async function drag(page, from, to, steps = 12) {
  const a = await toPage(page, from), b = await toPage(page, to);
  await page.mouse.move(a[0], a[1]);
  await waitFrames(page, 2);
  await page.mouse.down();
  await waitFrames(page, 2);
  for (let i = 1; i <= steps; i++) {
    await page.mouse.move(a[0] + (b[0] - a[0]) * i / steps, a[1] + (b[1] - a[1]) * i / steps);
    await waitFrames(page, 1);
  }
  await page.mouse.up();
  await waitFrames(page, 2);
}

export async function click(page, at) {
  const a = await toPage(page, at);
  await page.mouse.move(a[0], a[1]);
  await waitFrames(page, 2);
  await page.mouse.down();
  await waitFrames(page, 2);
  await page.mouse.up();
  await waitFrames(page, 2);
}

// The widget's rectangle once it is the same on two frames in a row (a tab bar or a window
// can still be moving for a frame or two after a robot switch or a resize: a click at the
// rectangle of the frame before would land on its neighbour). One round trip.
const kMissingFrames = 8;  // frames without the widget before it is declared not on screen
export async function stableWidget(page, name, timeout = 30000) {
  const found = await page.evaluate(([name, timeout, kMissingFrames]) => new Promise((resolve) => {
    const t0 = performance.now();
    let last = null, lastFrame = -1, framesWithout = 0;
    const tick = () => {
      const s = JSON.parse(Module.ccall('fivebar_state_json', 'string', [], []));
      const r = s.widgets[name];
      if (s.frames !== lastFrame) {
        if (r && last && r.every((v, i) => v === last[i])) return resolve({ rect: r });
        last = r || null;
        lastFrame = s.frames;
        framesWithout = r ? 0 : framesWithout + 1;
      }
      if (framesWithout > kMissingFrames || performance.now() - t0 > timeout) return resolve({ rect: null, have: Object.keys(s.widgets) });
      requestAnimationFrame(tick);
    };
    tick();
  }), [name, timeout, kMissingFrames]);
  if (!found.rect) throw new Error(`widget ${name} is not on screen (have: ${found.have.join(', ')})`);
  return found.rect;
}

// On a touch screen the rows above the tabs (options, language, robot, exports, file) are in a
// menu (ui.header_folded): a widget of theirs is reached as a user reaches it, by opening the
// menu first. `press` presses a point in canvas px (a click, or a tap).
export async function revealWidget(page, name, press = click) {
  const s = await state(page);
  if (!s.widgets[name] && s.ui.header_folded && !s.ui.menu_open && s.widgets['menu.open'])
    await press(page, centreOf(s.widgets['menu.open']));
  return stableWidget(page, name);
}

export async function clickWidget(page, name) {
  await click(page, centreOf(await revealWidget(page, name)));
}

export async function typeKey(page, key) {
  await page.keyboard.press(key);
  await waitFrames(page, 2);
}

// Every number in a JSON value is finite (NaN and ±inf would appear as null).
// Keys whose value is null by contract (no lesson loaded); any other null is a NaN written as null.
const kNullable = new Set(['$.lesson']);

export function allFinite(v, path = '$') {
  if (v === null) return kNullable.has(path) ? [] : [path];
  if (typeof v === 'number') return Number.isFinite(v) ? [] : [path];
  if (Array.isArray(v)) return v.flatMap((x, i) => allFinite(x, `${path}[${i}]`));
  if (typeof v === 'object') return Object.entries(v).flatMap(([k, x]) => allFinite(x, `${path}.${k}`));
  return [];
}

// Touch input through the DevTools protocol (playwright has no touch-move API).
export async function touchSession(page) { return page.context().newCDPSession(page); }

export async function touchDrag(page, cdp, from, to, steps = 10) {
  const a = await toPage(page, from), b = await toPage(page, to);
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: a[0], y: a[1] }] });
  await waitFrames(page, 2);
  for (let i = 1; i <= steps; i++) {
    const p = { x: a[0] + (b[0] - a[0]) * i / steps, y: a[1] + (b[1] - a[1]) * i / steps };
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [p] });
    await waitFrames(page, 1);
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await waitFrames(page, 2);
}

// Two fingers moving apart symmetrically about `centre` from `spread0` to `spread1` px.
export async function pinch(page, cdp, centre, spread0, spread1, steps = 8) {
  const c = await toPage(page, centre);
  const pts = (d) => [{ x: c[0] - d / 2, y: c[1], id: 1 }, { x: c[0] + d / 2, y: c[1], id: 2 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: pts(spread0) });
  await waitFrames(page, 2);
  for (let i = 1; i <= steps; i++) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: pts(spread0 + (spread1 - spread0) * i / steps) });
    await waitFrames(page, 1);
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await waitFrames(page, 2);
}
