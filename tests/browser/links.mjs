// RideLab browser test: a bad link or a bad stored setting never breaks the page (the published dist/ in headless
// Debian Chromium). Each of the issue's links — #speed_kmh=1e308, #k_seat=1e308, #dt=1e-300, #duration=1e300,
// #=paper9 — then a plain visit; corrupt stored settings; set() of each refused value; a lift-off link.
//
// Run: `node tests/browser/links.mjs` with an existing dist/ (run.mjs runs it as a child process and counts its
// checks). Env: RIDELAB_DIST (default dist), RIDELAB_LINKS_PORT (default: a free port), CHROMIUM (default
// /usr/bin/chromium). Prints one `ok  `/`FAIL` line per check.
import { execFileSync, spawn } from "node:child_process";
import { createServer } from "node:net";
import { existsSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS, firstFrameProbe } from "./common.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const dist = resolve(root, process.env.RIDELAB_DIST || "dist");
const port = Number(process.env.RIDELAB_LINKS_PORT) || await new Promise((ok, fail) => {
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
const J = (s) => JSON.parse(s);

// The native CLI is the reference for the paper's run and the lift-off run.
const native = join(root, "target/release/ridelab");
if (!existsSync(native)) execFileSync("cargo", ["build", "--release"], { cwd: root, stdio: "inherit" });
const report = (...args) => J(execFileSync(native, ["report", "--format", "json", ...args], { encoding: "utf8", maxBuffer: 1 << 26 }));
const paper60 = report().runs[0];
const liftoff60 = report("--set", "tyre_contact=liftoff").runs[0];

const server = spawn("python3", [join(root, "scripts/serve.py"), "--dir", dist, "--port", String(port)], { stdio: ["ignore", "pipe", "pipe"] });
server.stderr.on("data", () => {});
await new Promise((ok, fail) => {
  server.stdout.once("data", ok);
  server.once("exit", (code) => fail(new Error(`server exited ${code}`)));
});
const base = `http://127.0.0.1:${port}/`;

// One persistent profile: localStorage carries over from one visit to the next, as for a student.
const userDataDir = mkdtempSync(join(tmpdir(), "ridelab-links-"));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args: CHROMIUM_ARGS,
  viewport: { width: 1280, height: 720 },
});
context.setDefaultTimeout(90000);
await context.addInitScript(firstFrameProbe);
const pageErrors = [];

async function visit(hash) {
  const page = await context.newPage();
  page.on("pageerror", (e) => pageErrors.push(e.message));
  await page.goto(base + "index.html" + hash, { waitUntil: "load" });
  await page.waitForFunction(() => window.ridelab && window.__ridelab && window.__ridelab.firstDraw !== null, null, { timeout: 90000 });
  await page.waitForTimeout(200);
  return page;
}
const state = (page) =>
  page.evaluate(() => ({
    summary: JSON.parse(window.ridelab.summary()),
    settings: window.ridelab.settings(),
    notices: JSON.parse(window.ridelab.notices()),
    hash: location.hash,
    stored: localStorage.getItem("ridelab.settings"),
  }));
/// Two numbers alike to 1e-9 relative: the native CLI fuses multiply-adds where the CPU has FMA (src/solver/newmark.rs),
/// the wasm does not, so the last bits of a figure may differ; a real difference (another step, another run) is far larger.
const close = (x, y) => typeof x === "number" && typeof y === "number" && Math.abs(x - y) <= 1e-9 * Math.max(Math.abs(x), Math.abs(y), 1e-300);
const samePeaks = (a, b) => Object.keys(b.peaks).every((k) => close(a.peaks?.[k], b.peaks[k]));

try {
  // 1. Each bad link of the issue: a run, a notice naming the entry, nothing saved; then a plain visit.
  for (const [hash, entry] of [
    ["#speed_kmh=1e308", "speed_kmh"],
    ["#k_seat=1e308", "k_seat"],
    ["#dt=1e-300", "dt"],
    ["#duration=1e300", "duration"],
    ["#=paper9", "=paper9"],
    ["#road=paper9&k_seat=9000&nonsense", "road"],
  ]) {
    let page = await visit(hash);
    let s = await state(page);
    const named = s.notices.some((n) => n.includes(`Link: ignored ${entry}`));
    check(`link ${hash}: the page shows a run`, !s.summary.error && s.summary.road === "paper1", s.summary.error || "");
    check(`link ${hash}: a notice names '${entry}'`, named, JSON.stringify(s.notices));
    const kept = hash.includes("k_seat=9000") ? "k_seat=9000" : "";
    check(`link ${hash}: what is saved and in the address leaves it out`, s.stored === kept && s.settings === kept && s.hash === (kept ? `#${kept}` : ""), `stored ${JSON.stringify(s.stored)}, hash ${JSON.stringify(s.hash)}`);
    await page.close();
    page = await visit("");
    s = await state(page);
    check(`link ${hash}: a later plain visit runs without notices`, !s.summary.error && s.notices.length === 0 && s.settings === kept, JSON.stringify(s.notices));
    if (!kept) check(`link ${hash}: the later visit is the paper's run`, samePeaks(s.summary, paper60));
    await page.evaluate(() => window.ridelab.set("k_seat", 8000));
    await page.close();
  }

  // 2. Corrupt stored settings: the valid entries are kept, the others dropped with notices and not saved again.
  {
    let page = await visit("");
    await page.evaluate(() => localStorage.setItem("ridelab.settings", "speed_kmh=1e308&k_seat=-4&%%%&c_seat=700"));
    await page.close();
    page = await visit("");
    const s = await state(page);
    check("corrupt stored settings: the page shows a run", !s.summary.error);
    check("corrupt stored settings: the valid entry is kept", s.settings === "c_seat=700", s.settings);
    for (const entry of ["speed_kmh", "k_seat", "%%%"]) {
      check(`corrupt stored settings: a notice names '${entry}'`, s.notices.some((n) => n.includes(`Saved settings: ignored ${entry}`)), JSON.stringify(s.notices));
    }
    check("corrupt stored settings: the cleaned settings are saved", s.stored === "c_seat=700", s.stored);
    await page.evaluate(() => window.ridelab.set("c_seat", 600));
    await page.close();
  }

  // 3. set() of each refused value throws naming the field, and keeps the run and the saved settings.
  {
    const page = await visit("");
    const before = await state(page);
    const results = await page.evaluate(() =>
      [
        ["speed_kmh", 1e308],
        ["k_seat", 1e308],
        ["dt", 1e-300],
        ["duration", 1e300],
        ["road", "paper9"],
        ["tyre_contact", "sometimes"],
        ["seat_stroke", -0.01],
        ["nonsense", 1],
      ].map(([name, value]) => {
        try {
          window.ridelab.set(name, value);
          return { name, thrown: null };
        } catch (e) {
          return { name, thrown: e instanceof Error ? e.message : String(e) };
        }
      }),
    );
    for (const r of results) check(`set(${r.name}, refused value) throws naming it`, r.thrown && r.thrown.includes(r.name), r.thrown || "did not throw");
    const after = await state(page);
    check("refused set() calls keep the run", samePeaks(after.summary, before.summary) && after.settings === before.settings);
    check("refused set() calls save nothing", after.stored === before.stored, after.stored);
    await page.close();
  }

  // 4. The lift-off model through a link: the page's run is the native CLI's.
  {
    const page = await visit("#tyre_contact=liftoff");
    const s = await state(page);
    check("link #tyre_contact=liftoff: the run equals the native lift-off run", samePeaks(s.summary, liftoff60) && s.summary.tyre_contact === "liftoff");
    // Figures, not assertions (timings flake on a shared machine): a lift-off run in the page, a few times.
    const ms = await page.evaluate(async () => {
      const out = [window.ridelab.lastRunMs()];
      for (const k of [8100, 8200, 8300, 8000]) {
        window.ridelab.set("k_seat", k);
        out.push(window.ridelab.lastRunMs());
      }
      return out;
    });
    console.log(`figure: one lift-off run in the page, paper1 60 km/h, automatic step (ms): ${JSON.stringify(ms.map((x) => +x.toFixed(2)))}`);
    const air = s.summary.airborne_s || {};
    check("link #tyre_contact=liftoff: airborne_s per wheel as the CLI", ["wheel_fl", "wheel_rl", "wheel_fr", "wheel_rr"].every((k) => close(air[k], liftoff60.airborne_s[k])), JSON.stringify(air));
    await page.evaluate(() => window.ridelab.set("tyre_contact", "linear"));
    const back = await state(page);
    check("set('tyre_contact', 'linear') returns to the paper's run", samePeaks(back.summary, paper60) && back.settings === "");
    await page.close();
  }
  check("no page errors", pageErrors.length === 0, pageErrors.join("; "));
} finally {
  await context.close();
  server.kill();
  rmSync(userDataDir, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
