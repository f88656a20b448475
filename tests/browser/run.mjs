// RideLab browser tests: the built site in headless Debian Chromium (playwright-core), against the native CLI.
//
// Two builds: the published site dist/ (scripts/build-web.sh) and the test build dist-test/ (scripts/build-web.sh
// --test: the same bundle plus the widget locator `window.ridelab.widgetRect`, cargo feature test-locator).
// smoke.mjs checks the published dist/ (start-up, typed handle without the locator, no test-only panic export, service worker,
// offline); this file's checks drive the app through the canvas at the locator's positions, so they use dist-test/.
//
// Run: `RIDELAB_NO_BUILD=1 node tests/browser/run.mjs` (scripts/test.sh does, after both builds), or
// `node tests/browser/run.mjs` (builds both first unless RIDELAB_NO_BUILD=1).
// Env: RIDELAB_DIST (default dist-test), RIDELAB_SMOKE_DIST (default dist), CHROMIUM (default /usr/bin/chromium),
// RIDELAB_SKIP_SMOKE=1 (skip smoke.mjs), RIDELAB_SKIP_TUNE=1 (skip tune.mjs: tuneMap and the worker pool on dist-test/), RIDELAB_SKIP_LAYOUT=1 (skip layout.mjs: phone, tablet, laptop, projector and
// presentation layouts on dist-test/), RIDELAB_SKIP_LINKS=1 (skip links.mjs: bad links and stored settings on dist/),
// RIDELAB_SKIP_MONKEY=1 (skip monkey.mjs: a warm-up tour and 3 minutes of seeded random input on dist-test/;
// RIDELAB_MONKEY_SEED, default 1, replays), RIDELAB_SKIP_LANG=1 (skip lang.mjs: the five languages), RIDELAB_SKIP_A11Y=1 (skip a11y.mjs: axe-core, the accessibility
// tree and the keyboard on dist-test/, about 1.5 minutes), RIDELAB_SKIP_CLASS=1 (skip class.mjs: class links, embedding
// and the class link's QR code on dist-test/).
//
// Prints one `ok  `/`FAIL` line per check, figures as `figure: …` lines, and finally `N passed, M failed`;
// exits non-zero on any failure. Screenshots and figures.json land in tests/browser/artifacts/ (gitignored).
//
// It first runs smoke.mjs (served from a sub-path: loading message, error box, no panic export, service worker and
// its versioned cache, offline start, cache replacement by a new build) and layout.mjs (phone, tablet, laptop,
// projector and presentation mode through `layout()`, touch input, Save picture) as child processes, each on its
// own free port, and counts their checks, then checks the app through `window.ridelab` and the canvas itself.
import { execFileSync, spawn } from "node:child_process";
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { gzipSync } from "node:zlib";
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS, compareJson, firstFrameProbe, freePort, notBlank, pictureStats } from "./common.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const dist = resolve(root, process.env.RIDELAB_DIST || "dist-test");
const smokeDist = resolve(root, process.env.RIDELAB_SMOKE_DIST || "dist");
const artifacts = join(here, "artifacts");
mkdirSync(artifacts, { recursive: true });

const results = [];
function check(name, ok, detail = "") {
  results.push({ name, ok: !!ok, detail });
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? ` - ${detail}` : ""}`);
}
const figures = {};
function figure(name, value) {
  figures[name] = value;
  console.log(`figure: ${name}: ${typeof value === "string" ? value : JSON.stringify(value)}`);
}

// --- build (unless told not to) and the native reference ------------------------------------------
if (process.env.RIDELAB_NO_BUILD !== "1") {
  execFileSync(join(root, "scripts/build-web.sh"), { stdio: "inherit" });
  execFileSync(join(root, "scripts/build-web.sh"), ["--test"], { stdio: "inherit" });
}
const native = join(root, "target/release/ridelab");
if (!existsSync(native)) {
  console.log("building the native CLI (cargo build --release)");
  execFileSync("cargo", ["build", "--release"], { cwd: root, stdio: "inherit" });
}
function nativeReport(...args) {
  return JSON.parse(execFileSync(native, ["report", "--format", "json", ...args], { encoding: "utf8", maxBuffer: 1 << 26 }));
}
const ref = {
  paper: nativeReport(),
  kSeat16000: nativeReport("--set", "k_seat=16000"),
  kSeat12000: nativeReport("--set", "k_seat=12000"),
  dt1e4: nativeReport("--dt", "1e-4"),
};
const run = (report, road, speed) => report.runs.find((r) => r.road === road && r.speed_kmh === speed);

/// Largest relative difference over every peak and every seat_comfort number; names the worst.
function compareRuns(a, b) {
  let worst = { rel: 0, what: "" };
  const cmp = (what, x, y) => {
    const rel = x === y ? 0 : Math.abs(x - y) / Math.max(Math.abs(x), Math.abs(y));
    if (!(rel <= worst.rel)) worst = { rel, what: `${what}: ${x} vs ${y}` };
  };
  const keys = new Set([...Object.keys(a.peaks || {}), ...Object.keys(b.peaks || {})]);
  for (const k of keys) cmp(`peaks.${k}`, a.peaks?.[k], b.peaks?.[k]);
  for (const k of Object.keys(b.seat_comfort)) {
    if (typeof b.seat_comfort[k] === "number") cmp(`seat_comfort.${k}`, a.seat_comfort?.[k], b.seat_comfort[k]);
    else if (a.seat_comfort?.[k] !== b.seat_comfort[k]) worst = { rel: Infinity, what: `seat_comfort.${k}: ${a.seat_comfort?.[k]} vs ${b.seat_comfort[k]}` };
  }
  if (a.road !== b.road || a.speed_kmh !== b.speed_kmh) worst = { rel: Infinity, what: `run ${a.road}@${a.speed_kmh} vs ${b.road}@${b.speed_kmh}` };
  return { ...worst, peaks: keys.size };
}
const agrees = (a, b, tol = 1e-9) => {
  const c = compareRuns(a, b);
  return [c.rel < tol, `max rel diff ${c.rel.toExponential(2)} over ${c.peaks} peaks + seat_comfort${c.rel ? ` (worst ${c.what})` : ""}`];
};

/// A 3-axis record at 200 Hz over 12 s: sines of 0.3, 0.2, 0.8 m/s² at 1.5, 2.5, 4 Hz on x, y, z, gravity on z;
/// `header` then one `row(t, [x, y, z])` a line.
function sineRecord(header, row) {
  const lines = [header];
  for (let k = 0; k <= 2400; k++) {
    const t = k / 200;
    const a = [0.3 * Math.sin(2 * Math.PI * 1.5 * t), 0.2 * Math.sin(2 * Math.PI * 2.5 * t), 9.80665 + 0.8 * Math.sin(2 * Math.PI * 4 * t)];
    lines.push(row(t, a));
  }
  return lines.join("\n") + "\n";
}

// --- sizes -----------------------------------------------------------------------------------------
function wasmSize(dir) {
  const file = readdirSync(dir).find((f) => f.endsWith(".wasm"));
  const bytes = readFileSync(join(dir, file));
  return { file, raw_bytes: bytes.length, raw_kib: +(bytes.length / 1024).toFixed(1), gzip9_bytes: gzipSync(bytes, { level: 9 }).length };
}
const published = existsSync(smokeDist) ? wasmSize(smokeDist) : null;
const tested = wasmSize(dist);
figure("wasm size (published dist/)", published || "no dist/");
figure("wasm size (test build with the locator)", tested);
if (published) figure("the locator's cost in the bundle (bytes)", tested.raw_bytes - published.raw_bytes);

// --- 1. the smoke and layout tests (each its own server and browser) -----------------------------------------
async function child(script, prefix, portVar, childDist) {
  const childPort = await freePort();
  const out = await new Promise((ok) => {
    const proc = spawn(process.execPath, [join(here, script)], {
      env: { ...process.env, [portVar]: String(childPort), RIDELAB_DIST: childDist },
      stdio: ["ignore", "pipe", "inherit"],
    });
    let text = "";
    proc.stdout.on("data", (d) => (text += d));
    proc.on("exit", (code) => ok({ text, code }));
  });
  let counted = 0;
  for (const line of out.text.split("\n")) {
    const m = /^(ok  |FAIL) (.*)$/.exec(line);
    if (m) {
      counted++;
      check(`${prefix}: ${m[2]}`, m[1] === "ok  ");
    } else if (line.startsWith("figure: ")) {
      const f = /^figure: (.*?): (.*)$/.exec(line);
      if (f) figure(`${prefix}: ${f[1]}`, (() => { try { return JSON.parse(f[2]); } catch { return f[2]; } })());
    } else if (line.startsWith("timing") || line.startsWith("offline timing")) {
      console.log(`${prefix} ${line}`);
    }
  }
  check(`${prefix}: ${script} ran and exited 0`, out.code === 0 && counted > 0, `exit ${out.code}, ${counted} checks`);
}
// smoke.mjs checks the published site; layout.mjs finds widgets with the locator, so it runs on the test build.
if (process.env.RIDELAB_SKIP_SMOKE !== "1") await child("smoke.mjs", "smoke", "RIDELAB_SMOKE_PORT", smokeDist);
if (process.env.RIDELAB_SKIP_LAYOUT !== "1") await child("layout.mjs", "layout", "RIDELAB_LAYOUT_PORT", dist);
// links.mjs: bad links and stored settings never break the page (the published site).
if (process.env.RIDELAB_SKIP_LINKS !== "1") await child("links.mjs", "links", "RIDELAB_LINKS_PORT", smokeDist);
// tune.mjs: window.ridelab.tuneMap against `ridelab tune --json`, the worker pool (workers 1 vs N, the same JSON), the
// tuning view on the workers, the one-thread fallback, the no-SIMD message; the map's timings as figures.
if (process.env.RIDELAB_SKIP_TUNE !== "1") await child("tune.mjs", "tune", "RIDELAB_TUNE_PORT", dist);
// lang.mjs: the five languages by link, the browser's language, kept after a reload, precached; each first screen.
if (process.env.RIDELAB_SKIP_LANG !== "1") await child("lang.mjs", "lang", "RIDELAB_LANG_PORT", dist);
// class.mjs: class links and embedding — a course page on another origin embeds the page (ridelab:ready, :run,
// :set, :error), a controls=/reveal= link, the "Share with class" QR code read back with jsQR.
if (process.env.RIDELAB_SKIP_CLASS !== "1") await child("class.mjs", "class", "RIDELAB_CLASS_PORT", dist);
// a11y.mjs: axe-core, Chromium's accessibility tree and the keyboard alone (the DOM mirror, src/web/a11y).
if (process.env.RIDELAB_SKIP_A11Y !== "1") await child("a11y.mjs", "a11y", "RIDELAB_A11Y_PORT", dist);
// monkey.mjs: a warm-up tour, then three minutes of seeded random input and file drops on the test build (it
// finds tabs with the locator); no panic, no console error, memory flat after the first minute. The seed is fixed
// here (RIDELAB_MONKEY_SEED, default 1) so that a red run replays; RIDELAB_SKIP_MONKEY=1 skips it.
if (process.env.RIDELAB_SKIP_MONKEY !== "1") {
  process.env.RIDELAB_MONKEY_SEED ||= "1";
  await child("monkey.mjs", "monkey", "RIDELAB_MONKEY_PORT", dist);
}

// --- 2. this file's checks: one server at a random free port on 127.0.0.1 ----------------------------------
const port = await freePort();
const base = `http://127.0.0.1:${port}/`;
const server = spawn("python3", [join(root, "scripts/serve.py"), "--dir", dist, "--port", String(port)], { stdio: ["ignore", "pipe", "pipe"] });
server.stderr.on("data", () => {}); // access log
await new Promise((ok, fail) => {
  server.stdout.once("data", ok);
  server.once("exit", (code) => fail(new Error(`server exited ${code}`)));
});

const userDataDir = mkdtempSync(join(tmpdir(), "ridelab-chromium-"));
const args = CHROMIUM_ARGS;



async function openApp(page, url) {
  await page.goto(url, { waitUntil: "load" });
  await page.waitForFunction(() => window.ridelab && window.__ridelab && window.__ridelab.firstDraw !== null, null, { timeout: 60000 });
  await page.waitForTimeout(300); // a few frames: fonts, layout
}
const J = (s) => JSON.parse(s);

let context;
try {
  context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args,
    viewport: { width: 1600, height: 1000 },
  });
  context.setDefaultTimeout(60000);
  await context.addInitScript(firstFrameProbe);
  const consoleErrors = [];
  const foreign = [];
  context.on("request", (req) => {
    const u = new URL(req.url());
    if (!["data:", "blob:"].includes(u.protocol) && u.hostname !== "127.0.0.1") foreign.push(req.url());
  });
  context.on("page", (p) => {
    p.on("console", (m) => m.type() === "error" && consoleErrors.push(m.text()));
    p.on("pageerror", (e) => consoleErrors.push("pageerror: " + e.message));
  });

  // 2a. first visit: the handle appears, the canvas is painted
  const page = await context.newPage();
  const t0 = Date.now();
  await openApp(page, base);
  const first = await page.evaluate(() => ({ firstDraw: window.__ridelab.firstDraw, nav: performance.getEntriesByType("navigation")[0].toJSON() }));
  figure("time to first frame (ms since navigation start, first WebGL draw)", Math.round(first.firstDraw));
  figure("first visit wall time incl. 300 ms settle (ms)", Date.now() - t0);
  const handle = await page.evaluate(() => {
    const methods = ["summary", "params", "settings", "set", "study", "notices", "lastRunMs", "tuneProgress", "assessRecord", "seatOnFloor", "recordSummary", "widgetRect"];
    return {
      typed: window.ridelab instanceof window.wasmBindings.RideLab,
      missing: methods.filter((m) => typeof window.ridelab[m] !== "function"),
      version: window.ridelab.version,
    };
  });
  check(
    "window.ridelab (test build) is a RideLab with summary, params, settings, set, study, notices, lastRunMs, tuneProgress, assessRecord, seatOnFloor, recordSummary, widgetRect and version",
    handle.typed && handle.missing.length === 0 && typeof handle.version === "string" && handle.version.length > 0,
    `typed ${handle.typed}, missing [${handle.missing}], v${handle.version}`,
  );
  const shot = await page.screenshot({ path: join(artifacts, "run-first-visit.png") });
  const stats = await pictureStats(page, shot);
  check("first visit: the canvas is not blank (screenshot kept: artifacts/run-first-visit.png)", notBlank(stats), JSON.stringify(stats));

  // 2b. the default view equals the native CLI
  const def = J(await page.evaluate(() => window.ridelab.summary()));
  const nativeDefault = run(ref.paper, "paper1", 60);
  check("default view is paper1 at 60 km/h", def.road === "paper1" && def.speed_kmh === 60, `${def.road} @ ${def.speed_kmh} km/h, dt ${def.dt}`);
  check("summary() equals native `ridelab report --format json` (paper1, 60 km/h) to 1e-9", ...agrees(def, nativeDefault));
  check("summary() has the same dt as the native run", def.dt === nativeDefault.dt, `${def.dt} vs ${nativeDefault.dt}`);

  const historyBefore = await page.evaluate(() => history.length);
  // 2c. set(): a good value changes the seat figures, a bad one throws and changes nothing
  await page.evaluate(() => window.ridelab.set("k_seat", 16000));
  const stiff = J(await page.evaluate(() => window.ridelab.summary()));
  const seatChanged = stiff.peaks.x_seat !== def.peaks.x_seat && stiff.peaks.a_seat !== def.peaks.a_seat && stiff.seat_comfort.aw_rms !== def.seat_comfort.aw_rms;
  check("set(\"k_seat\", 16000) changes the seat figures", seatChanged, `x_seat ${def.peaks.x_seat} -> ${stiff.peaks.x_seat}, a_w ${def.seat_comfort.aw_rms} -> ${stiff.seat_comfort.aw_rms}`);
  check("… and equals native --set k_seat=16000 to 1e-9", ...agrees(stiff, run(ref.kSeat16000, "paper1", 60)));
  const bad = await page.evaluate(() => {
    try {
      window.ridelab.set("k_seat", -1);
      return { threw: false };
    } catch (e) {
      return { threw: true, isError: e instanceof Error, message: e.message };
    }
  });
  check("set(\"k_seat\", -1) throws an Error naming the field", bad.threw && bad.isError && /k_seat/.test(bad.message), bad.message || "did not throw");
  const kept = J(await page.evaluate(() => window.ridelab.params()));
  check("… and k_seat stays 16000 in params()", kept.k_seat === 16000, `k_seat = ${kept.k_seat}`);
  const unknown = await page.evaluate(() => { try { window.ridelab.set("nonsense", 1); return null; } catch (e) { return e.message; } });
  check("set(\"nonsense\", 1) throws", unknown !== null, unknown || "did not throw");
  await page.evaluate(() => window.ridelab.set("speed_kmh", "90"));
  const str = J(await page.evaluate(() => window.ridelab.summary()));
  check("set() takes a string value too (speed_kmh \"90\")", str.speed_kmh === 90, `speed ${str.speed_kmh}`);
  const hashNow = await page.evaluate(() => location.hash);
  check("a change writes the hash with replaceState (no new history entry)", /k_seat=16000/.test(hashNow) && /speed_kmh=90/.test(hashNow) && (await page.evaluate(() => history.length)) === historyBefore, hashNow);

  // figures: one run, and a loop of set() calls (each one re-runs the engine)
  const runMs = await page.evaluate(() => window.ridelab.lastRunMs());
  const loop = await page.evaluate(() => {
    const n = 20;
    const t = performance.now();
    for (let i = 0; i < n; i++) window.ridelab.set("k_seat", 8000 + 100 * (i % 2));
    return { n, ms_per_set: (performance.now() - t) / n, lastRunMs: window.ridelab.lastRunMs() };
  });
  figure("one run of the current scenario, lastRunMs() (paper1 @ 90 km/h, k_seat 16000)", +runMs.toFixed(2));
  figure("set() + re-run, mean of a loop of 20 (ms)", +loop.ms_per_set.toFixed(2));
  check("lastRunMs() is a positive number of milliseconds", runMs > 0 && loop.lastRunMs > 0, `${runMs}`);

  // 2d. study(): the whole paper study in wasm, the report's schema
  const studyAuto = J(await page.evaluate(() => window.ridelab.study()));
  check("study() has natural_frequencies_hz and 10 runs (paper1, paper2 × 5 speeds)", studyAuto.runs.length === 10 && studyAuto.natural_frequencies_hz.length === 8, `${studyAuto.runs.length} runs`);
  // (the vehicle now has k_seat 8100 from the loop; put the paper's back)
  await page.evaluate(() => window.ridelab.set("k_seat", 8000));
  // 3. speed: the same study in plain JavaScript (peer.js) in the same page; wasm and JS interleaved, 5 each
  // (the JS JIT warms up over the first runs), best of each.
  await page.addScriptTag({ content: readFileSync(join(here, "peer.js"), "utf8") });
  const bench = await page.evaluate(() => {
    const wasm = [], js = [];
    let ws, jsStudy;
    for (let i = 0; i < 5; i++) {
      let t = performance.now();
      ws = window.ridelab.study(1e-4);
      wasm.push(performance.now() - t);
      t = performance.now();
      jsStudy = window.ridelabPeer.paperStudy(1e-4);
      js.push(performance.now() - t);
    }
    return { wasm, js, ws, jsStudy };
  });
  const studies = [{ s: bench.ws }];
  const study = J(studies[0].s);
  const wasmMs = Math.min(...bench.wasm);
  let worstStudy = { rel: 0 };
  for (const r of study.runs) {
    const c = compareRuns(r, run(ref.dt1e4, r.road, r.speed_kmh));
    if (!(c.rel <= worstStudy.rel)) worstStudy = c;
  }
  check("study(1e-4) equals native `report --dt 1e-4` on all 10 runs to 1e-9", worstStudy.rel < 1e-9, `max rel diff ${worstStudy.rel.toExponential(2)}${worstStudy.what ? ` (${worstStudy.what})` : ""}`);
  const badStudy = await page.evaluate(() => { try { window.ridelab.study(-1); return null; } catch (e) { return e.message; } });
  check("study(-1) throws", badStudy !== null, badStudy || "did not throw");

  const peer = { ms: bench.js, s: bench.jsStudy };
  const wasmRuns = bench.wasm;
  const jsMs = Math.min(...peer.ms);
  figure("study(1e-4): wasm vs JS peer (best of 5, interleaved, ms)", { wasm_ms: +wasmMs.toFixed(1), js_ms: +jsMs.toFixed(1), js_over_wasm: +(jsMs / wasmMs).toFixed(2), wasm_runs_ms: wasmRuns.map((x) => +x.toFixed(1)), js_runs_ms: peer.ms.map((x) => +x.toFixed(1)) });
  check("study(1e-4) in wasm is at least 2x faster than the JS peer", 2 * wasmMs <= jsMs, `wasm ${wasmMs.toFixed(1)} ms, JS ${jsMs.toFixed(1)} ms (${(jsMs / wasmMs).toFixed(2)}x)`);
  let worstPeer = 0, worstAll = { rel: 0 };
  for (const r of peer.s.runs) {
    const w = study.runs.find((x) => x.road === r.road && x.speed_kmh === r.speed_kmh);
    worstPeer = Math.max(worstPeer, Math.abs(r.peaks.x_seat - w.peaks.x_seat) / Math.abs(w.peaks.x_seat));
    const c = compareRuns(r, { ...w, seat_comfort: Object.fromEntries(Object.keys(r.seat_comfort).map((k) => [k, w.seat_comfort[k]])) });
    if (!(c.rel <= worstAll.rel)) worstAll = c;
  }
  check("JS peer's peak seat displacement agrees with wasm to 1e-6 (all 10 runs)", worstPeer < 1e-6, `max rel diff ${worstPeer.toExponential(2)}`);
  figure("JS peer vs wasm, every peak and seat_comfort number (max rel diff)", `${worstAll.rel.toExponential(2)}${worstAll.what ? ` (${worstAll.what})` : ""}`);

  // 2e. settings survive a reload: set through the handle, then open the page without a hash
  await page.evaluate(() => {
    window.ridelab.set("k_seat", 9500);
    window.ridelab.set("speed_kmh", 90);
  });
  const saved = await page.evaluate(() => localStorage.getItem("ridelab.settings"));
  await page.goto("about:blank");
  await openApp(page, base);
  const afterReload = { params: J(await page.evaluate(() => window.ridelab.params())), summary: J(await page.evaluate(() => window.ridelab.summary())), hash: await page.evaluate(() => location.hash) };
  check(
    "settings survive a reload (localStorage; opened without a hash)",
    afterReload.params.k_seat === 9500 && afterReload.summary.speed_kmh === 90,
    `saved "${saved}"; after reload k_seat ${afterReload.params.k_seat}, speed ${afterReload.summary.speed_kmh}, hash "${afterReload.hash}"`,
  );

  // 2f. a deep link wins over the saved settings
  const deep = await context.newPage();
  await openApp(deep, `${base}#k_seat=12000&speed_kmh=120&road=paper2`);
  const deepParams = J(await deep.evaluate(() => window.ridelab.params()));
  const deepSummary = J(await deep.evaluate(() => window.ridelab.summary()));
  check("deep link #k_seat=12000&speed_kmh=120&road=paper2: params() has k_seat 12000", deepParams.k_seat === 12000, `k_seat ${deepParams.k_seat}`);
  check("… summary() is paper2 at 120 km/h", deepSummary.road === "paper2" && deepSummary.speed_kmh === 120, `${deepSummary.road} @ ${deepSummary.speed_kmh}`);
  check("… and equals native --set k_seat=12000 (paper2, 120 km/h) to 1e-9", ...agrees(deepSummary, run(ref.kSeat12000, "paper2", 120)));
  check("… with no notice", J(await deep.evaluate(() => window.ridelab.notices())).length === 0);
  await deep.screenshot({ path: join(artifacts, "run-deep-link.png") });
  await deep.close();

  // 2g. a garbage hash opens the defaults with a notice, drawn on the canvas
  const garbage = await context.newPage();
  await openApp(garbage, `${base}#%%%&k_seat=abc&nonsense=1`);
  const gParams = J(await garbage.evaluate(() => window.ridelab.params()));
  const gSummary = J(await garbage.evaluate(() => window.ridelab.summary()));
  const gNotices = J(await garbage.evaluate(() => window.ridelab.notices()));
  check("garbage hash: the app opens with the defaults", gParams.k_seat === 8000 && agrees(gSummary, nativeDefault)[0], `k_seat ${gParams.k_seat}, ${gSummary.road} @ ${gSummary.speed_kmh}`);
  check(
    "… and notices name the bad entries (%%%, k_seat, nonsense)",
    gNotices.length > 0 && ["%%%", "k_seat", "nonsense"].every((s) => gNotices.some((n) => n.includes(s))),
    JSON.stringify(gNotices),
  );
  const noticeRect = await garbage.evaluate((t) => window.ridelab.widgetRect(t), gNotices[0] || "Link:");
  const vp = garbage.viewportSize();
  const onScreen = (r) => r && r.x >= 0 && r.y >= 0 && r.x + r.width <= vp.width && r.y + r.height <= vp.height && r.width > 0;
  check("… the notice is drawn on the canvas, on screen (text found in the frame's shapes)", noticeRect && onScreen(noticeRect.label), JSON.stringify(noticeRect?.label));
  if (noticeRect?.label) {
    const r = noticeRect.label;
    await garbage.screenshot({ path: join(artifacts, "run-garbage-hash-notice.png"), clip: { x: 0, y: Math.max(0, r.y - 40), width: vp.width, height: Math.min(vp.height - Math.max(0, r.y - 40), r.height + 80) } });
  }
  await garbage.screenshot({ path: join(artifacts, "run-garbage-hash.png") });
  await garbage.close();

  // 2h. interaction through the canvas: the speed slider at its position in the app's layout
  await page.evaluate(() => window.ridelab.set("speed_kmh", 60));
  // egui paints only what is inside the scroll area's view: scroll the panel (wheel over a visible anchor
  // of the same panel) until the widget is drawn and wholly visible.
  async function sliderRect(p, label, anchor) {
    for (let i = 0; i < 40; i++) {
      const r = await p.evaluate((l) => window.ridelab.widgetRect(l), label);
      if (r && r.rect && r.visible) return r;
      let c = r?.clip;
      let down = r?.rect ? r.rect.y > c.y + c.height / 2 : true;
      if (!c) c = (await p.evaluate((l) => window.ridelab.widgetRect(l), anchor))?.clip;
      if (!c) return r;
      await p.mouse.move(c.x + c.width / 2, c.y + c.height / 2);
      await p.mouse.wheel(0, down ? 100 : -100);
      await p.waitForTimeout(100);
    }
    return p.evaluate((l) => window.ridelab.widgetRect(l), label);
  }
  const slider = await sliderRect(page, "speed_kmh", "k_seat");
  check("widgetRect(\"speed_kmh\") finds the speed slider on screen", slider && slider.rect && slider.visible, JSON.stringify(slider));
  if (slider?.rect) {
    const s = slider.rect;
    const y = s.y + s.height / 2;
    const at = (f) => s.x + f * s.width;
    const speedNow = async () => J(await page.evaluate(() => window.ridelab.summary())).speed_kmh;
    const v0 = await speedNow();
    await page.mouse.click(at(0.25), y);
    await page.waitForTimeout(300);
    const v1 = await speedNow();
    check("a click on the speed slider changes summary().speed_kmh", v1 !== v0, `${v0} -> ${v1} km/h (click at 25 % of the rail)`);
    // egui reads the pointer once per frame: let frames pass between press, moves and release,
    // or a slow (software GL, loaded CI) frame sees them all at once and takes a click.
    const frames = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => requestAnimationFrame(r)))));
    await page.waitForTimeout(600); // past egui's double-click window after the click above
    await page.mouse.move(at(0.25), y);
    await frames();
    await page.mouse.down();
    await frames();
    for (const f of [0.35, 0.45, 0.55, 0.65, 0.75]) {
      await page.mouse.move(at(f), y);
      await frames();
    }
    await page.mouse.up();
    await frames();
    await page.waitForTimeout(300);
    const v2 = await speedNow();
    check("a drag along the speed slider changes summary().speed_kmh (to the right: faster)", v2 > v1, `${v1} -> ${v2} km/h (drag 25 % -> 75 %)`);
    const hash = await page.evaluate(() => location.hash);
    check("… and the hash follows the slider", hash.includes(`speed_kmh=${v2}`) || hash.includes(`speed_kmh=${encodeURIComponent(String(v2))}`), hash);
    await page.screenshot({ path: join(artifacts, "run-after-slider.png") });
  }

  // 2h'. the platform requests behind the top-bar buttons, clicked on the canvas
  async function clickButton(p, text) {
    const r = await p.evaluate((t) => window.ridelab.widgetRect(t), text);
    const box = r?.rect || r?.label;
    if (!box) throw new Error(`no button "${text}" in the layout`);
    await p.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    return r;
  }
  // A tab by its full, medium or short title (the tab row uses the longest that fits on one row).
  async function clickTab(p, ...titles) {
    for (const t of titles) {
      const r = await p.evaluate((t) => window.ridelab.widgetRect(t), t);
      if (r?.rect || r?.label) return clickButton(p, t);
    }
    throw new Error(`no tab titled ${titles.join(" / ")} in the layout`);
  }
  const [download] = await Promise.all([page.waitForEvent("download", { timeout: 15000 }), clickButton(page, "Download CSV")]);
  const csvPath = join(artifacts, "download.csv");
  await download.saveAs(csvPath);
  const csv = readFileSync(csvPath, "utf8");
  const speedShown = J(await page.evaluate(() => window.ridelab.summary())).speed_kmh;
  check(
    "\"Download CSV\": a Blob download named after the run, with the CLI's columns",
    /^ridelab-paper1-.*kmh\.csv$/.test(download.suggestedFilename()) && csv.startsWith("t,x_seat,x_body,") && csv.split("\n").length > 100,
    `${download.suggestedFilename()} (${csv.length} bytes, speed ${speedShown})`,
  );
  await context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: base.replace(/\/$/, "") });
  await clickButton(page, "Copy link");
  await page.waitForTimeout(300);
  const clip = await page.evaluate(async () => ({ text: await navigator.clipboard.readText(), want: location.origin + location.pathname + location.hash }));
  check("\"Copy link\": the clipboard holds origin + path + hash", clip.text === clip.want && clip.text.includes("#"), clip.text);
  const [chooser] = await Promise.all([page.waitForEvent("filechooser", { timeout: 15000 }), clickButton(page, "Open parameters")]);
  await chooser.setFiles({ name: "test-params.json", mimeType: "application/json", buffer: Buffer.from(JSON.stringify({ k_seat: 11000, c_seat: 700 })) });
  await page.waitForFunction(() => JSON.parse(window.ridelab.params()).k_seat === 11000, null, { timeout: 10000 }).catch(() => {});
  const opened = J(await page.evaluate(() => window.ridelab.params()));
  const openNotices = J(await page.evaluate(() => window.ridelab.notices()));
  check(
    "\"Open parameters…\": the file picker's JSON reaches the app (k_seat 11000, c_seat 700, a notice)",
    opened.k_seat === 11000 && opened.c_seat === 700 && openNotices.some((n) => n.includes("test-params.json")),
    `k_seat ${opened.k_seat}, c_seat ${opened.c_seat}; ${JSON.stringify(openNotices)}`,
  );
  check("… and it is saved at once", /k_seat=11000/.test(await page.evaluate(() => localStorage.getItem("ridelab.settings"))));

  // 2h''. the other tabs: the seat-tuning map computed progressively (timed), then a look at each
  await clickTab(page, "Tuning map", "Tuning"); // "Seat tuning map", "Tuning map" or "Tuning", as they fit
  const tuneStart = Date.now();
  await page.waitForFunction(() => window.ridelab.tuneProgress() >= 1, null, { timeout: 120000, polling: 50 }).catch(() => {});
  const tuneMs = Date.now() - tuneStart;
  const tuneDone = await page.evaluate(() => window.ridelab.tuneProgress());
  await page.waitForTimeout(200);
  await page.screenshot({ path: join(artifacts, "tab-tuning-map.png") });
  check("the seat-tuning map (32 x 32) completes across frames without freezing the page", tuneDone >= 1, `progress ${tuneDone}`);
  figure("seat-tuning map 32 x 32 in the page, tab click to complete (ms)", tuneMs);
  for (const [tab, short, shot] of [["Frequency response", "FRF", "tab-frf.png"], ["Modes", "Modes", "tab-modes.png"], ["Animation", "Animate", "tab-animation.png"], ["About", "About", "tab-about.png"], ["Time histories", "Time", "tab-time.png"]]) {
    await clickTab(page, tab, short);
    await page.waitForTimeout(400);
    const png = await page.screenshot({ path: join(artifacts, shot) });
    check(`the "${tab}" tab draws`, notBlank(await pictureStats(page, png)));
  }

  // 2j. records: assessRecord() against the native `ridelab comfort --json`; a file dropped on the canvas
  // opens in the Record tab; "Compare with the model" overlays the model's seat.
  const recordPath = join(artifacts, "record-fixture.csv");
  const xyzText = sineRecord("t,x,y,z", (t, a) => `${t},${a[0]},${a[1]},${a[2]}`);
  writeFileSync(recordPath, xyzText);
  const cliRecord = J(execFileSync(native, ["comfort", recordPath, "--json"], { encoding: "utf8" }));
  const stateOf = () => page.evaluate(() => [window.ridelab.settings(), window.ridelab.summary(), window.ridelab.notices(), window.ridelab.recordSummary()]);
  const stateBefore = await stateOf();
  const assessed = J(await page.evaluate((t) => window.ridelab.assessRecord(t), xyzText));
  const cmpRecord = compareJson(assessed, cliRecord);
  check("assessRecord(text) equals native `ridelab comfort FILE --json` (every number to 1e-9 relative, the rest exactly)", cmpRecord.ok, `${cmpRecord.numbers} numbers, max rel diff ${cmpRecord.rel.toExponential(2)}${cmpRecord.what ? ` (${cmpRecord.what})` : ""}; a_w z ${assessed.axes?.z?.aw_rms}`);
  check("… and leaves the page as it was (settings, summary, notices, no record)", JSON.stringify(await stateOf()) === JSON.stringify(stateBefore) && stateBefore[3] === "null");
  const badRecord = await page.evaluate(() => {
    try {
      window.ridelab.assessRecord("t,x,y,z\n0,0,0,9.8\n0.01,0,oops,9.8\n");
      return { threw: false };
    } catch (e) {
      return { threw: true, isError: e instanceof Error, message: e.message };
    }
  });
  check("assessRecord(bad) throws an Error naming the line and the column", badRecord.threw && badRecord.isError && /line 3/.test(badRecord.message) && /column 3/.test(badRecord.message), badRecord.message || "did not throw");

  // 2k. seatOnFloor() against the native `ridelab seat --floor … [--seat …] --json`, with the page's settings:
  // a standard input written by the CLI is the floor; the seat record is the CLI's predicted seat on it
  // (k_seat 12000), so the pair identifies that seat.
  const seatFloorPath = join(artifacts, "seat-floor.csv");
  execFileSync(native, ["seat", "--input", "EM1", "--duration", "60", "--seed", "3", "--rate", "100", "--out", seatFloorPath]);
  const seatHistPath = join(artifacts, "seat-history.csv");
  execFileSync(native, ["seat", "--floor", seatFloorPath, "--set", "k_seat=12000", "--out", seatHistPath]);
  const seatPanPath = join(artifacts, "seat-pan.csv");
  const seatPanText = "t,a\n" + readFileSync(seatHistPath, "utf8").trim().split("\n").slice(1).map((l) => { const c = l.split(","); return `${c[0]},${c[2]}`; }).join("\n") + "\n";
  writeFileSync(seatPanPath, seatPanText);
  const seatFloorText = readFileSync(seatFloorPath, "utf8");
  // The page's vehicle (as set by the checks above) for the CLI: `ridelab seat --params`.
  const seatParamsPath = join(artifacts, "seat-page-params.json");
  const pageParams = async () => writeFileSync(seatParamsPath, await page.evaluate(() => window.ridelab.params()));
  await pageParams();
  const nativeSeat = (...args) => J(execFileSync(native, ["seat", "--floor", seatFloorPath, "--params", seatParamsPath, ...args, "--json"], { encoding: "utf8", maxBuffer: 1 << 26 }));
  const seatBefore = await stateOf();
  const pageSeat = J(await page.evaluate((t) => window.ridelab.seatOnFloor(t), seatFloorText));
  const cmpSeat = compareJson(pageSeat, nativeSeat());
  check("seatOnFloor(floorCsv) equals native `ridelab seat --floor FILE --json` (every number to 1e-9 relative, the rest exactly)", cmpSeat.ok, `${cmpSeat.numbers} numbers, max rel diff ${cmpSeat.rel.toExponential(2)}${cmpSeat.what ? ` (${cmpSeat.what})` : ""}; SEAT ${pageSeat.seat_percent} %`);
  const pagePair = J(await page.evaluate(([f, s]) => window.ridelab.seatOnFloor(f, s), [seatFloorText, seatPanText]));
  const cmpPair = compareJson(pagePair, nativeSeat("--seat", seatPanPath));
  check("seatOnFloor(floorCsv, seatCsv) equals native `ridelab seat --floor F --seat S --json` (identified, measured)", cmpPair.ok && pagePair.identified && pagePair.measured, `${cmpPair.numbers} numbers, max rel diff ${cmpPair.rel.toExponential(2)}${cmpPair.what ? ` (${cmpPair.what})` : ""}; f_n ${pagePair.identified?.f_n_hz} Hz, k_seat ${pagePair.identified?.k_seat} N/m`);
  check("… and leaves the page as it was", JSON.stringify(await stateOf()) === JSON.stringify(seatBefore));
  const kBefore = J(await page.evaluate(() => window.ridelab.params())).k_seat;
  await page.evaluate(() => window.ridelab.set("k_seat", 12000));
  const pageStiff = J(await page.evaluate((t) => window.ridelab.seatOnFloor(t), seatFloorText));
  await pageParams();
  await page.evaluate((k) => window.ridelab.set("k_seat", k), kBefore);
  const cmpStiff = compareJson(pageStiff, nativeSeat());
  check("seatOnFloor uses the page's settings: after set(\"k_seat\", 12000) it equals `ridelab seat --set k_seat=12000 --json`", cmpStiff.ok && pageStiff.column.k_seat === 12000, `max rel diff ${cmpStiff.rel.toExponential(2)}${cmpStiff.what ? ` (${cmpStiff.what})` : ""}`);
  const seatThrows = (f, s) => page.evaluate(([f, s]) => {
    try {
      window.ridelab.seatOnFloor(f, s);
      return { threw: false };
    } catch (e) {
      return { threw: true, isError: e instanceof Error, message: e.message };
    }
  }, [f, s]);
  const badFloor = await seatThrows("t,a\n0,1\n0.01,x\n", undefined);
  check("seatOnFloor(bad floor) throws an Error naming floorCsv, the line and the column", badFloor.threw && badFloor.isError && /floorCsv/.test(badFloor.message) && /line 3/.test(badFloor.message) && /column 2/.test(badFloor.message), badFloor.message || "did not throw");
  const badSeat = await seatThrows(seatFloorText, "t,a\n0,1\n0.01,x\n");
  check("seatOnFloor(floor, bad seat) throws an Error naming seatCsv, the line and the column", badSeat.threw && badSeat.isError && /seatCsv/.test(badSeat.message) && /line 3/.test(badSeat.message) && /column 2/.test(badSeat.message), badSeat.message || "did not throw");

  const phyphoxText = sineRecord('"Time (s)","Acceleration x (m/s^2)","Acceleration y (m/s^2)","Acceleration z (m/s^2)","Absolute acceleration (m/s^2)"',
    (t, a) => [t, ...a, Math.hypot(...a)].map((v) => v.toExponential(9).replace("e+", "E").replace("e", "E")).join(","));
  const phyphoxPath = join(artifacts, "Raw Data.csv");
  writeFileSync(phyphoxPath, phyphoxText);
  const cliPhyphox = J(execFileSync(native, ["comfort", phyphoxPath, "--json"], { encoding: "utf8" }));
  const dragTo = (type, text) => page.evaluate(([type, text]) => {
    const canvas = document.getElementById("ridelab_canvas");
    const dt = new DataTransfer();
    dt.items.add(new File([text], "Raw Data.csv", { type: "text/csv" }));
    const r = canvas.getBoundingClientRect();
    const init = { bubbles: true, cancelable: true, dataTransfer: dt, clientX: r.x + r.width / 2, clientY: r.y + r.height / 2 };
    return canvas.dispatchEvent(new DragEvent(type, init));
  }, [type, text]);
  await dragTo("dragenter", phyphoxText);
  await dragTo("dragover", phyphoxText);
  await page.waitForTimeout(300);
  const hint = await page.evaluate(() => window.ridelab.widgetRect("Drop the file to open it"));
  await page.screenshot({ path: join(artifacts, "record-drag-hover.png") });
  check("dragging a file over the canvas shows the drop hint (artifacts/record-drag-hover.png)", hint && hint.label && hint.label.width > 0, JSON.stringify(hint?.label));
  await dragTo("drop", phyphoxText);
  await page.waitForFunction(() => window.ridelab.recordSummary() !== "null", null, { timeout: 15000 }).catch(() => {});
  const dropped = J(await page.evaluate(() => window.ridelab.recordSummary()));
  const cmpDrop = dropped ? compareJson(dropped.report, cliPhyphox) : { ok: false, rel: NaN, numbers: 0 };
  check(
    "a phyphox \"Raw Data.csv\" dropped on the canvas opens in the Record tab (recordSummary: name, shown)",
    dropped && dropped.name === "Raw Data.csv" && dropped.shown === true && dropped.report.source_format === "phyphox",
    JSON.stringify(dropped && { name: dropped.name, shown: dropped.shown, format: dropped.report.source_format }),
  );
  check("… and its report equals native `ridelab comfort \"Raw Data.csv\" --json` to 1e-9", cmpDrop.ok, `${cmpDrop.numbers} numbers, max rel diff ${cmpDrop.rel.toExponential(2)}${cmpDrop.what ? ` (${cmpDrop.what})` : ""}`);
  const hintGone = await page.evaluate(() => window.ridelab.widgetRect("Drop the file to open it"));
  check("… and the drop hint is gone", hintGone === null, JSON.stringify(hintGone?.label));
  await page.waitForTimeout(300);
  const recordShot = await page.screenshot({ path: join(artifacts, "tab-record.png") });
  check("the Record tab draws (artifacts/tab-record.png)", notBlank(await pictureStats(page, recordShot)));
  const speedNowKmh = J(await page.evaluate(() => window.ridelab.summary())).speed_kmh;
  await clickButton(page, "Compare with the model");
  await page.waitForTimeout(400);
  const modelLegend = await page.evaluate((v) => window.ridelab.widgetRect(`model a_seat at ${v} km/h`), String(speedNowKmh));
  const modelReadout = await page.evaluate(() => window.ridelab.widgetRect("Model seat (Wk) at"));
  await page.screenshot({ path: join(artifacts, "tab-record-compare.png") });
  check(
    "\"Compare with the model\" draws the model's seat at the current speed on the vertical axis (artifacts/tab-record-compare.png)",
    modelLegend?.label && modelReadout?.label && modelReadout.text.includes(`${speedNowKmh} km/h`),
    `${modelLegend?.text} | ${modelReadout?.text}`,
  );
  const [recordChooser] = await Promise.all([page.waitForEvent("filechooser", { timeout: 15000 }), clickButton(page, "Open record")]);
  await recordChooser.setFiles({ name: "ride.csv", mimeType: "text/csv", buffer: Buffer.from(xyzText) });
  await page.waitForFunction(() => JSON.parse(window.ridelab.recordSummary())?.name === "ride.csv", null, { timeout: 10000 }).catch(() => {});
  const picked = J(await page.evaluate(() => window.ridelab.recordSummary()));
  check("\"Open record…\": the picked record replaces the one shown, with the CLI's figures", picked?.name === "ride.csv" && compareJson(picked.report, cliRecord).ok, picked?.name);

  // 2l. "Seat on this floor": a standard input (EM1, 2 minutes at 200 Hz, the defaults) drives the page's seat; the
  // readout follows a k_seat change; the 32 x 32 SEAT map on that floor (frequency domain) completes.
  const floor2minPath = join(artifacts, "seat-floor-2min.csv");
  execFileSync(native, ["seat", "--input", "EM1", "--duration", "120", "--seed", "1", "--rate", "200", "--out", floor2minPath]);
  const floor2minText = readFileSync(floor2minPath, "utf8");
  const seat2minMs = await page.evaluate((t) => {
    window.ridelab.seatOnFloor(t);
    const t0 = performance.now();
    for (let i = 0; i < 5; i++) window.ridelab.seatOnFloor(t);
    return (performance.now() - t0) / 5;
  }, floor2minText);
  figure("seatOnFloor on a 2-minute floor at 200 Hz: read, upsample, predict, report (ms, mean of 5; a slider move redoes only the prediction)", Math.round(seat2minMs * 10) / 10);
  await clickButton(page, "Seat on this floor");
  await page.waitForTimeout(300);
  await clickButton(page, "Standard input");
  await page.waitForTimeout(600);
  const seatBeforeMove = await page.evaluate(() => window.ridelab.widgetRect("Predicted SEAT:"));
  await page.evaluate(() => window.ridelab.set("k_seat", 16000));
  await page.waitForTimeout(400);
  const seatAfterMove = await page.evaluate(() => window.ridelab.widgetRect("Predicted SEAT:"));
  const nativeEm1 = (k) => J(execFileSync(native, ["seat", "--floor", floor2minPath, "--params", seatParamsPath, "--set", `k_seat=${k}`, "--json"], { encoding: "utf8" })).seat_percent;
  const shownSeat = (r) => Number((r?.text || "").match(/Predicted SEAT: ([0-9.]+)/)?.[1]);
  await pageParams();
  const [em1At8000, em1At16000] = [nativeEm1(kBefore), nativeEm1(16000)];
  check(
    "\"Seat on this floor\" on EM1 (standard input, no file): the readout's SEAT is the CLI's, and follows set(\"k_seat\", 16000)",
    Math.abs(shownSeat(seatBeforeMove) - em1At8000) <= 1e-3 * em1At8000 && Math.abs(shownSeat(seatAfterMove) - em1At16000) <= 1e-3 * em1At16000,
    `${seatBeforeMove?.text} → ${seatAfterMove?.text}; CLI ${em1At8000.toFixed(2)} → ${em1At16000.toFixed(2)} %`,
  );
  await page.evaluate((k) => window.ridelab.set("k_seat", k), kBefore);
  await page.screenshot({ path: join(artifacts, "tab-record-seat-floor.png") });
  await clickButton(page, "Tuning map on this floor");
  const mapT0 = Date.now();
  let mapDone = null;
  while (!mapDone && Date.now() - mapT0 < 90000) {
    await page.waitForTimeout(100);
    mapDone = await page.evaluate(() => window.ridelab.widgetRect("map complete (frequency domain)"));
  }
  const mapMs = Date.now() - mapT0;
  await page.screenshot({ path: join(artifacts, "tab-record-seat-map.png") });
  check("the 32 x 32 SEAT map on the 2-minute floor completes in the page (artifacts/tab-record-seat-map.png)", mapDone?.label, `${mapMs} ms`);
  figure("seat map 32 x 32 SEAT on a 2-minute floor in the page, frequency domain, click to complete (ms)", mapMs);
  await clickButton(page, "Tuning map on this floor");
  await clickButton(page, "Seat on this floor");
  await clickTab(page, "Time histories", "Time");

  // 2i. offline after the first visit: the service worker starts the app
  await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    for (let i = 0; i < 100 && !navigator.serviceWorker.controller; i++) await new Promise((r) => setTimeout(r, 100));
  });
  await context.setOffline(true);
  const off = await context.newPage();
  await openApp(off, base);
  const offSummary = J(await off.evaluate(() => window.ridelab.summary()));
  const offShot = await off.screenshot({ path: join(artifacts, "run-offline.png") });
  check("offline after the first visit: the app starts (service worker) and runs", notBlank(await pictureStats(off, offShot)) && offSummary.road === "paper1", `${offSummary.road} @ ${offSummary.speed_kmh}`);
  await off.close();
  await context.setOffline(false);

  check("no console errors on any page", consoleErrors.length === 0, consoleErrors.join(" | "));
  check("no request to a host other than 127.0.0.1", foreign.length === 0, foreign.join(" "));

  // 2j. a Rust panic shows its message in the page: the test-only export `ridelab_test_panic` is in
  // this build only (cargo feature test-locator; smoke.mjs checks that dist/ has none). Last: it
  // writes console errors on purpose.
  const panicPage = await context.newPage();
  await openApp(panicPage, base);
  const hasPanic = await panicPage.evaluate(() => typeof window.wasmBindings?.ridelab_test_panic === "function");
  await panicPage.evaluate(() => window.wasmBindings.ridelab_test_panic()).catch(() => {});
  const box = await panicPage.evaluate(() => {
    const b = document.getElementById("ridelab_error");
    return { hidden: b.hidden, text: b.textContent };
  });
  await panicPage.screenshot({ path: join(artifacts, "panic.png") });
  check("panic message is shown in the error box (test build's ridelab_test_panic)", hasPanic && !box.hidden && box.text.includes("deliberate panic"), box.text.split("\n")[2] || "");
  await panicPage.close();
} catch (err) {
  check("browser tests ran to the end", false, err.stack || String(err));
} finally {
  if (context) await context.close();
  server.kill("SIGTERM");
  rmSync(userDataDir, { recursive: true, force: true });
}

writeFileSync(join(artifacts, "figures.json"), JSON.stringify(figures, null, 2));
const failed = results.filter((r) => !r.ok).length;
console.log(`${results.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
