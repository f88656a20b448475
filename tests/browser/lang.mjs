// RideLab browser test: the page's five languages (src/app/i18n, assets/lang/xx.json) in headless Debian Chromium.
// `#lang=xx` speaks xx (`window.ridelab.language()`, `strings()` = that language's table, checked against the file
// served, every key of en.json there); a first visit follows the browser's language (a context with locale de-DE),
// a chosen language is kept after a reload without the hash, a bad code is a notice and the page stays English;
// the service worker precaches the tables; each language's first screen at phone and laptop sizes is drawn (not
// blank) and saved for a look (artifacts/lang-xx-phone.png, lang-xx-laptop.png).
//
// Run: `node tests/browser/lang.mjs` with an existing dist-test/ (run.mjs runs it as a child process and counts its
// checks). Env: RIDELAB_DIST (default dist-test), RIDELAB_LANG_PORT (default: a free port), CHROMIUM.
import { mkdirSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS, firstFrameProbe, freePort, notBlank, pictureStats, serveDist } from "./common.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const dist = resolve(root, process.env.RIDELAB_DIST || "dist-test");
const artifacts = join(here, "artifacts");
mkdirSync(artifacts, { recursive: true });
const port = Number(process.env.RIDELAB_LANG_PORT) || (await freePort());

let failed = 0;
function check(name, ok, detail = "") {
  if (!ok) failed++;
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? ` - ${detail}` : ""}`);
}

const LANGS = ["en", "tr", "de", "es", "fr"];
const table = (code) => JSON.parse(readFileSync(join(root, "assets/lang", `${code}.json`), "utf8"));
const english = table("en");

const { server, base } = await serveDist(root, dist, port);
const dirs = [];
const errors = [];

async function open(options = {}) {
  const userDataDir = mkdtempSync(join(tmpdir(), "ridelab-lang-"));
  dirs.push(userDataDir);
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    args: CHROMIUM_ARGS,
    viewport: { width: 1280, height: 720 },
    ...options,
  });
  context.setDefaultTimeout(120000);
  await context.addInitScript(firstFrameProbe);
  return context;
}
async function visit(context, hash = "") {
  const page = context.pages()[0] || (await context.newPage());
  page.on("pageerror", (e) => errors.push(e.message));
  page.on("console", (m) => m.type() === "error" && errors.push(m.text()));
  await page.goto(base + hash, { waitUntil: "load" });
  await page.waitForFunction(() => window.ridelab && window.__ridelab && window.__ridelab.firstDraw !== null, null, { timeout: 90000 });
  return page;
}
/// Waits until the page speaks `code` (its table arrived: strings() differs from English for a translated key).
async function speaks(page, code) {
  const probe = Object.keys(english).find((k) => table(code)[k] && table(code)[k] !== k) || "Copy link";
  await page.waitForFunction(([code, probe, want]) => window.ridelab.language() === code
    && JSON.parse(window.ridelab.strings())[probe] === want, [code, probe, code === "en" ? probe : table(code)[probe]], { timeout: 30000 }).catch(() => {});
  await page.waitForTimeout(300);
}

try {
  // 1. Each language by link, at laptop and phone sizes.
  const analysis = await open();
  const analysisPage = await analysis.newPage();
  for (const [size, viewport, mobile] of [["laptop", { width: 1280, height: 720 }, false], ["phone", { width: 390, height: 844 }, true]]) {
    const context = await open({ viewport, isMobile: mobile, hasTouch: mobile, deviceScaleFactor: mobile ? 2 : 1 });
    for (const code of LANGS) {
      const page = await visit(context, `#lang=${code}`);
      await speaks(page, code);
      const got = await page.evaluate(() => ({ lang: window.ridelab.language(), strings: JSON.parse(window.ridelab.strings()) }));
      if (size === "laptop") {
        const want = table(code);
        const keys = Object.keys(english);
        const missing = keys.filter((k) => !(k in got.strings));
        const wrong = keys.filter((k) => (want[k] ?? k) !== got.strings[k]);
        check(`lang=${code}: language() is "${code}" and strings() is lang/${code}.json, every key of en.json (${keys.length})`,
          got.lang === code && missing.length === 0 && wrong.length === 0, `${missing.length} missing, ${wrong.length} differ${wrong.length ? `: ${JSON.stringify(wrong.slice(0, 3))}` : ""}`);
        if (code !== "en") {
          const own = keys.filter((k) => got.strings[k] !== k).length;
          check(`lang=${code}: most texts are not English`, own > 0.8 * keys.length, `${own} of ${keys.length}`);
        }
      }
      const png = await page.screenshot({ path: join(artifacts, `lang-${code}-${size}.png`) });
      const stats = await pictureStats(analysisPage, png);
      check(`lang=${code} at ${size} size draws its first screen (artifacts/lang-${code}-${size}.png)`, notBlank(stats), JSON.stringify(stats));
      const hash = await page.evaluate(() => location.hash);
      check(`lang=${code} at ${size} size: the address keeps lang=${code}`, code === "en" ? true : hash.includes(`lang=${code}`), hash);
      await page.close();
    }
    await context.close();
  }
  await analysis.close();

  // 2. A first visit follows the browser; a choice is kept; a bad code is a notice.
  const german = await open({ locale: "de-DE" });
  let page = await visit(german);
  await speaks(page, "de");
  check("a first visit in a German browser speaks German (no lang in the link)", (await page.evaluate(() => window.ridelab.language())) === "de");
  page = await visit(german, "#lang=fr");
  await speaks(page, "fr");
  await page.goto(base, { waitUntil: "load" });
  await page.waitForFunction(() => window.ridelab && window.ridelab.language, null, { timeout: 90000 });
  await speaks(page, "fr");
  check("a language chosen by a link is kept after a reload without it (saved with the settings)",
    (await page.evaluate(() => window.ridelab.language())) === "fr");
  const swTables = await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    const names = await caches.keys();
    const found = [];
    for (const n of names) {
      const cache = await caches.open(n);
      for (const r of await cache.keys()) if (/\/lang\/[a-z]{2}\.json$/.test(r.url)) found.push(r.url.replace(/.*\/lang\//, ""));
    }
    return [...new Set(found)].sort();
  }).catch((e) => String(e));
  check("the service worker precaches the five language tables (offline in any language)", JSON.stringify(swTables) === JSON.stringify(["de.json", "en.json", "es.json", "fr.json", "tr.json"]), JSON.stringify(swTables));
  await german.close();
  const plain = await open({ locale: "en-US" });
  page = await visit(plain, "#lang=xx&speed_kmh=90");
  await page.waitForTimeout(300);
  const bad = await page.evaluate(() => ({ lang: window.ridelab.language(), summary: JSON.parse(window.ridelab.summary()) }));
  check("lang=xx: the page stays English and keeps the rest of the link", bad.lang === "en" && bad.summary.speed_kmh === 90, JSON.stringify({ lang: bad.lang, speed: bad.summary.speed_kmh }));
  await plain.close();
  check("no page errors", errors.length === 0, errors.slice(0, 3).join(" | "));
} catch (e) {
  check(`lang.mjs ran to the end`, false, e.stack || String(e));
} finally {
  server.kill();
  for (const d of dirs) rmSync(d, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
