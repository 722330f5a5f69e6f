// The body a sign is made with, set up once per skeleton: the arm chains, the joints the BAPs drive
// (all, each hand's fingers, each arm), the palm and other sites, the body's places as sites that
// move with their joints. synthesize() keeps one per skeleton.
import type { HAnimSiteName } from '../../tables/hanim-joints.ts';
import { JOINT_BAPS } from '../kinematics/bap-rotation.ts';
import { sub, unit, type Vec3 } from '../kinematics/vec.ts';
import { isBelow, type Skeleton, type SkeletonSite } from '../kinematics/skeleton.ts';
import type { HandSide } from '../interpret/plan.ts';
import type { BodyLandmarks } from '../interpret/space.ts';
import { armChain, type ArmChain } from './arm-ik.ts';

/** Everything about the body that stays the same from sign to sign. */
export interface Rig {
  skeleton: Skeleton;
  body: BodyLandmarks;
  chains: Record<HandSide, ArmChain>;
  /** Skeleton index of every joint that has BAPs, with its BAP columns. */
  driven: { index: number; baps: NonNullable<ReturnType<typeof JOINT_BAPS.get>> }[];
  /** The driven joints below each wrist (fingers and thumb). */
  fingers: Record<HandSide, Rig['driven']>;
  /** Shoulder, elbow and wrist of each arm, with their BAP columns. */
  arms: Record<HandSide, Rig['driven']>;
  /** Each side's arm and fingers (arms then fingers): the joints its hand poses. */
  hand: Record<HandSide, Rig['driven']>;
  /** By skeleton index, the side whose hand poses the joint (undefined for the rest of the body). */
  handOf: readonly (HandSide | undefined)[];
  /** Each palm site, and its offset from the wrist in the default pose. */
  palms: Record<HandSide, { site: SkeletonSite; offset: Vec3 }>;
  /** Sites by name. */
  sites: ReadonlyMap<HAnimSiteName, SkeletonSite>;
  /** The places of tables/body-places.ts as sites that move with their joints, with their normals. */
  places: ReadonlyMap<string, SkeletonSite & { normal: Vec3 }>;
  /** Each hand's thumb-side direction across the knuckles (little → index knuckle), default pose. */
  restRadial: Record<HandSide, Vec3>;
}

export function makeRig(skeleton: Skeleton, body: BodyLandmarks): Rig {
  const driven = skeleton.joints.flatMap((j, index) => {
    const baps = JOINT_BAPS.get(j.name);
    return baps ? [{ index, baps }] : [];
  });
  const chains = { r: armChain(skeleton, 'r'), l: armChain(skeleton, 'l') };
  const below = (wrist: number) => driven.filter((d) => isBelow(skeleton, d.index, wrist));
  const arm = (c: ArmChain) => driven.filter((d) => d.index === c.shoulder || d.index === c.elbow || d.index === c.wrist);
  const sites = new Map(skeleton.sites.map((s) => [s.name, s]));
  const palm = (side: HandSide) => {
    const site = sites.get(`${side}_palm`)!;
    return { site, offset: sub(site.position, skeleton.joints[chains[side].wrist]!.center) };
  };
  const centre = (name: string) => skeleton.joints[skeleton.joints.findIndex((j) => j.name === name)]!.center;
  const radial = (side: HandSide) => unit(sub(centre(`${side}_index1`), centre(`${side}_pinky1`)));
  const fingers = { r: below(chains.r.wrist), l: below(chains.l.wrist) };
  const arms = { r: arm(chains.r), l: arm(chains.l) };
  const hand = { r: [...arms.r, ...fingers.r], l: [...arms.l, ...fingers.l] };
  const handOf: (HandSide | undefined)[] = skeleton.joints.map(() => undefined);
  for (const side of ['r', 'l'] as const) for (const d of hand[side]) handOf[d.index] = side;
  return {
    skeleton,
    body,
    chains,
    driven,
    fingers,
    arms,
    hand,
    handOf,
    palms: { r: palm('r'), l: palm('l') },
    sites,
    places: new Map([...body.places].map(([name, p]) => [name, { name: name as SkeletonSite['name'], parent: p.parent, position: p.at, normal: p.normal }])),
    restRadial: { r: radial('r'), l: radial('l') },
  };
}
