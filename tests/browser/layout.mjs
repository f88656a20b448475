// RideLab browser layout test: dist/ in headless Debian Chromium at a phone (390 x 844, mobile emulation,
// touch, devicePixelRatio 3), a tablet (768 x 1024, touch, dpr 2), a laptop / classroom projector (1280 x 720),
// a full-HD projector (1920 x 1080) and in presentation mode (1280 x 720, #present=1), read through
// `window.ridelab.layout()` (the rectangles of the controls, plots and readout as the app drew them).
//
// Run: `node tests/browser/layout.mjs` with an existing dist/ (run.mjs runs it as a child process and counts its
// checks). Env: RIDELAB_DIST (default dist), RIDELAB_LAYOUT_PORT (default: a free port), CHROMIUM (default /usr/bin/chromium).
//
// Checks: the plots' share of the screen at each size, nothing outside the viewport and no horizontal scroll, touch
// targets, a finger drag on the speed slider in the phone's controls sheet changes the run, a swipe scrolls the
// controls, a tap switches tabs, the arrow keys step the speed in presentation mode, "Save picture" downloads a PNG
// named after the run, no console errors. Figures: the layout() rectangles at each size and the phone's first frame
// (normal and with the CPU throttled 4x). Screenshots: tests/browser/artifacts/layout-*.png.
import { spawn } from "node:child_process";
import { createServer } from "node:net";
import { mkdirSync, readFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS, firstFrameProbe, notBlank, pictureStats } from "./common.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const dist = resolve(root, process.env.RIDELAB_DIST || "dist");
// A free port on 127.0.0.1 unless told.
const port = Number(process.env.RIDELAB_LAYOUT_PORT) || await new Promise((ok, fail) => {
  const s = createServer();
  s.once("error", fail);
  s.listen(0, "127.0.0.1", () => {
    const { port } = s.address();
    s.close(() => ok(port));
  });
});
const artifacts = join(here, "artifacts");
mkdirSync(artifacts, { recursive: true });

const results = [];
function check(name, ok, detail = "") {
  results.push({ name, ok: !!ok, detail });
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? ` - ${detail}` : ""}`);
}
function figure(name, value) {
  console.log(`figure: ${name}: ${typeof value === "string" ? value : JSON.stringify(value)}`);
}
const J = (s) => JSON.parse(s);

const server = spawn("python3", [join(root, "scripts/serve.py"), "--dir", dist, "--port", String(port)], { stdio: ["ignore", "pipe", "pipe"] });
server.stderr.on("data", () => {}); // access log
await new Promise((ok, fail) => {
  server.stdout.once("data", ok);
  server.once("exit", (code) => fail(new Error(`server exited ${code}`)));
});
const base = `http://127.0.0.1:${port}/`;

const PHONE = { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, deviceScaleFactor: 3 };
const TABLET = { viewport: { width: 768, height: 1024 }, isMobile: true, hasTouch: true, deviceScaleFactor: 2 };
const LAPTOP = { viewport: { width: 1280, height: 720 } };
const PROJECTOR = { viewport: { width: 1920, height: 1080 } };

let browser;
const consoleErrors = [];
const frames = (page, n = 3) =>
  page.evaluate((n) => new Promise((r) => { const f = (k) => (k ? requestAnimationFrame(() => f(k - 1)) : r()); f(n); }), n);

async function open(options, hash = "", throttle = 0) {
  const context = await browser.newContext(options);
  context.setDefaultTimeout(90000);
  await context.addInitScript(firstFrameProbe);
  const page = await context.newPage();
  page.on("console", (m) => m.type() === "error" && consoleErrors.push(m.text()));
  page.on("pageerror", (e) => consoleErrors.push("pageerror: " + e.message));
  if (throttle) {
    const cdp = await context.newCDPSession(page);
    await cdp.send("Emulation.setCPUThrottlingRate", { rate: throttle });
  }
  await page.goto(base + hash, { waitUntil: "load" });
  await page.waitForFunction(() => window.ridelab && window.__ridelab && window.__ridelab.firstDraw !== null, null, { timeout: 90000 });
  const firstDraw = await page.evaluate(() => window.__ridelab.firstDraw);
  await page.waitForTimeout(400);
  await frames(page);
  return { context, page, firstDraw };
}
const layout = async (page) => J(await page.evaluate(() => window.ridelab.layout()));
const rect = (page, text) => page.evaluate((t) => window.ridelab.widgetRect(t), text);
const centre = (r) => ({ x: r.x + r.width / 2, y: r.y + r.height / 2 });
const fmt = (r) => (r ? `${r.x.toFixed(0)},${r.y.toFixed(0)} ${r.width.toFixed(0)}x${r.height.toFixed(0)}` : "null");

/// The checks every size gets; returns the layout.
async function common(name, page, want) {
  const L = await layout(page);
  const vp = await page.evaluate(() => ({
    w: innerWidth,
    h: innerHeight,
    scrollW: Math.max(document.documentElement.scrollWidth, document.body.scrollWidth),
    dpr: devicePixelRatio,
  }));
  figure(`layout() at ${name} ${vp.w}x${vp.h} (dpr ${vp.dpr})`, { mode: L.mode, present: L.present, touch: L.touch, ...L.regions });
  check(`${name}: layout() mode is ${want.mode}${want.present ? " (presenting)" : ""}`, L.mode === want.mode && L.present === !!want.present, `${L.mode}, present ${L.present}`);
  check(
    `${name}: egui points are CSS px (layout().screen is the viewport at dpr ${vp.dpr})`,
    Math.abs(L.screen.width - vp.w) < 1 && Math.abs(L.screen.height - vp.h) < 1,
    `${fmt(L.screen)} vs ${vp.w}x${vp.h}`,
  );
  const p = L.regions.plots;
  if (want.width) check(`${name}: the plots span at least ${want.width * 100} % of the width`, p && p.width >= want.width * vp.w, `${fmt(p)}: ${p ? ((100 * p.width) / vp.w).toFixed(0) : 0} %`);
  if (want.height) check(`${name}: the plots fill at least ${(want.height * 100).toFixed(0)} % of the height (first screen)`, p && p.height >= want.height * vp.h, `${p ? ((100 * p.height) / vp.h).toFixed(0) : 0} %`);
  if (want.area) check(`${name}: the plots take at least ${want.area * 100} % of the screen`, p && p.width * p.height >= want.area * vp.w * vp.h, `${p ? ((100 * p.width * p.height) / (vp.w * vp.h)).toFixed(0) : 0} %`);
  const out = Object.entries(L.regions).filter(([, r]) => r && (r.x < -0.5 || r.y < -0.5 || r.x + r.width > vp.w + 0.5 || r.y + r.height > vp.h + 0.5));
  check(`${name}: every region lies inside the viewport`, out.length === 0, out.map(([k, r]) => `${k} ${fmt(r)}`).join("; "));
  check(`${name}: no horizontal scroll of the page`, vp.scrollW <= vp.w, `scrollWidth ${vp.scrollW}, width ${vp.w}`);
  if (want.touch !== undefined) check(`${name}: touch-sized targets ${want.touch ? "on" : "off"}`, L.touch === want.touch);
  const png = await page.screenshot({ path: join(artifacts, `layout-${name}.png`) });
  check(`${name}: the screenshot is not blank`, notBlank(await pictureStats(page, png)));
  return L;
}

/// A finger on the canvas through the DevTools protocol, frames between each event.
async function touchDrag(page, cdp, from, to, steps = 8) {
  const point = (p) => [{ x: p.x, y: p.y, id: 1, radiusX: 4, radiusY: 4, force: 1 }];
  await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: point(from) });
  await frames(page, 2);
  for (let i = 1; i <= steps; i++) {
    const p = { x: from.x + ((to.x - from.x) * i) / steps, y: from.y + ((to.y - from.y) * i) / steps };
    await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: point(p) });
    await frames(page, 2);
  }
  await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  await frames(page, 3);
}
async function tap(page, text) {
  const r = await rect(page, text);
  const box = r?.rect || r?.label;
  if (!box) throw new Error(`no "${text}" on the screen`);
  await page.touchscreen.tap(box.x + box.width / 2, box.y + box.height / 2);
  await page.waitForTimeout(150);
  await frames(page);
  return box;
}

try {
  browser = await chromium.launch({ executablePath: process.env.CHROMIUM || "/usr/bin/chromium", headless: true, args: CHROMIUM_ARGS });

  // --- phone ---------------------------------------------------------------------------------------------------
  {
    const { context, page, firstDraw } = await open(PHONE);
    figure("phone 390x844 dpr 3, first frame (ms since navigation start)", Math.round(firstDraw));
    const L = await common("phone", page, { mode: "phone", width: 0.9, height: 1 / 3, touch: true });
    check("phone: the controls wait behind their button", L.regions.controls === null);
    check("phone: the readout strip lies under the plots", L.regions.readout && L.regions.plots && L.regions.readout.y >= L.regions.plots.y + L.regions.plots.height - 1, fmt(L.regions.readout));
    const controls = await rect(page, "Controls");
    check("phone: \"Controls\" is a touch-sized button (>= 44 px high)", controls?.rect && controls.rect.height >= 43.5, fmt(controls?.rect));

    // The sheet, a finger on the speed slider (the row under the name and field), a swipe through the inputs.
    await tap(page, "Controls");
    const L2 = await common("phone-controls", page, { mode: "phone", width: 0.9 });
    check("phone: a tap on \"Controls\" opens the sheet", L2.regions.controls !== null, fmt(L2.regions.controls));
    const cdp = await context.newCDPSession(page);
    const speed = await rect(page, "speed_kmh");
    const sheet = L2.regions.controls;
    if (speed?.label && sheet) {
      const rowBottom = Math.max(speed.label.y + speed.label.height, speed.rect ? speed.rect.y + speed.rect.height : 0);
      const y = rowBottom + 6 + 22; // item spacing, then the middle of a 44 px slider
      const x0 = speed.label.x;
      const x1 = sheet.x + sheet.width - 30;
      const at = (f) => ({ x: x0 + f * (x1 - x0), y });
      const v0 = J(await page.evaluate(() => window.ridelab.summary())).speed_kmh;
      await touchDrag(page, cdp, at(0.3), at(0.8));
      const v1 = J(await page.evaluate(() => window.ridelab.summary())).speed_kmh;
      const hash = await page.evaluate(() => location.hash);
      check("phone: a finger drag along the speed slider changes the run (to the right: faster)", v1 > v0 + 30, `${v0} -> ${v1} km/h; hash ${hash}`);
      await page.screenshot({ path: join(artifacts, "layout-phone-after-drag.png") });
    } else check("phone: the speed input is in the sheet", false, JSON.stringify(speed));
    const hint = await rect(page, "Drag a slider or type");
    const before = await rect(page, "Paper defaults");
    if (hint?.label && before?.label) {
      // (Headless Chromium: about one first swipe in three after the sheet opens moves nothing — egui saw the
      // touches but took no drag; a second swipe always scrolls. Two tries, both reported.)
      const from = centre(hint.label);
      let after, tries = 0, moved = false;
      while (!moved && tries < 2) {
        tries++;
        await touchDrag(page, cdp, from, { x: from.x, y: from.y - 220 });
        await page.waitForTimeout(300);
        after = await rect(page, "Paper defaults");
        moved = !after || !after.visible || after.label.y < before.label.y - 100;
      }
      check("phone: a swipe up scrolls the controls", moved, `"Paper defaults" at y ${before.label.y.toFixed(0)} -> ${after ? after.label.y.toFixed(0) : "scrolled away"} (swipe ${tries} of 2)`);
      await page.screenshot({ path: join(artifacts, "layout-phone-scrolled.png") });
    } else check("phone: the top of the controls is on screen", false, JSON.stringify({ hint, before }));
    await tap(page, "Close controls");
    check("phone: \"Close controls\" closes the sheet", (await layout(page)).regions.controls === null);

    // A tap switches tabs; every tab drawn (a picture of each).
    const tabs = [["Tuning", "Seat tuning map"], ["FRF", "Frequency response"], ["Modes", "Modes"], ["Animate", "Animation"], ["About", "About the model"], ["Time", "Time histories"]];
    const seen = [];
    for (const [short, full] of tabs) {
      await tap(page, short);
      await page.waitForTimeout(300);
      seen.push((await layout(page)).tab === full);
      await page.screenshot({ path: join(artifacts, `layout-phone-tab-${short.toLowerCase()}.png`) });
    }
    check("phone: a tap switches tabs (each of the six, then back to Time)", seen.every(Boolean), JSON.stringify(seen));
    await context.close();

    // First frame with the CPU throttled 4x (a mid-range phone), a fresh profile each time.
    const slow = await open(PHONE, "", 4);
    figure("phone 390x844 dpr 3, CPU throttled 4x, first frame (ms since navigation start)", Math.round(slow.firstDraw));
    check("phone, CPU 4x slower: the app draws its first frame", slow.firstDraw > 0, `${Math.round(slow.firstDraw)} ms`);
    await slow.page.screenshot({ path: join(artifacts, "layout-phone-throttled.png") });
    // A second visit (a reload, still throttled): the browser has the wasm's compiled code cached (V8 keeps the
    // optimised code of a module compiled by streaming), so nothing runs in the baseline tier. A figure, not a check.
    await slow.page.waitForTimeout(3000);
    await slow.page.reload({ waitUntil: "load" });
    await slow.page.waitForFunction(() => window.ridelab && window.__ridelab && window.__ridelab.firstDraw !== null, null, { timeout: 90000 });
    figure("phone 390x844 dpr 3, CPU throttled 4x, second visit (reload), first frame (ms since navigation start)", Math.round(await slow.page.evaluate(() => window.__ridelab.firstDraw)));
    await slow.context.close();
  }

  // --- tablet ----------------------------------------------------------------------------------------------------
  {
    const { context, page } = await open(TABLET);
    const L = await common("tablet", page, { mode: "tablet", width: 0.6, touch: true });
    check("tablet: the controls wait behind their button", L.regions.controls === null);
    await tap(page, "Controls");
    const L2 = await common("tablet-controls", page, { mode: "tablet" });
    check("tablet: a tap on \"Controls\" opens the side panel on the left", L2.regions.controls && L2.regions.controls.x + L2.regions.controls.width <= L2.regions.plots.x + 1, fmt(L2.regions.controls));
    await context.close();
  }

  // --- laptop / projector -------------------------------------------------------------------------------------------
  for (const [name, options, mode] of [["laptop", LAPTOP, "laptop"], ["projector", PROJECTOR, "projector"]]) {
    const { context, page } = await open(options);
    const L = await common(name, page, { mode, width: 0.5, height: 0.5, touch: false });
    check(`${name}: controls and readout beside the plots`, L.regions.controls && L.regions.readout && L.regions.controls.x + L.regions.controls.width <= L.regions.plots.x + 1 && L.regions.readout.x >= L.regions.plots.x + L.regions.plots.width - 1);
    if (name === "laptop") {
      // Save picture: a PNG of the canvas, named after the run.
      const r = await rect(page, "Save picture");
      const [download] = await Promise.all([page.waitForEvent("download", { timeout: 20000 }), page.mouse.click(centre(r.rect).x, centre(r.rect).y)]);
      const path = join(artifacts, "layout-saved-picture.png");
      await download.saveAs(path);
      const png = readFileSync(path);
      const sig = png.subarray(0, 8).toString("hex") === "89504e470d0a1a0a";
      const [w, h] = sig ? [png.readUInt32BE(16), png.readUInt32BE(20)] : [0, 0];
      const stats = sig ? await pictureStats(page, png) : {};
      check(
        "laptop: \"Save picture\" downloads a PNG of the view named after the run",
        download.suggestedFilename() === "ridelab-paper1-60kmh.png" && sig && w === 1280 && h === 720 && notBlank(stats),
        `${download.suggestedFilename()}, ${png.length} bytes, ${w}x${h}, ${JSON.stringify(stats)}`,
      );
      // The panels hide.
      await page.mouse.click(centre((await rect(page, "Controls")).rect).x, centre((await rect(page, "Controls")).rect).y);
      await frames(page);
      const L2 = await layout(page);
      check("laptop: \"Controls\" hides the controls and the plots widen", L2.regions.controls === null && L2.regions.plots.width > L.regions.plots.width + 200, `${fmt(L.regions.plots)} -> ${fmt(L2.regions.plots)}`);
    }
    await context.close();
  }

  // --- presentation mode ------------------------------------------------------------------------------------------
  {
    const { context, page } = await open(LAPTOP, "#present=1");
    const L = await common("present", page, { mode: "laptop", present: true, area: 0.7 });
    check("present: the editor waits behind its button", L.regions.controls === null);
    const notices = J(await page.evaluate(() => window.ridelab.notices()));
    check("present: #present=1 gives no notice and is kept in the address", notices.length === 0 && (await page.evaluate(() => location.hash)) === "#present=1", JSON.stringify(notices));
    const speed = async () => J(await page.evaluate(() => window.ridelab.summary())).speed_kmh;
    const steps = [];
    for (const key of ["ArrowRight", "ArrowRight", "ArrowLeft"]) {
      await page.keyboard.press(key);
      await frames(page);
      steps.push(await speed());
    }
    const hash = await page.evaluate(() => location.hash);
    check("present: → → ← step the speed through the paper's speeds (90, 120, 90 km/h)", steps.join() === "90,120,90", `${steps.join(", ")} km/h; hash ${hash}`);
    check("present: the address keeps present=1 with the speed", hash === "#speed_kmh=90&present=1", hash);
    await page.screenshot({ path: join(artifacts, "layout-present-90kmh.png") });
    await context.close();
  }
  check("layout: no console errors", consoleErrors.length === 0, consoleErrors.join(" | "));
} catch (err) {
  check("layout test ran to the end", false, err.stack || String(err));
} finally {
  if (browser) await browser.close();
  server.kill("SIGTERM");
}

const failed = results.filter((r) => !r.ok).length;
console.log(`${results.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
