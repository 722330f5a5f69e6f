// The binding's last step each frame: each bound node's humanoid-frame rotation (BoundNode.w)
// written as its local rotation (step 4 of src/avatar/binding.ts), and the world matrices brought
// up to date as scene.updateMatrixWorld(true) would leave them, redoing only the subtrees under the
// nodes that moved (in most frames the arms, hands and face, not the legs, hair and meshes).
// Set up once per avatar; a frame allocates nothing.
import { Matrix4, Quaternion, type Object3D } from 'three';
import type { BoundNode } from './bound-nodes.ts';

// Scratch: one frame allocates nothing.
const q = new Quaternion();

export interface NodeWriter {
  /** Per bound node: its local transform changed this frame (set by write(), or by the caller). */
  readonly moved: Uint8Array;
  /** Local rotations from BoundNode.w; a node whose rotation is unchanged is not written. */
  write(): void;
  /** World matrices of the moved subtrees (all of them when the avatar root moved). */
  update(): void;
  /** Every node back at its rest position and rotation, world matrices updated. */
  reset(): void;
}

export function nodeWriter(scene: Object3D, nodes: BoundNode[]): NodeWriter {
  // The bound nodes parents first, each with its nearest bound ancestor (−1: none).
  const depth = (o: Object3D) => {
    let d = 0;
    for (let p = o.parent; p; p = p.parent) d++;
    return d;
  };
  const topDown = nodes.map((_, i) => i).sort((a, b) => depth(nodes[a]!.node) - depth(nodes[b]!.node));
  const boundAt = new Map(nodes.map((b, i) => [b.node, i]));
  const boundParent = nodes.map((b) => {
    for (let p = b.node.parent; p && p !== scene; p = p.parent) {
      const i = boundAt.get(p);
      if (i !== undefined) return i;
    }
    return -1;
  });
  const moved = new Uint8Array(nodes.length);
  /** Per bound node: its world matrix is updated this frame. */
  const updated = new Uint8Array(nodes.length);
  /** The avatar root's world matrix at the last update: when it moves, everything is updated. */
  const rootWorld = new Matrix4();

  return {
    moved,
    write() {
      for (let i = 0; i < nodes.length; i++) {
        const b = nodes[i]!;
        // Each write to an Object3D's quaternion recomputes its Euler `rotation` (three's onChange):
        // the product is made in scratch, and a node whose rotation is unchanged (most of the body
        // in most frames) is not written at all.
        const r = b.identityRest ? b.w : q.copy(b.pre).multiply(b.w).multiply(b.restWorld);
        const to = b.node.quaternion;
        if (to.x !== r.x || to.y !== r.y || to.z !== r.z || to.w !== r.w) {
          to.copy(r);
          moved[i] = 1;
        }
      }
    },
    update() {
      scene.updateWorldMatrix(true, false);
      if (!scene.matrixWorld.equals(rootWorld)) {
        scene.updateMatrixWorld(true);
        rootWorld.copy(scene.matrixWorld);
      } else {
        for (const i of topDown) {
          const p = boundParent[i]!;
          updated[i] = p >= 0 ? updated[p]! : 0;
          if (moved[i] && !updated[i]) {
            nodes[i]!.node.updateMatrixWorld(true);
            updated[i] = 1;
          }
        }
      }
      moved.fill(0);
    },
    reset() {
      for (const b of nodes) {
        b.w.identity();
        b.node.position.copy(b.restPosition);
        b.node.quaternion.copy(b.restLocal);
      }
      scene.updateMatrixWorld(true);
      rootWorld.copy(scene.matrixWorld);
      moved.fill(0);
    },
  };
}
