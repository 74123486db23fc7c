// node anim_boxes.mjs FILE.glb T...
// Loads a .glb with three.js' GLTFLoader in Node, plays its first animation with an
// AnimationMixer, and prints, for each time T (seconds), the world box of every glTF node that
// draws a mesh, as three.js places it (mixer.setTime, then updateMatrixWorld; the box of the
// mesh's vertices under its matrixWorld):
//   {"times":[T...],"nodes":[{"node":i,"name":"...","boxes":[[lo x,y,z, hi x,y,z], ...]}, ...]}
// Exit 1 when the file does not load. The keyframer tests compare these boxes with lib3ds'.
import { readFile } from 'node:fs/promises';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

globalThis.self ??= globalThis;  // GLTFLoader reads self.URL
const [file, ...ts] = process.argv.slice(2);
if (!file || !ts.length) {
  console.error('usage: node anim_boxes.mjs FILE.glb T...');
  process.exit(2);
}
const raw = await readFile(file);
const data = raw.buffer.slice(raw.byteOffset, raw.byteOffset + raw.byteLength);
let gltf;
try {
  gltf = await new Promise((res, rej) => new GLTFLoader().parse(data, '', res, rej));
} catch (e) {
  console.error(`${file}: ${e.message ?? e}`);
  process.exit(1);
}
const root = gltf.scene;
const mixer = new THREE.AnimationMixer(root);
// Played once and held at its end (by default an action loops, wrapping times past the clip's
// last key, where glTF holds the last value). A held action is paused, so it is reset before
// each time is set.
let action = null;
if (gltf.animations.length) {
  action = mixer.clipAction(gltf.animations[0]);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
}
// The glTF node index of each object three.js made for a node.
const meshNodes = [];
root.traverse((o) => {
  const a = gltf.parser.associations.get(o);
  if (a && a.nodes !== undefined) {
    let draws = false;
    o.traverse((c) => { draws = draws || c.isMesh; });
    const own = o.isMesh || o.children.some((c) => c.isMesh && !gltf.parser.associations.get(c)?.nodes);
    if (draws && own) meshNodes.push({ node: a.nodes, name: o.name, object: o, boxes: [] });
  }
});
const times = ts.map(Number);
for (const t of times) {
  action?.reset();
  mixer.setTime(t);
  root.updateMatrixWorld(true);
  for (const m of meshNodes) {
    const box = new THREE.Box3();
    const v = new THREE.Vector3();
    const add = (mesh) => {
      const p = mesh.geometry.attributes.position;
      for (let i = 0; i < p.count; ++i) box.expandByPoint(v.fromBufferAttribute(p, i).applyMatrix4(mesh.matrixWorld));
    };
    if (m.object.isMesh) add(m.object);
    else for (const c of m.object.children) if (c.isMesh && !gltf.parser.associations.get(c)?.nodes) add(c);
    m.boxes.push([box.min.x, box.min.y, box.min.z, box.max.x, box.max.y, box.max.z]);
  }
}
meshNodes.sort((a, b) => a.node - b.node);
console.log(JSON.stringify({ times, nodes: meshNodes.map(({ node, name, boxes }) => ({ node, name, boxes })) }));
