// Shared by the browser tests (smoke.mjs, run.mjs, tune.mjs, …): Chromium's headless flags, the first-frame probe,
// a free port and the site's server, the "canvas is not blank" picture check and the comparison of the page's JSON
// with the CLI's.
import { spawn } from "node:child_process";
import { createServer } from "node:net";
import { join } from "node:path";

// Headless Debian Chromium with software GL; no background traffic (this machine reaches no other host).
export const CHROMIUM_ARGS = [
  "--no-sandbox",
  "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--no-first-run",
  "--disable-default-apps",
  "--disable-features=Translate,OptimizationHints,MediaRouter",
];

// A free TCP port on 127.0.0.1.
export function freePort() {
  return new Promise((ok, fail) => {
    const s = createServer();
    s.once("error", fail);
    s.listen(0, "127.0.0.1", () => {
      const { port } = s.address();
      s.close(() => ok(port));
    });
  });
}

// scripts/serve.py serving `dir` on 127.0.0.1:`port`, started: { server (kill it at the end), base (its address) }.
export async function serveDist(root, dir, port) {
  const server = spawn("python3", [join(root, "scripts/serve.py"), "--dir", dir, "--port", String(port)], { stdio: ["ignore", "pipe", "pipe"] });
  server.stderr.on("data", () => {}); // access log
  await new Promise((ok, fail) => {
    server.stdout.once("data", ok);
    server.once("exit", (code) => fail(new Error(`server exited ${code}`)));
  });
  return { server, base: `http://127.0.0.1:${port}/` };
}

// Records the time of the first WebGL draw call (= eframe painted its first frame).
export function firstFrameProbe() {
  window.__ridelab = { firstDraw: null, started: null };
  for (const proto of [window.WebGLRenderingContext?.prototype, window.WebGL2RenderingContext?.prototype]) {
    if (!proto) continue;
    const draw = proto.drawElements;
    proto.drawElements = function (...a) {
      if (window.__ridelab.firstDraw === null) window.__ridelab.firstDraw = performance.now();
      return draw.apply(this, a);
    };
  }
  addEventListener("TrunkApplicationStarted", () => (window.__ridelab.started = performance.now()));
}


// A screenshot is "not blank" when egui painted over the page background (#1b1f24, shown by an empty canvas):
// another dominant colour, many distinct colours (anti-aliased text) and some pixels off the dominant one.
export async function pictureStats(analysisPage, png) {
  return analysisPage.evaluate(async (b64) => {
    const img = new Image();
    img.src = "data:image/png;base64," + b64;
    await img.decode();
    const c = new OffscreenCanvas(img.width, img.height);
    const g = c.getContext("2d");
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, img.width, img.height).data;
    const counts = new Map();
    for (let i = 0; i < d.length; i += 4) {
      const k = (d[i] << 16) | (d[i + 1] << 8) | d[i + 2];
      counts.set(k, (counts.get(k) || 0) + 1);
    }
    let top = 0;
    let dominant = 0;
    for (const [k, n] of counts) if (n > top) [top, dominant] = [n, k];
    return {
      width: img.width,
      height: img.height,
      colors: counts.size,
      dominant: "#" + dominant.toString(16).padStart(6, "0"),
      offBackground: 1 - top / (d.length / 4),
    };
  }, png.toString("base64"));
}


export const notBlank = (s) => s.dominant !== "#1b1f24" && s.colors >= 16 && s.offBackground >= 0.002;

// Two JSON values alike: the same keys and strings, numbers to `tol` relative; the worst difference named.
export function compareJson(a, b, tol = 1e-9) {
  let worst = { rel: 0, what: "" };
  let numbers = 0;
  let ok = true;
  const walk = (x, y, path) => {
    if (typeof x === "number" && typeof y === "number") {
      numbers++;
      const rel = x === y ? 0 : Math.abs(x - y) / Math.max(Math.abs(x), Math.abs(y));
      if (!(rel <= worst.rel)) worst = { rel, what: `${path}: ${x} vs ${y}` };
      if (!(rel <= tol)) ok = false;
    } else if (x && y && typeof x === "object" && typeof y === "object") {
      const keys = new Set([...Object.keys(x), ...Object.keys(y)]);
      for (const k of keys) walk(x[k], y[k], `${path}.${k}`);
    } else if (x !== y) {
      ok = false;
      worst = { rel: Infinity, what: `${path}: ${JSON.stringify(x)} vs ${JSON.stringify(y)}` };
    }
  };
  walk(a, b, "");
  return { ok, numbers, ...worst };
}
