// 3ds Max's Phong/Blinn law for three.js: material.extras.phong (docs/GLTF.md, docs/MODEL.md
// §10) → the uniforms of the ShaderMaterial in phong.frag, the same choices as
// model/shading.cpp prepare(), the highlight curve, and the way back to extras.phong JSON.
import * as THREE from 'three';

export const MAX_LIGHTS = 8;
const GREY_150 = 150 / 255, GREY_229 = 229 / 255;

// A new 3ds Max Standard material (model/material.h), with the project's Phong default.
export function defaultPhong() {
  return {
    name: '', shader: 'phong',
    ambient: [GREY_150, GREY_150, GREY_150], diffuse: [GREY_150, GREY_150, GREY_150],
    specular: [GREY_229, GREY_229, GREY_229],
    specular_level: 0, glossiness: 0.1, exponent_override: null, soften: 0.1,
    k_mode: 'soften', k: 1, self_illum: 0, self_illum_color: null, opacity: 1,
    two_sided: false, faceted: false, wire: false, maps: {},
  };
}

const clamp = (x, lo, hi) => Math.min(hi, Math.max(lo, x));
const num = (v, d) => (typeof v === 'number' && Number.isFinite(v) ? v : d);
const col = (v, d) => (Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number')
  ? v.map((x) => clamp(x, 0, 1)) : d.slice());

// extras.phong → a plain parameter object (missing keys keep the defaults, values clamped to
// their ranges as sanitizeMaterial does).
export function parsePhong(j) {
  const p = defaultPhong();
  if (!j || typeof j !== 'object') return p;
  if (typeof j.name === 'string') p.name = j.name;
  p.shader = j.shader === 'blinn' ? 'blinn' : 'phong';
  p.ambient = col(j.ambient, p.ambient);
  p.diffuse = col(j.diffuse, p.diffuse);
  p.specular = col(j.specular, p.specular);
  p.specular_level = clamp(num(j.specular_level, 0), 0, 9.99);
  p.glossiness = clamp(num(j.glossiness, 0.1), 0, 1);
  if (j.exponent_override === true) p.exponent_override = num(j.exponent, 1);
  p.soften = clamp(num(j.soften, 0.1), 0, 1);
  p.k_mode = ['soften', 'inside_const', 'outside_const'].includes(j.k_mode) ? j.k_mode : 'soften';
  p.k = clamp(num(j.k, 1), 0, 1);
  if (Array.isArray(j.self_illum)) p.self_illum_color = col(j.self_illum, [0, 0, 0]);
  else p.self_illum = clamp(num(j.self_illum, 0), 0, 1);
  p.opacity = clamp(num(j.opacity, 1), 0, 1);
  p.two_sided = j.two_sided === true;
  p.faceted = j.faceted === true;
  p.wire = j.wire === true;
  p.maps = j.maps && typeof j.maps === 'object' ? JSON.parse(JSON.stringify(j.maps)) : {};
  return p;
}

// n = 2^(10·g) (Phong), 4·2^(10·g) (Blinn); an override drives n directly.
export function specularExponent(p) {
  if (p.exponent_override !== null && p.exponent_override !== undefined) return p.exponent_override;
  const n = Math.pow(2, 10 * clamp(p.glossiness, 0, 1));
  return p.shader === 'blinn' ? 4 * n : n;
}

// model/shading.cpp prepare(): the specular path and its constants.
export function prepare(p) {
  let n = specularExponent(p);
  let usable = true;
  if (!Number.isFinite(n) || n <= 0) { usable = false; n = 1; }
  n = Math.max(n, 1);
  const hasLevel = p.specular_level > 0 || !!p.maps.specular_level;
  let path = 0, k = 1, soften = 0;
  if (usable && hasLevel) {
    if (p.k_mode === 'soften') {
      if (p.soften > 0) { path = 1; soften = p.soften; } else { path = 2; k = 1; }
    } else if (p.k_mode === 'inside_const') { path = 2; k = p.k; } else { path = 3; k = p.k; }
  }
  let selfMode = 0;
  if (p.self_illum_color) selfMode = 2;
  else if (p.self_illum > 0 || p.maps.self_illum) selfMode = 1;
  return {path, n, k, soften, selfMode, blinn: p.shader === 'blinn'};
}

// s(r) = r(2 − r), r clamped to [0, 1].
export function softenFactor(r) { r = clamp(r, 0, 1); return r * (2 - r); }

// x^n for x ∈ [0, 1], flushed to 0 below 2^-100 (model/shading.h safePow).
export function safePow(x, n) {
  if (!(x > 0)) return 0;
  if (x >= 1) return 1;
  const l = n * Math.log2(x);
  return l < -100 ? 0 : Math.pow(2, l);
}

// The highlight curve 3ds Max draws beside Blinn Basic Parameters, for the viewer on the
// normal (V = N) and a light at angle φ from it: N·L = cos φ, Phong c = R·V = cos φ,
// Blinn c = N·H = cos(φ/2); value = level · lobe (Soften, k as the law). φ in degrees.
export function highlightAt(p, phiDeg) {
  const pr = prepare(p);
  const phi = Math.abs(phiDeg) * Math.PI / 180;
  const NL = Math.cos(phi);
  if (NL <= 0 || pr.path === 0) return 0;
  let c = clamp(pr.blinn ? Math.cos(phi / 2) : NL, 0, 1);
  let lobe;
  if (pr.path === 1) {
    if (NL < pr.soften) c *= softenFactor(NL / pr.soften);
    lobe = safePow(c, pr.n);
  } else if (pr.path === 2) lobe = safePow(pr.k * c, pr.n);
  else lobe = pr.k * safePow(c, pr.n);
  return p.specular_level * lobe;
}

// Draws the curve on a 2D canvas: φ from −90° to 90°, value axis 0 … max(1, level) with the
// output clamp (1) drawn as a line, as in 3ds Max a level over 100 % flattens the top.
export function drawHighlightCurve(canvas, p) {
  const g = canvas.getContext('2d');
  const W = canvas.width, H = canvas.height, pad = 6;
  const top = Math.max(1, p.specular_level);
  g.fillStyle = '#1e1e1e';
  g.fillRect(0, 0, W, H);
  g.strokeStyle = '#555';
  g.lineWidth = 1;
  const y1 = H - pad - (H - 2 * pad) / top;
  g.beginPath(); g.moveTo(0, y1 + 0.5); g.lineTo(W, y1 + 0.5); g.stroke();
  g.beginPath(); g.moveTo(W / 2 + 0.5, 0); g.lineTo(W / 2 + 0.5, H); g.stroke();
  g.strokeStyle = '#e8e8e8';
  g.lineWidth = 1.5;
  g.beginPath();
  for (let x = 0; x <= W; x++) {
    const phi = (x / W) * 180 - 90;
    const v = highlightAt(p, phi);
    const y = H - pad - (H - 2 * pad) * (v / top);
    if (x === 0) g.moveTo(x, y); else g.lineTo(x, y);
  }
  g.stroke();
}

// The map's transform in .3ds UV space (model/mapping.cpp uvAffine): t = A·uv + b.
export function uvAffine(m) {
  const W = num(m.uv_rotation_deg, 0) * Math.PI / 180;
  const cw = Math.cos(W), sw = Math.sin(W);
  const s = Array.isArray(m.uv_scale) ? m.uv_scale : [1, 1];
  const o = Array.isArray(m.uv_offset) ? m.uv_offset : [0, 0];
  const k = m.tiling === 'mirror' ? 2 : 1;
  const a = k * s[0] * cw, b = -k * s[0] * sw, c = k * s[1] * sw, d = k * s[1] * cw;
  const px = 0.5 + o[0], py = 0.5 + o[1];
  return {A: new THREE.Vector4(a, b, c, d), b: new THREE.Vector2(-(a * px + b * py) + k * 0.5, -(c * px + d * py) + k * 0.5)};
}

const MAP_UNIFORMS = {
  diffuse: ['uMapDiffuse', 'uTexDiffuse'], specular: ['uMapSpecular', 'uTexSpecular'],
  specular_level: ['uMapLevel', 'uTexLevel'], opacity: ['uMapOpacity', 'uTexOpacity'],
  self_illum: ['uMapSelf', 'uTexSelf'], glossiness: ['uMapGloss', 'uTexGloss'],
};
export const MAP_CHANNELS = Object.keys(MAP_UNIFORMS);

// Lights, scene ambient and terms, shared by every Phong material of a view.
export function makeEnvUniforms() {
  const lights = [], colors = [];
  for (let i = 0; i < MAX_LIGHTS; i++) { lights.push(new THREE.Vector4()); colors.push(new THREE.Vector3()); }
  return {
    uAmbientLight: {value: new THREE.Vector3()}, uNumLights: {value: 0},
    uLight: {value: lights}, uLightColor: {value: colors}, uTerms: {value: new THREE.Vector3(1, 1, 1)},
  };
}

// env: {ambient:[3], lights:[{type, position|direction, color}], terms:{ambient,diffuse,specular}}.
export function setEnv(u, env) {
  const a = env.ambient || [0, 0, 0];
  u.uAmbientLight.value.set(a[0], a[1], a[2]);
  const ls = (env.lights || []).slice(0, MAX_LIGHTS);
  u.uNumLights.value = ls.length;
  ls.forEach((l, i) => {
    const c = l.color || [1, 1, 1];
    u.uLightColor.value[i].set(c[0], c[1], c[2]);
    if (l.type === 'directional') {
      const d = new THREE.Vector3(...l.direction).normalize().negate();
      u.uLight.value[i].set(d.x, d.y, d.z, 0);
    } else u.uLight.value[i].set(l.position[0], l.position[1], l.position[2], 1);
  });
  const t = env.terms || {};
  u.uTerms.value.set(t.ambient === false ? 0 : 1, t.diffuse === false ? 0 : 1, t.specular === false ? 0 : 1);
}

function emptyMap() {
  return {on: false, A: new THREE.Vector4(1, 0, 0, 1), b: new THREE.Vector2(), tiling: 0, amount: 1, invert: false};
}

// textures: {channel: THREE.Texture} — the images the glTF carries for the material's maps.
export function createPhongMaterial(p, env, textures = {}, sphere = null) {
  const uniforms = {
    uAmbient: {value: new THREE.Vector3()}, uDiffuse: {value: new THREE.Vector3()},
    uSpecular: {value: new THREE.Vector3()}, uLevel: {value: 0}, uN: {value: 1}, uSoften: {value: 0},
    uK: {value: 1}, uOpacity: {value: 1}, uSelfIllum: {value: 0}, uPath: {value: 0}, uBlinn: {value: false},
    uSelfMode: {value: 0}, uSelfColor: {value: new THREE.Vector3()}, uGlossiness: {value: 0.1},
    uSphere: {value: sphere ? new THREE.Vector4(sphere.center[0], sphere.center[1], sphere.center[2], sphere.radius)
                            : new THREE.Vector4(0, 0, 0, 0)},
  };
  for (const ch of MAP_CHANNELS) {
    uniforms[MAP_UNIFORMS[ch][0]] = {value: emptyMap()};
    uniforms[MAP_UNIFORMS[ch][1]] = {value: null};
  }
  Object.assign(uniforms, env);
  const mat = new THREE.ShaderMaterial({
    uniforms, vertexShader: window.P3DS_ASSETS['phong.vert'], fragmentShader: window.P3DS_ASSETS['phong.frag'],
  });
  mat.userData.textures = textures;
  setPhongParams(mat, p);
  return mat;
}

function rawTexture(t, tiling) {
  // The glTF texture's image, sampled as stored (display values: no sRGB decode), wrapped as
  // the tracer's filter wraps (tracer/surface_maps.cpp: repeat for wrap, clamp otherwise).
  const c = t.clone();
  c.colorSpace = THREE.NoColorSpace;
  c.flipY = false;
  c.wrapS = c.wrapT = tiling === 'wrap' ? THREE.RepeatWrapping : THREE.ClampToEdgeWrapping;
  c.offset.set(0, 0); c.repeat.set(1, 1); c.rotation = 0; c.matrixAutoUpdate = true;
  c.minFilter = THREE.LinearMipmapLinearFilter;
  c.magFilter = THREE.LinearFilter;
  c.needsUpdate = true;
  return c;
}

export function setPhongParams(mat, p) {
  const u = mat.uniforms, pr = prepare(p);
  u.uAmbient.value.set(...p.ambient);
  u.uDiffuse.value.set(...p.diffuse);
  u.uSpecular.value.set(...p.specular);
  u.uLevel.value = p.specular_level;
  u.uN.value = pr.n;
  u.uSoften.value = pr.soften;
  u.uK.value = pr.k;
  u.uPath.value = pr.path;
  u.uBlinn.value = pr.blinn;
  u.uOpacity.value = p.opacity;
  u.uSelfIllum.value = p.self_illum;
  u.uSelfMode.value = pr.selfMode;
  u.uSelfColor.value.set(...(p.self_illum_color || [0, 0, 0]));
  u.uGlossiness.value = p.glossiness;
  const texs = mat.userData.textures || {};
  mat.userData.raw = mat.userData.raw || {};
  for (const ch of MAP_CHANNELS) {
    const m = p.maps[ch];
    const [mu, tu] = MAP_UNIFORMS[ch];
    const src = texs[ch];
    // As the tracer binds maps (tracer/surface_maps.cpp): amount 0 never shows; self-illum only
    // in mono mode; a glossiness map only when it sets n (no override, a highlight at all).
    let use = !!(m && src && num(m.amount, 1) > 0);
    if (ch === 'self_illum' && p.self_illum_color) use = false;
    if (ch === 'glossiness' && (p.exponent_override !== null || pr.path === 0)) use = false;
    if (!use) { u[mu].value = emptyMap(); u[tu].value = null; continue; }
    const key = ch + ':' + (m.tiling || 'wrap');
    if (!mat.userData.raw[key]) mat.userData.raw[key] = rawTexture(src, m.tiling || 'wrap');
    const aff = uvAffine(m);
    u[mu].value = {on: true, A: aff.A, b: aff.b, tiling: m.tiling === 'mirror' ? 1 : m.tiling === 'clamp' ? 2 : 0,
                   amount: clamp(num(m.amount, 1), 0, 1), invert: m.invert === true};
    u[tu].value = mat.userData.raw[key];
  }
  mat.side = p.two_sided ? THREE.DoubleSide : THREE.FrontSide;
  const transparent = p.opacity < 1 || !!(u.uMapOpacity.value.on);
  mat.transparent = transparent;
  if (transparent) {
    mat.blending = THREE.CustomBlending;
    mat.blendSrc = THREE.OneFactor;
    mat.blendDst = THREE.OneMinusSrcAlphaFactor;
    mat.depthWrite = false;
  } else {
    mat.blending = THREE.NoBlending;
    mat.depthWrite = true;
  }
  mat.needsUpdate = true;
}

const short = (x) => Number.parseFloat(Number(x).toPrecision(7));

// The parameters as extras.phong (schema version 1, docs/GLTF.md): what
// `phong3ds render` reads in a scene file's "materials" and the glTF reader reads back.
export function toExtrasPhong(p) {
  const j = {version: 1};
  if (p.name) j.name = p.name;
  j.shader = p.shader;
  j.ambient = p.ambient.map(short);
  j.diffuse = p.diffuse.map(short);
  j.specular = p.specular.map(short);
  j.specular_level = short(p.specular_level);
  j.glossiness = short(p.glossiness);
  j.exponent = short(Math.max(specularExponent(p), 1));
  if (p.exponent_override !== null && p.exponent_override !== undefined) {
    j.exponent = short(p.exponent_override);
    j.exponent_override = true;
  }
  j.soften = short(p.soften);
  j.k_mode = p.k_mode;
  j.k = short(p.k);
  j.self_illum = p.self_illum_color ? p.self_illum_color.map(short) : short(p.self_illum);
  j.opacity = short(p.opacity);
  j.two_sided = p.two_sided;
  j.faceted = p.faceted;
  j.wire = p.wire;
  j.maps = JSON.parse(JSON.stringify(p.maps));
  return j;
}
