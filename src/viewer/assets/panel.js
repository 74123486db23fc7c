// The material panel (3ds Max's Blinn Basic Parameters): colours, Specular Level, Glossiness,
// Soften, Self-Illumination, Opacity, the highlight curve, a sample-slot sphere and
// "copy as extras.phong JSON". Used by the viewer page and by the figures gallery.
import * as THREE from 'three';
import {createPhongMaterial, drawHighlightCurve, makeEnvUniforms, setEnv, setPhongParams, toExtrasPhong} from 'p3ds/phong.js';

const hex = (c) => '#' + c.map((x) => Math.round(Math.min(1, Math.max(0, x)) * 255).toString(16).padStart(2, '0')).join('');
const unhex = (h) => [1, 3, 5].map((i) => parseInt(h.substr(i, 2), 16) / 255);

function el(tag, attrs = {}, ...kids) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v; else if (k === 'text') e.textContent = v; else e.setAttribute(k, v);
  }
  for (const k of kids) e.append(k);
  return e;
}

// The 3ds Max sample slot (scene/default_view.h swatchScene): a unit sphere, 30° camera at
// distance 1/sin(atan(0.9·tan 15°)), key light toward (−1, 1, 1)/√3, back light 0.6 toward
// (1, −1, −1)/√3, ambient 0.1, background 0.2.
export function createSampleSlot(canvas) {
  const renderer = new THREE.WebGLRenderer({canvas, antialias: false, preserveDrawingBuffer: true});
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  renderer.toneMapping = THREE.NoToneMapping;
  renderer.setPixelRatio(1);
  renderer.setClearColor(new THREE.Color().setRGB(0.2, 0.2, 0.2, THREE.LinearSRGBColorSpace), 1);
  const scene = new THREE.Scene();
  const alpha = Math.atan(0.9 * Math.tan(15 * Math.PI / 180));
  const camera = new THREE.PerspectiveCamera(30, 1, 0.5, 10);
  camera.position.set(0, 0, 1 / Math.sin(alpha));
  camera.lookAt(0, 0, 0);
  const env = makeEnvUniforms();
  const k = 1 / Math.sqrt(3);
  setEnv(env, {ambient: [0.1, 0.1, 0.1], lights: [
    {type: 'directional', direction: [k, -k, -k], color: [1, 1, 1]},
    {type: 'directional', direction: [-k, k, k], color: [0.6, 0.6, 0.6]}]});
  let mesh = null;
  return {
    update(p, textures = {}) {
      if (!mesh) {
        mesh = new THREE.Mesh(new THREE.SphereGeometry(1, 128, 64),
                              createPhongMaterial(p, env, textures, {center: [0, 0, 0], radius: 1}));
        scene.add(mesh);
      } else setPhongParams(mesh.material, p);
      renderer.setSize(canvas.clientWidth || canvas.width, canvas.clientHeight || canvas.height, false);
      renderer.render(scene, camera);
    },
  };
}

// spinner + slider for one scalar in UI units (percent, as 3ds Max shows them).
function scalarRow(label, key, min, max, step, toUi, fromUi, onInput) {
  const range = el('input', {type: 'range', min, max, step, 'data-key': key});
  const box = el('input', {type: 'number', min, max, step, 'data-key': key, class: 'spin'});
  const set = (ui) => { range.value = ui; box.value = ui; };
  const fire = (e) => { const v = Number(e.target.value); if (!Number.isFinite(v)) return; set(v); onInput(key, fromUi(v)); };
  range.addEventListener('input', fire);
  box.addEventListener('input', fire);
  const row = el('label', {class: 'row'}, el('span', {text: label}), range, box);
  return {row, show: (p) => set(toUi(p[key]))};
}

// materials: [{name, params, textures}]; onChange(index, params) after every edit;
// onSelect(index) when the list changes the current material.
export function createPanel(container, {materials, onChange = () => {}, onSelect = () => {}, title = 'Blinn Basic Parameters'}) {
  let current = 0;
  if (!materials.length) {
    container.append(el('h3', {text: title}), el('p', {text: 'The file has no materials.'}));
    return {select() {}, current: () => -1, edit() {}, refresh() {}};
  }
  const originals = materials.map((m) => JSON.parse(JSON.stringify(m.params)));
  const list = el('select', {class: 'materials', 'aria-label': 'material'});
  materials.forEach((m, i) => list.append(el('option', {value: String(i), text: m.name || `material ${i}`})));
  const shader = el('select', {'data-key': 'shader'}, el('option', {value: 'phong', text: 'Phong'}), el('option', {value: 'blinn', text: 'Blinn'}));
  const colours = {};
  const colourRow = (label, key) => {
    const input = el('input', {type: 'color', 'data-key': key});
    input.addEventListener('input', () => edit(key, unhex(input.value)));
    colours[key] = input;
    return el('label', {class: 'row colour'}, el('span', {text: label}), input);
  };
  const rows = [
    scalarRow('Specular Level', 'specular_level', 0, 999, 1, (v) => Math.round(v * 100), (u) => u / 100, (k, v) => edit(k, v)),
    scalarRow('Glossiness', 'glossiness', 0, 100, 1, (v) => Math.round(v * 100), (u) => u / 100, (k, v) => edit(k, v)),
    scalarRow('Soften', 'soften', 0, 1, 0.01, (v) => Math.round(v * 100) / 100, (u) => u, (k, v) => edit(k, v)),
    scalarRow('Self-Illumination', 'self_illum', 0, 100, 1, (v) => Math.round(v * 100), (u) => u / 100, (k, v) => edit(k, v)),
    scalarRow('Opacity', 'opacity', 0, 100, 1, (v) => Math.round(v * 100), (u) => u / 100, (k, v) => edit(k, v)),
  ];
  const curve = el('canvas', {width: 180, height: 90, class: 'curve', title: 'specular highlight: level × lobe against the light angle, −90° … 90°'});
  const slot = el('canvas', {width: 128, height: 128, class: 'slot', title: 'sample slot'});
  const json = el('textarea', {class: 'json', readonly: 'readonly', rows: 8, spellcheck: 'false'});
  const copy = el('button', {type: 'button', text: 'Copy as extras.phong JSON'});
  const reset = el('button', {type: 'button', text: 'Reset material'});
  const status = el('span', {class: 'copied'});
  container.append(
    el('h3', {text: title}),
    el('label', {class: 'row'}, el('span', {text: 'Material'}), list),
    el('label', {class: 'row'}, el('span', {text: 'Shader'}), shader),
    colourRow('Ambient', 'ambient'), colourRow('Diffuse', 'diffuse'), colourRow('Specular', 'specular'),
    ...rows.map((r) => r.row),
    el('div', {class: 'highlight'}, el('div', {}, el('div', {class: 'caption', text: 'Specular Highlights'}), curve),
       el('div', {}, el('div', {class: 'caption', text: 'Sample slot'}), slot)),
    el('div', {class: 'buttons'}, copy, reset, status), json);
  const sample = createSampleSlot(slot);

  function show() {
    const p = materials[current].params;
    list.value = String(current);
    shader.value = p.shader;
    for (const k of Object.keys(colours)) colours[k].value = hex(p[k]);
    for (const r of rows) r.show(p);
    // Colour-mode self-illumination has no percentage: the spinner then shows 100.
    drawHighlightCurve(curve, p);
    sample.update(p, materials[current].textures || {});
    json.value = JSON.stringify(toExtrasPhong(p), null, 1);
  }
  function edit(key, value) {
    const p = materials[current].params;
    p[key] = value;
    if (key === 'self_illum') p.self_illum_color = null;
    show();
    onChange(current, p);
  }
  shader.addEventListener('change', () => edit('shader', shader.value));
  list.addEventListener('change', () => { current = Number(list.value); show(); onSelect(current); });
  copy.addEventListener('click', async () => {
    const text = json.value;
    try { await navigator.clipboard.writeText(text); status.textContent = 'copied'; } catch (e) {
      json.focus(); json.select(); status.textContent = document.execCommand('copy') ? 'copied' : 'select and copy';
    }
  });
  reset.addEventListener('click', () => {
    materials[current].params = JSON.parse(JSON.stringify(originals[current]));
    show();
    onChange(current, materials[current].params);
  });
  show();
  return {
    select(i) { if (i >= 0 && i < materials.length) { current = i; show(); } },
    current: () => current,
    edit,
    refresh: show,
  };
}
