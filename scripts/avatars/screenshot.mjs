// Renders each avatar in headless Debian Chromium (SwiftShader) and saves PNGs under test-results/screens/.
// Usage: node scripts/avatars/screenshot.mjs [name ...]   (default: every public/avatars/*.glb)
// Shots per avatar: full body front, face close-up, left hand close-up, three-quarter view, the head from the side
// and three-quarters, and the sites (red dots) on the face, the side of the head, the torso and arms, the hand.
import { chromium } from '@playwright/test';
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';

const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..');
const outDir = process.env.SCREENS_DIR ? path.resolve(process.env.SCREENS_DIR) : path.join(root, 'test-results/screens');
fs.mkdirSync(outDir, { recursive: true });
const names = process.argv.slice(2).length
  ? process.argv.slice(2)
  : fs.readdirSync(path.join(root, 'public/avatars')).filter((f) => f.endsWith('.glb')).map((f) => f.slice(0, -4));

const page = `<!doctype html><html><head><style>html,body{margin:0;background:#d9dde3}</style>
<script type="importmap">{"imports":{"three":"/node_modules/three/build/three.module.js","three/addons/":"/node_modules/three/examples/jsm/"}}</script>
</head><body><script type="module">
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setSize(720, 960);
renderer.outputColorSpace = THREE.SRGBColorSpace;
renderer.toneMapping = THREE.ACESFilmicToneMapping;
renderer.toneMappingExposure = 1.0;
document.body.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xd9dde3);
scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 1.6));
const key = new THREE.DirectionalLight(0xffffff, 2.2); key.position.set(1.5, 2.5, 3); scene.add(key);
const fill = new THREE.DirectionalLight(0xdde6ff, 0.8); fill.position.set(-2, 1.2, 2); scene.add(fill);
const rim = new THREE.DirectionalLight(0xffffff, 0.7); rim.position.set(0, 2, -3); scene.add(rim);
const camera = new THREE.PerspectiveCamera(30, 720 / 960, 0.01, 20);
window.shoot = async (url, view, morphs, pose, markers) => {
  for (const c of [...scene.children]) if (c.userData.avatar) scene.remove(c);
  const gltf = await new GLTFLoader().setMeshoptDecoder(MeshoptDecoder).loadAsync(url);
  gltf.scene.userData.avatar = true;
  scene.add(gltf.scene);
  gltf.scene.updateMatrixWorld(true);
  gltf.scene.traverse((o) => {
    if (o.morphTargetDictionary && morphs) for (const [k, v] of Object.entries(morphs)) {
      const i = o.morphTargetDictionary[k]; if (i !== undefined) o.morphTargetInfluences[i] = v;
    }
  });
  // pose: { joint: [ax, ay, az, radians] } rotations in the humanoid frame = local (identity rest)
  for (const [j, [x, y, z, a]] of Object.entries(pose ?? {})) {
    gltf.scene.getObjectByName(j).quaternion.setFromAxisAngle(new THREE.Vector3(x, y, z).normalize(), a);
  }
  gltf.scene.updateMatrixWorld(true);
  if (markers) gltf.scene.traverse((o) => {
    if (o.userData?.hanimType === 'Site') {
      const m = new THREE.Mesh(new THREE.SphereGeometry(0.004), new THREE.MeshBasicMaterial({ color: 0xff2020, depthTest: false }));
      m.renderOrder = 10; o.add(m);
    }
  });
  const p = (n) => gltf.scene.getObjectByName(n).getWorldPosition(new THREE.Vector3());
  const v = {
    body: [new THREE.Vector3(0, 0.9, 4.2), new THREE.Vector3(0, 0.88, 0)],
    face: [p('nose_tip').add(new THREE.Vector3(0, 0.02, 0.55)), p('nose_tip').add(new THREE.Vector3(0, 0.02, 0))],
    hand: [p('l_palm').add(new THREE.Vector3(0.45, 0.0, 0.25)), p('l_palm')],
    three: [new THREE.Vector3(2.2, 1.4, 3.2), new THREE.Vector3(0, 0.95, 0)],
    side: [new THREE.Vector3(4.2, 0.9, 0), new THREE.Vector3(0, 0.88, 0)],
    back: [new THREE.Vector3(-1.2, 1.5, -2.2), new THREE.Vector3(0, 1.2, 0)],
    eyes: [p('l_eyeball_joint').add(new THREE.Vector3(-0.01, 0.0, 0.22)), p('l_eyeball_joint').add(new THREE.Vector3(-0.015, 0, 0))],
    // the head from her left side and from three-quarters front-left (hairline, ears, neck)
    'head-side': [p('sellion').add(new THREE.Vector3(0.6, 0.0, -0.07)), p('sellion').add(new THREE.Vector3(0, -0.02, -0.07))],
    'head-three': [p('sellion').add(new THREE.Vector3(0.42, 0.03, 0.42)), p('sellion').add(new THREE.Vector3(0, -0.03, -0.06))],
    'head-back': [p('sellion').add(new THREE.Vector3(-0.3, 0.05, -0.75)), p('sellion').add(new THREE.Vector3(0, -0.06, -0.12))],
    torso: [p('sternum').add(new THREE.Vector3(0.35, 0.05, 1.3)), p('sternum').add(new THREE.Vector3(0, 0, 0))],
  }[view];
  camera.position.copy(v[0]); camera.lookAt(v[1]);
  renderer.render(scene, camera);
  return true;
};
window.ready = true;
</script></body></html>`;

const types = { '.js': 'text/javascript', '.glb': 'model/gltf-binary', '.html': 'text/html' };
const server = http.createServer((req, res) => {
  const u = decodeURIComponent(new URL(req.url, 'http://x').pathname);
  if (u === '/') { res.writeHead(200, { 'content-type': 'text/html' }); res.end(page); return; }
  const f = path.join(root, u);
  if (!f.startsWith(root) || !fs.existsSync(f)) { res.writeHead(404); res.end(); return; }
  res.writeHead(200, { 'content-type': types[path.extname(f)] || 'application/octet-stream' });
  fs.createReadStream(f).pipe(res);
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const port = server.address().port;
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--no-first-run', '--disable-quic', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});
try {
  const tab = await browser.newPage({ viewport: { width: 720, height: 960 } });
  tab.on('console', (m) => { if (m.type() === 'error') console.error('page:', m.text()); });
  await tab.goto(`http://127.0.0.1:${port}/`);
  await tab.waitForFunction(() => window.ready === true);
  // left fist: finger flexion about +Z with a negative angle for the left hand (palm faces -X at rest)
  const fist = {};
  for (const n of [2, 3, 4, 5]) {
    fist[`l_metacarpophalangeal_${n}`] = [0, 0, 1, -1.35];
    fist[`l_carpal_proximal_interphalangeal_${n}`] = [0, 0, 1, -1.5];
    fist[`l_carpal_distal_interphalangeal_${n}`] = [0, 0, 1, -1.0];
  }
  fist.l_metacarpophalangeal_1 = [0, 1, 0, 0.5];
  fist.l_carpal_interphalangeal_1 = [0, 0, 1, -0.6];
  // raise the left forearm (elbow flexion about X, negative = forearm forward/up) to show the palm
  const wave = { l_elbow: [1, 0, 0, -1.9], l_radiocarpal: [0, 1, 0, -1.2] };
  // both hands in front of the chest: shoulder flexion + abduction, elbows bent, forearms pronated
  const sign = {
    l_shoulder: [-0.35, 0, 0.25, 0.75], r_shoulder: [-0.35, 0, -0.25, 0.75],
    l_elbow: [1, 0, 0, -1.6], r_elbow: [1, 0, 0, -1.6],
    l_forearm_twist: [0, 1, 0, -0.4], l_radiocarpal: [0, 1, 0, -0.4],
    r_forearm_twist: [0, 1, 0, 0.4], r_radiocarpal: [0, 1, 0, 0.4],
  };
  const shots = [['body'], ['face'], ['hand'], ['three'], ['side'],
    ['face', { jawOpen: 0.6, mouthSmileLeft: 0.7, mouthSmileRight: 0.7, browInnerUp: 0.8 }, 'face-expr'],
    ['hand', null, 'hand-fist', fist], ['body', null, 'sites', null, true], ['hand', null, 'hand-sites', null, true],
    ['three', null, 'elbow-raised', wave], ['back'], ['eyes'], ['three', null, 'signing-space', sign],
    ['head-side'], ['head-three'], ['head-back'], ['face', null, 'face-sites', null, true], ['head-side', null, 'head-side-sites', null, true],
    ['torso', null, 'torso-sites', null, true]];
  for (const name of names) {
    for (const [view, morphs, label, pose, markers] of shots) {
      await tab.evaluate(([u, v, m, p, k]) => window.shoot(u, v, m, p, k),
        [`/public/avatars/${name}.glb`, view, morphs ?? null, pose ?? null, markers ?? false]);
      const file = path.join(outDir, `${name}-${label ?? view}.png`);
      await tab.locator('canvas').screenshot({ path: file });
      console.log(file);
    }
  }
} finally {
  await browser.close();
  server.close();
}
