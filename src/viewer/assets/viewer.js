// The viewer page (phong3ds view): the model in two laws — "3ds Max" (phong.frag, the exact
// law from extras.phong) and "glTF PBR" (three's own material from the same file) — toggled
// or side by side, one camera for both, orbit/pan/zoom/reset, picking, and the panel.
// Query options (for tests and links): law=max|pbr|both, size=WxH (fixed canvas size in CSS
// pixels), panel=0 (no panel).
import * as THREE from 'three';
import {OrbitControls} from 'three/addons/controls/OrbitControls.js';
import {GLTFLoader} from 'three/addons/loaders/GLTFLoader.js';
import {createPhongMaterial, makeEnvUniforms, parsePhong, setEnv, setPhongParams} from 'p3ds/phong.js';
import {createPanel} from 'p3ds/panel.js';

const app = document.getElementById('p3ds-app');
const query = new URLSearchParams(location.search);
let readyResolve;
const ready = new Promise((r) => { readyResolve = r; });
window.p3ds = {ready};

function fail(message) {
  app.textContent = 'phong3ds view: ' + message;
  app.classList.add('error');
  document.documentElement.dataset.p3dsReady = 'error';
  console.error('phong3ds view: ' + message);
}

async function modelBytes() {
  const block = document.getElementById('p3ds-model');
  if (block.dataset.src) {
    const r = await fetch(block.dataset.src);
    if (!r.ok) throw new Error(block.dataset.src + ': HTTP ' + r.status);
    return r.arrayBuffer();
  }
  const u = window.P3DS_BYTES(block.textContent);
  return u.buffer;
}

function srgbToLinear(c) { return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4); }

// scene/default_view.cpp fitDefaultView for a Y-up scene: three-quarter view (1, 0.9, 1.25) fitted
// so the bounding sphere fills the 35° view; a white key point light above-left of the camera
// at four bounding radii; ambient 0.1.
function fitDefaultView(box, view, needCamera, needLights) {
  const c = box.getCenter(new THREE.Vector3());
  const r = Math.max(0.5 * box.getSize(new THREE.Vector3()).length(), 1e-6);
  if (needCamera) {
    const dir = new THREE.Vector3(1, 0.9, 1.25).normalize();
    const half = 0.5 * 35 * Math.PI / 180;
    const dist = 1.05 * r / Math.sin(half);
    view.camera = {eye: c.clone().addScaledVector(dir, dist).toArray(), target: c.toArray(), up: [0, 1, 0], fov_deg: 35, fitted: true};
  }
  if (needLights) {
    const eye = new THREE.Vector3(...view.camera.eye), target = new THREE.Vector3(...view.camera.target);
    const up = new THREE.Vector3(...view.camera.up);
    const f = target.clone().sub(eye).normalize();
    const right = f.clone().cross(up).normalize();
    const camUp = right.clone().cross(f);
    const d = f.clone().negate().addScaledVector(right, -0.6).addScaledVector(camUp, 0.8).normalize();
    view.lights = [{type: 'point', position: c.clone().addScaledVector(d, 4 * r).toArray(), color: [1, 1, 1]}];
    view.lights_fitted = true;
    const a = view.ambient || [0, 0, 0];
    if (a[0] === 0 && a[1] === 0 && a[2] === 0) view.ambient = [0.1, 0.1, 0.1];
  }
}

// A glTF without a view JSON (IN.gltf / IN.glb): its first camera and its KHR_lights_punctual
// lights (colour × intensity, no attenuation: the law's lights), else the defaults above.
function viewFromGltf(gltf, root, box) {
  const view = {ambient: [0, 0, 0], background: [0.2, 0.2, 0.2], terms: {}, spheres: []};
  root.updateMatrixWorld(true);
  const cam = gltf.cameras && gltf.cameras.find((c) => c.isPerspectiveCamera);
  if (cam) {
    cam.updateMatrixWorld(true);
    const eye = new THREE.Vector3().setFromMatrixPosition(cam.matrixWorld);
    const dir = new THREE.Vector3(0, 0, -1).transformDirection(cam.matrixWorld);
    const up = new THREE.Vector3(0, 1, 0).transformDirection(cam.matrixWorld);
    const dist = Math.max(box.getCenter(new THREE.Vector3()).sub(eye).dot(dir), 1e-3);
    view.camera = {eye: eye.toArray(), target: eye.clone().addScaledVector(dir, dist).toArray(), up: up.toArray(), fov_deg: cam.fov, fitted: false};
  }
  const lights = [];
  root.traverse((o) => {
    if (!o.isLight || o.isAmbientLight) return;
    // Our own lights carry 3ds Max's colour (docs/GLTF.md §1): the law's light, no falloff.
    const c3 = o.userData && o.userData.color_3ds;
    const c = Array.isArray(c3) && c3.length === 3 ? c3.slice() : o.color.toArray().map((x) => x * o.intensity);
    if (o.isDirectionalLight) {
      const p = new THREE.Vector3().setFromMatrixPosition(o.matrixWorld);
      const t = new THREE.Vector3().setFromMatrixPosition(o.target.matrixWorld);
      lights.push({type: 'directional', direction: t.sub(p).toArray(), color: c});
    } else {
      lights.push({type: 'point', position: new THREE.Vector3().setFromMatrixPosition(o.matrixWorld).toArray(), color: c});
    }
  });
  view.lights = lights;
  fitDefaultView(box, view, !cam, lights.length === 0);
  return view;
}

function makeRenderer(canvas, law) {
  const r = new THREE.WebGLRenderer({canvas, antialias: false, preserveDrawingBuffer: true});
  r.setPixelRatio(query.has('size') ? 1 : window.devicePixelRatio || 1);
  r.toneMapping = THREE.NoToneMapping;
  // 3ds Max: the law's display values straight to the canvas. PBR: three's linear working
  // space encoded to sRGB, as a glTF viewer shows it.
  r.outputColorSpace = law === 'max' ? THREE.LinearSRGBColorSpace : THREE.SRGBColorSpace;
  return r;
}

async function main() {
  const view0 = JSON.parse(document.getElementById('p3ds-view').textContent || '{}');
  const buffer = await modelBytes();
  const gltf = await new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
  const root = gltf.scene || new THREE.Group();  // a material library has no scene
  root.updateMatrixWorld(true);
  const box = new THREE.Box3().setFromObject(root);
  if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));
  const view = view0.camera ? view0 : viewFromGltf(gltf, root, box);
  // The page lights both views with view.lights alone (the law's lights, as the tracer's); the
  // glTF's own KHR_lights_punctual lights, read into view.lights above when there is no view
  // JSON, are switched off so that three.js does not light the PBR view twice. (Switched off,
  // not removed: a light can be the node object that holds children.)
  root.traverse((o) => { if (o.isLight) o.intensity = 0; });
  const spheres = new Map((view.spheres || []).map((s) => [s.node, s]));

  // Materials: every three material on a mesh, with its extras.phong (GLTFLoader puts a
  // material's extras in userData). A material without extras.phong is shown with the
  // Phong law of a new 3ds Max material of its base colour (and said so in the list).
  const env = makeEnvUniforms();
  setEnv(env, view);
  const materials = [];
  const byPbr = new Map();
  const meshes = [];
  const info = new Map();  // mesh (either tree) → {index, pbr, phong}; userData would be cloned as JSON
  root.traverse((o) => { if (o.isMesh) meshes.push(o); });
  for (const mesh of meshes) {
    const pbr = mesh.material;
    if (!byPbr.has(pbr)) {
      const extras = pbr.userData && pbr.userData.phong;
      let params = parsePhong(extras);
      if (!extras) {
        const c = pbr.color ? pbr.color.clone().convertLinearToSRGB().toArray() : params.diffuse;
        params.ambient = c.slice(); params.diffuse = c.slice();
        params.name = (pbr.name || 'material') + ' (no extras.phong)';
      }
      if (!params.name) params.name = pbr.name || `material ${materials.length}`;
      const textures = {};
      if (pbr.map) textures.diffuse = pbr.map;
      if (pbr.specularColorMap) textures.specular = pbr.specularColorMap;
      if (pbr.emissiveMap) textures.self_illum = pbr.emissiveMap;
      byPbr.set(pbr, materials.length);
      materials.push({name: params.name, params, textures, pbr, phong: []});
    }
    const m = materials[byPbr.get(pbr)];
    const s = spheres.get(mesh.name) || spheres.get(mesh.parent && mesh.parent.name);
    const phong = createPhongMaterial(m.params, env, m.textures, s || null);
    m.phong.push(phong);
    info.set(mesh, {index: byPbr.get(pbr), pbr, phong});
  }
  // Materials no mesh uses (a material library, or spare entries the writer keeps): listed
  // too, shown on the sample slot only.
  const used = new Set(materials.map((m) => gltf.parser.associations.get(m.pbr)?.materials));
  (gltf.parser.json.materials || []).forEach((jm, i) => {
    if (used.has(i)) return;
    const params = parsePhong(jm.extras && jm.extras.phong);
    if (!params.name) params.name = jm.name || `material ${i}`;
    materials.push({name: params.name, params, textures: {}, pbr: null, phong: []});
  });
  // Two scenes share the geometry: the original tree with Phong materials, a clone with PBR.
  const sceneMax = new THREE.Scene();
  const scenePbr = new THREE.Scene();
  const pbrRoot = root.clone(true);
  const pbrMeshes = [];
  pbrRoot.traverse((o) => { if (o.isMesh) pbrMeshes.push(o); });
  meshes.forEach((mesh, i) => {
    const m = info.get(mesh);
    pbrMeshes[i].material = m.pbr;
    info.set(pbrMeshes[i], m);
    mesh.material = m.phong;
  });
  sceneMax.add(root);
  scenePbr.add(pbrRoot);
  const toLinear = (c) => c.map(srgbToLinear);
  scenePbr.add(new THREE.AmbientLight(new THREE.Color().setRGB(...toLinear(view.ambient || [0, 0, 0]), THREE.LinearSRGBColorSpace), Math.PI));
  for (const l of view.lights || []) {
    const c = new THREE.Color().setRGB(...toLinear(l.color.map((x) => Math.min(x, 1))), THREE.LinearSRGBColorSpace);
    const k = Math.PI * Math.max(1, ...l.color);
    if (l.type === 'directional') {
      const d = new THREE.DirectionalLight(c, k);
      d.position.set(...l.direction.map((x) => -x));
      d.target.position.set(0, 0, 0);
      scenePbr.add(d, d.target);
    } else {
      const p = new THREE.PointLight(c, k, 0, 0);
      p.position.set(...l.position);
      scenePbr.add(p);
    }
  }
  const bg = view.background || [0.2, 0.2, 0.2];

  // The keyframer's animation: one mixer per tree, the clip played once and held at its end as
  // glTF holds the last key (frame f is at time (f − first) / fps, as the converter wrote it).
  const frames = gltf.animations.length && view.frames ? view.frames : null;
  const mixers = frames ? [root, pbrRoot].map((r) => {
    const mixer = new THREE.AnimationMixer(r);
    const action = mixer.clipAction(gltf.animations[0]);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    return {mixer, action};
  }) : [];
  let frame = frames ? frames.first : 0;
  const setFrame = (f) => {
    if (!frames) return;
    frame = Math.min(frames.last, Math.max(frames.first, Math.round(f)));
    for (const {mixer, action} of mixers) {
      action.reset();  // a held action is paused: start again, then go to the time
      mixer.setTime((frame - frames.first) / frames.fps);
    }
    root.updateMatrixWorld(true);
    pbrRoot.updateMatrixWorld(true);
  };
  setFrame(frame);

  // Layout.
  app.textContent = '';
  const size = query.get('size') && /^(\d+)x(\d+)$/.exec(query.get('size'));
  const bar = document.createElement('header');
  bar.innerHTML = '<strong></strong> <span class="laws">' +
    '<label><input type="radio" name="law" value="max"> 3ds Max</label>' +
    '<label><input type="radio" name="law" value="pbr"> glTF PBR</label>' +
    '<label><input type="radio" name="law" value="both"> side by side</label></span>' +
    ' <button type="button" class="reset">Reset view</button>' +
    (frames ? ' <label class="frame">frame <input type="range" step="1"> <output></output></label>' : '') +
    ' <span class="hint">drag: orbit · right-drag: pan · wheel: zoom · click: pick a material</span>';
  bar.querySelector('strong').textContent = app.dataset.title || '';
  const views = document.createElement('div');
  views.className = 'views';
  const cell = (law, label) => {
    const c = document.createElement('div');
    c.className = 'view view-' + law;
    const canvas = document.createElement('canvas');
    canvas.id = 'p3ds-canvas-' + law;
    const tag = document.createElement('div');
    tag.className = 'tag';
    tag.textContent = label;
    c.append(canvas, tag);
    views.append(c);
    return {cell: c, canvas};
  };
  const vMax = cell('max', '3ds Max (exact law)');
  const vPbr = cell('pbr', 'glTF PBR (three.js)');
  const main = document.createElement('main');
  const aside = document.createElement('aside');
  main.append(views);
  if (query.get('panel') !== '0') main.append(aside);
  app.append(bar, main);
  if (size) {
    for (const v of [vMax, vPbr]) {
      v.canvas.style.width = size[1] + 'px';
      v.canvas.style.height = size[2] + 'px';
    }
    views.classList.add('fixed');
  }

  const rMax = makeRenderer(vMax.canvas, 'max');
  const rPbr = makeRenderer(vPbr.canvas, 'pbr');
  rMax.setClearColor(new THREE.Color().setRGB(bg[0], bg[1], bg[2], THREE.LinearSRGBColorSpace), 1);
  // The background is a display value too: the PBR canvas shows the same grey.
  rPbr.setClearColor(new THREE.Color().setRGB(...toLinear(bg), THREE.LinearSRGBColorSpace), 1);

  const cam = view.camera;
  const camera = new THREE.PerspectiveCamera(cam.fov_deg, 1, 1, 10);
  const radius = Math.max(0.5 * box.getSize(new THREE.Vector3()).length(), 1e-6);
  const home = () => {
    camera.position.set(...cam.eye);
    camera.up.set(...cam.up);
    camera.fov = cam.fov_deg;
    controls.target.set(...cam.target);
    camera.lookAt(controls.target);
    controls.update();
  };
  const controls = new OrbitControls(camera, views);
  controls.enableDamping = false;
  controls.screenSpacePanning = true;

  let law = ['max', 'pbr', 'both'].includes(query.get('law')) ? query.get('law') : 'both';
  function layout() {
    vMax.cell.hidden = law === 'pbr';
    vPbr.cell.hidden = law === 'max';
    views.dataset.law = law;
    bar.querySelector(`input[value="${law}"]`).checked = true;
  }
  function render() {
    const shown = [law !== 'pbr' ? [rMax, sceneMax, vMax.canvas] : null, law !== 'max' ? [rPbr, scenePbr, vPbr.canvas] : null].filter(Boolean);
    for (const [r, s, c] of shown) {
      const w = size ? Number(size[1]) : Math.max(1, c.clientWidth), h = size ? Number(size[2]) : Math.max(1, c.clientHeight);
      r.setSize(w, h, !size ? false : true);
      camera.aspect = w / h;
      // The file's vertical fov at the file's image shape; a narrower canvas widens it so the
      // tracer's framing stays whole (a fixed size= of that shape keeps it exactly).
      const imageAspect = view.image ? view.image.width / view.image.height : 1;
      const t = Math.tan(cam.fov_deg * Math.PI / 360) * Math.max(1, imageAspect / camera.aspect);
      camera.fov = 2 * Math.atan(t) * 180 / Math.PI;
      const d = camera.position.distanceTo(box.getCenter(new THREE.Vector3()));
      camera.near = Math.max(1e-4 * (d + radius), d - 2 * radius, 1e-6);
      camera.far = d + 2 * radius;
      camera.updateProjectionMatrix();
      r.render(s, camera);
    }
  }
  controls.addEventListener('change', render);
  window.addEventListener('resize', render);
  bar.querySelectorAll('input[name=law]').forEach((i) => i.addEventListener('change', () => { law = i.value; layout(); render(); }));
  bar.querySelector('.reset').addEventListener('click', () => { home(); render(); });
  const slider = bar.querySelector('.frame input');
  if (slider) {
    slider.min = String(frames.first);
    slider.max = String(frames.last);
    slider.value = String(frame);
    const shown = bar.querySelector('.frame output');
    shown.textContent = String(frame);
    slider.addEventListener('input', () => { setFrame(Number(slider.value)); shown.textContent = String(frame); render(); });
  }

  let panel = null;
  if (query.get('panel') !== '0') {
    panel = createPanel(aside, {
      materials,
      onChange(i, p) { for (const m of materials[i].phong) setPhongParams(m, p); render(); },
    });
  }
  // Picking: a click (not a drag) on either view selects the material under the cursor.
  let down = null;
  views.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
  views.addEventListener('pointerup', (e) => {
    if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4 || !panel) return;
    const c = e.target.closest('canvas');
    if (!c) return;
    const rect = c.getBoundingClientRect();
    const ndc = new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    camera.aspect = rect.width / rect.height;
    camera.updateProjectionMatrix();
    ray.setFromCamera(ndc, camera);
    const hit = ray.intersectObject(c === vMax.canvas ? root : pbrRoot, true)[0];
    if (hit && info.has(hit.object)) panel.select(info.get(hit.object).index);
  });

  layout();
  home();
  render();
  // Test and scripting hooks.
  Object.assign(window.p3ds, {
    view, materials, camera, render,
    // The lights that light the PBR view (intensity > 0; the ambient light apart).
    pbrLights: () => {
      let n = 0;
      scenePbr.traverse((o) => { if (o.isLight && !o.isAmbientLight && o.intensity > 0) ++n; });
      return n;
    },
    setLaw(l) { law = l; layout(); render(); },
    frames,
    // Shows keyframer frame f (clamped to the segment) and returns the frame shown.
    setFrame(f) {
      setFrame(f);
      if (slider) { slider.value = String(frame); bar.querySelector('.frame output').textContent = String(frame); }
      render();
      return frame;
    },
    // RGBA bytes of a view's canvas, rows from the top, as base64.
    // clear: another background colour for this read (a pixel that changes with it is not
    // covered by an opaque surface).
    pixels(which = 'max', clear = null) {
      const r = which === 'max' ? rMax : rPbr;
      const saved = r.getClearColor(new THREE.Color());
      if (clear) r.setClearColor(new THREE.Color().setRGB(clear[0], clear[1], clear[2], THREE.LinearSRGBColorSpace), 1);
      render();
      const gl = r.getContext();
      const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
      const px = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
      if (clear) {
        r.setClearColor(saved, 1);
        render();
      }
      const out = new Uint8Array(w * h * 4);
      for (let y = 0; y < h; y++) out.set(px.subarray((h - 1 - y) * w * 4, (h - y) * w * 4), y * w * 4);
      let s = '';
      for (let i = 0; i < out.length; i += 0x8000) s += String.fromCharCode.apply(null, out.subarray(i, i + 0x8000));
      return {width: w, height: h, rgba: btoa(s)};
    },
    panel,
  });
  document.documentElement.dataset.p3dsReady = '1';
  readyResolve(true);
}

main().catch((e) => fail(e && e.message ? e.message : String(e)));
