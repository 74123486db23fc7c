// The three.js agreement (docs/GLTF.md §10): three.js r187's render of our converted glTF
// (look_render.mjs) against our tracer's glTF-BRDF render of the same material
// (`phong3ds compare --spp 1`, one sample at each pixel's centre as the rasteriser takes it),
// per-pixel CIEDE2000 (look_delta.mjs, a peer of the C++ one) over the pixels wholly on the
// sphere, on constructed materials (make_look_fixtures: glossiness 0…100 % at three levels,
// Soften, tinted specular, dark and saturated diffuse) and on corpus files' materials.
//
//   node look_agreement.mjs --phong3ds BIN --gltf 3DS2GLTF --fixtures MAKE_LOOK_FIXTURES
//                           --corpus DIR --out DIR
//
// Fails when a material's mean ΔE exceeds kMean or its 95th percentile exceeds kP95 (the
// tolerance docs/GLTF.md §10 states), or when a material has no render of its name. Writes
// OUT/agreement.md (the table of every material). Exit 0 pass, 1 fail, 77 skipped (no
// chromium or puppeteer-core; or no corpus, after the constructed materials passed).
import {execFileSync} from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import {fileURLToPath} from 'node:url';
import {compareImages, deltaE2000, readPng} from './look_delta.mjs';

// Measured (docs/GLTF.md §10): mean ≤ 0.60 and p95 ≤ 1.48 on every material of the formulas and
// every corpus material of the fitted factors; the tolerance leaves room for SwiftShader builds.
const kMean = 1.0, kP95 = 2.5;
// The constructed grid under the fitted factors reaches F0 up to ~0.8 with a rough lobe
// (glossiness ≤ 0.2, level ≥ 1), where three.js' multiple-scattering compensation of the
// direct specular, 1 + F0·(1/E_ss − 1), which the glTF BRDF does not have, brightens the
// highlight: measured mean 4.12, p95 5.77 at worst (g0_l200). That set has its own tolerance.
const kMeanHighF0 = 4.5, kP95HighF0 = 6.5;

const here = path.dirname(fileURLToPath(import.meta.url));
const args = {};
for (let i = 2; i < process.argv.length; i += 2) args[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
for (const k of ['phong3ds', 'gltf', 'fixtures', 'out'])
  if (!args[k]) { console.error(`look_agreement: --${k} is required`); process.exit(2); }
const out = path.resolve(args.out);
fs.rmSync(out, {recursive: true, force: true});
fs.mkdirSync(out, {recursive: true});
let failures = 0;
const fail = (msg) => { failures++; console.log('FAIL ' + msg); };

// The ΔE code first, on Sharma, Wu and Dalal's published pairs (their table 1: pairs 1, 17, 34).
for (const [a, b, want] of [[[50, 2.6772, -79.7751], [50, 0, -82.7485], 2.0425],
                            [[50, 2.5, 0], [73, 25, -18], 27.1492],
                            [[2.0776, 0.0795, -1.135], [0.9033, -0.0636, -0.5514], 0.9082]])
  if (Math.abs(deltaE2000(a, b) - want) > 5e-5) fail(`CIEDE2000 ${a} ${b}: ${deltaE2000(a, b)}, want ${want}`);

// Corpus files: untextured and textured, diffuse-only and glossy, translucent, many materials.
const corpusFiles = ['assimp/test/models/3DS/fels.3ds', 'assimp/test/models/3DS/cubes_with_alpha.3DS',
                     'assimp/test/models/3DS/test1.3ds', 'online3dviewer/test/testfiles/3ds/cube_with_materials.3ds',
                     'celestiacontent/extras-standard/apollo/models/apollo.3ds',
                     'celestiacontent/extras-standard/shroxmars/models/marsglobalsurvr.3ds',
                     'celestiacontent/extras-standard/skylab/models/skylab.3ds',
                     'celestiacontent/extras-standard/shroxclassic/models/gemini.3ds'];
const run = (bin, argv) => execFileSync(bin, argv, {stdio: ['ignore', 'pipe', 'pipe']}).toString();

const fx = path.join(out, 'fixtures');
run(args.fixtures, [fx]);
const inputs = [{label: 'constructed', file: path.join(fx, 'look_grid.mli'), pbr: 'formulas'},
                {label: 'constructed (fitted)', file: path.join(fx, 'look_grid.mli'), pbr: 'fitted',
                 mean: kMeanHighF0, p95: kP95HighF0}];
let corpusMissing = !args.corpus || !fs.existsSync(args.corpus);
for (const f of corpusFiles) {
  const p = path.join(args.corpus || '', f);
  if (!fs.existsSync(p)) { corpusMissing = true; continue; }
  inputs.push({label: f, file: p, pbr: 'fitted'});
}

// Each input alone in a folder (no texture found: base colours stay, as compare's maps-off
// side), converted, compared, and its glTF rendered by three.js.
const jobs = [];
inputs.forEach((inp, k) => {
  const stage = path.join(out, 'stage', String(k));
  fs.mkdirSync(stage, {recursive: true});
  const src = path.join(stage, path.basename(inp.file));
  fs.copyFileSync(inp.file, src);
  inp.gltf = path.join(stage, 'model.gltf');
  inp.cmp = path.join(out, 'compare', String(k));
  inp.three = path.join(out, 'three', String(k));
  run(args.gltf, [src, '-o', inp.gltf, '-q', '--pbr', inp.pbr]);
  run(args.phong3ds, ['compare', src, '-o', inp.cmp, '--spp', '1', '-q', '--pbr', inp.pbr]);
  jobs.push(`${inp.gltf}\t${inp.three}`);
});
fs.writeFileSync(path.join(out, 'jobs.tsv'), jobs.join('\n') + '\n');
try {
  execFileSync(process.execPath, [path.join(here, 'look_render.mjs'), '--jobs', path.join(out, 'jobs.tsv')],
               {stdio: ['ignore', 'inherit', 'inherit']});
} catch (e) {
  if (e.status === 77) { console.log('look_agreement: SKIP — no chromium or puppeteer-core'); process.exit(77); }
  fail(`look_render.mjs exit ${e.status}`);
}

// compare's rows (its page: data-file and the name as UTF-8 text) against look.json's names.
const unescape = (s) => s.replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&#39;/g, "'")
  .replace(/&amp;/g, '&');
const rows = [];
for (const inp of inputs) {
  const html = fs.readFileSync(path.join(inp.cmp, 'index.html'), 'utf8');
  const look = JSON.parse(fs.readFileSync(path.join(inp.three, 'look.json'), 'utf8'));
  if (look.error) { fail(`${inp.label}: three.js: ${look.error}`); continue; }
  const taken = new Set();
  for (const m of html.matchAll(/<tr data-file="([^"]*)"><td class="name">(.*?)<br>/g)) {
    const name = unescape(m[2]);
    const r = look.materials.find((x) => x.name === name && !taken.has(x.index));
    if (!r) { fail(`${inp.label}: material '${name}' has no three.js render`); continue; }
    taken.add(r.index);
    const d = compareImages(readPng(path.join(inp.three, r.file)), readPng(path.join(inp.cmp, unescape(m[1]) + '.gltf.png')));
    rows.push({label: inp.label, name, ...d});
    const tm = inp.mean ?? kMean, tp = inp.p95 ?? kP95;
    if (d.mean > tm || d.p95 > tp)
      fail(`${inp.label} '${name}': mean ΔE ${d.mean.toFixed(3)} (≤ ${tm}), p95 ${d.p95.toFixed(3)} (≤ ${tp})`);
  }
}
const q = (v, p) => { const s = [...v].sort((a, b) => a - b); return s.length ? s[Math.ceil(p * s.length) - 1] : 0; };
let md = '| set | materials | median mean ΔE | max mean ΔE | median p95 | max p95 | max ΔE |\n|---|---|---|---|---|---|---|\n';
for (const set of ['constructed', 'constructed (fitted)', 'corpus']) {
  const rs = rows.filter((r) => (set === 'corpus' ? !r.label.startsWith('constructed') : r.label === set));
  if (!rs.length) continue;
  md += `| ${set} | ${rs.length} | ${q(rs.map((r) => r.mean), 0.5).toFixed(3)} | ${q(rs.map((r) => r.mean), 1).toFixed(3)} | ` +
        `${q(rs.map((r) => r.p95), 0.5).toFixed(3)} | ${q(rs.map((r) => r.p95), 1).toFixed(3)} | ${q(rs.map((r) => r.max), 1).toFixed(2)} |\n`;
}
md += '\n| input | material | mean | p95 | max |\n|---|---|---|---|---|\n';
for (const r of rows) md += `| ${r.label} | ${r.name} | ${r.mean.toFixed(3)} | ${r.p95.toFixed(3)} | ${r.max.toFixed(2)} |\n`;
fs.writeFileSync(path.join(out, 'agreement.md'), md);
console.log(md.split('\n\n')[0]);
console.log(`look_agreement: ${rows.length} materials, tolerance mean ≤ ${kMean}, p95 ≤ ${kP95} (constructed, fitted: ${kMeanHighF0}, ${kP95HighF0}): ${failures ? 'FAIL' : 'ok'}`);
if (failures) process.exit(1);
if (corpusMissing) { console.log(`look_agreement: SKIP — corpus files missing under ${args.corpus}`); process.exit(77); }
