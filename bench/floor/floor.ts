// What the first avatar draw cannot go under on a machine (bench/site.ts --floor), cold like the app:
//   ?kind=webgl     a WebGL2 context with three.js's attributes (the app's: antialias, kept drawing
//                   buffer) drawing one flat triangle — no three.js;
//   ?kind=triangle  three.js with the app's renderer settings (src/player/stage.ts createStage) and
//                   lights (lightForSigning) drawing one MeshStandardMaterial triangle;
//   ?kind=skinned   the same drawing one skinned mesh: a 64 × 64-segment cylinder (4,290 vertices, about
//                   ada's body) on a 70-bone chain (ada has 70 joints), 2 weights a vertex.
// Each marks 'avatar-first-draw' right after its first draw call returns, as the app does.
import { Bone, BufferGeometry, Color, CylinderGeometry, Float32BufferAttribute, Mesh, MeshStandardMaterial, PerspectiveCamera, Scene, Skeleton, SkinnedMesh, SRGBColorSpace, Uint16BufferAttribute, WebGLRenderer } from 'three';
import { lightForSigning } from '../../src/player/stage.ts';

const kind = new URLSearchParams(location.search).get('kind') ?? 'triangle';
const canvas = document.getElementById('view') as HTMLCanvasElement;
/** The stage's background (src/player/stage.ts BACKGROUND). */
const BACKGROUND = 0xdfe4ea;

if (kind === 'webgl') {
  // three.js asks for these attributes (alpha true; the renderer's own alpha is its background).
  const gl = canvas.getContext('webgl2', { alpha: true, depth: true, stencil: false, antialias: true, premultipliedAlpha: true, preserveDrawingBuffer: true })!;
  canvas.width = canvas.clientWidth;
  canvas.height = canvas.clientHeight;
  const shader = (type: number, source: string) => {
    const s = gl.createShader(type)!;
    gl.shaderSource(s, source);
    gl.compileShader(s);
    return s;
  };
  const program = gl.createProgram()!;
  gl.attachShader(program, shader(gl.VERTEX_SHADER, '#version 300 es\nin vec2 p;\nvoid main() { gl_Position = vec4(p, 0.0, 1.0); }'));
  gl.attachShader(program, shader(gl.FRAGMENT_SHADER, '#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = vec4(0.75, 0.5, 0.38, 1.0); }'));
  gl.linkProgram(program);
  gl.useProgram(program);
  gl.bindBuffer(gl.ARRAY_BUFFER, gl.createBuffer());
  gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-0.5, -0.5, 0.5, -0.5, 0, 0.5]), gl.STATIC_DRAW);
  gl.enableVertexAttribArray(0);
  gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
  gl.viewport(0, 0, canvas.width, canvas.height);
  const bg = new Color(BACKGROUND);
  gl.clearColor(bg.r, bg.g, bg.b, 1);
  gl.clear(gl.COLOR_BUFFER_BIT);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  performance.mark('avatar-first-draw');
} else {
  // The stage's renderer settings (src/player/stage.ts createStage).
  const renderer = new WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.outputColorSpace = SRGBColorSpace;
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.setSize(canvas.clientWidth, canvas.clientHeight, false);
  const scene = new Scene();
  scene.background = new Color(BACKGROUND);
  lightForSigning(scene);
  const camera = new PerspectiveCamera(30, canvas.clientWidth / canvas.clientHeight, 0.01, 30);
  camera.position.set(0, 0.9, 4);
  camera.lookAt(0, 0.9, 0);
  const material = new MeshStandardMaterial({ color: 0xc08060, roughness: 0.6, metalness: 0 });
  if (kind === 'skinned') {
    const height = 1.6; // m
    const joints = 70;
    const geometry = new CylinderGeometry(0.25, 0.25, height, 64, 64).translate(0, height / 2, 0);
    const count = geometry.getAttribute('position').count;
    const index = new Uint16Array(count * 4);
    const weight = new Float32Array(count * 4);
    for (let i = 0; i < count; i++) {
      const j = Math.max(0, Math.min(joints - 2, Math.floor((geometry.getAttribute('position').getY(i) / height) * (joints - 1))));
      index.set([j, j + 1, 0, 0], i * 4);
      weight.set([0.6, 0.4, 0, 0], i * 4);
    }
    geometry.setAttribute('skinIndex', new Uint16BufferAttribute(index, 4));
    geometry.setAttribute('skinWeight', new Float32BufferAttribute(weight, 4));
    const bones = Array.from({ length: joints }, () => new Bone());
    bones.forEach((bone, i) => i > 0 && ((bone.position.y = height / (joints - 1)), bones[i - 1]!.add(bone)));
    const mesh = new SkinnedMesh(geometry, material);
    mesh.add(bones[0]!);
    mesh.bind(new Skeleton(bones));
    mesh.frustumCulled = false; // as the stage does with the avatar
    scene.add(mesh);
  } else {
    const geometry = new BufferGeometry().setAttribute('position', new Float32BufferAttribute([-0.5, 0.4, 0, 0.5, 0.4, 0, 0, 1.4, 0], 3));
    geometry.computeVertexNormals();
    scene.add(new Mesh(geometry, material));
  }
  // As the app: compile first, then draw.
  renderer.compile(scene, camera);
  renderer.render(scene, camera);
  performance.mark('avatar-first-draw');
}
