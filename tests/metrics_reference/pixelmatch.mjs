// Runs the real pixelmatch 7 and 8 (npm) on every pair of a manifest and prints
// their counts as JSON. Used by tests/metrics_reference.rs; not part of gimbal.
// usage: node pixelmatch.mjs NODE_MODULES_DIR MANIFEST.json
// The manifest is [{ "name", "expected", "actual" }]; the output is
// { name: { "pm7": [[threshold, includeAA, count], ...], "pm8": [...] } }.
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { join } from 'node:path';

const [modules, manifestPath] = process.argv.slice(2);
const require = createRequire(join(modules, 'noop.js'));
const { PNG } = require('pngjs');
const pm7 = (await import(pathToFileURL(join(modules, 'pm7', 'index.js')))).default;
const pm8 = (await import(pathToFileURL(join(modules, 'pm8', 'index.js')))).default;
const version = (name) => JSON.parse(readFileSync(join(modules, name, 'package.json'))).version;

const out = { versions: { pm7: version('pm7'), pm8: version('pm8') }, pairs: {} };
for (const pair of JSON.parse(readFileSync(manifestPath))) {
  const a = PNG.sync.read(readFileSync(pair.expected));
  const b = PNG.sync.read(readFileSync(pair.actual));
  const result = { pm7: [], pm8: [] };
  for (const threshold of pair.thresholds) {
    for (const includeAA of [false, true]) {
      // pixelmatch 7 blends translucent pixels over white only with checkerboard: false
      // (its default since 7.0 is a checkerboard); that is pixelmatch 5/6 and Playwright's YIQ.
      result.pm7.push([threshold, includeAA,
        pm7(a.data, b.data, null, a.width, a.height, { threshold, includeAA, checkerboard: false })]);
      result.pm8.push([threshold, includeAA,
        pm8(a.data, b.data, null, a.width, a.height, { threshold, includeAA })]);
    }
  }
  out.pairs[pair.name] = result;
}
console.log(JSON.stringify(out));
