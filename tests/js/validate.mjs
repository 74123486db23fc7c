// node validate.mjs [-v] FILE.gltf|FILE.glb ...   (-v: also list info messages)
// Runs the Khronos glTF-Validator on each file (external .bin and images loaded through
// externalResourceFunction, so they are validated too). Prints one line per file and every
// message of severity error, warning or info; exits 1 if any file has an error or a warning.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

const verbose = process.argv.includes('-v');
const files = process.argv.slice(2).filter((a) => a !== '-v');
if (files.length === 0) {
  console.error('usage: node validate.mjs FILE.gltf|FILE.glb ...');
  process.exit(2);
}

let bad = 0;
let totals = { errors: 0, warnings: 0, infos: 0, hints: 0 };
for (const file of files) {
  const data = new Uint8Array(await readFile(file));
  const dir = path.dirname(file);
  let report;
  try {
    report = await validator.validateBytes(data, {
      uri: path.basename(file),
      maxIssues: 0,
      externalResourceFunction: (uri) =>
        readFile(path.join(dir, decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
    });
  } catch (e) {
    console.log(`FAIL ${file}: validator rejected the input: ${e}`);
    ++bad;
    continue;
  }
  const is = report.issues;
  totals.errors += is.numErrors;
  totals.warnings += is.numWarnings;
  totals.infos += is.numInfos;
  totals.hints += is.numHints;
  const ok = is.numErrors === 0 && is.numWarnings === 0;
  if (!ok) ++bad;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${file}: ${is.numErrors} errors, ${is.numWarnings} warnings, ` +
              `${is.numInfos} infos, ${is.numHints} hints`);
  for (const m of is.messages) {
    if (m.severity <= (verbose ? 2 : 1)) {
      const sev = ['error', 'warning', 'info'][m.severity];
      console.log(`    ${sev} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
    }
  }
}
console.log(`validator ${validator.version()}: ${files.length} files, ${bad} with errors or warnings ` +
            `(totals: ${totals.errors} errors, ${totals.warnings} warnings, ${totals.infos} infos, ${totals.hints} hints)`);
process.exit(bad ? 1 : 0);
