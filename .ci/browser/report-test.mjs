// Opens geotraj HTML reports in Chromium or Firefox with every network request refused, and
// checks what a person would see: the page loads without console errors, the 3D canvas is
// drawn (pixel variance above a threshold), the drawn tool sits at the trajectory's FK position
// at t = 0 and at the end (to 1e-6 m), and moving the time slider moves the arm.
//
// Usage: node report-test.mjs [--browser chromium|firefox] SCREENSHOT_DIR REPORT.html[:CSV[:VISUALS]] ...
// With `:CSV` (a trajectory CSV with columns t, q..., x, y, z, ...), the tool's first and last
// positions are also checked against that file's x, y, z. With `:VISUALS` (a number), the page
// must draw that many URDF visuals, each at the position the CLI computed by FK at t = 0 and
// at the end (to 1e-6 m), and hiding them must change the picture. Prints "N passed, N failed".
//
// Chromium (default) is driven by playwright-core over CDP, headless, with SwiftShader's
// software WebGL. Firefox (`--browser firefox`, Debian's firefox-esr) is driven by
// puppeteer-core over WebDriver BiDi; headless Firefox on Linux creates no WebGL context
// (Mozilla bug 1375585), so it runs with a window on a virtual X display (run.sh starts it
// under xvfb-run) and draws with Mesa's llvmpipe. Both run the same checks, through the small
// driver objects below.
import { chromium } from 'playwright-core';
import puppeteer from 'puppeteer-core';
import { readFileSync, mkdirSync, writeFileSync } from 'node:fs';
import { inflateSync } from 'node:zlib';
import { basename, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const TOLERANCE = 1e-6; // m
const MIN_VARIANCE = 50; // grey-level variance of the canvas (0..255 squared); blank is 0

/** Decodes an 8-bit RGB or RGBA, non-interlaced PNG (what Chromium's screenshots are). */
function decodePng(buf) {
  let pos = 8;
  let width = 0;
  let height = 0;
  let channels = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const type = buf.toString('ascii', pos + 4, pos + 8);
    const body = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      const [depth, colour, , , interlace] = body.subarray(8, 13);
      if (depth !== 8 || interlace !== 0 || (colour !== 2 && colour !== 6)) {
        throw new Error(`unsupported PNG: depth ${depth}, colour type ${colour}, interlace ${interlace}`);
      }
      channels = colour === 6 ? 4 : 3;
    } else if (type === 'IDAT') {
      idat.push(body);
    } else if (type === 'IEND') {
      break;
    }
    pos += 12 + len;
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const out = Buffer.alloc(stride * height);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? out[y * stride + x - channels] : 0;
      const b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? out[(y - 1) * stride + x - channels] : 0;
      let v = line[x];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a);
        const pb = Math.abs(p - b);
        const pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      out[y * stride + x] = v & 255;
    }
  }
  return { width, height, channels, pixels: out };
}

/** Variance of the grey level over the image. */
function greyVariance(png) {
  const { pixels, channels } = png;
  const n = pixels.length / channels;
  let sum = 0;
  let sum2 = 0;
  for (let i = 0; i < pixels.length; i += channels) {
    const g = 0.299 * pixels[i] + 0.587 * pixels[i + 1] + 0.114 * pixels[i + 2];
    sum += g;
    sum2 += g * g;
  }
  const mean = sum / n;
  return sum2 / n - mean * mean;
}

/** Fraction of pixels that differ between two images of the same size. */
function changedFraction(a, b) {
  if (a.pixels.length !== b.pixels.length) return 1;
  let changed = 0;
  for (let i = 0; i < a.pixels.length; i += a.channels) {
    if (Math.abs(a.pixels[i] - b.pixels[i]) + Math.abs(a.pixels[i + 1] - b.pixels[i + 1]) + Math.abs(a.pixels[i + 2] - b.pixels[i + 2]) > 30) changed++;
  }
  return changed / (a.pixels.length / a.channels);
}

/** The x, y, z of the first and last rows of a trajectory CSV. */
function csvEnds(path) {
  const lines = readFileSync(path, 'utf8').trim().split('\n');
  const header = lines[0].split(',');
  const [ix, iy, iz] = ['x', 'y', 'z'].map((k) => header.indexOf(k));
  const row = (l) => l.split(',').map(Number);
  const first = row(lines[1]);
  const last = row(lines[lines.length - 1]);
  return [[first[ix], first[iy], first[iz]], [last[ix], last[iy], last[iz]]];
}

const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);

let args = process.argv.slice(2);
let browserName = 'chromium';
if (args[0] === '--browser') {
  browserName = args[1];
  args = args.slice(2);
}
const [shotDir, ...reports] = args;
if (!shotDir || reports.length === 0 || !['chromium', 'firefox'].includes(browserName)) {
  console.error('usage: node report-test.mjs [--browser chromium|firefox] SCREENSHOT_DIR REPORT.html[:CSV[:VISUALS]] ...');
  process.exit(2);
}
mkdirSync(shotDir, { recursive: true });
const VIEWPORT = { width: 1400, height: 1000 };
const nextFrames = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));

/** Chromium by playwright-core: a page per report in an offline context. */
async function chromiumDriver() {
  const browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    args: [
      '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
      // Software WebGL (SwiftShader): the machine has no GPU.
      '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      // No host resolves: nothing off this file could load even if a request got through.
      '--host-resolver-rules=MAP * ~NOTFOUND',
    ],
  });
  return {
    name: `chromium ${browser.version()}`,
    close: () => browser.close(),
    async open(url, errors, requests) {
      const context = await browser.newContext({ viewport: VIEWPORT, offline: true });
      const page = await context.newPage();
      page.on('console', (msg) => { if (msg.type() === 'error') errors.push(msg.text()); });
      page.on('pageerror', (e) => errors.push(String(e)));
      await page.route('**/*', (route) => {
        const u = route.request().url();
        if (u === url) return route.continue();
        requests.push(u);
        return route.abort();
      });
      await page.goto(url);
      const canvas = page.locator('#view canvas');
      return {
        evaluate: (fn, arg) => page.evaluate(fn, arg),
        waitFor: (fn, timeout) => page.waitForFunction(fn, null, { timeout }).then(() => true, () => false),
        canvasShot: () => canvas.screenshot(),
        pageShot: (path) => page.screenshot({ path, fullPage: true }),
        setSlider: (value) => page.locator('#slider').fill(value),
        press: (key) => page.keyboard.press(key),
        hover: (selector) => page.locator(selector).first().hover(),
        close: () => context.close(),
      };
    },
  };
}

/** Firefox (firefox-esr) by puppeteer-core over WebDriver BiDi, every proxy set to a closed
 * local port so that no request could leave the machine, and each request seen counted. */
async function firefoxDriver() {
  const dead = { host: '127.0.0.1', port: 9 };
  const browser = await puppeteer.launch({
    browser: 'firefox',
    protocol: 'webDriverBiDi',
    executablePath: process.env.FIREFOX || '/usr/bin/firefox-esr',
    headless: false,
    extraPrefsFirefox: {
      'network.proxy.type': 1,
      'network.proxy.http': dead.host, 'network.proxy.http_port': dead.port,
      'network.proxy.ssl': dead.host, 'network.proxy.ssl_port': dead.port,
      'network.proxy.socks': dead.host, 'network.proxy.socks_port': dead.port,
      'network.proxy.no_proxies_on': '',
      'network.proxy.allow_hijacking_localhost': true,
      'network.dns.disablePrefetch': true,
      'network.prefetch-next': false,
      'browser.safebrowsing.malware.enabled': false,
      'browser.safebrowsing.phishing.enabled': false,
      'app.update.enabled': false,
    },
  });
  const version = await browser.version();
  return {
    name: version,
    close: () => browser.close(),
    async open(url, errors, requests) {
      const page = await browser.newPage();
      await page.setViewport(VIEWPORT);
      page.on('console', (msg) => { if (msg.type() === 'error') errors.push(msg.text()); });
      page.on('pageerror', (e) => errors.push(String(e)));
      page.on('request', (req) => { if (req.url() !== url) requests.push(req.url()); });
      await page.goto(url);
      const shot = async (el) => Buffer.from(await el.screenshot());
      return {
        evaluate: (fn, arg) => page.evaluate(fn, arg),
        waitFor: (fn, timeout) => page.waitForFunction(fn, { timeout }).then(() => true, () => false),
        canvasShot: async () => shot(await page.$('#view canvas')),
        pageShot: async (path) => writeFileSync(path, Buffer.from(await page.screenshot({ fullPage: true }))),
        // What playwright's fill does for a range input: set the value, fire input.
        setSlider: (value) => page.$eval('#slider', (el, v) => {
          el.focus();
          el.value = v;
          el.dispatchEvent(new Event('input', { bubbles: true }));
          el.dispatchEvent(new Event('change', { bubbles: true }));
        }, value),
        // Over BiDi, puppeteer names the space bar by its character.
        press: (key) => page.keyboard.press(key === 'Space' ? ' ' : key),
        hover: (selector) => page.hover(selector),
        close: () => page.close(),
      };
    },
  };
}

const driver = browserName === 'firefox' ? await firefoxDriver() : await chromiumDriver();
console.log(`     browser: ${driver.name}`);
let passed = 0;
let failed = 0;
const check = (name, ok, detail) => {
  if (ok) passed++; else failed++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ': ' + detail : ''}`);
};

try {
  for (const spec of reports) {
    const [file, csv, visualSpec] = spec.split(':');
    const expectedVisuals = visualSpec === undefined ? 0 : Number(visualSpec);
    const label = basename(file);
    const started = Date.now();
    const errors = [];
    const requests = [];
    const url = pathToFileURL(resolve(file)).href;
    const page = await driver.open(url, errors, requests);
    const ready = await page.waitFor(() => window.geotraj && window.geotraj.ready, 30000);
    check(`${label}: window.geotraj.ready`, ready);
    if (!ready) {
      check(`${label}: no console errors`, errors.length === 0, errors.join(' | '));
      await page.close();
      continue;
    }
    const canvas = { screenshot: () => page.canvasShot() };
    const shot0 = await canvas.screenshot();
    writeFileSync(`${shotDir}/${label}.t0.png`, shot0);
    await page.pageShot(`${shotDir}/${label}.png`);
    const png0 = decodePng(shot0);
    const variance = greyVariance(png0);
    check(`${label}: the 3D canvas is drawn (grey variance ${variance.toFixed(1)} > ${MIN_VARIANCE})`, variance > MIN_VARIANCE);

    const ends = await page.evaluate(() => {
      const g = window.geotraj;
      const n = g.frames;
      g.setTime(0);
      const drawn0 = g.toolPositionDrawn();
      g.setTime(g.duration);
      const drawn1 = g.toolPositionDrawn();
      return { n, duration: g.duration, drawn0, drawn1, data0: g.toolPositionData(0), data1: g.toolPositionData(n - 1), t1: g.frameTime(n - 1) };
    });
    check(`${label}: the last frame is at the end of the move`, Math.abs(ends.t1 - ends.duration) < 1e-12, `${ends.t1} vs ${ends.duration}`);
    const e0 = distance(ends.drawn0, ends.data0);
    const e1 = distance(ends.drawn1, ends.data1);
    check(`${label}: drawn tool at t = 0 is the data's FK position`, e0 <= TOLERANCE, `${e0.toExponential(2)} m`);
    check(`${label}: drawn tool at t = T is the data's FK position`, e1 <= TOLERANCE, `${e1.toExponential(2)} m`);
    if (csv) {
      const [c0, c1] = csvEnds(csv);
      const d0 = distance(ends.drawn0, c0);
      const d1 = distance(ends.drawn1, c1);
      check(`${label}: drawn tool at t = 0 is the CSV's tool position`, d0 <= TOLERANCE, `${d0.toExponential(2)} m`);
      check(`${label}: drawn tool at t = T is the CSV's tool position`, d1 <= TOLERANCE, `${d1.toExponential(2)} m`);
    }

    // URDF visuals: as many as expected, each drawn where FK puts it, and visible.
    const vis = await page.evaluate(() => {
      const g = window.geotraj;
      g.setTime(0);
      const drawn0 = g.visualPointsDrawn();
      g.setTime(g.duration);
      const drawn1 = g.visualPointsDrawn();
      return { count: g.visualCount, drawn0, drawn1, data0: g.visualPointsData(0), data1: g.visualPointsData(1) };
    });
    check(`${label}: ${expectedVisuals} URDF visuals drawn`, vis.count === expectedVisuals && vis.data0.length === expectedVisuals, `${vis.count} meshes, ${vis.data0.length} in the data`);
    if (expectedVisuals > 0) {
      const worst = (drawn, want) => Math.max(...drawn.map((p, k) => (want[k] ? distance(p, want[k]) : Infinity)));
      const v0 = worst(vis.drawn0, vis.data0);
      const v1 = worst(vis.drawn1, vis.data1);
      check(`${label}: drawn visuals at t = 0 are at their FK positions`, v0 <= TOLERANCE, `worst ${v0.toExponential(2)} m`);
      check(`${label}: drawn visuals at t = T are at their FK positions`, v1 <= TOLERANCE, `worst ${v1.toExponential(2)} m`);
      const moved = Math.max(...vis.drawn0.map((p, k) => distance(p, vis.drawn1[k])));
      check(`${label}: the visuals move with the arm`, moved > 1e-3, `${(moved * 1e3).toFixed(1)} mm`);
      await page.evaluate(() => window.geotraj.setTime(0));
      const withVisuals = decodePng(await canvas.screenshot());
      await page.evaluate(() => window.geotraj.showVisuals(false));
      const without = decodePng(await canvas.screenshot());
      await page.evaluate(() => window.geotraj.showVisuals(true));
      const changed = changedFraction(withVisuals, without);
      check(`${label}: the visuals are in the picture`, changed > 0.005, `${(changed * 100).toFixed(2)} % of pixels`);
    }

    // The slider, as a person moves it: to the start, then to the middle.
    await page.setSlider('0');
    await page.evaluate(nextFrames);
    const before = await page.evaluate(() => window.geotraj.toolPositionDrawn());
    const canvasBefore = decodePng(await canvas.screenshot());
    await page.setSlider(String(ends.duration / 2));
    await page.evaluate(nextFrames);
    const after = await page.evaluate(() => ({ p: window.geotraj.toolPositionDrawn(), t: window.geotraj.time() }));
    const shotMid = await canvas.screenshot();
    writeFileSync(`${shotDir}/${label}.mid.png`, shotMid);
    const moved = distance(before, after.p);
    const changed = changedFraction(canvasBefore, decodePng(shotMid));
    check(`${label}: the slider sets the time`, Math.abs(after.t - ends.duration / 2) < 1e-9, `t = ${after.t}`);
    check(`${label}: the slider moves the drawn tool`, moved > 1e-3, `${(moved * 1e3).toFixed(2)} mm`);
    check(`${label}: the slider changes the picture`, changed > 0.001, `${(changed * 100).toFixed(2)} % of pixels`);

    // Space plays: the time advances by itself.
    await page.evaluate(() => window.geotraj.setTime(0));
    await page.press('Space');
    await new Promise((r) => setTimeout(r, 400));
    await page.press('Space');
    const played = await page.evaluate(() => window.geotraj.time());
    check(`${label}: space plays and pauses`, played > 0 && played < ends.duration, `t = ${played.toFixed(3)} s`);
    await page.press('ArrowRight');
    const stepped = await page.evaluate(() => window.geotraj.time());
    check(`${label}: an arrow steps forward`, stepped > played, `t = ${stepped.toFixed(3)} s`);

    const charts = await page.evaluate(() => document.querySelectorAll('.chart canvas').length);
    check(`${label}: charts drawn`, charts >= 2, `${charts} chart canvases`);
    // Hovering a chart shows the values under the cursor in its legend.
    await page.hover('.chart .u-over');
    const shown = await page.evaluate(() => [...document.querySelector('.chart').querySelectorAll('.u-legend .u-value')].map((e) => e.textContent));
    const numbers = shown.filter((v) => Number.isFinite(Number(v)));
    check(`${label}: hovering a chart shows values`, numbers.length >= 2, shown.join(', '));
    check(`${label}: no console errors`, errors.length === 0, errors.join(' | '));
    check(`${label}: no network request`, requests.length === 0, requests.join(' '));
    console.log(`     ${label}: ${((Date.now() - started) / 1000).toFixed(1)} s`);
    await page.close();
  }
} finally {
  await driver.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
