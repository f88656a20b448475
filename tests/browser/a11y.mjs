// RideLab accessibility test: the built site in headless Debian Chromium (playwright-core) with the renderer's
// accessibility on (--force-renderer-accessibility), read through axe-core (pinned in package.json, injected into
// the page), Chromium's own accessibility tree (CDP Accessibility.getFullAXTree) and the keyboard alone.
//
// Run: `node tests/browser/a11y.mjs` with an existing build (run.mjs runs it as a child process on dist-test/ and counts
// its checks). Env: RIDELAB_DIST (default dist-test), RIDELAB_A11Y_PORT (default: a free port), CHROMIUM.
//
// Checks: axe-core's WCAG 2.0/2.1 A and AA rules find 0 violations on each tab (laptop), on a phone (sheet closed and
// open), at 320 CSS px and at 200 % zoom; no horizontal scroll at 320 px or 200 %; the accessibility tree lists every
// slider of the controls panel with its name and value (its unit in aria-valuetext), the tabs in a tab list, the
// buttons and the live region; a keyboard-only walk (Tab to the speed slider, ArrowRight) changes the run, as
// settings() and the live region say; T opens the data table of the plots' figures and Escape closes it;
// activating "Let the wheels leave the road" through its DOM node switches the tyre.
// Figures: the mirror's cost per frame with the controls open (performance.now() around its output hook: mean,
// median, 90th percentile, largest) while runs change and while only the pointer moves, and the number of
// mirrored nodes — a measurement, not a timed check.
import { spawn } from "node:child_process";
import { createServer } from "node:net";
import { readFileSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS, firstFrameProbe } from "./common.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const dist = resolve(root, process.env.RIDELAB_DIST || "dist-test");
const port = Number(process.env.RIDELAB_A11Y_PORT) || await new Promise((ok, fail) => {
  const s = createServer();
  s.once("error", fail);
  s.listen(0, "127.0.0.1", () => {
    const { port } = s.address();
    s.close(() => ok(port));
  });
});
const AXE = readFileSync(join(here, "node_modules/axe-core/axe.min.js"), "utf8");
const WCAG_AA = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"];

const results = [];
function check(name, ok, detail = "") {
  results.push({ name, ok: !!ok, detail });
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? ` - ${detail}` : ""}`);
}
function figure(name, value) {
  console.log(`figure: ${name}: ${typeof value === "string" ? value : JSON.stringify(value)}`);
}

const server = spawn("python3", [join(root, "scripts/serve.py"), "--dir", dist, "--port", String(port)], { stdio: ["ignore", "pipe", "pipe"] });
server.stderr.on("data", () => {});
await new Promise((ok, fail) => {
  server.stdout.once("data", ok);
  server.once("exit", (code) => fail(new Error(`server exited ${code}`)));
});
const base = `http://127.0.0.1:${port}/`;

const LAPTOP = { viewport: { width: 1280, height: 720 } };
const PHONE = { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true, deviceScaleFactor: 3 };
const NARROW = { viewport: { width: 320, height: 640 } };
// 200 % browser zoom of a 1280 x 720 window: a 640 x 360 CSS px viewport at devicePixelRatio 2.
const ZOOM200 = { viewport: { width: 640, height: 360 }, deviceScaleFactor: 2 };

const frames = (page, n = 3) =>
  page.evaluate((n) => new Promise((r) => { const f = (k) => (k ? requestAnimationFrame(() => f(k - 1)) : r()); f(n); }), n);

let browser;
const consoleErrors = [];
async function open(options, hash = "") {
  const context = await browser.newContext(options);
  context.setDefaultTimeout(90000);
  await context.addInitScript(firstFrameProbe);
  const page = await context.newPage();
  page.on("console", (m) => m.type() === "error" && consoleErrors.push(m.text()));
  page.on("pageerror", (e) => consoleErrors.push("pageerror: " + e.message));
  await page.goto(base + hash, { waitUntil: "load" });
  await page.waitForFunction(() => window.ridelab && window.__ridelab && window.__ridelab.firstDraw !== null, null, { timeout: 90000 });
  await page.waitForFunction(() => document.querySelector("#ridelab_a11y [data-ak]"), null, { timeout: 30000 });
  await page.waitForTimeout(300);
  await frames(page, 5);
  return { context, page };
}

/// axe-core's WCAG 2.0/2.1 A + AA violations on the page, as "rule: target" lines.
async function axe(page) {
  if (!(await page.evaluate(() => !!window.axe))) await page.addScriptTag({ content: AXE });
  const v = await page.evaluate(async (tags) => {
    const r = await window.axe.run(document, { runOnly: { type: "tag", values: tags }, resultTypes: ["violations"] });
    return r.violations.map((x) => `${x.id} (${x.impact}): ${x.nodes.slice(0, 3).map((n) => n.target.join(" ")).join(", ")}${x.nodes.length > 3 ? ` … ${x.nodes.length} nodes` : ""}`);
  }, WCAG_AA);
  return v;
}

/// Clicks the mirror's element named `name` (its aria-label), as a screen reader's activation does.
async function activate(page, name, role = null) {
  const ok = await page.evaluate(([name, role]) => {
    const els = [...document.querySelectorAll("#ridelab_a11y [aria-label]")].filter(
      (e) => e.getAttribute("aria-label") === name && (!role || e.getAttribute("role") === role));
    if (!els.length) return false;
    els[0].click();
    return true;
  }, [name, role]);
  await frames(page, 6);
  return ok;
}

/// The tab titles shown (full, medium or short) by the mirror's tab elements.
const tabNames = (page) => page.evaluate(() => [...document.querySelectorAll("#ridelab_a11y [role=tablist] [role=tab]")].map((e) => e.getAttribute("aria-label")));

/// Chromium's accessibility tree: [{role, name, value}] of the page's nodes.
async function axTree(page) {
  const cdp = await page.context().newCDPSession(page);
  const { nodes } = await cdp.send("Accessibility.getFullAXTree");
  await cdp.detach();
  return nodes
    .filter((n) => !n.ignored)
    .map((n) => ({ role: n.role?.value, name: n.name?.value ?? "", value: n.value?.value ?? "", props: Object.fromEntries((n.properties || []).map((p) => [p.name, p.value?.value])) }));
}

const settings = (page) => page.evaluate(() => window.ridelab.settings());
const status = (page) => page.evaluate(() => document.getElementById("ridelab_status").textContent);

try {
  browser = await chromium.launch({
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    args: [...CHROMIUM_ARGS, "--force-renderer-accessibility"],
  });

  // --- laptop: axe on every tab, the accessibility tree, the per-frame cost ----------------------------------------
  {
    const { context, page } = await open(LAPTOP);
    const tabs = await tabNames(page);
    check("the mirror has the seven tabs in a tab list", tabs.length === 7, tabs.join(", "));
    for (const t of tabs) {
      const ok = await activate(page, t, "tab");
      await page.waitForTimeout(200);
      await frames(page, 4);
      const selected = await page.evaluate((t) => document.querySelector(`#ridelab_a11y [role=tab][aria-selected=true]`)?.getAttribute("aria-label"), t);
      check(`laptop: the tab "${t}" opens from its DOM node`, ok && selected === t, `selected ${selected}`);
      const v = await axe(page);
      check(`laptop, tab "${t}": axe-core WCAG 2.0/2.1 A+AA: 0 violations`, v.length === 0, v.join("; "));
    }
    await activate(page, tabs[0], "tab");
    await page.waitForTimeout(300);

    // The groups the panel starts with closed, opened through their DOM nodes.
    for (const g of ["Tyres", "Masses and inertias", "Geometry (where the seat sits)"]) {
      check(`the controls group "${g}" opens from its DOM node`, await activate(page, g));
    }
    await page.waitForTimeout(300);
    await frames(page, 4);
    // The accessibility tree Chromium gives screen readers.
    const ax = await axTree(page);
    const sliders = ax.filter((n) => n.role === "slider");
    // The 8-DOF car's parameters (the seat column's occupant, occupant_*, is not the car's: not in this panel).
    const paramNames = Object.entries(JSON.parse(await page.evaluate(() => window.ridelab.params())))
      .filter(([k, v]) => typeof v === "number" && !k.startsWith("occupant")).map(([k]) => k);
    const missing = paramNames.filter((p) => !sliders.some((s) => s.name === `${p} slider`));
    figure("sliders in the accessibility tree", sliders.length);
    check("the accessibility tree lists a slider for every vehicle parameter of the controls panel", missing.length === 0 && paramNames.length > 10, `${sliders.length} sliders; missing ${missing.join(", ")}`);
    // The value: Chromium's tree has each slider's number (aria-valuenow). Its unit is in aria-valuetext, which
    // Chromium passes to screen readers but CDP does not report (its "valuetext" property is "" for every ARIA
    // slider, even on a plain page: Chromium 156), so the text is read from the element Chromium named.
    const texts = await page.evaluate((names) => Object.fromEntries(names.map((n) => [n,
      document.querySelector(`#ridelab_a11y [role=slider][aria-label="${n}"]`)?.getAttribute("aria-valuetext") ?? null])), sliders.map((s) => s.name));
    // (Chromium keeps the number as a 32-bit float: 1.4 reads 1.399999976.)
    const unvalued = sliders.filter((s) => {
      const m = /^(-?[\d.]+(?:e[+-]?\d+)?) \S/.exec(String(texts[s.name]));
      return typeof s.value !== "number" || !m || Math.abs(Number(m[1]) - s.value) > 1e-6 * Math.max(1, Math.abs(s.value));
    });
    check("… each with its value (tree) and its unit (aria-valuetext)", sliders.length > 0 && unvalued.length === 0, unvalued.slice(0, 5).map((s) => `${s.name}=${s.value} "${texts[s.name]}"`).join(", ") || sliders.slice(0, 3).map((s) => `${s.name}: ${s.value}, "${texts[s.name]}"`).join("; "));
    const kSeat = sliders.find((s) => s.name === "k_seat slider");
    check("k_seat's slider is 8000 and says 8000 N/m", kSeat && kSeat.value === 8000 && texts["k_seat slider"] === "8000 N/m", JSON.stringify(kSeat));
    const axTabs = ax.filter((n) => n.role === "tab").map((n) => n.name);
    check("the tree has the tabs (in a tab list)", axTabs.length === 7 && ax.some((n) => n.role === "tablist"), axTabs.join(", "));
    const buttons = ax.filter((n) => n.role === "button").map((n) => n.name);
    const want = ["Copy link", "Download CSV"];
    check("the tree has the buttons, named", want.every((b) => buttons.includes(b)) && buttons.every((b) => b.trim()), `${buttons.length}: ${buttons.slice(0, 12).join(", ")}`);
    check("the tree has the live region (status)", ax.some((n) => n.role === "status"));

    // The mirror's cost per frame with the controls panel open.
    await page.evaluate(() => window.wasmBindings.ridelab_a11y_stats(true));
    for (let i = 0; i < 20; i++) {
      await page.evaluate(() => window.ridelab.set("k_seat", 8000 + 100 * Math.round(Math.random() * 40)));
      await frames(page, 3);
    }
    const stats = JSON.parse(await page.evaluate(() => window.wasmBindings.ridelab_a11y_stats(true)));
    figure("mirror per frame (laptop, controls open, runs changing)", stats);
    // Frames where nothing but the pointer moves (egui still sends its whole tree each frame).
    for (let i = 0; i < 40; i++) {
      await page.mouse.move(700 + (i % 10) * 3, 300 + i);
      await frames(page, 1);
    }
    const quiet = JSON.parse(await page.evaluate(() => window.wasmBindings.ridelab_a11y_stats(true)));
    figure("mirror per frame (laptop, controls open, pointer moving)", quiet);
    // A setting changed in every frame for 2 s, as a slider dragged at the display's rate: egui builds its tree only
    // in the frames the mirror applies (at most every 100 ms), the others cost one comparison.
    await page.evaluate(() => new Promise((done) => {
      const t0 = performance.now();
      let i = 0;
      const f = () => {
        window.ridelab.set("k_seat", 8000 + 10 * (i++ % 40));
        if (performance.now() - t0 < 2000) requestAnimationFrame(f);
        else done();
      };
      requestAnimationFrame(f);
    }));
    const drag = JSON.parse(await page.evaluate(() => window.wasmBindings.ridelab_a11y_stats(true)));
    figure("mirror per frame (laptop, controls open, a setting changed every frame for 2 s)", drag);
    // A measurement, not a timed test (the target, under 1 ms per frame, is judged from these figures): here only
    // that it was taken over a mirrored tree with the panel open.
    check("the mirror's cost per frame is measured with the controls open", stats.frames >= 20 && quiet.frames >= 10 && drag.frames >= 10 && stats.nodes > 100,
      `runs changing: ${stats.mean_ms} ms mean, ${stats.p50_ms} median, ${stats.p90_ms} p90, ${stats.max_ms} max over ${stats.frames} frames; pointer moving: ${quiet.mean_ms} mean, ${quiet.p50_ms} median; every frame: ${drag.mean_ms} mean over ${drag.frames} frames (${drag.applied} applied); ${stats.nodes} nodes`);
    await context.close();
  }

  // --- the keyboard alone: Tab to the speed slider, ArrowRight ---------------------------------------------------------
  {
    const { context, page } = await open(LAPTOP);
    const before = await settings(page);
    await page.evaluate(() => document.activeElement && document.activeElement.blur());
    let reached = null;
    const seen = [];
    for (let i = 0; i < 400 && !reached; i++) {
      await page.keyboard.press("Tab");
      const name = await page.evaluate(() => document.activeElement?.getAttribute("aria-label") || document.activeElement?.tagName);
      seen.push(name);
      if (name === "speed_kmh slider") reached = i + 1;
    }
    check("Tab reaches the speed slider", reached !== null, reached ? `${reached} presses` : seen.slice(0, 20).join(" | "));
    await frames(page, 4);
    const ring = await page.evaluate(() => {
      const s = getComputedStyle(document.activeElement);
      return { outline: s.outlineStyle, width: s.outlineWidth, colour: s.outlineColor, visible: document.activeElement.matches(":focus-visible") };
    });
    check("the focused slider shows a focus ring", ring.visible && ring.outline === "solid" && parseFloat(ring.width) >= 2, JSON.stringify(ring));
    await page.keyboard.press("ArrowRight");
    await frames(page, 6);
    await page.waitForTimeout(300);
    const after = await settings(page);
    const said = await status(page);
    check("ArrowRight on the speed slider changes the run (settings())", /speed_kmh=/.test(after) && after !== before, `"${before}" -> "${after}"`);
    const kmh = Number(/speed_kmh=([\d.]+)/.exec(after)?.[1]);
    const saidKmh = Number(/([\d.]+) km\/h:/.exec(said)?.[1]);
    check("… and the live region says the new run", kmh > 0 && Math.abs(saidKmh - kmh) <= 0.001 * kmh && /a_w/.test(said), `${kmh} km/h: "${said}"`);
    await page.keyboard.press("End");
    await frames(page, 6);
    const end = await settings(page);
    check("End moves the speed slider to its maximum", end !== after && /speed_kmh=/.test(end), end);
    // The data table of the plots' figures: T opens it (a table in the mirror), Escape closes it.
    await page.keyboard.press("t");
    await frames(page, 6);
    const table = await page.evaluate(() => {
      const t = document.querySelector("#ridelab_a11y [role=table]");
      if (!t) return null;
      const rows = [...t.querySelectorAll("[role=row]")].map((r) => [...r.querySelectorAll("[role=columnheader],[role=rowheader],[role=cell]")].map((c) => c.textContent));
      return { name: t.getAttribute("aria-label"), rows };
    });
    const shown = table?.rows.find((r) => /\(shown\)$/.test(r[0] || ""));
    check("T opens the data table (a table of the figures in the mirror)", table && table.name === "Figures behind the plots" && table.rows.length >= 2 && shown && /200 km\/h/.test(shown[0]),
      table ? `${table.rows.length} rows; header ${table.rows[0].join(" | ")}; shown: ${shown?.join(" | ")}` : "no table");
    const tv = await axe(page);
    check("data table open: axe-core WCAG 2.0/2.1 A+AA: 0 violations", tv.length === 0, tv.join("; "));
    await page.keyboard.press("Escape");
    await frames(page, 6);
    check("Escape closes the data table", await page.evaluate(() => !document.querySelector("#ridelab_a11y [role=table]")));
    await context.close();
  }

  // --- activating "Let the wheels leave the road" through its DOM node switches the tyre -----------------------------
  {
    const { context, page } = await open(LAPTOP);
    const ok = await activate(page, "Let the wheels leave the road");
    await page.waitForTimeout(300);
    const s = await settings(page);
    check("activating \"Let the wheels leave the road\" on its DOM node switches the tyre", ok && /tyre_contact=liftoff/.test(s), `found ${ok}, settings "${s}"`);
    await context.close();
  }

  // --- a phone, 320 CSS px and 200 % zoom ----------------------------------------------------------------------------
  for (const [name, options] of [["phone", PHONE], ["320 px", NARROW], ["200 % zoom", ZOOM200]]) {
    const { context, page } = await open(options);
    const scroll = await page.evaluate(() => ({ w: innerWidth, scrollW: Math.max(document.documentElement.scrollWidth, document.body.scrollWidth) }));
    check(`${name}: no horizontal scroll`, scroll.scrollW <= scroll.w, JSON.stringify(scroll));
    let v = await axe(page);
    check(`${name}: axe-core WCAG 2.0/2.1 A+AA: 0 violations`, v.length === 0, v.join("; "));
    const opened = await activate(page, "Controls");
    if (opened) {
      await page.waitForTimeout(300);
      v = await axe(page);
      check(`${name}, controls open: axe-core WCAG 2.0/2.1 A+AA: 0 violations`, v.length === 0, v.join("; "));
      const speed = await page.evaluate(() => !!document.querySelector('#ridelab_a11y [aria-label="speed_kmh slider"]'));
      check(`${name}: the controls sheet's speed slider is in the mirror`, speed);
    }
    await context.close();
  }
  check("no console errors", consoleErrors.length === 0, consoleErrors.slice(0, 5).join(" | "));
} catch (e) {
  check("a11y test ran to the end", false, String(e && e.stack || e));
} finally {
  if (browser) await browser.close();
  server.kill();
}
const failed = results.filter((r) => !r.ok).length;
console.log(`${results.length - failed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
