// node three_load.mjs [--peers DIR] [--outroot DIR] [--scaled-base] FILE.gltf|FILE.glb ...
// Loads every file with three.js's GLTFLoader in Node (parse from an ArrayBuffer; external
// .bin/images are inlined as data: URIs first, since Node has no file fetch). Image decoding
// needs a DOM and may fail here: that is tolerated (the material still loads).
// Checks, per file: every light loads (one per light node, with its intensity, type and cone),
// every material loads (count = materials in the JSON), and each material's
// base colour and opacity equal values computed here, independently of the converter:
//  - files under OUTROOT/corpus/<path>: from lib3ds' reading of the source file
//    (PEERS/<path with / as __>.<ext>.lib3ds.json) — linear = sRGB EOTF of the diffuse colour,
//    × (1 − self-illumination); white × (1 − si) when the material carries a diffuse texture;
//    opacity = 1 − transparency. Material names must be lib3ds' names (plus our default);
//  - the test fixtures (tests/gltf/fixtures.h), by file name, from their 8-bit colours.
// With --scaled-base (3ds2gltf --pbr fitted, docs/GLTF.md §2.1) each material's base colour may be
// the expected one times a scale k ∈ [0.3, 1.5] of its own, the same for r, g and b (channels
// clipped at 1): the fit scales the colour, never its hue.
// Exits 1 on any failure.
import { readFile, readdir } from 'node:fs/promises';
import path from 'node:path';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

// Node has no ProgressEvent (three's FileLoader reports progress with it).
globalThis.self ??= globalThis;  // GLTFLoader reads self.URL
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) {
    super(type);
    this.lengthComputable = init.lengthComputable ?? false;
    this.loaded = init.loaded ?? 0;
    this.total = init.total ?? 0;
  }
};

const args = process.argv.slice(2);
let peers = null, outroot = null, scaledBase = false;
const files = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--peers') peers = args[++i];
  else if (args[i] === '--outroot') outroot = args[++i];
  else if (args[i] === '--scaled-base') scaledBase = true;
  else files.push(args[i]);
}
if (!files.length) {
  console.error('usage: node three_load.mjs [--peers DIR] [--outroot DIR] FILE...');
  process.exit(2);
}

const srgb = (c) => (c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4));
const b8 = (v) => srgb(v / 255);
const DEFAULT = '3ds Max default';
const grey150 = b8(150);

// Fixture expectations (fixtures.h): name → [r, g, b, alpha] in linear.
const fixtures = {
  quad: { red: [1, 0, 0, 1] },
  cube_flat: { grey: [b8(128), b8(128), b8(128), 1] },
  cube_smooth: { grey: [b8(128), b8(128), b8(128), 1] },
  rig: { grey: [b8(128), b8(128), b8(128), 1] },
  lamps: { grey: [b8(128), b8(128), b8(128), 1] },
  axes: { white: [1, 1, 1, 1] },
  groups: { A: [1, 0, 0, 1], B: [0, 1, 0, 1], C: [0, 0, 1, 1], [DEFAULT]: [grey150, grey150, grey150, 1] },
  phong: { shiny: [1, 1, 1, 0.75] },  // textured (checkerboard.png found): factor white; 25 % transparent
  big: { steel: [b8(100), b8(110), b8(120), 1] },
  library: { lib_a: [b8(200), b8(100), b8(50), 1], lib_b: [b8(10), b8(200), b8(90), 1] },
  // tests/gltf/texture_fixtures.h, converted in tree mode: every map found (EVIL.PNG in the
  // tree's outside/ folder) gives a white factor; HORSE.JPG is missing, so its colour stays.
  ship: Object.fromEntries(['hull', 'deck', 'lights', 'flag', 'crate', 'wood', 'evil'].map((n) => [n, [1, 1, 1, 1]])
    .concat([['horse', [b8(51), b8(102), b8(204), 1]]])),
};

// Fixture lights (fixtures.h lamps(), gltf/light.cpp's rule derived by hand): three's object
// name → type, intensity (π · d² · lin(m), d from the light to the cube's centre), world position,
// and for the spot angle = falloff / 2 = 30°, penumbra = 1 − hotspot / falloff = 0.5.
const fixtureLights = {
  lamps: {
    bulb: { type: 'PointLight', intensity: Math.PI * 25 * srgb(2), at: [0, 5, 0] },
    beamlight: { type: 'SpotLight', intensity: 16 * Math.PI, at: [4, 0, 0], angle: Math.PI / 6, penumbra: 0.5 },
  },
};

let peerNames = null;
async function peerFor(file) {
  if (!peers || !outroot) return null;
  let rel = path.relative(path.join(outroot, 'corpus'), file);
  if (rel.startsWith('..')) rel = path.relative(path.join(outroot, 'corpus_glb'), file);
  if (rel.startsWith('..')) return null;
  const stem = rel.replace(/\.(gltf|glb)$/i, '').split(path.sep).join('__');
  peerNames ??= await readdir(peers);
  const hit = peerNames.find((n) => n.endsWith('.lib3ds.json') && n.startsWith(stem + '.') &&
                                    n.slice(stem.length + 1, -'.lib3ds.json'.length).indexOf('.') < 0);
  return hit ? JSON.parse(await readFile(path.join(peers, hit), 'utf8')) : null;
}

function inlineGltf(json, dir) {
  return Promise.all([
    ...(json.buffers ?? []).map(async (b) => {
      if (b.uri && !b.uri.startsWith('data:')) {
        const bytes = await readFile(path.join(dir, decodeURIComponent(b.uri)));
        b.uri = 'data:application/octet-stream;base64,' + bytes.toString('base64');
      }
    }),
    ...(json.images ?? []).map(async (im) => {
      if (im.uri && !im.uri.startsWith('data:')) {
        const bytes = await readFile(path.join(dir, decodeURIComponent(im.uri)));
        const mime = bytes[0] === 0x89 ? 'image/png' : 'image/jpeg';
        im.uri = `data:${mime};base64,` + bytes.toString('base64');
      }
    }),
  ]);
}

function glbJson(buf) {
  const len = buf.readUInt32LE(12);
  return JSON.parse(buf.subarray(20, 20 + len).toString('utf8'));
}

const close = (a, b, tol = 2e-4) => Math.abs(a - b) <= tol;
let failures = 0;
const silence = console.warn, silenceErr = console.error;
let textureFailures = 0;
for (const file of files) {
  const problems = [];
  try {
    const raw = await readFile(file);
    const isGlb = raw.subarray(0, 4).toString('latin1') === 'glTF';
    let json, data;
    if (isGlb) {
      json = glbJson(raw);
      data = raw.buffer.slice(raw.byteOffset, raw.byteOffset + raw.byteLength);
    } else {
      json = JSON.parse(raw.toString('utf8'));
      await inlineGltf(json, path.dirname(file));
      data = JSON.stringify(json);
    }
    const loader = new GLTFLoader();
    // Texture decoding fails without a DOM: expected here, counted, not printed.
    console.warn = () => {};
    console.error = (...a) => { if (String(a[0]).includes("Couldn't load texture")) ++textureFailures; else silenceErr(...a); };
    const gltf = await new Promise((res, rej) => loader.parse(data, '', res, rej));
    const mats = await gltf.parser.getDependencies('material');
    console.warn = silence;
    console.error = silenceErr;
    const nJson = (json.materials ?? []).length;
    if (mats.length !== nJson) problems.push(`${mats.length} materials loaded, ${nJson} in the file`);

    // Expected colours.
    const stem = path.basename(file).replace(/\.(gltf|glb)$/i, '');
    let expected = null;
    const peer = await peerFor(file);
    if (peer && peer.ok !== false) {
      // Duplicate names exist (mercury7.3ds) and lib3ds sorts by name: compare per name as
      // multisets (each name's colours sorted).
      expected = {};
      for (const m of peer.materials) {
        const si = m.self_ilpct ?? 0;
        const textured = (json.materials ?? []).some((g) => g.name === m.name && g.pbrMetallicRoughness?.baseColorTexture);
        const rgb = textured ? [1, 1, 1] : m.diffuse.map(srgb);
        (expected[m.name] ??= []).push([...rgb.map((c) => c * (1 - si)), 1 - (m.transparency ?? 0)]);
      }
      expected[DEFAULT] = [[grey150, grey150, grey150, 1]];
      const names = new Set(peer.materials.map((m) => m.name));
      for (const m of mats) if (!names.has(m.name) && m.name !== DEFAULT) problems.push(`material '${m.name}' unknown to lib3ds`);
      for (const n of names) if (!mats.some((m) => m.name === n)) problems.push(`lib3ds material '${n}' missing`);
    } else if (fixtures[stem]) {
      expected = Object.fromEntries(Object.entries(fixtures[stem]).map(([k, v]) => [k, [v]]));
      if (Object.keys(expected).length !== mats.length) problems.push(`expected ${Object.keys(expected).length} materials`);
    }
    let checked = 0;
    if (expected) {
      const byName = {};
      for (const m of mats) (byName[m.name] ??= []).push(m);
      const lex = (a, b) => a.findIndex((v, k) => v !== b[k]) < 0 ? 0 : a[a.findIndex((v, k) => v !== b[k])] - b[a.findIndex((v, k) => v !== b[k])];
      for (const [name, list] of Object.entries(byName)) {
        const e = expected[name];
        if (!e) {
          problems.push(`no expectation for material '${name}'`);
          continue;
        }
        if (name !== DEFAULT && e.length !== list.length) problems.push(`material '${name}': ${list.length} loaded, lib3ds has ${e.length}`);
        const got = list.map((m) => [m.color.r, m.color.g, m.color.b, m.opacity]).sort(lex);
        const want = [...e].sort(lex);
        // The fitted base scale: k from the largest expected channel, then every channel k · expected.
        const scaled = (g, w) => {
          const wm = Math.max(w[0], w[1], w[2]);
          if (wm <= 0) return w;
          const k = Math.max(g[0], g[1], g[2]) / wm;
          if (!(k >= 0.3 - 1e-6 && k <= 1.5 + 1e-6) && Math.max(g[0], g[1], g[2]) < 1) return w;
          return [...w.slice(0, 3).map((c) => Math.min(c * k, 1)), w[3]];
        };
        got.forEach((g, i) => {
          const w = want[i] && scaledBase ? scaled(g, want[i]) : want[i];
          if (!w || !g.every((v, k) => close(v, w[k])))
            problems.push(`material '${name}': colour/opacity ${g.map((v) => v.toFixed(5))} expected ${w ? w.map((v) => v.toFixed(5)) : 'none'}`);
          ++checked;
        });
        for (const m of list)
          if ((m.opacity < 1) !== m.transparent) problems.push(`material '${name}': transparent = ${m.transparent} at opacity ${m.opacity}`);
      }
    } else {
      problems.push('no expectation found (not a fixture, no lib3ds peer)');
    }
    // KHR_lights_punctual: three makes one light per light node, with the file's intensity and,
    // for a spot, angle = outerConeAngle and penumbra = 1 − inner/outer (its GLTFLoader's rules).
    const jsonLights = json.extensions?.KHR_lights_punctual?.lights ?? [];
    const lightNodes = (json.nodes ?? []).filter((n) => n.extensions?.KHR_lights_punctual);
    const threeLights = [];
    gltf.scene?.traverse((o) => { if (o.isLight) threeLights.push(o); });
    if (threeLights.length !== lightNodes.length)
      problems.push(`${threeLights.length} lights loaded, ${lightNodes.length} light nodes in the file`);
    for (const l of threeLights) {
      // three names a node's object after the node, reserved characters dropped.
      const sanitized = (n) => (n ?? '').replace(/\s/g, '_').replace(/[\[\].:/]/g, '');
      const node = lightNodes.find((n) => sanitized(n.name) === l.name);
      const j = node ? jsonLights[node.extensions.KHR_lights_punctual.light] : null;
      if (!j) { problems.push(`light '${l.name}' not in the file`); continue; }
      if (!close(l.intensity, j.intensity ?? 1, 1e-9 * Math.max(1, j.intensity ?? 1)))
        problems.push(`light '${l.name}': intensity ${l.intensity}, file ${j.intensity}`);
      if ((j.type === 'spot') !== !!l.isSpotLight || (j.type === 'point') !== !!l.isPointLight)
        problems.push(`light '${l.name}': type ${l.type}, file ${j.type}`);
      if (j.type === 'spot') {
        const outer = j.spot?.outerConeAngle ?? Math.PI / 4, inner = j.spot?.innerConeAngle ?? 0;
        if (!close(l.angle, outer, 1e-9) || !close(l.penumbra, 1 - inner / outer, 1e-9))
          problems.push(`light '${l.name}': angle ${l.angle}, penumbra ${l.penumbra}`);
      }
    }
    const wantLights = fixtureLights[stem];
    if (wantLights) {
      if (threeLights.length !== Object.keys(wantLights).length) problems.push(`expected ${Object.keys(wantLights).length} lights`);
      for (const l of threeLights) {
        const w = wantLights[l.name];
        if (!w) { problems.push(`no expectation for light '${l.name}'`); continue; }
        l.updateWorldMatrix(true, false);
        const p = l.getWorldPosition(new l.position.constructor());
        if (l.type !== w.type || !close(l.intensity, w.intensity, 1e-5 * w.intensity) ||
            ![p.x, p.y, p.z].every((v, k) => close(v, w.at[k], 1e-5)) ||
            (w.angle !== undefined && (!close(l.angle, w.angle, 1e-6) || !close(l.penumbra, w.penumbra, 1e-6))))
          problems.push(`light '${l.name}': ${l.type} intensity ${l.intensity} at ${[p.x, p.y, p.z]} angle ${l.angle} ` +
                        `penumbra ${l.penumbra}, expected ${JSON.stringify(w)}`);
      }
    }
    console.log(`${problems.length ? 'FAIL' : 'ok  '} ${file}: ${mats.length} materials (${checked} colours checked), ` +
                `${gltf.scene ? gltf.scene.children.length : 0} nodes, ${threeLights.length} lights`);
  } catch (e) {
    console.warn = silence;
    console.error = silenceErr;
    problems.push(`GLTFLoader failed: ${e?.message ?? e}`);
    console.log(`FAIL ${file}`);
  }
  for (const p of problems) console.log(`    ${p}`);
  if (problems.length) ++failures;
}
console.log(`three.js GLTFLoader: ${files.length} files, ${failures} failed ` +
            `(${textureFailures} texture images not decodable in Node, tolerated)`);
process.exit(failures ? 1 : 0);
