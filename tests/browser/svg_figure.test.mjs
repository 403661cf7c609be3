// Vector figures (issue 17): `fivebar-headless render --svg` writes the mechanism, joint and
// plot panels from the same drawing code as the PNG. The SVG is parsed (panels, loci, robot,
// ellipses, the labels A1 A2 B1 B2 P), then rendered by Chromium in place over the same
// background and compared with the PNG of the same state, panel by panel: the drawn area
// (pixels that are not the panel's canvas colour) must agree. The app's SVG button is tested in
// single_file.test.mjs (from file://, the hardest place).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtemp, readFile, rm, stat } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { repo, launchBrowser, decodePng, saveArtifact } from './harness.mjs';

const bin = process.env.FIVEBAR_HEADLESS || join(repo, 'build/native/fivebar-headless');
const kCanvasDark = [20, 20, 24];     // Palette::canvas (dark theme, src/ui/theme.cpp)
const kBackgroundDark = [26, 26, 31]; // Palette::background
const kTol = 24;                      // per channel: a pixel is "drawn" when further from the canvas
const kMaxAreaRatioError = 0.1;       // |drawn(SVG) − drawn(PNG)| / drawn(PNG), per panel
const kMinOverlap = 0.9;              // drawn pixels of the PNG with a drawn SVG pixel within kNearPx
const kNearPx = 2;
let dir, browser;
before(async () => { dir = await mkdtemp(join(tmpdir(), 'fivebar-svg-')); browser = await launchBrowser(); });
after(async () => { await browser?.close(); if (dir) await rm(dir, { recursive: true, force: true }); });

function render(args) {
  return execFileSync(bin, ['render', ...args], { encoding: 'utf8' });
}

// Panel rectangles from the SVG's first clip path of each panel: [x0, y0, x1, y1].
function panelRects(svg) {
  const out = {};
  for (const m of svg.matchAll(/<clipPath id="(mechanism|joint|plots)-clip0"><rect x="([-\d.]+)" y="([-\d.]+)" width="([\d.]+)" height="([\d.]+)"/g))
    out[m[1]] = [Number(m[2]), Number(m[3]), Number(m[2]) + Number(m[4]), Number(m[3]) + Number(m[5])];
  return out;
}

function drawnMask(img, rect, bg) {
  const [x0, y0, x1, y1] = rect.map(Math.round);
  const w = x1 - x0, h = y1 - y0, mask = new Uint8Array(w * h);
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++) {
      const i = ((y + y0) * img.width + (x + x0)) * 4;
      mask[y * w + x] = Math.abs(img.rgba[i] - bg[0]) > kTol || Math.abs(img.rgba[i + 1] - bg[1]) > kTol ||
                        Math.abs(img.rgba[i + 2] - bg[2]) > kTol ? 1 : 0;
    }
  return { w, h, mask };
}

function compare(a, b) {
  let na = 0, nb = 0, near = 0;
  for (let y = 0; y < a.h; y++)
    for (let x = 0; x < a.w; x++) {
      if (b.mask[y * b.w + x]) nb++;
      if (!a.mask[y * a.w + x]) continue;
      na++;
      let hit = false;
      for (let dy = -kNearPx; dy <= kNearPx && !hit; dy++)
        for (let dx = -kNearPx; dx <= kNearPx && !hit; dx++) {
          const xx = x + dx, yy = y + dy;
          if (xx >= 0 && yy >= 0 && xx < b.w && yy < b.h && b.mask[yy * b.w + xx]) hit = true;
        }
      if (hit) near++;
    }
  return { png: na, svg: nb, overlap: near / Math.max(1, na) };
}

test('render --svg: the three panels as paths and text, like the PNG of the same state', { timeout: 120000 }, async () => {
  const png = join(dir, 'fig3.png'), svgPath = join(dir, 'fig3.svg');
  const t0 = Date.now();
  render(['--lesson', 'fig3-parallel-inverse', '--png', png, '--svg', svgPath, '--svg-theme', 'screen']);
  console.log(`# render --png --svg: ${Date.now() - t0} ms`);
  const svg = await readFile(svgPath, 'utf8');
  console.log(`# fig3 SVG (three panels, screen theme): ${(await stat(svgPath)).size} bytes`);
  assert.match(svg, /^<\?xml version="1.0" encoding="UTF-8"\?>\n<svg xmlns="http:\/\/www.w3.org\/2000\/svg"/);
  const rects = panelRects(svg);
  assert.deepEqual(Object.keys(rects).sort(), ['joint', 'mechanism']);  // this lesson hides the plots
  for (const label of ['A1', 'A2', 'B1', 'B2', 'P', 'ROBOT', 'E_ẋ', 'E_f', 'E_q̇', 'E_τ'])
    assert.ok(svg.includes(`>${label}</text>`), `label ${label}`);
  assert.ok((svg.match(/<path /g) || []).length >= 20, 'loci, robot, ellipses as paths');
  assert.ok(svg.includes('stroke="#eb322d"'), 'serial locus colour (dark theme)');
  assert.ok(/stroke="#4696e6" stroke-width="2\.2" stroke-dasharray/.test(svg), 'parallel locus, dashed');
  assert.doesNotMatch(svg, /NaN|Infinity|undefined/);

  // Chromium draws the SVG where its viewBox says, over the window background, beside the PNG.
  const [vx, vy, vw, vh] = /viewBox="([-\d.]+) ([-\d.]+) ([\d.]+) ([\d.]+)"/.exec(svg).slice(1).map(Number);
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await page.setContent(`<body style="margin:0;background:rgb(${kBackgroundDark})">
    <img id="f" style="position:absolute;left:${vx}px;top:${vy}px;width:${vw}px;height:${vh}px"
         src="data:image/svg+xml;base64,${Buffer.from(svg).toString('base64')}"></body>`);
  await page.waitForFunction(() => document.getElementById('f').complete);
  const shot = await page.screenshot();
  await saveArtifact('svg-fig3-chromium.png', shot);
  await page.close();
  const a = decodePng(await readFile(png)), b = decodePng(shot);
  for (const [name, rect] of Object.entries(rects)) {
    const c = compare(drawnMask(a, rect, kCanvasDark), drawnMask(b, rect, kCanvasDark));
    const err = Math.abs(c.svg - c.png) / c.png;
    console.log(`# ${name}: drawn px PNG ${c.png}, SVG ${c.svg} (${(100 * err).toFixed(1)} % apart), ` +
                `${(100 * c.overlap).toFixed(1)} % of the PNG's within ${kNearPx} px of the SVG's`);
    assert.ok(err < kMaxAreaRatioError, `${name}: drawn area ${c.svg} vs ${c.png}`);
    assert.ok(c.overlap > kMinOverlap, `${name}: overlap ${c.overlap}`);
  }
});

test('render --svg-panel: one panel, print colours by default; bad values are refused', async () => {
  for (const panel of ['mechanism', 'joint', 'plots']) {
    const out = join(dir, `${panel}.svg`);
    render(['--lesson', 'fig6-serial-force', '--time', '65', '--svg', out, '--svg-panel', panel]);
    const svg = await readFile(out, 'utf8');
    console.log(`# fig6 at t = 65 s, ${panel} only (print theme): ${svg.length} bytes`);
    assert.deepEqual(Object.keys(panelRects(svg)), [panel]);
    assert.ok(svg.includes('fill="#f5f5f7"'), 'the light print background');
    assert.ok(!svg.includes('fill="#141418"'), 'no dark canvas');
  }
  const plots = await readFile(join(dir, 'plots.svg'), 'utf8');
  // each box's title names its lines, each name in its line's colour (plot_series.hpp)
  for (const title of ['θ1d, ', 'θ1', 'θ2d, ', 'θ2', 'τ1 [N·m]', 'τ2 [N·m]']) assert.ok(plots.includes(`>${title}</text>`), title);
  for (const bad of [['--svg-panel', 'robot'], ['--svg', join(dir, 'x.svg'), '--svg-theme', 'pink'], ['--svg-panel', 'joint']]) {
    assert.throws(() => execFileSync(bin, ['render', ...bad], { stdio: 'pipe' }),
                  (e) => e.status === 2 && /--svg/.test(String(e.stderr)), bad.join(' '));
  }
});
