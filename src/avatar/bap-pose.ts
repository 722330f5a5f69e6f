// The per-frame BAP half of the binding: a frame's BAP row turned into each bound node's rotation
// in the humanoid frame (BoundNode.w), steps 1–3 and 5 of src/avatar/binding.ts — the BAP rotations
// per joint, joints the avatar lacks folded into neighbours, twist spread over helper bones, and the
// HumanoidRoot translation. Set up once per avatar; the per-frame calls allocate nothing (scratch
// objects below).
import { Matrix3, Matrix4, Quaternion, Vector3 } from 'three';
import { BAPS, BAP_COMPOSITION, BAP_UNITS } from '../../tables/bap.ts';
import type { HAnimJointName } from '../../tables/hanim-joints.ts';
import type { JointBaps } from '../kinematics/bap-rotation.ts';
import { drivesRow, jointDrivers } from '../kinematics/joint-drivers.ts';
import { chainDepth } from '../kinematics/skeleton.ts';
import { BAP_COUNT, type FbaClip } from '../mpeg4/clip.ts';
import type { BoundNodes } from './bound-nodes.ts';
import type { AvatarProfile } from './profile.ts';

interface JointDriver {
  target: number;
  own: JointBaps | null;
  /** Missing descendants folded in after the joint's own rotation, in chain order. */
  after: JointBaps[];
  /** Missing ancestors folded in before it. */
  before: JointBaps[];
}

interface TwistChain {
  j: number;
  h: number;
  c: number;
  aJC: Vector3;
  aHC: Vector3;
  /** Fraction of J's twist that stays at J. */
  keep: number;
  /** Fraction of the (J + C) twist the helper takes. */
  helper: number;
  childTwist: boolean;
}

const STEP = BAP_UNITS.angle.step;
const AXIS_VECTORS = { x: new Vector3(1, 0, 0), y: new Vector3(0, 1, 0), z: new Vector3(0, 0, 1) } as const;
const ORDER = BAP_COMPOSITION.order;
const TRANSLATIONS = BAPS.filter((b) => b.unit === 'mm').map((b) => ({ column: b.id - 1, axis: AXIS_VECTORS[b.axis], sign: b.sign as number }));

// Scratch objects: one frame allocates nothing.
const ROW = new Int32Array(BAP_COUNT);
const qA = new Quaternion();
const qB = new Quaternion();
const qC = new Quaternion();
const vA = new Vector3();

/** Writes the rotation of one joint's BAPs (row as in jointRotation, offset 0) into out. */
export function jointRotationInto(row: ArrayLike<number>, baps: JointBaps, out: Quaternion): Quaternion {
  out.identity();
  for (const axis of ORDER) {
    const column = baps.column[axis];
    if (column < 0) continue;
    const value = row[column] ?? 0;
    if (value === 0) continue;
    qA.setFromAxisAngle(AXIS_VECTORS[axis], baps.sign[axis] * value * STEP);
    out.premultiply(qA);
  }
  return out;
}

/** Twist angle of q about unit axis a (swing–twist, q = swing · twist), in (−π, π]. */
export function twistAngle(q: Quaternion, a: Vector3): number {
  let d = q.x * a.x + q.y * a.y + q.z * a.z;
  let w = q.w;
  if (w < 0) {
    d = -d;
    w = -w;
  }
  return 2 * Math.atan2(d, w);
}

export interface BapPose {
  /** H-Anim joints with BAPs the scene lacks, folded into a present neighbour. */
  readonly folded: HAnimJointName[];
  /** H-Anim joints with BAPs the scene lacks and no neighbour takes. */
  readonly dropped: HAnimJointName[];
  /** Index in nodes of HumanoidRoot, when bound. */
  readonly rootIndex: number | undefined;
  /** The frame's BAPs, unmasked ones read as 0 (a shared scratch row, valid until the next call). */
  row(clip: FbaClip, frame: number): Int32Array;
  /** Steps 1–2: each driven node's w from the row (w starts at identity, set by the caller). */
  rotate(row: Int32Array): void;
  /** Step 3: spreads twist over the helper bones (after every rotation, the FAP ones included). */
  shareTwists(): void;
  /** Step 5: the root's position from BAPs 181–183 (mm); true when it changed. */
  translateRoot(clip: FbaClip, row: Int32Array): boolean;
}

/** rootInv: the inverse of the scene root's world matrix (the humanoid frame). */
export function bindBaps(bound: BoundNodes, profile: AvatarProfile, rootInv: Matrix4): BapPose {
  const { nodes, nodeIndex, byHanim } = bound;
  // 1–2. Which BAP sets drive which bound node (src/kinematics/joint-drivers.ts).
  const shared = jointDrivers(new Set(byHanim.keys()));
  const driverList: JointDriver[] = shared.drivers.map((d) => ({ target: byHanim.get(d.joint)!, own: d.own, after: d.after, before: d.before }));

  // 3. Twist chains, parents first.
  const centerOf = new Map(profile.joints.map((j) => [j.name, new Vector3(...j.center)]));
  const chains: TwistChain[] = [];
  for (const t of profile.twist ?? []) {
    const j = nodeIndex.get(t.parent);
    const h = nodeIndex.get(t.joint);
    const c = nodeIndex.get(t.child);
    const pj = centerOf.get(t.parent);
    const ph = centerOf.get(t.joint);
    const pc = centerOf.get(t.child);
    if (j === undefined || h === undefined || c === undefined || !pj || !ph || !pc) continue;
    const child11 = profile.joints.find((x) => x.name === t.child)?.hanim11 ?? t.child;
    const childTwist = (t.bap ?? []).some((b) => b.startsWith(`${child11}_`));
    chains.push({
      j,
      h,
      c,
      aJC: pc.clone().sub(pj).normalize(),
      aHC: pc.clone().sub(ph).normalize(),
      keep: childTwist ? 0 : t.share,
      helper: childTwist ? t.share : 1 - t.share,
      childTwist,
    });
  }
  const parentJoint = new Map(profile.joints.map((j) => [j.name, j.parent]));
  const jointDepth = (name: string) => chainDepth(name, (n) => parentJoint.get(n));
  const nameOfIndex = new Map([...nodeIndex].map(([k, v]) => [v, k]));
  chains.sort((a, b) => jointDepth(nameOfIndex.get(a.j)!) - jointDepth(nameOfIndex.get(b.j)!));

  // 5. Root translation, in the root's parent frame.
  const rootIndex = byHanim.get('HumanoidRoot');
  const rootParentInv = new Matrix3();
  if (rootIndex !== undefined) {
    const parent = nodes[rootIndex]!.node.parent;
    if (parent) rootParentInv.setFromMatrix4(new Matrix4().multiplyMatrices(rootInv, parent.matrixWorld)).invert();
  }

  /**
   * Spreads twist over a helper bone H between joints J and C, keeping J·H·C = W_J·W_C and C's
   * position: θJ = twist of W_J about J→C, θC = twist of W_C about H→C (forearm only);
   * W_J ← W_J·R(aJC, −(1−keep)θJ); W_H = R(aHC, φ) with φ = helper·(θJ + θC);
   * W_C ← R(aHC, −φ)·R(aJC, (1−keep)θJ)·W_C. R(aJC, …) fixes C − J and R(aHC, …) fixes C − H, so C
   * stays put, and the products telescope, so the hand's orientation is exactly the unshared one.
   */
  function shareTwist(ch: TwistChain): void {
    const wJ = nodes[ch.j]!.w;
    const wH = nodes[ch.h]!.w;
    const wC = nodes[ch.c]!.w;
    const thetaJ = twistAngle(wJ, ch.aJC);
    const thetaC = ch.childTwist ? twistAngle(wC, ch.aHC) : 0;
    const moved = (1 - ch.keep) * thetaJ;
    const phi = ch.helper * (thetaJ + thetaC);
    if (moved === 0 && phi === 0) return;
    wJ.multiply(qB.setFromAxisAngle(ch.aJC, -moved));
    wH.setFromAxisAngle(ch.aHC, phi);
    qC.setFromAxisAngle(ch.aJC, moved);
    wC.premultiply(qC).premultiply(qB.setFromAxisAngle(ch.aHC, -phi));
  }

  return {
    folded: shared.folded,
    dropped: shared.dropped,
    rootIndex,
    row(clip, frame) {
      const base = frame * BAP_COUNT;
      for (let i = 0; i < BAP_COUNT; i++) ROW[i] = clip.bapMask[i] ? (clip.bap[base + i] ?? 0) : 0;
      return ROW;
    },
    rotate(row) {
      for (const d of driverList) {
        const w = nodes[d.target]!.w;
        if (d.own && drivesRow(row, d.own)) jointRotationInto(row, d.own, w);
        for (const m of d.after) if (drivesRow(row, m)) w.multiply(jointRotationInto(row, m, qB));
        for (const m of d.before) if (drivesRow(row, m)) w.premultiply(jointRotationInto(row, m, qB));
      }
    },
    shareTwists() {
      for (const ch of chains) shareTwist(ch);
    },
    translateRoot(clip, row) {
      if (rootIndex === undefined) return false;
      const root = nodes[rootIndex]!;
      vA.set(0, 0, 0);
      for (const t of TRANSLATIONS) {
        if (!clip.bapMask[t.column]) continue;
        const v = row[t.column]!;
        if (v !== 0) vA.addScaledVector(t.axis, t.sign * v * BAP_UNITS.mm.step);
      }
      vA.applyMatrix3(rootParentInv).add(root.restPosition);
      if (root.node.position.equals(vA)) return false;
      root.node.position.copy(vA);
      return true;
    },
  };
}
