// Per-pixel CIEDE2000 between two sample-slot PNGs, written here from the formulas and apart
// from the C++ one (src/image/color_difference.h), so the tests that use it are a peer check:
// 8-bit sRGB (IEC 61966-2-1) → linear → XYZ (D65) → CIELAB (CIE 15:2004), then CIEDE2000
// (Sharma, Wu, Dalal 2005, kL = kC = kH = 1). Statistics over the pixels wholly inside the
// sphere's silhouette (the circle of radius 0.45·size about the centre, src/scene/default_view.h
// swatchPixelOnSphere): mean, 95th percentile by nearest rank, maximum.
//
//   node look_delta.mjs A.png B.png      prints "mean p95 max n" for the pair
import fs from 'node:fs';
import zlib from 'node:zlib';
import {fileURLToPath} from 'node:url';

// 8-bit greyscale, grey+alpha, RGB or RGBA PNG, not interlaced → {width, height, rgb}.
export function decodePng(bytes) {
  const sig = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];
  if (bytes.length < 8 || sig.some((v, i) => bytes[i] !== v)) throw new Error('not a PNG');
  let at = 8, w = 0, h = 0, type = -1;
  const idat = [];
  while (at + 8 <= bytes.length) {
    const len = bytes.readUInt32BE(at), kind = bytes.toString('latin1', at + 4, at + 8);
    const data = bytes.subarray(at + 8, at + 8 + len);
    if (kind === 'IHDR') {
      w = data.readUInt32BE(0), h = data.readUInt32BE(4), type = data[9];
      if (data[8] !== 8 || data[12] !== 0 || ![0, 2, 4, 6].includes(type)) throw new Error('unsupported PNG format');
    } else if (kind === 'IDAT') idat.push(data);
    else if (kind === 'IEND') break;
    at += 12 + len;
  }
  const ch = {0: 1, 2: 3, 4: 2, 6: 4}[type];
  if (!ch || !w || !h) throw new Error('no IHDR');
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = w * ch;
  if (raw.length < (stride + 1) * h) throw new Error('truncated image data');
  const px = Buffer.alloc(stride * h);
  for (let y = 0; y < h; ++y) {
    const f = raw[y * (stride + 1)], src = y * (stride + 1) + 1, dst = y * stride;
    for (let i = 0; i < stride; ++i) {
      const a = i >= ch ? px[dst + i - ch] : 0, b = y ? px[dst - stride + i] : 0;
      const c = i >= ch && y ? px[dst - stride + i - ch] : 0;
      let p = raw[src + i];
      if (f === 1) p += a;
      else if (f === 2) p += b;
      else if (f === 3) p += (a + b) >> 1;
      else if (f === 4) {
        const q = a + b - c, pa = Math.abs(q - a), pb = Math.abs(q - b), pc = Math.abs(q - c);
        p += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      } else if (f !== 0) throw new Error('bad filter type');
      px[dst + i] = p & 255;
    }
  }
  const rgb = new Uint8Array(3 * w * h);
  for (let i = 0; i < w * h; ++i)
    for (let c = 0; c < 3; ++c) rgb[3 * i + c] = px[ch * i + (ch >= 3 ? c : 0)];
  return {width: w, height: h, rgb};
}

const lin = (v) => { const c = v / 255; return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4); };
export function lab(r, g, b) {
  const R = lin(r), G = lin(g), B = lin(b);
  const X = 0.4124 * R + 0.3576 * G + 0.1805 * B, Y = 0.2126 * R + 0.7152 * G + 0.0722 * B;
  const Z = 0.0193 * R + 0.1192 * G + 0.9505 * B;
  const f = (t) => (t > 216 / 24389 ? Math.cbrt(t) : (24389 / 27 * t + 16) / 116);
  const fx = f(X / 0.95047), fy = f(Y / 1.0), fz = f(Z / 1.08883);
  return [116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)];
}
const deg = Math.PI / 180;
export function deltaE2000([L1, a1, b1], [L2, a2, b2]) {
  const C1 = Math.hypot(a1, b1), C2 = Math.hypot(a2, b2), Cm = (C1 + C2) / 2;
  const G = 0.5 * (1 - Math.sqrt(Cm ** 7 / (Cm ** 7 + 25 ** 7)));
  const ap1 = (1 + G) * a1, ap2 = (1 + G) * a2;
  const Cp1 = Math.hypot(ap1, b1), Cp2 = Math.hypot(ap2, b2);
  const hue = (b, a) => { if (a === 0 && b === 0) return 0; const h = Math.atan2(b, a) / deg; return h < 0 ? h + 360 : h; };
  const h1 = hue(b1, ap1), h2 = hue(b2, ap2);
  const dL = L2 - L1, dC = Cp2 - Cp1;
  let dh = 0;
  if (Cp1 * Cp2 !== 0) { dh = h2 - h1; if (dh > 180) dh -= 360; else if (dh < -180) dh += 360; }
  const dH = 2 * Math.sqrt(Cp1 * Cp2) * Math.sin(dh / 2 * deg);
  const Lm = (L1 + L2) / 2, Cpm = (Cp1 + Cp2) / 2;
  let hm = h1 + h2;
  if (Cp1 * Cp2 !== 0) {
    if (Math.abs(h1 - h2) <= 180) hm = (h1 + h2) / 2;
    else hm = h1 + h2 < 360 ? (h1 + h2 + 360) / 2 : (h1 + h2 - 360) / 2;
  }
  const T = 1 - 0.17 * Math.cos((hm - 30) * deg) + 0.24 * Math.cos(2 * hm * deg) + 0.32 * Math.cos((3 * hm + 6) * deg) -
            0.2 * Math.cos((4 * hm - 63) * deg);
  const dTheta = 30 * Math.exp(-(((hm - 275) / 25) ** 2));
  const RC = 2 * Math.sqrt(Cpm ** 7 / (Cpm ** 7 + 25 ** 7));
  const SL = 1 + 0.015 * (Lm - 50) ** 2 / Math.sqrt(20 + (Lm - 50) ** 2), SC = 1 + 0.045 * Cpm, SH = 1 + 0.015 * Cpm * T;
  const RT = -Math.sin(2 * dTheta * deg) * RC;
  return Math.sqrt((dL / SL) ** 2 + (dC / SC) ** 2 + (dH / SH) ** 2 + RT * (dC / SC) * (dH / SH));
}

export function onSphere(size, x, y) {
  const c = 0.5 * size, r = 0.45 * size;
  const dx = Math.max(Math.abs(x - c), Math.abs(x + 1 - c)), dy = Math.max(Math.abs(y - c), Math.abs(y + 1 - c));
  return dx * dx + dy * dy <= r * r;
}

// ΔE of every on-sphere pixel of two equal-size images, and its statistics. `only(x, y)`, when
// given, narrows the pixels further.
export function compareImages(A, B, only = null) {
  if (A.width !== B.width || A.height !== B.height || A.width !== A.height)
    throw new Error(`sizes differ or not square: ${A.width}x${A.height}, ${B.width}x${B.height}`);
  const v = [];
  for (let y = 0; y < A.height; ++y)
    for (let x = 0; x < A.width; ++x) {
      if (!onSphere(A.width, x, y) || (only && !only(x, y))) continue;
      const i = 3 * (y * A.width + x);
      v.push(deltaE2000(lab(A.rgb[i], A.rgb[i + 1], A.rgb[i + 2]), lab(B.rgb[i], B.rgb[i + 1], B.rgb[i + 2])));
    }
  if (!v.length) return {mean: 0, p95: 0, max: 0, n: 0, values: v};
  const mean = v.reduce((s, d) => s + d, 0) / v.length;
  const sorted = [...v].sort((a, b) => a - b);
  return {mean, p95: sorted[Math.ceil(0.95 * sorted.length) - 1], max: sorted[sorted.length - 1], n: v.length, values: v};
}

export const readPng = (file) => decodePng(fs.readFileSync(file));

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  if (process.argv.length !== 4) {
    console.error('usage: node look_delta.mjs A.png B.png');
    process.exit(2);
  }
  const r = compareImages(readPng(process.argv[2]), readPng(process.argv[3]));
  console.log(`${r.mean.toFixed(3)} ${r.p95.toFixed(3)} ${r.max.toFixed(3)} ${r.n}`);
}
