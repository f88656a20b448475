// Trunk post_build hook: stamps dist/sw.js with this build's cache version (a hash of the app shell) and precache list.
// Runs in Trunk's staging dir ($TRUNK_STAGING_DIR), after index.html and the hashed .js/.wasm are written there.
import { createHash } from "node:crypto";
import { readdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";

const dir = process.env.TRUNK_STAGING_DIR || process.argv[2];
if (!dir) {
  console.error("stamp-sw: no TRUNK_STAGING_DIR (run as a Trunk hook, or pass the dist folder)");
  process.exit(1);
}

// The app shell: the page, the hashed bindings and wasm, the manifest, icons and language tables. Relative URLs only,
// so the site works from any sub-path.
const files = readdirSync(dir)
  .filter((f) => /\.(html|js|wasm|webmanifest|svg|png)$/.test(f) && f !== "sw.js")
  .sort();
if (!files.some((f) => f.endsWith(".wasm")) || !files.includes("index.html")) {
  console.error(`stamp-sw: expected index.html and a .wasm in ${dir}, found: ${files.join(", ")}`);
  process.exit(1);
}
// The language tables (lang/xx.json), so the page speaks any of its languages offline.
let langs = [];
try {
  langs = readdirSync(join(dir, "lang")).filter((f) => f.endsWith(".json")).sort().map((f) => "lang/" + f);
} catch {
  console.error(`stamp-sw: no lang/ folder in ${dir}`);
  process.exit(1);
}
files.push(...langs);
const hash = createHash("sha256");
for (const f of files) {
  hash.update(f + "\0");
  hash.update(readFileSync(join(dir, f)));
}
const version = hash.digest("hex").slice(0, 16);
const shell = ["./", ...files.map((f) => "./" + f)];

const swPath = join(dir, "sw.js");
const source = readFileSync(swPath, "utf8");
const line = /^const BUILD = .*;$/m;
if (!line.test(source)) {
  console.error("stamp-sw: no `const BUILD = ...;` line in sw.js");
  process.exit(1);
}
writeFileSync(swPath, source.replace(line, `const BUILD = ${JSON.stringify({ version, shell })};`));
console.log(`stamp-sw: cache ridelab-shell-${version}, ${shell.length} files`);
