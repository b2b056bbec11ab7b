// Gzipped size of the initial JavaScript of the built front end (issue #3: target ≤ 1 MB).
//
//   node benchmarks/bundle_size.mjs [web/dist] [--json OUT] [--check]
//
// "Initial" is what a browser must fetch before the first screen: the module scripts and
// modulepreload links of index.html and, transitively, their static imports (import … from "…",
// import "…"); the lazy chunks behind import("…") (the 3D walk panel, the PDF writer) are listed
// apart. Sizes are zlib gzip at level 9 of each file (what a server's gzip would send, roughly).
// With --check the exit code is 1 when the initial JavaScript is over the target.
import { existsSync, readdirSync, readFileSync, writeFileSync } from "node:fs";
import { dirname, join, relative, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { gzipSync } from "node:zlib";

const TARGET_BYTES = 1_000_000; // 1 MB
const args = process.argv.slice(2);
const jsonOut = args.includes("--json") ? args[args.indexOf("--json") + 1] : null;
const check = args.includes("--check");
const positional = args.filter((a, i) => !a.startsWith("--") && args[i - 1] !== "--json");
const here = dirname(fileURLToPath(import.meta.url));
const dist = resolve(positional[0] ?? join(here, "..", "web", "dist"));
if (!existsSync(join(dist, "index.html"))) {
  console.error(`no ${join(dist, "index.html")}: build the front end first (make web-build)`);
  process.exit(2);
}

const html = readFileSync(join(dist, "index.html"), "utf8");
const toFile = (url, from) => (url.startsWith("/") ? join(dist, url) : resolve(dirname(from), url));

/** Static import specifiers of an ES module (not `import(` calls). */
export function staticImports(code) {
  const out = new Set();
  const re = /(?:^|[^\w$.])import\s*(?:[\w$*{}\s,]+?\s*from\s*)?["']([^"']+\.m?js)["']/g;
  for (const m of code.matchAll(re)) out.add(m[1]);
  // re-exports: export … from "…"
  for (const m of code.matchAll(/(?:^|[^\w$.])export\s*(?:\*|\{[^}]*\})\s*from\s*["']([^"']+\.m?js)["']/g)) out.add(m[1]);
  return [...out];
}

const entries = [];
for (const m of html.matchAll(/<script[^>]*type="module"[^>]*src="([^"]+)"/g)) entries.push(toFile(m[1], join(dist, "index.html")));
for (const m of html.matchAll(/<link[^>]*rel="modulepreload"[^>]*href="([^"]+)"/g)) entries.push(toFile(m[1], join(dist, "index.html")));
const css = [...html.matchAll(/<link[^>]*rel="stylesheet"[^>]*href="([^"]+)"/g)].map((m) => toFile(m[1], join(dist, "index.html")));

const initial = new Map(); // file -> { raw, gz }
const queue = [...entries];
while (queue.length) {
  const file = queue.shift();
  if (initial.has(file) || !existsSync(file)) continue;
  const buf = readFileSync(file);
  initial.set(file, { raw: buf.length, gz: gzipSync(buf, { level: 9 }).length });
  for (const spec of staticImports(buf.toString("utf8"))) if (spec.startsWith(".") || spec.startsWith("/")) queue.push(toFile(spec, file));
}

const size = (f) => {
  const buf = readFileSync(f);
  return { raw: buf.length, gz: gzipSync(buf, { level: 9 }).length };
};
const assets = existsSync(join(dist, "assets")) ? readdirSync(join(dist, "assets")).map((f) => join(dist, "assets", f)) : [];
const lazy = assets.filter((f) => /\.m?js$/.test(f) && !initial.has(f)).map((f) => [f, size(f)]);
const cssSizes = css.filter(existsSync).map((f) => [f, size(f)]);

const kb = (n) => `${(n / 1024).toFixed(1).padStart(8)} KiB`;
const sum = (rows) => rows.reduce((s, [, v]) => s + v.gz, 0);
const sumRaw = (rows) => rows.reduce((s, [, v]) => s + v.raw, 0);
const rel = (f) => relative(dist, f);
const initRows = [...initial.entries()];
console.log(`initial JavaScript of ${dist} (entry + static imports):`);
for (const [f, v] of initRows) console.log(`  ${rel(f).padEnd(44)} raw ${kb(v.raw)}  gzip ${kb(v.gz)}`);
const total = sum(initRows);
console.log(`  ${"TOTAL initial JS".padEnd(44)} raw ${kb(sumRaw(initRows))}  gzip ${kb(total)}  (${total} bytes)`);
for (const [f, v] of cssSizes) console.log(`  initial CSS ${rel(f).padEnd(32)} raw ${kb(v.raw)}  gzip ${kb(v.gz)}`);
console.log("lazy chunks (not in the initial load):");
for (const [f, v] of lazy) console.log(`  ${rel(f).padEnd(44)} raw ${kb(v.raw)}  gzip ${kb(v.gz)}`);
console.log(`  ${"TOTAL lazy JS".padEnd(44)} raw ${kb(sumRaw(lazy))}  gzip ${kb(sum(lazy))}`);
const met = total <= TARGET_BYTES;
console.log(`initial JS gzip ${(total / 1e6).toFixed(3)} MB (target ≤ ${(TARGET_BYTES / 1e6).toFixed(0)} MB): ${met ? "met" : "MISSED"}`);
if (jsonOut) {
  writeFileSync(
    jsonOut,
    JSON.stringify(
      {
        initial_js: Object.fromEntries(initRows.map(([f, v]) => [rel(f), v])),
        initial_js_gzip_bytes: total,
        initial_css: Object.fromEntries(cssSizes.map(([f, v]) => [rel(f), v])),
        lazy_js: Object.fromEntries(lazy.map(([f, v]) => [rel(f), v])),
        target_bytes: TARGET_BYTES,
        met,
      },
      null,
      2,
    ),
  );
}
if (check && !met) process.exit(1);
