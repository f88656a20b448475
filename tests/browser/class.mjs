// RideLab browser test: class links and embedding (the test build dist-test/ in headless Debian Chromium).
// The README's example course page ("Class links and embedding"), served here by node on another origin with its
// iframe pointed at the test server, embeds RideLab with #embed=1&controls=k_seat,c_seat&reveal=1: it receives ridelab:ready and ridelab:run (the summary as an object), a ridelab:set message changes
// the run (a new ridelab:run at the new speed), a refused or malformed ridelab:* message posts ridelab:error, and a
// message of another type is ignored. Then a #controls=…&reveal=1 link through the real page (layout(), the
// widget locator, "Reveal"), and the "Share with class" dialog: its QR code, read from a screenshot with jsQR
// (pngjs decodes the PNG), is the class link.
//
// Run: `node tests/browser/class.mjs` with an existing dist-test/ (run.mjs runs it as a child process and counts
// its checks). Env: RIDELAB_DIST (default dist-test), RIDELAB_CLASS_PORT (default: a free port), CHROMIUM
// (default /usr/bin/chromium). Prints one `ok  `/`FAIL` line per check.
import { mkdirSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { createServer as httpServer } from "node:http";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import jsQR from "jsqr";
import { PNG } from "pngjs";
import { chromium } from "playwright-core";
import { CHROMIUM_ARGS, firstFrameProbe, freePort, serveDist } from "./common.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, "../..");
const dist = resolve(root, process.env.RIDELAB_DIST || "dist-test");
const artifacts = join(here, "artifacts");
mkdirSync(artifacts, { recursive: true });
const port = Number(process.env.RIDELAB_CLASS_PORT) || (await freePort());

let failed = 0;
function check(name, ok, detail = "") {
  if (!ok) failed++;
  console.log(`${ok ? "ok  " : "FAIL"} ${name}${detail ? ` - ${detail}` : ""}`);
}
const J = (s) => JSON.parse(s);

// RideLab on 127.0.0.1:port; the course page on localhost:coursePort (another origin: postMessage must cross it).
const { server, base } = await serveDist(root, dist, port);
// The README's example page, as written but for the address of the iframe.
const readme = readFileSync(join(root, "README.md"), "utf8");
const example = readme.split("\n### Class links and embedding\n")[1]?.split("```html\n")[2]?.split("\n```")[0] || "";
const coursePage = example.replaceAll("https://example.org/ridelab/", base);
// The messages the page keeps (its `messages`) and a raw postMessage to the iframe (the README's `send` makes
// only good ridelab:set messages).
const post = (page, m) => page.evaluate((m) => document.getElementById("ridelab").contentWindow.postMessage(m, "*"), m);
const course = httpServer((req, res) => {
  res.writeHead(200, { "content-type": "text/html; charset=utf-8", "cache-control": "no-cache" });
  res.end(coursePage);
});
const coursePort = await freePort();
await new Promise((ok) => course.listen(coursePort, "127.0.0.1", ok));

const userDataDir = mkdtempSync(join(tmpdir(), "ridelab-class-"));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
  headless: true,
  args: CHROMIUM_ARGS,
  viewport: { width: 1280, height: 720 },
  locale: "en-US",
});
context.setDefaultTimeout(90000);
await context.addInitScript(firstFrameProbe);
const pageErrors = [];

async function visit(hash) {
  const page = await context.newPage();
  page.on("pageerror", (e) => pageErrors.push(e.message));
  await page.goto(base + "index.html" + hash, { waitUntil: "load" });
  await page.waitForFunction(() => window.ridelab && window.__ridelab && window.__ridelab.firstDraw !== null, null, { timeout: 90000 });
  await page.waitForTimeout(300);
  return page;
}
const rect = (page, text) => page.evaluate((t) => window.ridelab.widgetRect(t), text);
async function click(page, text) {
  const r = await rect(page, text);
  if (!r) return false;
  const box = r.rect || r.label;
  await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
  await page.waitForTimeout(300);
  return true;
}
/// The course page's messages of `type` (waits up to `ms` for `count` of them).
async function messages(page, type, count = 1, ms = 30000) {
  try {
    await page.waitForFunction(([t, n]) => messages.filter((m) => m && m.type === t).length >= n, [type, count], { timeout: ms });
  } catch {
    // (fewer: the checks below say so)
  }
  return page.evaluate((t) => messages.filter((m) => m && m.type === t), type);
}

try {
  // 1. Embedded on another origin: ready, the first run, set, errors, foreign types ignored.
  {
    const page = await context.newPage();
    page.on("pageerror", (e) => pageErrors.push(e.message));
    check("the README has the example course page", example.includes("<iframe") && example.includes("ridelab:set"), `${example.length} characters`);
    await page.goto(`http://localhost:${coursePort}/course.html`, { waitUntil: "load" });
    const ready = await messages(page, "ridelab:ready");
    check("embedded: ridelab:ready is posted once with the version", ready.length === 1 && typeof ready[0].version === "string" && ready[0].version.length > 0, JSON.stringify(ready));
    const runs = await messages(page, "ridelab:run");
    const first = runs[0]?.summary;
    check(
      "embedded: ridelab:run carries the summary as an object (paper1 at 60 km/h)",
      first && typeof first === "object" && first.road === "paper1" && first.speed_kmh === 60 && typeof first.seat_comfort?.aw_rms === "number",
      JSON.stringify(first)?.slice(0, 200),
    );
    const frame = page.frames().find((f) => f.url().startsWith(base));
    const layout = frame ? J(await frame.evaluate(() => window.ridelab.layout())) : {};
    check(
      "embedded: the README's link is applied (layout(): embed, reveal, controls k_seat, c_seat)",
      layout.embed === true && layout.reveal === true && JSON.stringify(layout.controls) === JSON.stringify(["k_seat", "c_seat"]),
      JSON.stringify(layout).slice(0, 200),
    );
    const copyLink = frame ? await frame.evaluate(() => window.ridelab.widgetRect("Copy link")) : "no frame";
    check("embedded: no top bar (no \"Copy link\" button)", copyLink === null, JSON.stringify(copyLink));

    const before = runs.length;
    // The README's buttons: "120 km/h" sends a ridelab:set.
    await page.click("button[data-speed='120']");
    const after = await messages(page, "ridelab:run", before + 1);
    const last = after[after.length - 1]?.summary;
    check("ridelab:set speed_kmh 120: a new ridelab:run at 120 km/h", after.length === before + 1 && last?.speed_kmh === 120, `${after.length} runs, last at ${last?.speed_kmh}`);
    const logged = await page.evaluate(() => document.getElementById("log").textContent);
    check("the README page logs ready and both runs", /is ready/.test(logged) && /60 km\/h: seat a_w/.test(logged) && /120 km\/h: seat a_w/.test(logged), JSON.stringify(logged));
    const inFrame = frame ? J(await frame.evaluate(() => window.ridelab.summary())) : {};
    check("… and the page's own summary() is that run", inFrame.speed_kmh === 120 && inFrame.peaks?.x_seat?.value === last?.peaks?.x_seat?.value);

    await post(page, { type: "ridelab:set", name: "speed_kmh", value: 1e308 });
    let errors = await messages(page, "ridelab:error", 1);
    check("a refused ridelab:set posts ridelab:error naming the field", errors.length === 1 && errors[0].message.includes("speed_kmh"), JSON.stringify(errors));
    await post(page, { type: "ridelab:set", value: 1 });
    errors = await messages(page, "ridelab:error", 2);
    check("a ridelab:set without a name posts ridelab:error", errors.length === 2 && /name/.test(errors[1].message), JSON.stringify(errors[1]));
    await post(page, { type: "ridelab:reload" });
    errors = await messages(page, "ridelab:error", 3);
    check("an unknown ridelab:* type posts ridelab:error naming it", errors.length === 3 && errors[2].message.includes("ridelab:reload"), JSON.stringify(errors[2]));
    const count = await page.evaluate(() => messages.length);
    await post(page, { type: "someone-else", name: "speed_kmh", value: 90 });
    await post(page, "ridelab:set");
    await page.waitForTimeout(1000);
    const now = await page.evaluate(() => messages.length);
    const speed = frame ? J(await frame.evaluate(() => window.ridelab.summary())).speed_kmh : null;
    check("messages of other types are ignored (no answer, no change)", now === count && speed === 120, `${now - count} answers, speed ${speed}`);
    const runsAtEnd = await messages(page, "ridelab:run", 0, 10);
    check("no refused message posts a run", runsAtEnd.length === before + 1, `${runsAtEnd.length} runs`);
    await page.close();
  }

  // 2. Not embedded: the page posts nothing to itself.
  {
    const page = await visit("");
    const own = await page.evaluate(() => new Promise((ok) => {
      const seen = [];
      addEventListener("message", (e) => seen.push(e.data));
      window.ridelab.set("speed_kmh", 90);
      setTimeout(() => ok(seen), 500);
    }));
    check("a page on its own posts no ridelab:* message", own.length === 0, JSON.stringify(own));
    await page.evaluate(() => window.ridelab.set("speed_kmh", 60));
    await page.close();
  }

  // 3. A class link through the real page: only the named controls, the answer behind "Reveal".
  {
    const page = await visit("#controls=k_seat,speed_kmh&reveal=1");
    const L = J(await page.evaluate(() => window.ridelab.layout()));
    check("link controls=k_seat,speed_kmh: layout() names them", JSON.stringify(L.controls) === JSON.stringify(["k_seat", "speed_kmh"]) && L.reveal === true, JSON.stringify({ controls: L.controls, reveal: L.reveal }));
    check("… the k_seat control is drawn", (await rect(page, "k_seat")) !== null);
    check("… k_front and \"Paper defaults\" are not", (await rect(page, "k_front")) === null && (await rect(page, "Paper defaults")) === null);
    check("reveal=1: no a_w figure before Reveal", (await rect(page, "a_w = ")) === null);
    check("reveal=1: a Reveal button", await click(page, "Reveal"));
    const shown = await rect(page, "a_w = ");
    check("after Reveal the a_w figure is drawn", shown !== null && (await rect(page, "Reveal")) === null, JSON.stringify(shown?.text));
    await page.evaluate(() => window.ridelab.set("k_seat", 9000));
    await page.waitForTimeout(300);
    check("a changed setting hides it again", (await rect(page, "a_w = ")) === null);
    const hash = await page.evaluate(() => location.hash);
    check("the address keeps the view entries", hash === "#k_seat=9000&controls=k_seat,speed_kmh&reveal=1", hash);

    // 4. "Share with class": the QR code in a screenshot decodes to the class link.
    check("\"Share with class\" opens the dialog", await click(page, "Share with class"));
    await page.waitForTimeout(500);
    const png = await page.screenshot({ path: join(artifacts, "class-share-dialog.png") });
    const img = PNG.sync.read(png);
    const code = jsQR(new Uint8ClampedArray(img.data.buffer, img.data.byteOffset, img.data.length), img.width, img.height);
    const want = `${base}index.html#k_seat=9000&controls=speed_kmh,k_seat&reveal=1`;
    check("the dialog's QR code (jsQR on a screenshot) is the class link", code?.data === want, `${JSON.stringify(code?.data)} vs ${want}`);
    if (code) {
      const side = Math.abs(code.location.topRightCorner.x - code.location.topLeftCorner.x);
      check("the QR code is drawn large (at least 250 px between its corner finders)", side >= 250, `${side.toFixed(0)} px`);
    }
    await page.keyboard.press("Escape");
    await page.waitForTimeout(300);
    check("Escape closes the dialog", (await rect(page, "Class link")) === null);
    await page.evaluate(() => window.ridelab.set("k_seat", 8000));
    await page.close();
  }

  // 5. A later plain visit is the ordinary page: the view entries are not stored.
  {
    const page = await visit("");
    const L = J(await page.evaluate(() => window.ridelab.layout()));
    check("a later plain visit shows every control, no reveal, no embed", L.controls === null && L.reveal === false && L.embed === false, JSON.stringify({ controls: L.controls, reveal: L.reveal, embed: L.embed }));
    await page.close();
  }
  check("no page errors", pageErrors.length === 0, pageErrors.join("; "));
} finally {
  await context.close();
  server.kill();
  course.close();
  rmSync(userDataDir, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
