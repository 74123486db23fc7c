// three.js r187's rendering of glTF materials on the 3ds Max sample slot (docs/GLTF.md §10):
// every material of a .gltf/.glb, as three's GLTFLoader reads it, on a unit sphere seen through
// the sample slot of src/scene/default_view.h swatchScene, in headless Chromium (Debian's
// /usr/bin/chromium, SwiftShader WebGL) driven by puppeteer-core; no browser is downloaded.
//
//   node look_render.mjs [options] IN.gltf|IN.glb -o OUTDIR
//   node look_render.mjs [options] --jobs LIST      (LIST: one "IN<TAB>OUTDIR" per line)
//
// Options: --size N (image side, default 256), --segments N (the sphere cap's segments around
// the view axis, default 512; a quarter as many rings), --chromium PATH (default $CHROMIUM or
// /usr/bin/chromium).
//
// The scene: camera on +Z at d = 1/sin(atan(0.9·tan 15°)) looking at the origin, 30° vertical
// field of view; key light toward (−1, 1, 1)/√3 with intensity 1, back light toward
// (1, −1, −1)/√3 with 0.6, ambient 0.1, all white, each as 3ds2gltf writes a light (the sample
// slot's values are 3ds Max's display values: a viewer gets lin(v), so 1, lin(0.6) = 0.3185 and
// lin(0.1) = 0.0100; gltf/gltf_writer.h writtenGltfScene); background grey 0.2 (display value);
// renderer.outputColorSpace sRGB, NoToneMapping, no antialiasing (one sample at each pixel's
// centre). Light units: our tracer's radiance is π·f·C·(N·L) + ambient·(1 − metallic)·base;
// three r187 shades a punctual light as f·(colour·intensity)·(N·L) (RE_Direct_Physical,
// irradiance = dotNL · directLight.color) and an ambient light as
// (colour·intensity)·diffuse/π (RE_IndirectDiffuse_Physical, BRDF_Lambert), so every
// intensity here is π times ours. Maps off: every texture is removed from the material (its
// factors stay), so only colours, roughness, metalness, specular and emissive factors shade.
//
// Writes, per input, OUTDIR/NNN_<name>.png (NNN the glTF material index, <name> the name with
// every byte but ASCII letters, digits, '-' and '_' turned into '_', at most 48) and
// OUTDIR/look.json: {source, renderer, size, segments, materials: [{index, name, file, type,
// textures_removed}], error}. Exit: 0 every input rendered; 1 an input failed (its look.json
// holds the error; the others are rendered); 2 usage; 77 no chromium or puppeteer-core.
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import {fileURLToPath, pathToFileURL} from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const threeDir = path.join(here, 'node_modules/three');
const ppPath = path.join(here, 'node_modules/puppeteer-core/lib/puppeteer/puppeteer-core.js');

function usage(msg) {
  console.error(`look_render: ${msg}\nusage: node look_render.mjs [--size N] [--segments N] [--chromium PATH] ` +
                `(IN.gltf|IN.glb -o OUTDIR | --jobs LIST)`);
  process.exit(2);
}
const opt = {size: 256, segments: 512, chromium: process.env.CHROMIUM || '/usr/bin/chromium'};
const jobs = [];
let input = null, out = null, list = null;
const argv = process.argv.slice(2);
for (let i = 0; i < argv.length; ++i) {
  const a = argv[i];
  const value = () => (i + 1 < argv.length ? argv[++i] : usage(`${a} needs a value`));
  if (a === '--size' || a === '--segments') {
    const n = Number(value());
    if (!Number.isInteger(n) || n < 8 || n > 4096) usage(`${a} needs an integer 8-4096`);
    opt[a.slice(2)] = n;
  } else if (a === '--chromium') opt.chromium = value();
  else if (a === '-o') out = value();
  else if (a === '--jobs') list = value();
  else if (a.startsWith('-')) usage(`unknown option '${a}'`);
  else if (input === null) input = a;
  else usage(`more than one input ('${input}', '${a}')`);
}
if (list !== null) {
  if (input !== null || out !== null) usage('--jobs takes no IN or -o');
  let text;
  try { text = fs.readFileSync(list, 'utf8'); } catch (e) { usage(`${list}: ${e.message}`); }
  for (const line of text.split('\n')) {
    if (!line.trim()) continue;
    const [i, o] = line.split('\t');
    if (!i || !o) usage(`${list}: a line is not "IN<TAB>OUTDIR": ${line}`);
    jobs.push({input: path.resolve(i), out: path.resolve(o)});
  }
} else {
  if (input === null || out === null) usage('needs IN and -o OUTDIR');
  jobs.push({input: path.resolve(input), out: path.resolve(out)});
}
if (!fs.existsSync(ppPath) || !fs.existsSync(opt.chromium) || !fs.existsSync(threeDir)) {
  console.log(`look_render: SKIP — needs ${opt.chromium}, puppeteer-core and three in tests/js/node_modules ` +
              '(scripts/setup.sh)');
  process.exit(77);
}

// ---- PNG (8-bit RGB, no colour chunks: sRGB as the tracer's PNGs) ---------------------------
function pngChunk(type, data) {
  const len = Buffer.alloc(4);
  len.writeUInt32BE(data.length);
  const td = Buffer.concat([Buffer.from(type, 'latin1'), data]);
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(zlib.crc32(td) >>> 0);
  return Buffer.concat([len, td, crc]);
}
function encodePng(w, h, rgbaBottomUp) {
  const raw = Buffer.alloc((3 * w + 1) * h);
  for (let y = 0; y < h; ++y) {
    const src = (h - 1 - y) * w * 4;  // WebGL rows start at the bottom
    const dst = y * (3 * w + 1);
    raw[dst] = 0;
    for (let x = 0; x < w; ++x)
      for (let c = 0; c < 3; ++c) raw[dst + 1 + 3 * x + c] = rgbaBottomUp[src + 4 * x + c];
  }
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(w, 0);
  ihdr.writeUInt32BE(h, 4);
  ihdr[8] = 8;   // bit depth
  ihdr[9] = 2;   // RGB
  return Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), pngChunk('IHDR', ihdr),
                        pngChunk('IDAT', zlib.deflateSync(raw)), pngChunk('IEND', Buffer.alloc(0))]);
}
const sanitise = (name) => (name || '').replace(/[^A-Za-z0-9_-]/g, '_').slice(0, 48) || 'unnamed';

// ---- the page ----------------------------------------------------------------------------
// Served from a made-up origin by request interception: three from tests/js/node_modules, the
// model's files from its folder (file:// pages may not import modules).
const origin = 'http://look.invalid';
const pageHtml = `<!DOCTYPE html><html><head><meta charset="utf-8">
<script type="importmap">{"imports": {"three": "/three/build/three.module.js", "three/addons/": "/three/examples/jsm/"}}</script>
</head><body style="margin:0"><canvas id="c"></canvas><script type="module">
import * as THREE from 'three';
import {GLTFLoader} from 'three/addons/loaders/GLTFLoader.js';
// The sphere: the cap the camera sees (up to 80° from the axis toward the camera; the silhouette
// is at acos(1/d) ≈ 76.5°), segments around the axis and segments / 4 rings, the pole on +Z.
function visibleCap(segments) {
  const g = new THREE.SphereGeometry(1, segments, segments / 4, 0, 2 * Math.PI, 0, 80 * Math.PI / 180);
  g.rotateX(Math.PI / 2);
  return g;
}
// Renders every material of the file at url; the materials are drawn side by side into tiles of
// one canvas of at most 2048² (tiles × tiles of them at a time), read back with one readPixels
// per batch (SwiftShader's cost is mostly per readback).
window.look = async (url, size, segments) => {
  const tiles = Math.max(1, Math.floor(2048 / size));
  const canvas = document.getElementById('c');
  const renderer = window.lookRenderer || new THREE.WebGLRenderer({canvas, antialias: false, preserveDrawingBuffer: true});
  window.lookRenderer = renderer;
  renderer.setPixelRatio(1);
  renderer.setSize(tiles * size, tiles * size, false);
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  renderer.toneMapping = THREE.NoToneMapping;
  renderer.setScissorTest(true);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color().setRGB(0.2, 0.2, 0.2, THREE.SRGBColorSpace);
  const d = 1 / Math.sin(Math.atan(0.9 * Math.tan(15 * Math.PI / 180)));
  const camera = new THREE.PerspectiveCamera(30, 1, 0.1, 100);
  camera.position.set(0, 0, d);
  camera.lookAt(0, 0, 0);
  // sRGB EOTF: a display value as the converter writes a light's (core/srgb.h).
  const lin = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);
  const light = (k, x, y, z) => {
    const l = new THREE.DirectionalLight(0xffffff, Math.PI * lin(k));
    l.position.set(x, y, z);  // toward the light; the target stays at the origin
    scene.add(l, l.target);
  };
  light(1, -1, 1, 1);
  light(0.6, 1, -1, -1);
  scene.add(new THREE.AmbientLight(0xffffff, Math.PI * lin(0.1)));
  const sphere = new THREE.Mesh(visibleCap(segments));
  scene.add(sphere);
  const gltf = await new GLTFLoader().loadAsync(url);
  const materials = await gltf.parser.getDependencies('material');
  const json = gltf.parser.json.materials || [];
  const gl = renderer.getContext();
  const W = tiles * size;
  const px = new Uint8Array(4 * W * W), tile = new Uint8Array(4 * size * size);
  const out = [], used = [];
  for (let first = 0; first < materials.length; first += tiles * tiles) {
    const batch = materials.slice(first, first + tiles * tiles);
    batch.forEach((src, k) => {
      const m = src.clone();
      const removed = [];
      for (const [key, v] of Object.entries(m)) if (v && v.isTexture) { m[key] = null; removed.push(key); }
      m.needsUpdate = true;
      sphere.material = m;
      const x = (k % tiles) * size, y = Math.floor(k / tiles) * size;
      renderer.setViewport(x, y, size, size);
      renderer.setScissor(x, y, size, size);
      renderer.render(scene, camera);
      const i = first + k;
      out.push({index: i, name: (json[i] && json[i].name) || '', type: m.type, textures_removed: removed, x, y});
      used.push(m);  // disposed at the end: a disposed material's program is freed, the next compiles it again
    });
    gl.readPixels(0, 0, W, W, gl.RGBA, gl.UNSIGNED_BYTE, px);
    for (const o of out.slice(first)) {
      for (let r = 0; r < size; ++r) tile.set(px.subarray(4 * ((o.y + r) * W + o.x), 4 * ((o.y + r) * W + o.x + size)), 4 * r * size);
      let s = '';
      for (let k = 0; k < tile.length; k += 0x8000) s += String.fromCharCode.apply(null, tile.subarray(k, k + 0x8000));
      o.rgba = btoa(s);
      delete o.x; delete o.y;
    }
  }
  for (const m of used) m.dispose();
  sphere.geometry.dispose();
  return out;
};
window.lookReady = true;
</script></body></html>`;

function contentType(p) {
  return p.endsWith('.js') ? 'text/javascript' : p.endsWith('.html') ? 'text/html' : 'application/octet-stream';
}

const {default: puppeteer} = await import(pathToFileURL(ppPath).href);
const browser = await puppeteer.launch({
  executablePath: opt.chromium, headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
         '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
let failed = 0;
try {
  const page = await browser.newPage();
  const consoleErrors = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e.message || e)));
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    const u = new URL(r.url());
    if (u.origin !== origin) return r.abort();
    const p = decodeURIComponent(u.pathname);
    let file = null;
    if (p === '/') return r.respond({status: 200, contentType: 'text/html', body: pageHtml});
    if (p.startsWith('/three/')) file = path.join(threeDir, path.normalize(p.slice('/three/'.length)));
    else if (p.startsWith('/model/')) file = path.normalize(p.slice('/model'.length));
    if (!file || !fs.existsSync(file) || !fs.statSync(file).isFile()) return r.respond({status: 404, body: ''});
    r.respond({status: 200, contentType: contentType(file), body: fs.readFileSync(file)});
  });
  await page.goto(origin + '/', {waitUntil: 'load', timeout: 120000});
  await page.waitForFunction(() => window.lookReady, {timeout: 120000});
  for (const job of jobs) {
    const record = {source: job.input, renderer: 'three.js r187 GLTFLoader, WebGLRenderer (Chromium SwiftShader)',
                    size: opt.size, segments: opt.segments, materials: [], error: null};
    fs.mkdirSync(job.out, {recursive: true});
    consoleErrors.length = 0;
    try {
      if (!fs.existsSync(job.input)) throw new Error('no such file');
      const url = origin + '/model' + job.input.split(path.sep).map(encodeURIComponent).join('/');
      const got = await page.evaluate((url, size, segments) => window.look(url, size, segments), url, opt.size,
                                      opt.segments);
      for (const g of got) {
        const file = `${String(g.index).padStart(3, '0')}_${sanitise(g.name)}.png`;
        fs.writeFileSync(path.join(job.out, file), encodePng(opt.size, opt.size, Buffer.from(g.rgba, 'base64')));
        record.materials.push({index: g.index, name: g.name, file, type: g.type, textures_removed: g.textures_removed});
      }
    } catch (e) {
      record.error = String(e.message || e).split('\n')[0];
      failed++;
      console.error(`look_render: ${job.input}: ${record.error}`);
    }
    if (consoleErrors.length) record.console_errors = consoleErrors.slice(0, 20);
    fs.writeFileSync(path.join(job.out, 'look.json'), JSON.stringify(record, null, 1) + '\n');
  }
} finally {
  await browser.close();
}
process.exit(failed ? 1 : 0);
