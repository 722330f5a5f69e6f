/**
 * Mixamo rig bone names → H-Anim 1.1 joints (and end bones → H-Anim sites), for binding a glTF
 * exported from a Mixamo-rigged character.
 *
 * Sources: the bone names of the Adobe Mixamo auto-rigger skeleton as they appear in its FBX exports
 * (prefix `mixamorig:`, sometimes `mixamorig1:` …; three.js's GLTFLoader strips the `:` so the node
 * is `mixamorigHips`) — e.g. three.js's examples/models/gltf/Xbot.glb and Soldier.glb use them;
 * H-Anim 1.1 joint names from ./hanim-joints.ts. Mixamo exports usually sit under an `Armature` node
 * with scale 0.01 (bones in centimetres); the binding works in world space, so that does not matter.
 * The pairing is ours, by anatomy (see ./retarget-vrm.ts for the same choices):
 * Hips → HumanoidRoot, Spine → vl5, Spine1 → vt10, Spine2 → vt6, Neck → vc7, Head → skullbase,
 * LeftShoulder (clavicle) → l_sternoclavicular, LeftArm → l_shoulder, LeftForeArm → l_elbow,
 * LeftHand → l_wrist, LeftHandThumb1–3 → l_thumb1–3, LeftHandIndex1–3 → l_index1–3 (no metacarpal
 * bones), the `…4` end bones → the fingertip sites, LeftToeBase → l_metatarsal.
 * Units: none (names only).
 */
import type { HAnimJointName, HAnimSiteName } from './hanim-joints.ts';

/** Mixamo bone name without its `mixamorig:` prefix → H-Anim 1.1 joint. */
export const MIXAMO_TO_HANIM = {
  Hips: 'HumanoidRoot',
  Spine: 'vl5',
  Spine1: 'vt10',
  Spine2: 'vt6',
  Neck: 'vc7',
  Head: 'skullbase',
  LeftEye: 'l_eyeball_joint',
  RightEye: 'r_eyeball_joint',
  LeftUpLeg: 'l_hip',
  LeftLeg: 'l_knee',
  LeftFoot: 'l_ankle',
  LeftToeBase: 'l_metatarsal',
  RightUpLeg: 'r_hip',
  RightLeg: 'r_knee',
  RightFoot: 'r_ankle',
  RightToeBase: 'r_metatarsal',
  LeftShoulder: 'l_sternoclavicular',
  LeftArm: 'l_shoulder',
  LeftForeArm: 'l_elbow',
  LeftHand: 'l_wrist',
  RightShoulder: 'r_sternoclavicular',
  RightArm: 'r_shoulder',
  RightForeArm: 'r_elbow',
  RightHand: 'r_wrist',
  LeftHandThumb1: 'l_thumb1',
  LeftHandThumb2: 'l_thumb2',
  LeftHandThumb3: 'l_thumb3',
  LeftHandIndex1: 'l_index1',
  LeftHandIndex2: 'l_index2',
  LeftHandIndex3: 'l_index3',
  LeftHandMiddle1: 'l_middle1',
  LeftHandMiddle2: 'l_middle2',
  LeftHandMiddle3: 'l_middle3',
  LeftHandRing1: 'l_ring1',
  LeftHandRing2: 'l_ring2',
  LeftHandRing3: 'l_ring3',
  LeftHandPinky1: 'l_pinky1',
  LeftHandPinky2: 'l_pinky2',
  LeftHandPinky3: 'l_pinky3',
  RightHandThumb1: 'r_thumb1',
  RightHandThumb2: 'r_thumb2',
  RightHandThumb3: 'r_thumb3',
  RightHandIndex1: 'r_index1',
  RightHandIndex2: 'r_index2',
  RightHandIndex3: 'r_index3',
  RightHandMiddle1: 'r_middle1',
  RightHandMiddle2: 'r_middle2',
  RightHandMiddle3: 'r_middle3',
  RightHandRing1: 'r_ring1',
  RightHandRing2: 'r_ring2',
  RightHandRing3: 'r_ring3',
  RightHandPinky1: 'r_pinky1',
  RightHandPinky2: 'r_pinky2',
  RightHandPinky3: 'r_pinky3',
} as const satisfies Record<string, HAnimJointName>;

/** Mixamo end bones → H-Anim sites. */
export const MIXAMO_SITES = {
  LeftHandThumb4: 'l_thumb_distal_tip',
  LeftHandIndex4: 'l_index_distal_tip',
  LeftHandMiddle4: 'l_middle_distal_tip',
  LeftHandRing4: 'l_ring_distal_tip',
  LeftHandPinky4: 'l_pinky_distal_tip',
  RightHandThumb4: 'r_thumb_distal_tip',
  RightHandIndex4: 'r_index_distal_tip',
  RightHandMiddle4: 'r_middle_distal_tip',
  RightHandRing4: 'r_ring_distal_tip',
  RightHandPinky4: 'r_pinky_distal_tip',
} as const satisfies Record<string, HAnimSiteName>;
