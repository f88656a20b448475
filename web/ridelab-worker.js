// RideLab's worker (src/web/pool.rs): instantiates the page's own wasm module, posted once compiled, and computes rows
// of a seat-tuning map or runs of the paper's study. Messages in: {type: "init", module, glue} (a WebAssembly.Module and
// the address of the wasm-bindgen glue), then {type: "row", job, row, text?} (the job's text with a job's first piece to
// this worker only: the worker keeps the job built from it for the pieces that follow). Out: {type: "ready"},
// {type: "row", job, row, cells, errors} (a map's row; cells a Float64Array, transferred), {type: "row", job, row, json}
// or {..., error} (a study's run), or {type: "failed", reason} after which the page computes on its own thread.
let glue = null;
const failed = (err) => postMessage({ type: "failed", reason: String((err && (err.message || err)) || "unknown error") });

self.onmessage = async (e) => {
  const m = e.data;
  if (m.type === "init") {
    try {
      glue = await import(m.glue);
      // Same module, own memory; its start function sees no window and starts nothing.
      glue.initSync({ module: m.module });
      postMessage({ type: "ready" });
    } catch (err) {
      failed(err);
    }
  } else if (m.type === "row") {
    try {
      if (m.text !== undefined) glue.ridelab_worker_job(m.text);
      const r = glue.ridelab_worker_row(m.row);
      postMessage({ type: "row", job: m.job, row: m.row, ...r }, r.cells ? [r.cells.buffer] : []);
    } catch (err) {
      failed(err);
    }
  }
};
