// RideLab browser smoke test: serves dist/ from a sub-path, loads it in headless Debian Chromium (playwright-core),
// checks console/requests/canvas/no test-only panic export/offline start, and writes screenshots to
// tests/browser/artifacts/ (the panic box itself is checked on the test build by run.mjs).
//
// It runs on the published build (no widget locator): it also checks the typed handle `window.ridelab` there, and
// that no trace of the test-only `widgetRect` is in the handle, the .js glue, the .wasm or the .d.ts.
//
// Run: scripts/smoke-web.sh (builds first), or `node tests/browser/smoke.mjs` with an existing dist/.
// Env: RIDELAB_DIST (default dist), RIDELAB_SMOKE_PORT (default 8765), CHROMIUM (default /usr/bin/chromium).
import { execFileSync, spawn } from "node:child_process";
import { cpSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, symlinkSync, unlinkSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { gzipSync } from "node:zlib";
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS, firstFrameProbe, notBlank, pictureStats } from "./common.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const dist = resolve(root, process.env.RIDELAB_DIST || "dist");
const port = Number(process.env.RIDELAB_SMOKE_PORT || 8765);
const artifacts = join(here, "artifacts");
mkdirSync(artifacts, { recursive: true });

const results = [];
function check(name, ok, detail = "") {
  results.push({ name, ok: !!ok, detail });
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? ` - ${detail}` : ""}`);
}

// --- bundle size -------------------------------------------------------------------------------
const distFiles = readdirSync(dist);
const wasmName = distFiles.find((f) => f.endsWith(".wasm"));
const jsName = distFiles.find((f) => /^ridelab-.*\.js$/.test(f));
const wasmBytes = readFileSync(join(dist, wasmName));
const size = {
  wasm: wasmName,
  wasm_raw: wasmBytes.length,
  wasm_gzip9: gzipSync(wasmBytes, { level: 9 }).length,
  js_raw: statSync(join(dist, jsName)).size,
  js_gzip9: gzipSync(readFileSync(join(dist, jsName)), { level: 9 }).length,
};
console.log(`size: ${JSON.stringify(size)}`);
const dtsName = distFiles.find((f) => f.endsWith(".d.ts"));
const dts = dtsName ? readFileSync(join(dist, dtsName), "utf8") : "";
const noLocator = (text) => !/widgetrect/i.test(text);

// --- static server: dist/ is served at /some/sub/path/ to prove the relative URLs ------------------
const siteRoot = mkdtempSync(join(tmpdir(), "ridelab-site-"));
mkdirSync(join(siteRoot, "some/sub"), { recursive: true });
symlinkSync(dist, join(siteRoot, "some/sub/path"));
const base = `http://127.0.0.1:${port}/some/sub/path/`;
let server;
function startServer() {
  server = spawn("python3", [join(root, "scripts/serve.py"), "--dir", siteRoot, "--port", String(port)], {
    stdio: ["ignore", "pipe", "pipe"],
  });
  server.stderr.on("data", () => {}); // access log
  return new Promise((ok, fail) => {
    server.stdout.once("data", ok);
    server.once("exit", (code) => fail(new Error(`server exited ${code}`)));
  });
}
function stopServer() {
  return new Promise((ok) => {
    if (!server || server.exitCode !== null) return ok();
    server.once("exit", ok);
    server.kill("SIGTERM");
  });
}

// --- browser ---------------------------------------------------------------------------------------
const userDataDir = mkdtempSync(join(tmpdir(), "ridelab-chromium-"));
const args = CHROMIUM_ARGS;



async function waitForFirstFrame(page, timeoutMs = 60000) {
  await page.waitForFunction(() => window.__ridelab && window.__ridelab.firstDraw !== null, null, { timeout: timeoutMs });
  // give egui a couple of frames (fonts, layout) before the screenshot
  await page.waitForTimeout(500);
  return page.evaluate(() => window.__ridelab);
}

let context;
try {
  await startServer();
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args,
    viewport: { width: 1024, height: 640 },
  });
  context.setDefaultTimeout(60000);
  const analysis = await context.newPage();

  const consoleErrors = [];
  const foreign = [];
  const requested = [];
  context.on("request", (req) => {
    const u = new URL(req.url());
    requested.push(u.pathname);
    if (!["data:", "blob:"].includes(u.protocol) && u.hostname !== "127.0.0.1") foreign.push(req.url());
  });
  const watch = (page, sink) => {
    page.on("console", (m) => m.type() === "error" && sink.push(m.text()));
    page.on("pageerror", (e) => sink.push("pageerror: " + e.message));
  };

  // 1. first visit
  const page = await context.newPage();
  watch(page, consoleErrors);
  await page.addInitScript(firstFrameProbe);
  const t0 = Date.now();
  await page.goto(base, { waitUntil: "load" });
  const timing = await waitForFirstFrame(page);
  const wall = Date.now() - t0;
  const nav = await page.evaluate(() => {
    const n = performance.getEntriesByType("navigation")[0];
    return { domContentLoaded: n.domContentLoadedEventEnd, load: n.loadEventEnd };
  });
  console.log(`timing (ms since navigation start): ${JSON.stringify({ ...nav, ...timing, wall_to_first_frame_plus_500: wall })}`);
  const dom = await page.evaluate(() => ({
    loading: !!document.getElementById("ridelab_loading"),
    errorHidden: document.getElementById("ridelab_error").hidden,
    canvas: (() => {
      const c = document.getElementById("ridelab_canvas");
      return { w: c.width, h: c.height, hidden: c.hidden };
    })(),
  }));
  check("loading message removed once the app runs", !dom.loading);
  check("error box stays hidden", dom.errorHidden);
  check("canvas has a drawing buffer", dom.canvas.w > 0 && dom.canvas.h > 0, `${dom.canvas.w}x${dom.canvas.h}`);
  const shot1 = await page.screenshot({ path: join(artifacts, "first-visit.png") });
  const stats1 = await pictureStats(analysis, shot1);
  check("first visit: screenshot is not blank", notBlank(stats1), JSON.stringify(stats1));

  // (input through the canvas is checked by run.mjs on the test build, at the slider's position from the locator)

  // 1b. the typed handle of the published build, without the test-only locator
  const api = await page.evaluate(() => {
    const h = window.ridelab;
    const methods = ["summary", "params", "settings", "set", "study", "notices", "lastRunMs", "tuneProgress", "assessRecord", "recordSummary"];
    let thrown = null;
    try {
      h.set("k_seat", -1);
    } catch (e) {
      thrown = { isError: e instanceof Error, message: e.message };
    }
    return {
      typed: h instanceof window.wasmBindings.RideLab,
      missing: methods.filter((m) => typeof h[m] !== "function"),
      locator: "widgetRect" in h,
      version: h.version,
      road: JSON.parse(h.summary()).road,
      kSeat: JSON.parse(h.params()).k_seat,
      thrown,
    };
  });
  check(
    "window.ridelab is a RideLab (wasm-bindgen class) with summary, params, settings, set, study, notices, lastRunMs, tuneProgress, assessRecord, recordSummary, version",
    api.typed && api.missing.length === 0 && typeof api.version === "string" && api.road === "paper1" && api.kSeat === 8000,
    `typed ${api.typed}, missing [${api.missing}], v${api.version}, ${api.road}, k_seat ${api.kSeat}`,
  );
  check("… set(\"k_seat\", -1) throws an Error naming the field", api.thrown?.isError && /k_seat/.test(api.thrown.message), api.thrown?.message || "did not throw");
  check(
    "the published build has no widget locator (not in the handle, the .js glue, the .wasm)",
    !api.locator && noLocator(readFileSync(join(dist, jsName), "utf8")) && noLocator(wasmBytes.toString("latin1")),
  );
  check(
    "the TypeScript declarations (.d.ts) declare class RideLab with the handle's members, no widgetRect",
    /export class RideLab \{/.test(dts) &&
      ["summary(): string;", "set(name: string, value: number | string): void;", 'study(dt?: number | "auto"): string;', 'studyAsync(dt?: number | "auto", options?: {workers?: number}): Promise<string>;', "lastRunMs(): number;", "tuneProgress(): number;", "assessRecord(csvText: string): string;", "recordSummary(): string;", "readonly version: string;"].every((m) => dts.includes(m)) &&
      noLocator(dts),
    dtsName || "no .d.ts in dist/",
  );

  // 2. the service worker takes over and precaches the shell
  const sw = await page.evaluate(async () => {
    const reg = await navigator.serviceWorker.ready;
    for (let i = 0; i < 100 && !navigator.serviceWorker.controller; i++) await new Promise((r) => setTimeout(r, 100));
    const names = await caches.keys();
    const cache = await caches.open(names.find((n) => n.startsWith("ridelab-shell-")));
    const keys = (await cache.keys()).map((r) => new URL(r.url).pathname);
    return { scope: reg.scope, controlled: !!navigator.serviceWorker.controller, names, keys };
  });
  check("service worker controls the page", sw.controlled, sw.scope);
  check(
    "versioned cache precaches index.html, .js, .wasm, manifest, icons",
    sw.names.length === 1 &&
      sw.names[0] !== "ridelab-shell-dev" &&
      ["index.html", ".js", ".wasm", "manifest.webmanifest", "icon.svg"].every((s) => sw.keys.some((k) => k.endsWith(s))),
    `${sw.names.join(",")}: ${sw.keys.length} entries`,
  );

  // 3. the test-only panic export is not in the published bundle (run.mjs checks the panic box on the
  // test build, dist-test/, where it is)
  const panicPage = await context.newPage();
  const panicErrors = [];
  watch(panicPage, panicErrors);
  await panicPage.addInitScript(firstFrameProbe);
  await panicPage.goto(base);
  await waitForFirstFrame(panicPage);
  const exported = await panicPage.evaluate(() => Object.keys(window.wasmBindings || {}).filter((k) => /panic/i.test(k)));
  const glue = readFileSync(join(dist, jsName), "utf8");
  check(
    "no test-only panic export in the published bundle (wasmBindings, .js glue, .d.ts)",
    exported.length === 0 && !/ridelab_test_panic/.test(glue) && !/ridelab_test_panic/.test(dts),
    exported.join(", "),
  );
  check("… and no console error on that page", panicErrors.length === 0, panicErrors.join(" | "));
  await panicPage.close();

  // 4. offline start: server stopped and the browser offline, reload -> the app still starts
  await stopServer();
  await context.setOffline(true);
  const offlineErrors = [];
  const offline = await context.newPage();
  watch(offline, offlineErrors);
  await offline.addInitScript(firstFrameProbe);
  await offline.goto(base, { waitUntil: "load" });
  const offTiming = await waitForFirstFrame(offline);
  await offline.reload({ waitUntil: "load" });
  const offTiming2 = await waitForFirstFrame(offline);
  console.log(`offline timing: ${JSON.stringify({ visit: offTiming, reload: offTiming2 })}`);
  const shot2 = await offline.screenshot({ path: join(artifacts, "offline-reload.png") });
  const stats2 = await pictureStats(analysis, shot2);
  check("offline reload: the app starts (screenshot not blank)", notBlank(stats2), JSON.stringify(stats2));
  check("offline reload: no console errors", offlineErrors.length === 0, offlineErrors.join(" | "));

  // 5. a new build replaces the cache: serve a copy of dist/ with a changed index.html, re-stamped sw.js
  const dist2 = join(siteRoot, "dist2");
  cpSync(dist, dist2, { recursive: true, dereference: true });
  writeFileSync(join(dist2, "index.html"), readFileSync(join(dist2, "index.html"), "utf8") + "\n<!-- next build -->\n");
  cpSync(join(root, "assets/sw.js"), join(dist2, "sw.js"));
  execFileSync("node", [join(root, "scripts/stamp-sw.mjs"), dist2], { stdio: "ignore" });
  unlinkSync(join(siteRoot, "some/sub/path"));
  symlinkSync(dist2, join(siteRoot, "some/sub/path"));
  await context.setOffline(false);
  await startServer();
  const oldCache = sw.names[0];
  await offline.reload({ waitUntil: "load" });
  const update = await offline.evaluate(async (old) => {
    const reg = await navigator.serviceWorker.getRegistration();
    await reg.update();
    for (let i = 0; i < 100; i++) {
      const names = await caches.keys();
      if (names.length === 1 && names[0] !== old) return names;
      await new Promise((r) => setTimeout(r, 100));
    }
    return caches.keys();
  }, oldCache);
  check("a new build gets a new cache and the old one is deleted", update.length === 1 && update[0] !== oldCache, `${oldCache} -> ${update.join(",")}`);

  check("first visit: no console errors", consoleErrors.length === 0, consoleErrors.join(" | "));
  check("no request to a host other than 127.0.0.1", foreign.length === 0, foreign.join(" "));
  writeFileSync(
    join(artifacts, "summary.json"),
    JSON.stringify({ size, timing, nav, offline: offTiming2, sw, requested: [...new Set(requested)] }, null, 2),
  );
} catch (err) {
  check("smoke test ran to the end", false, err.stack || String(err));
} finally {
  if (context) await context.close();
  await stopServer();
  rmSync(userDataDir, { recursive: true, force: true });
  rmSync(siteRoot, { recursive: true, force: true });
}

const failed = results.filter((r) => !r.ok).length;
console.log(`${results.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
