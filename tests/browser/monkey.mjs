// RideLab monkey test: minutes of random input on the test build dist-test/ in headless Debian Chromium — taps,
// drags, keys, tab switches, window resizes between a phone (390 x 844, mobile, touch, devicePixelRatio 3) and a
// laptop (1280 x 720, mouse), and file drops (good phyphox and Sensor Logger records, a 1 Hz record, a road
// profile, a parameters file; bad ones: random bytes, empty, huge numbers, NaN, text) — from a seeded generator,
// so a failure reproduces: the seed is printed, RIDELAB_MONKEY_SEED=<seed> replays it.
//
// Run: `node tests/browser/monkey.mjs` with an existing dist-test/ (run.mjs runs it once as a child process and
// counts its checks). Env: RIDELAB_DIST (default dist-test), RIDELAB_MONKEY_PORT (default: a free port),
// RIDELAB_MONKEY_SEED (default: from the clock), RIDELAB_MONKEY_SECONDS (default 180), CHROMIUM.
//
// First a warm-up tour (every tab at both sizes with a "Save picture", each good file once), then random input.
// Checks: the page never panics (#ridelab_error stays hidden), no console error, window.ridelab.summary() still
// answers (every 10 s and at the end), and memory is flat after the first minute: the wasm heap in use (the test
// build's counting allocator, window.ridelab.heapInUse()) never exceeds its first-minute maximum by more than 10 %
// or 4 MiB, and the JS heap (used size after a forced garbage collection, CDP Runtime.getHeapUsage) grows by less
// than 10 % or 4 MiB from the sample at 60 s to the last one. The wasm linear memory (WebAssembly.Memory buffer,
// from Trunk's TrunkApplicationStarted event) is reported: it is the allocator's high-water mark. Figures: the seed, the actions done by kind, the memory samples.
import { spawn } from "node:child_process";
import { mkdirSync } from "node:fs";
import { createServer } from "node:net";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS, firstFrameProbe } from "./common.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const dist = resolve(root, process.env.RIDELAB_DIST || "dist-test");
const seconds = Number(process.env.RIDELAB_MONKEY_SECONDS) || 180;
mkdirSync(join(here, "artifacts"), { recursive: true });
const seed = (Number(process.env.RIDELAB_MONKEY_SEED) || Date.now()) >>> 0;
const port = Number(process.env.RIDELAB_MONKEY_PORT) || await new Promise((ok, fail) => {
  const s = createServer();
  s.once("error", fail);
  s.listen(0, "127.0.0.1", () => {
    const { port } = s.address();
    s.close(() => ok(port));
  });
});

const results = [];
function check(name, ok, detail = "") {
  results.push({ name, ok: !!ok, detail });
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? ` - ${detail}` : ""}`);
}
function figure(name, value) {
  console.log(`figure: ${name}: ${typeof value === "string" ? value : JSON.stringify(value)}`);
}
console.log(`monkey: seed ${seed} (replay with RIDELAB_MONKEY_SEED=${seed}), ${seconds} s`);
figure("monkey seed", String(seed));

// mulberry32: a small seeded generator (the same sequence on every machine).
let state = seed;
function random() {
  state = (state + 0x6d2b79f5) >>> 0;
  let t = state;
  t = Math.imul(t ^ (t >>> 15), t | 1);
  t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
  return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
}
const pick = (a) => a[Math.floor(random() * a.length)];
const between = (lo, hi) => lo + (hi - lo) * random();

// --- the files dropped -------------------------------------------------------------------------------------------
const G = 9.80665;
function sines(t) {
  return [0.3 * Math.sin(2 * Math.PI * 1.5 * t), 0.2 * Math.sin(2 * Math.PI * 2.5 * t), G + 0.8 * Math.sin(2 * Math.PI * 4 * t)];
}
function phyphox(rate, secs) {
  const lines = ['"Time (s)","Acceleration x (m/s^2)","Acceleration y (m/s^2)","Acceleration z (m/s^2)","Absolute acceleration (m/s^2)"'];
  for (let k = 0; k <= rate * secs; k++) {
    const t = k / rate;
    const a = sines(t);
    lines.push([t, ...a, Math.hypot(...a)].map((v) => v.toExponential(9).replace("e+", "E").replace("e", "E")).join(","));
  }
  return lines.join("\n") + "\n";
}
function sensorLogger(rate, secs) {
  const lines = ["time,seconds_elapsed,z,y,x"];
  const start = 1698241234567890123n;
  for (let k = 0; k <= rate * secs; k++) {
    const t = k / rate;
    const a = sines(t);
    lines.push(`${start + BigInt(Math.round(t * 1e9))},${t},${a[2] - G},${a[1]},${a[0]}`);
  }
  return lines.join("\n") + "\n";
}
function generic(rate, secs) {
  const lines = ["t,x,y,z"];
  for (let k = 0; k <= rate * secs; k++) {
    const t = k / rate;
    lines.push(`${t},${sines(t).join(",")}`);
  }
  return lines.join("\n") + "\n";
}
function randomBytes(n) {
  const b = new Uint8Array(n);
  for (let i = 0; i < n; i++) b[i] = Math.floor(random() * 256);
  return Array.from(b);
}
const files = [
  { kind: "good phyphox 200 Hz", name: "Raw Data.csv", text: () => phyphox(200, Math.round(between(2, 20))) },
  { kind: "good Sensor Logger 100 Hz", name: "Accelerometer.csv", text: () => sensorLogger(100, Math.round(between(2, 30))) },
  { kind: "good 1 Hz, 10 min", name: "slow.csv", text: () => generic(1, 600) },
  { kind: "good road profile", name: "road.csv", text: () => Array.from({ length: 200 }, (_, i) => `${i * 0.5},${0.01 * Math.sin(i / 5)}`).join("\n") + "\n" },
  { kind: "good parameters", name: "params.json", text: () => JSON.stringify({ k_seat: Math.round(between(8000, 20000)), c_seat: Math.round(between(300, 1200)) }) },
  { kind: "bad random bytes", name: "noise.csv", bytes: () => randomBytes(Math.floor(between(1, 3000))) },
  { kind: "bad empty", name: "empty.csv", text: () => "" },
  { kind: "bad huge numbers", name: "huge.csv", text: () => "t,x,y,z\n0,1e300,-1e308,9.8\n0.01,1e300,1e308,9.8\n0.02,5e307,0,1e309\n" },
  { kind: "bad huge times", name: "times.csv", text: () => "t,a\n0,1\n1e30,2\n2e30,3\n" },
  { kind: "bad NaN", name: "nan.csv", text: () => "t,x,y,z\n0,0,0,9.8\n0.01,NaN,0,9.8\n0.02,0,inf,9.8\n" },
  { kind: "bad prose", name: "notes.csv", text: () => "time is not on my side\nyes it is\n" },
  { kind: "bad parameters", name: "bad.json", text: () => '{"k_seat": -5, "c_seat": "x", "nonsense": 1e400}' },
];

// --- the page ----------------------------------------------------------------------------------------------------
const server = spawn("python3", [join(root, "scripts/serve.py"), "--dir", dist, "--port", String(port)], { stdio: ["ignore", "pipe", "pipe"] });
server.stderr.on("data", () => {}); // access log
await new Promise((ok, fail) => {
  server.stdout.once("data", ok);
  server.once("exit", (code) => fail(new Error(`server exited ${code}`)));
});
const base = `http://127.0.0.1:${port}/`;

const PHONE = { width: 390, height: 844, deviceScaleFactor: 3, mobile: true };
const LAPTOP = { width: 1280, height: 720, deviceScaleFactor: 1, mobile: false };
const TABS = [["Time histories", "Time"], ["Record"], ["Seat tuning map", "Tuning map", "Tuning"], ["Frequency response", "FRF"], ["Modes"], ["Animation", "Animate"], ["About the model", "About"]];
const KEYS = ["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown", "Tab", "Shift+Tab", "Enter", "Escape", " ", "Backspace", "Delete", "Home", "End", "a", "7", "-", ".", "e", "PageDown"];

const consoleErrors = [];
const log = []; // the last actions, for a failure's message
const done = {};
let browser;
let screen = LAPTOP;
const frames = (page, n = 2) =>
  page.evaluate((n) => new Promise((r) => { const f = (k) => (k ? requestAnimationFrame(() => f(k - 1)) : r()); f(n); }), n);

async function emulate(cdp, s) {
  screen = s;
  await cdp.send("Emulation.setDeviceMetricsOverride", { width: s.width, height: s.height, deviceScaleFactor: s.deviceScaleFactor, mobile: s.mobile });
  await cdp.send("Emulation.setTouchEmulationEnabled", { enabled: s.mobile, maxTouchPoints: s.mobile ? 5 : 1 });
}

/// The state that must hold after any action: no panic box, a handle that answers.
async function healthy(page) {
  return page.evaluate(() => {
    const box = document.getElementById("ridelab_error");
    let answers = false;
    let summary = null;
    try {
      summary = JSON.parse(window.ridelab.summary()); // an object, or null while no run is shown
      answers = true;
    } catch (e) {
      summary = String(e);
    }
    return { panicked: !!box && !box.hidden, text: box && !box.hidden ? box.textContent.slice(0, 400) : "", answers, summary };
  });
}

async function memory(page, cdp) {
  await cdp.send("HeapProfiler.collectGarbage");
  const heap = await cdp.send("Runtime.getHeapUsage");
  const [wasm, live] = await page.evaluate(() => [window.__monkeyMemory?.buffer.byteLength ?? null, window.ridelab.heapInUse?.() ?? null]);
  return { wasm, live, js: heap.usedSize };
}

const point = (p) => [{ x: p.x, y: p.y, id: 1, radiusX: 4, radiusY: 4, force: 1 }];
const somewhere = () => ({ x: between(2, screen.width - 2), y: between(2, screen.height - 2) });

/// A tap at `p`: a touch on the phone, a mouse click on the laptop.
async function tap(page, cdp, p) {
  if (screen.mobile) {
    await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: point(p) });
    await frames(page, 1);
    await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
  } else {
    await page.mouse.click(p.x, p.y);
  }
}

/// The centre of the first widget the locator finds for one of `titles`, with the title it matched, or null.
async function findWidget(page, titles) {
  for (const title of titles) {
    const w = await page.evaluate((t) => window.ridelab.widgetRect(t), title);
    const box = w?.rect || w?.label;
    if (box) return { title, at: { x: box.x + box.width / 2, y: box.y + box.height / 2 } };
  }
  return null;
}

/// Drops a file named `name` (payload `{text}` or `{bytes}`) on the canvas at `p`.
async function dropFile(page, name, payload, p) {
  await page.evaluate(([name, payload, p]) => {
    const canvas = document.getElementById("ridelab_canvas");
    const body = payload.bytes ? new Uint8Array(payload.bytes) : payload.text;
    const dt = new DataTransfer();
    dt.items.add(new File([body], name, { type: name.endsWith(".json") ? "application/json" : "text/csv" }));
    for (const type of ["dragenter", "dragover", "drop"]) {
      canvas.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: dt, clientX: p.x, clientY: p.y }));
    }
  }, [name, payload, p]);
}

async function act(page, cdp) {
  const r = random();
  let kind;
  let what = "";
  if (r < 0.3) {
    kind = "tap";
    const p = somewhere();
    what = `(${p.x.toFixed(0)}, ${p.y.toFixed(0)})`;
    await tap(page, cdp, p);
  } else if (r < 0.5) {
    kind = "drag";
    const a = somewhere();
    const b = somewhere();
    const steps = 3 + Math.floor(random() * 6);
    what = `(${a.x.toFixed(0)}, ${a.y.toFixed(0)}) -> (${b.x.toFixed(0)}, ${b.y.toFixed(0)}) in ${steps}`;
    const at = (i) => ({ x: a.x + ((b.x - a.x) * i) / steps, y: a.y + ((b.y - a.y) * i) / steps });
    if (screen.mobile) {
      await cdp.send("Input.dispatchTouchEvent", { type: "touchStart", touchPoints: point(a) });
      for (let i = 1; i <= steps; i++) {
        await frames(page, 1);
        await cdp.send("Input.dispatchTouchEvent", { type: "touchMove", touchPoints: point(at(i)) });
      }
      await cdp.send("Input.dispatchTouchEvent", { type: "touchEnd", touchPoints: [] });
    } else {
      await page.mouse.move(a.x, a.y);
      await page.mouse.down();
      for (let i = 1; i <= steps; i++) {
        await frames(page, 1);
        await page.mouse.move(at(i).x, at(i).y);
      }
      await page.mouse.up();
    }
  } else if (r < 0.68) {
    kind = "key";
    const n = 1 + Math.floor(random() * 4);
    const keys = Array.from({ length: n }, () => pick(KEYS));
    what = keys.join(" ");
    for (const k of keys) await page.keyboard.press(k);
  } else if (r < 0.82) {
    kind = "tab";
    const titles = pick(TABS);
    what = titles[0];
    const found = await findWidget(page, titles);
    if (found) {
      await tap(page, cdp, found.at);
      what += ` (${found.title})`;
    }
  } else if (r < 0.9) {
    kind = "resize";
    const s = screen === PHONE ? LAPTOP : PHONE;
    what = s === PHONE ? "phone" : "laptop";
    await emulate(cdp, s);
  } else {
    kind = "drop";
    const f = pick(files);
    what = `${f.kind} (${f.name})`;
    const payload = f.bytes ? { bytes: f.bytes() } : { text: f.text() };
    const p = somewhere();
    await dropFile(page, f.name, payload, p);
  }
  done[kind] = (done[kind] || 0) + 1;
  log.push(`${kind} ${what}`);
  if (log.length > 30) log.shift();
  await frames(page, 2);
  // Which action grew the wasm linear memory (it never shrinks: each growth is a new high-water mark).
  const bytes = await page.evaluate(() => window.__monkeyMemory?.buffer.byteLength ?? null);
  if (bytes !== null && lastWasmBytes !== null && bytes > lastWasmBytes) {
    growths.push({ s: Math.round((Date.now() - startedAt) / 1000), action: `${kind} ${what}`.slice(0, 120), mib: +(bytes / 1048576).toFixed(2) });
  }
  lastWasmBytes = bytes;
}
const growths = [];
let lastWasmBytes = null;
let startedAt = Date.now();

try {
  browser = await chromium.launch({ executablePath: process.env.CHROMIUM || "/usr/bin/chromium", headless: true, args: [...CHROMIUM_ARGS, "--enable-precise-memory-info"] });
  const context = await browser.newContext({ viewport: null });
  context.setDefaultTimeout(90000);
  await context.addInitScript(firstFrameProbe);
  // Trunk hands the wasm instance's exports to this event: keep its linear memory.
  await context.addInitScript(() => addEventListener("TrunkApplicationStarted", (e) => (window.__monkeyMemory = e.detail?.wasm?.memory)));
  const page = await context.newPage();
  // Chromium's own intervention notice for a touch event that a scroll made non-cancelable (eframe's touch
  // handlers call preventDefault on every touch; CDP touch input mid-scroll triggers it) is not a page error.
  const intervention = /^Ignored attempt to cancel a touch(start|move|end) event with cancelable=false/;
  page.on("console", (m) => m.type() === "error" && !intervention.test(m.text()) && consoleErrors.push(m.text()));
  page.on("pageerror", (e) => consoleErrors.push("pageerror: " + e.message));
  page.on("dialog", (d) => d.dismiss().catch(() => {}));
  page.on("download", (d) => d.cancel().catch(() => {}));
  page.on("filechooser", () => {}); // a picker opened by a tap stays unanswered, as a user who closes it
  const cdp = await context.newCDPSession(page);
  await emulate(cdp, LAPTOP);
  await page.goto(base, { waitUntil: "load" });
  await page.waitForFunction(() => window.ridelab && window.__ridelab && window.__ridelab.firstDraw !== null, null, { timeout: 90000 });
  const hasMemory = await page.evaluate(() => window.__monkeyMemory instanceof WebAssembly.Memory);
  check("the wasm linear memory is found (TrunkApplicationStarted's exports)", hasMemory);

  const samples = [];
  const t0 = Date.now();
  startedAt = t0;
  // The warm-up (inside the first minute): every tab at both sizes, a "Save picture" at each (its screenshot is
  // the page's largest transient buffer: 4 bytes a device pixel, twice), and each good file once — so that the
  // wasm memory's high-water mark is reached before the check starts, and growth after it means a leak.
  let toured = 0;
  for (const size of [PHONE, LAPTOP]) {
    await emulate(cdp, size);
    await frames(page, 5);
    for (const titles of TABS) {
      const tab = await findWidget(page, titles);
      if (!tab) continue;
      await tap(page, cdp, tab.at);
      await frames(page, 3);
      const save = await findWidget(page, ["Save picture"]);
      if (save) {
        await tap(page, cdp, save.at);
        await frames(page, 3);
      }
      await frames(page, 5);
      toured++;
      const m = await memory(page, cdp);
      samples.push({ s: Math.round((Date.now() - t0) / 1000), wasm_bytes: m.wasm, live_bytes: m.live, js_heap_bytes: m.js, actions: 0 });
    }
  }
  for (const f of files.filter((f) => f.kind.startsWith("good"))) {
    await dropFile(page, f.name, { text: f.text() }, { x: 200, y: 200 });
    await frames(page, 5);
  }
  figure("monkey warm-up", { tabs_visited: toured, seconds: Math.round((Date.now() - t0) / 1000) });
  let nextSample = 0;
  let firstBad = null;
  let actions = 0;
  while (Date.now() - t0 < seconds * 1000) {
    const elapsed = (Date.now() - t0) / 1000;
    if (elapsed >= nextSample) {
      const h = await healthy(page);
      const m = await memory(page, cdp);
      samples.push({ s: Math.round(elapsed), wasm_bytes: m.wasm, live_bytes: m.live, js_heap_bytes: m.js, actions });
      if (!firstBad && (h.panicked || !h.answers || consoleErrors.length)) {
        firstBad = { at_s: Math.round(elapsed), ...h, console: consoleErrors.slice(0, 3), last_actions: log.slice() };
      }
      nextSample += 10;
    }
    await act(page, cdp);
    actions++;
  }
  const end = await healthy(page);
  const last = await memory(page, cdp);
  samples.push({ s: Math.round((Date.now() - t0) / 1000), wasm_bytes: last.wasm, live_bytes: last.live, js_heap_bytes: last.js, actions });
  figure("monkey actions by kind", done);
  figure("monkey wasm memory growths (s, action, MiB after)", growths);
  figure("monkey memory samples (s, wasm linear memory bytes, wasm heap in use bytes, JS heap used bytes after GC)", samples.map((x) => [x.s, x.wasm_bytes, x.live_bytes, x.js_heap_bytes]));

  check("no panic: #ridelab_error stays hidden", !end.panicked && !(firstBad && firstBad.panicked), end.text || (firstBad ? JSON.stringify(firstBad) : ""));
  check("window.ridelab.summary() still answers (every 10 s and at the end)", end.answers && !(firstBad && !firstBad.answers), JSON.stringify(end.summary).slice(0, 200));
  check("no console error", consoleErrors.length === 0, consoleErrors.slice(0, 5).join(" | ") + (firstBad ? ` — first at ${firstBad.at_s} s after: ${firstBad.last_actions.slice(-8).join("; ")}` : ""));
  check(`${actions} random actions in ${seconds} s (taps, drags, keys, tabs, resizes, drops all done)`, ["tap", "drag", "key", "tab", "resize", "drop"].every((k) => done[k] > 0), JSON.stringify(done));
  const at60 = samples.find((x) => x.s >= 60) || samples[0];
  const flat = (key, label) => {
    const a = at60[key];
    const b = samples[samples.length - 1][key];
    const growth = b - a;
    const allowed = Math.max(0.1 * a, 4 * 1024 * 1024);
    const mib = (v) => (v / 1048576).toFixed(2);
    figure(`${label} at ${at60.s} s and at the end (MiB)`, `${mib(a)} -> ${mib(b)} (${growth >= 0 ? "+" : ""}${mib(growth)} MiB, ${((100 * growth) / a).toFixed(1)} %)`);
    check(`${label} flat after the first minute (growth < max(10 %, 4 MiB))`, typeof a === "number" && growth < allowed, `${mib(a)} -> ${mib(b)} MiB`);
  };
  // The wasm heap in use (the test build's counting allocator): its largest value after the first minute
  // against its largest value in the first minute (the warm-up toured every tab and file kind then): a leak
  // grows past it, a tab or a record that is merely open does not. The linear memory only ever grows (the
  // allocator's high-water mark, raised by large short-lived buffers such as a screenshot's copies and by
  // fragmentation), so it is reported, not checked.
  {
    const mib = (v) => (v / 1048576).toFixed(2);
    const before = Math.max(...samples.filter((x) => x.s <= at60.s).map((x) => x.live_bytes));
    const after = Math.max(...samples.filter((x) => x.s > at60.s).map((x) => x.live_bytes));
    const allowed = Math.max(0.1 * before, 4 * 1024 * 1024);
    figure("wasm heap in use, largest up to the first minute and after it (MiB)", `${mib(before)} -> ${mib(after)}`);
    check(
      "wasm heap in use flat after the first minute (largest after it < largest before it + max(10 %, 4 MiB))",
      Number.isFinite(before) && Number.isFinite(after) && after < before + allowed,
      `${mib(before)} -> ${mib(after)} MiB`,
    );
    const w0 = at60.wasm_bytes;
    const w1 = samples[samples.length - 1].wasm_bytes;
    figure(`wasm linear memory (high-water mark) at ${at60.s} s and at the end (MiB)`, `${mib(w0)} -> ${mib(w1)}`);
  }
  flat("js_heap_bytes", "JS heap (used, after GC)");
  await page.screenshot({ path: join(here, "artifacts", "monkey-end.png") }).catch(() => {});
} catch (err) {
  check("the monkey test ran to the end", false, `${err.stack || err} — last actions: ${log.slice(-8).join("; ")}`);
} finally {
  if (browser) await browser.close();
  server.kill("SIGTERM");
}
const failed = results.filter((r) => !r.ok).length;
console.log(`${results.length - failed} passed, ${failed} failed (seed ${seed})`);
process.exit(failed ? 1 : 0);
