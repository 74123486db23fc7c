// Live panels of the figures gallery (figures 5–7): each <div class="p3ds-live"> holds a
// <script type="application/json"> with the figure's scene (camera, lights, ambient,
// background, one sphere) and material; it is rendered with the 3ds Max law (phong.frag) and
// driven by the same panel as the viewer, whose slider for the figure's parameter sweeps it.
import * as THREE from 'three';
import {createPhongMaterial, makeEnvUniforms, parsePhong, setEnv, setPhongParams} from 'p3ds/phong.js';
import {createPanel} from 'p3ds/panel.js';

function live(div) {
  const spec = JSON.parse(div.querySelector('script[type="application/json"]').textContent);
  const canvas = document.createElement('canvas');
  canvas.className = 'figure';
  canvas.width = spec.image.width;
  canvas.height = spec.image.height;
  const side = document.createElement('div');
  side.className = 'p3ds-panel';
  div.append(canvas, side);
  const renderer = new THREE.WebGLRenderer({canvas, antialias: false, preserveDrawingBuffer: true});
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  renderer.toneMapping = THREE.NoToneMapping;
  renderer.setPixelRatio(1);
  renderer.setSize(spec.image.width, spec.image.height, false);
  const bg = spec.image.background;
  renderer.setClearColor(new THREE.Color().setRGB(bg[0], bg[1], bg[2], THREE.LinearSRGBColorSpace), 1);
  const env = makeEnvUniforms();
  setEnv(env, spec);
  const scene = new THREE.Scene();
  const params = parsePhong(spec.material);
  const mats = [];
  for (const s of spec.spheres) {
    const m = createPhongMaterial(params, env, {}, s);
    mats.push(m);
    const mesh = new THREE.Mesh(new THREE.SphereGeometry(s.radius, 128, 64), m);
    mesh.position.set(...s.center);
    scene.add(mesh);
  }
  const c = spec.camera;
  const camera = new THREE.PerspectiveCamera(c.fov_deg, spec.image.width / spec.image.height, 0.01, 100);
  camera.position.set(...c.eye);
  camera.up.set(...c.up);
  camera.lookAt(...c.target);
  const render = () => renderer.render(scene, camera);
  const panel = createPanel(side, {
    materials: [{name: params.name || spec.title, params}],
    title: spec.title,
    onChange(i, p) { for (const m of mats) setPhongParams(m, p); render(); },
  });
  render();
  // RGBA of the live canvas, rows from the top, base64 (the browser tests compare it with the
  // strip's panel images).
  const pixels = () => {
    render();
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const out = new Uint8Array(w * h * 4);
    for (let y = 0; y < h; y++) out.set(px.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
    let str = '';
    for (let i = 0; i < out.length; i += 0x8000) str += String.fromCharCode.apply(null, out.subarray(i, i + 0x8000));
    return {width: w, height: h, rgba: btoa(str)};
  };
  // The figure's parameter first: its slider is the one the caption talks about.
  const row = side.querySelector(`input[type=range][data-key="${spec.parameter}"]`);
  if (row) row.closest('.row').classList.add('swept');
  return {panel, render, renderer, pixels, figure: div.closest('section') && div.closest('section').id};
}

const panels = [...document.querySelectorAll('.p3ds-live')].map(live);
window.p3dsGallery = {panels};
document.documentElement.dataset.p3dsLive = String(panels.length);
