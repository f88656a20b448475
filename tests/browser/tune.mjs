// RideLab browser test: the seat-tuning map on the page's web workers (src/web/pool.rs, web/ridelab-worker.js) in
// headless Debian Chromium. `window.ridelab.tuneMap(options)` against the native `ridelab tune --json` with the same
// options; workers: 1 against workers: N (the same JSON text, bit for bit); bad options rejected with an Error naming
// the option; the page keeps drawing while the workers compute; the tuning view on the workers, cancel and resume;
// without web workers (window.Worker removed) the same JSON on the page's thread and a notice in the view; the service
// worker precaches the worker script; `studyAsync(dt, options)` (the paper's study, its runs on the workers) gives the
// text of `study(dt)`, on the workers and without them. Figures (not assertions): the 32 x 32 map (paper1, 60 km/h) on
// 1 and 2 workers; study(1e-4) on the page's thread, on 1 and 2 workers, and the plain-JS peer.
//
// Run: `node tests/browser/tune.mjs` with an existing dist-test/ (run.mjs runs it as a child process and counts its
// checks). Env: RIDELAB_DIST (default dist-test), RIDELAB_TUNE_PORT (default: a free port), CHROMIUM (default
// /usr/bin/chromium). Prints one `ok  `/`FAIL` line per check and `figure: ...` lines.
import { execFileSync, spawn } from "node:child_process";
import { createServer } from "node:net";
import { existsSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { loadavg, tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS, compareJson, firstFrameProbe } from "./common.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const dist = resolve(root, process.env.RIDELAB_DIST || "dist-test");
const port = Number(process.env.RIDELAB_TUNE_PORT) || await new Promise((ok, fail) => {
  const s = createServer();
  s.once("error", fail);
  s.listen(0, "127.0.0.1", () => {
    const { port } = s.address();
    s.close(() => ok(port));
  });
});

let failed = 0;
function check(name, ok, detail = "") {
  if (!ok) failed++;
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? ` - ${detail}` : ""}`);
}
const figure = (name, value) => console.log(`figure: ${name}: ${typeof value === "string" ? value : JSON.stringify(value)}`);

// The native CLI is the reference.
const native = join(root, "target/release/ridelab");
if (!existsSync(native)) execFileSync("cargo", ["build", "--release"], { cwd: root, stdio: "inherit" });
const cliTune = (...args) => execFileSync(native, ["tune", "--json", ...args], { encoding: "utf8", maxBuffer: 1 << 26 }).trim();

/// Two JSON texts alike (common.mjs's compareJson on the parsed values), and whether they are the same text.
const compareJsonText = (a, b, tol = 1e-9) => ({ ...compareJson(JSON.parse(a), JSON.parse(b), tol), exact: a === b });
const describe = (c) => `${c.numbers} numbers, ${c.exact ? "the same text" : `max rel diff ${c.rel.toExponential(2)}${c.what ? ` (${c.what})` : ""}`}`;

const server = spawn("python3", [join(root, "scripts/serve.py"), "--dir", dist, "--port", String(port)], { stdio: ["ignore", "pipe", "pipe"] });
server.stderr.on("data", () => {});
await new Promise((ok, fail) => {
  server.stdout.once("data", ok);
  server.once("exit", (code) => fail(new Error(`server exited ${code}`)));
});
const base = `http://127.0.0.1:${port}/`;
const userDataDir = mkdtempSync(join(tmpdir(), "ridelab-tune-"));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args: CHROMIUM_ARGS,
  viewport: { width: 1600, height: 1000 },
});
context.setDefaultTimeout(180000);
await context.addInitScript(firstFrameProbe);
const pageErrors = [];
const warnings = [];

async function visit(init) {
  const page = await context.newPage();
  if (init) await page.addInitScript(init);
  page.on("pageerror", (e) => pageErrors.push(e.message));
  page.on("console", (m) => {
    if (m.type() === "error") pageErrors.push(m.text());
    if (m.type() === "warning" && m.text().startsWith("RideLab")) warnings.push(m.text());
  });
  await page.goto(base, { waitUntil: "load" });
  await page.waitForFunction(() => window.ridelab && window.__ridelab && window.__ridelab.firstDraw !== null, null, { timeout: 90000 });
  await page.waitForTimeout(200);
  return page;
}
async function clickText(page, text) {
  const r = await page.evaluate((t) => window.ridelab.widgetRect(t), text);
  const box = r?.rect || r?.label;
  if (!box) throw new Error(`no widget "${text}" in the layout`);
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
}
/// tuneMap(options) timed, with what the page's thread did meanwhile: the frames drawn (requestAnimationFrame) and
/// the longest stall of a 10 ms timer (how long the thread could not answer): {json, ms, frames, stall}.
const timedMap = (page, options) =>
  page.evaluate(async (options) => {
    let frames = 0;
    let stall = 0;
    let going = true;
    const tick = () => {
      frames++;
      if (going) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
    let last = performance.now();
    const timer = setInterval(() => {
      const now = performance.now();
      stall = Math.max(stall, now - last - 10);
      last = now;
    }, 10);
    const t0 = performance.now();
    const json = await window.ridelab.tuneMap(options);
    const ms = performance.now() - t0;
    going = false;
    clearInterval(timer);
    return { json, ms, frames, stall };
  }, options);
const best = (runs) => runs.reduce((a, b) => (b.ms < a.ms ? b : a));

try {
  const page = await visit();
  const cores = await page.evaluate(() => navigator.hardwareConcurrency);
  figure("navigator.hardwareConcurrency", cores);

  // 1. tuneMap against the CLI: a small map with every option, then the default 32 x 32 map.
  const options = { grid: 6, metric: "aw", k_seat_range: [3000, 30000], c_seat_range: "200:3000", travel_limit: 0.03, paper_speeds: true, combine: "mean" };
  const small = await timedMap(page, options);
  const cliSmall = cliTune("--grid", "6", "--metric", "aw", "--k-seat-range", "3000:30000", "--c-seat-range", "200:3000", "--travel-limit", "0.03", "--paper-speeds", "--combine", "mean");
  const cmpSmall = compareJsonText(small.json, cliSmall);
  check("tuneMap({grid: 6, metric, ranges, travel_limit, paper_speeds, combine}) equals `ridelab tune --json` with the same flags (numbers to 1e-9)", cmpSmall.ok, describe(cmpSmall));
  const promise = await page.evaluate(() => window.ridelab.tuneMap({ grid: 2 }) instanceof Promise);
  check("tuneMap returns a Promise", promise);

  // 2. workers: 1 against workers: N on the 32 x 32 map (paper1, 60 km/h: the page's default settings), timed.
  // Untimed first: the workers start and V8 tiers the module's code up (the code is shared by every instance).
  const warm = await timedMap(page, { workers: cores });
  const ones = [];
  const twos = [];
  for (let r = 0; r < 3; r++) {
    ones.push(await timedMap(page, { workers: 1 }));
    twos.push(await timedMap(page, { workers: 2 }));
  }
  const all = cores === 2 ? twos[0] : await timedMap(page, { workers: cores });
  const def = await timedMap(page, undefined);
  const one = best(ones);
  const two = best(twos);
  check(`workers: 1, 2 and ${cores} (all, the default) give the same JSON text (32 x 32)`, [...ones, ...twos, all, def, warm].every((r) => r.json === one.json), `${one.json.length} characters`);
  const cmpMap = compareJsonText(all.json, cliTune());
  check("tuneMap() (32 x 32) equals `ridelab tune --json` (numbers to 1e-9)", cmpMap.ok, describe(cmpMap));
  figure("tuneMap 32 x 32, paper1 60 km/h, best of 3 (ms)", { workers_1: +one.ms.toFixed(0), workers_2: +two.ms.toFixed(0), speedup_2_over_1: +(one.ms / two.ms).toFixed(2), runs_1: ones.map((r) => +r.ms.toFixed(0)), runs_2: twos.map((r) => +r.ms.toFixed(0)), first_run_on_2: +warm.ms.toFixed(0) });
  figure("the page's thread while the map ran (frames drawn, longest 10 ms-timer stall ms)", { workers_1: [one.frames, +one.stall.toFixed(0)], workers_2: [two.frames, +two.stall.toFixed(0)] });
  check("the page's thread stayed free while the workers computed (a 10 ms timer never stalled for half the run)", twos.every((r) => r.stall < r.ms / 2) && ones.every((r) => r.stall < r.ms / 2), `longest stall ${Math.max(...[...ones, ...twos].map((r) => r.stall)).toFixed(0)} ms`);
  // The paper's five speeds: five times the work, so less at the mercy of the machine's other load.
  const five1 = await timedMap(page, { paper_speeds: true, workers: 1 });
  const five2 = await timedMap(page, { paper_speeds: true, workers: 2 });
  check("paper_speeds: workers 1 and 2 give the same JSON text", five1.json === five2.json);
  figure("tuneMap 32 x 32, paper1, the paper's five speeds (ms)", { workers_1: +five1.ms.toFixed(0), workers_2: +five2.ms.toFixed(0), speedup: +(five1.ms / five2.ms).toFixed(2) });
  figure("load average of the machine (1, 5, 15 min)", loadavg().map((x) => +x.toFixed(2)));
  check("no warning from the pool on the first page (the maps ran on the workers)", warnings.length === 0, warnings.join(" | "));

  // 3. bad options: an Error naming the option, nothing computed.
  for (const [opts, name] of [[{ grid: 2.5 }, "grid"], [{ grid: 1 }, "grid"], [{ metric: "loud" }, "metric"], [{ k_seat_range: [5000, 100] }, "k_seat_range"], [{ c_seat_range: [1] }, "c_seat_range"], [{ travel_limit: -1 }, "travel_limit"], [{ paper_speeds: "maybe" }, "paper_speeds"], [{ combine: "best" }, "combine"], [{ workers: 0 }, "workers"], [{ workers: 1.5 }, "workers"], [{ speed: 60 }, "speed"]]) {
    const r = await page.evaluate(async (o) => {
      try {
        await window.ridelab.tuneMap(o);
        return { threw: false };
      } catch (e) {
        return { threw: true, isError: e instanceof Error, message: e.message };
      }
    }, opts);
    check(`tuneMap(${JSON.stringify(opts)}) is rejected with an Error naming ${name}`, r.threw && r.isError && r.message.startsWith(`${name}: `), r.message || "resolved");
  }

  // 3b. studyAsync(dt, options): the paper's study with its ten runs on the workers, the text of study(dt); timed
  // against study(dt) on the page's thread and the plain-JS peer (tests/browser/peer.js).
  await page.addScriptTag({ content: readFileSync(join(here, "peer.js"), "utf8") });
  const studies = await page.evaluate(async () => {
    const r = window.ridelab;
    // Refused (0.01 s steps over a bump) and left uncaught on purpose: the page must not take it for its own failure.
    const isPromise = r.studyAsync(0.01, { workers: 1 }) instanceof Promise;
    const sync = r.study(1e-4);
    const out = { isPromise, same: [], ms: { sync: [], w1: [], w2: [], js: [] } };
    for (let i = 0; i < 3; i++) {
      let t = performance.now();
      r.study(1e-4);
      out.ms.sync.push(performance.now() - t);
      t = performance.now();
      out.same.push((await r.studyAsync(1e-4, { workers: 1 })) === sync);
      out.ms.w1.push(performance.now() - t);
      t = performance.now();
      out.same.push((await r.studyAsync(1e-4)) === sync);
      out.ms.w2.push(performance.now() - t);
      t = performance.now();
      window.ridelabPeer.paperStudy(1e-4);
      out.ms.js.push(performance.now() - t);
    }
    out.same.push((await r.studyAsync("auto", { workers: 2 })) === r.study("auto"));
    r.set("k_seat", 12345.5);
    r.set("tyre_contact", "liftoff");
    out.same.push((await r.studyAsync(2e-3)) === r.study(2e-3));
    r.set("k_seat", 8000);
    r.set("tyre_contact", "linear");
    return out;
  });
  check("studyAsync returns a Promise", studies.isPromise);
  await page.waitForTimeout(100);
  const uncaught = pageErrors.filter((e) => e.includes("steps over the road's narrowest bump"));
  pageErrors.splice(0, pageErrors.length, ...pageErrors.filter((e) => !uncaught.includes(e)));
  const errorBox = await page.evaluate(() => document.getElementById("ridelab_error").hidden);
  check("a refusal the caller leaves uncaught is the caller's: the error box stays hidden (it is on the console)", errorBox && uncaught.length >= 1, `${uncaught.length} uncaught, box ${errorBox ? "hidden" : "shown"}`);
  check("studyAsync(dt) on 1 and all workers gives the text of study(dt) (1e-4, auto, and a changed vehicle with lift-off)", studies.same.length === 8 && studies.same.every(Boolean), JSON.stringify(studies.same));
  const bestStudy = Object.fromEntries(Object.entries(studies.ms).map(([k, v]) => [k, Math.min(...v)]));
  figure("study(1e-4) on the page's thread vs studyAsync(1e-4) on 1 and 2 workers vs the JS peer, best of 3 (ms)", { study: +bestStudy.sync.toFixed(1), studyAsync_1: +bestStudy.w1.toFixed(1), studyAsync_2: +bestStudy.w2.toFixed(1), js_peer: +bestStudy.js.toFixed(1), js_over_studyAsync_2: +(bestStudy.js / bestStudy.w2).toFixed(2), js_over_study: +(bestStudy.js / bestStudy.sync).toFixed(2) });
  for (const [args, name] of [[[-1], "dt"], [["soon"], "dt"], [[2e-6], "dt"], [[1e-3, { workers: 0 }], "workers"], [[1e-3, { grid: 4 }], "grid"], [[1e-3, [2]], "studyAsync(dt, options)"]]) {
    const r = await page.evaluate(async (a) => {
      try {
        await window.ridelab.studyAsync(...a);
        return { threw: false };
      } catch (e) {
        return { threw: true, isError: e instanceof Error, message: e.message };
      }
    }, args);
    check(`studyAsync(${args.map((a) => JSON.stringify(a)).join(", ")}) is rejected with an Error naming ${name}`, r.threw && r.isError && r.message.startsWith(`${name}: `), r.message || "resolved");
  }

  check("no warning from the pool after studyAsync (its runs were made on the workers)", warnings.length === 0, warnings.join(" | "));

  // 4. the tuning view on the workers: progress, cancel, resume, complete (20 s runs at dt = 1e-4 s: seconds of work).
  await page.evaluate(() => {
    window.ridelab.set("dt", 1e-4);
    window.ridelab.set("duration", 20);
  });
  await clickText(page, "Tuning map").catch(() => clickText(page, "Tuning"));
  await page.waitForFunction(() => window.ridelab.tuneProgress() > 0.02, null, { timeout: 60000, polling: 20 }).catch(() => {});
  const label = await page.evaluate(() => window.ridelab.widgetRect("computing on"));
  check("the tuning view computes on the workers (\"computing on N workers\")", label?.text?.includes(`on ${cores} workers`), label?.text);
  await clickText(page, "Cancel");
  await page.waitForTimeout(1500); // rows in flight come back
  const p1 = await page.evaluate(() => window.ridelab.tuneProgress());
  await page.waitForTimeout(1000);
  const p2 = await page.evaluate(() => window.ridelab.tuneProgress());
  check("Cancel stops the map (no progress after the rows in flight)", p1 < 1 && p2 === p1, `${p1} then ${p2}`);
  await clickText(page, "Resume");
  await page.waitForFunction(() => window.ridelab.tuneProgress() >= 1, null, { timeout: 120000, polling: 50 }).catch(() => {});
  check("Resume completes the map", (await page.evaluate(() => window.ridelab.tuneProgress())) >= 1);
  await page.evaluate(() => {
    window.ridelab.set("dt", "auto");
    window.ridelab.set("duration", "auto");
  });
  check("(dt back to automatic)", (await page.evaluate(() => window.ridelab.settings())) === "");

  // 5. the service worker precaches the worker script.
  const sw = await page.evaluate(async () => (await fetch("sw.js")).text());
  check("sw.js precaches ./ridelab-worker.js", sw.includes('"./ridelab-worker.js"'));
  await page.close();

  // 6. no web workers: the same map on the page's thread, and a notice in the view.
  const lone = await visit(() => {
    delete window.Worker;
  });
  const loneMap = await timedMap(lone, { grid: 6, metric: "aw", k_seat_range: [3000, 30000], c_seat_range: "200:3000", travel_limit: 0.03, paper_speeds: true, combine: "mean" });
  check("without web workers tuneMap gives the same JSON text on the page's thread", loneMap.json === small.json, `${loneMap.json.length} characters`);
  const loneStudy = await lone.evaluate(async () => (await window.ridelab.studyAsync(2e-3)) === window.ridelab.study(2e-3));
  check("… and studyAsync the text of study(dt) on the page's thread", loneStudy);
  await clickText(lone, "Tuning map").catch(() => clickText(lone, "Tuning"));
  await lone.waitForFunction(() => window.ridelab.tuneProgress() >= 1, null, { timeout: 180000, polling: 100 }).catch(() => {});
  const notice = await lone.evaluate(() => window.ridelab.widgetRect("The map is computed on the page's thread"));
  check("… and the tuning view completes its map on the page's thread with a notice", (await lone.evaluate(() => window.ridelab.tuneProgress())) >= 1 && notice?.text, notice?.text);
  await lone.close();
  // 7. a browser without WebAssembly SIMD (WebAssembly.validate says no to SIMD): a clear message, not a blank page.
  const noSimd = await context.newPage();
  await noSimd.addInitScript(() => {
    const validate = WebAssembly.validate;
    WebAssembly.validate = (bytes) => (bytes.length === 31 ? false : validate(bytes));
  });
  await noSimd.goto(base, { waitUntil: "load" });
  await noSimd.waitForTimeout(500);
  const box = await noSimd.evaluate(() => ({ hidden: document.getElementById("ridelab_error").hidden, text: document.getElementById("ridelab_error").textContent }));
  check("a browser without wasm SIMD is told so in the error box", !box.hidden && box.text.includes("WebAssembly SIMD") && box.text.includes("Firefox 89+"), box.text.split("\n").pop());
  await noSimd.close();
  // The page's own console warnings say why; errors would be failures.
  check("no page errors", pageErrors.length === 0, pageErrors.join("; "));
} catch (err) {
  check("tune.mjs ran to the end", false, err.stack || String(err));
} finally {
  await context.close();
  server.kill();
  rmSync(userDataDir, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
