// Pre-compress the built front end: NAME.br and NAME.gz beside every text asset of web/dist (the
// service sends them with Content-Encoding when the browser accepts it, service/http.py).
// Usage: node scripts/compress.mjs [dist]   (run by `npm run build`)
import { readdirSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { brotliCompressSync, constants, gzipSync } from "node:zlib";

const TEXT = /\.(js|mjs|css|html|svg|json|txt|ttf|woff|wasm)$/;
const MIN_BYTES = 1024;

function* files(dir) {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) yield* files(path);
    else yield path;
  }
}

const dist = process.argv[2] ?? "dist";
let raw = 0;
let br = 0;
let gz = 0;
for (const path of files(dist)) {
  if (!TEXT.test(path)) continue;
  const data = readFileSync(path);
  if (data.length < MIN_BYTES) continue;
  const b = brotliCompressSync(data, {
    params: { [constants.BROTLI_PARAM_QUALITY]: 11, [constants.BROTLI_PARAM_SIZE_HINT]: data.length },
  });
  const g = gzipSync(data, { level: 9 });
  writeFileSync(`${path}.br`, b);
  writeFileSync(`${path}.gz`, g);
  raw += data.length;
  br += b.length;
  gz += g.length;
}
const mb = (n) => (n / 1e6).toFixed(2);
console.log(`compress: ${mb(raw)} MB of text assets -> ${mb(gz)} MB gzip, ${mb(br)} MB brotli`);
