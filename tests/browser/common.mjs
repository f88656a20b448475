// Shared by the browser tests (smoke.mjs, run.mjs, tune.mjs, …): Chromium's headless flags, the first-frame probe,
// the "canvas is not blank" picture check and the comparison of the page's JSON with the CLI's.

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
