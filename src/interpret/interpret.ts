// Sign → SignPlan: the linguistic reading of one sign box, before any timing or joint.
import { CONTACTS, DYNAMICS, MOVEMENTS, MOVEMENT_SHAPES, type DynamicsMeaning } from '../../tables/movements.ts';
import type { HAnimSiteName } from '../../tables/hanim-joints.ts';
import { classify } from '../notation/iswa.ts';
import type { Sign, SignSymbol } from '../notation/types.ts';
import { add, cross, scale, unit, type Vec3 } from '../kinematics/vec.ts';
import { isHandshapeBase, type HandSide } from './handshape.ts';
import { handOrientation, pageAngle, pageDirection } from './orientation.ts';
import type { ContactPlan, HandPlan, MovementPlan, SignPlan } from './plan.ts';
import { glyphCentre, glyphSize, handPlace, OFF_SKIN, pagePlace, trunkPlaceNear, type BodyLandmarks } from './space.ts';
import { HEAD_RADIUS, LIMB_RANGE, PLACE_SYMBOLS } from '../../tables/body-places.ts';

/** Pauses of the punctuation symbols S387–S38B, seconds. */
const PAUSES: Record<number, number> = { 0x387: 0.5, 0x388: 0.8, 0x389: 0.3, 0x38a: 0.3, 0x38b: 0.3 };

/** A contact star within this many FSW units of another glyph's box is drawn on it. */
const ON_GLYPH = 5;

/** Distance from a page point to a symbol's glyph box (0 inside), FSW units. */
function boxDistance(p: { x: number; y: number }, s: SignSymbol): number {
  const [w, h] = glyphSize(s);
  const dx = Math.max(s.x - p.x, 0, p.x - (s.x + w));
  const dy = Math.max(s.y - p.y, 0, p.y - (s.y + h));
  return Math.hypot(dx, dy);
}

/** Gap between two glyph boxes (0 when they overlap), FSW units. */
function boxGap(a: SignSymbol, b: SignSymbol): number {
  const [aw, ah] = glyphSize(a);
  const [bw, bh] = glyphSize(b);
  return Math.hypot(Math.max(0, a.x - (b.x + bw), b.x - (a.x + aw)), Math.max(0, a.y - (b.y + bh), b.y - (a.y + ah)));
}

/** Hand glyphs closer than this (FSW units, about half a hand glyph) are drawn together. */
const HANDS_TOGETHER = 14;

/** What the page says about places: the head circle, the places face symbols name, limbs drawn. */
interface PageFrame {
  head?: { x: number; y: number };
  radius: number;
  named: Set<string>;
  /** Place symbols that name places, with the places they name. */
  namers: { symbol: SignSymbol; places: readonly string[] }[];
  limbs: SignSymbol[];
  /** Hands that have a contact star nearest them. */
  starred: Set<HandSide>;
}

/**
 * Reads one sign. Example: interpretSign({ lane: 'M', max: [518, 529], symbols: [S14c20 at 481,471,
 * S27106 at 503,489] }, body) → a right flat hand, palm forward, moving with one straight arrow.
 */
export function interpretSign(sign: Sign, body: BodyLandmarks): SignPlan {
  const plan: SignPlan = { hands: {}, movements: [], contacts: [], duration: 2, alternation: 'together', easing: 'smooth', notAnimated: [], places: [], face: [], body: [] };
  const handSymbols: SignSymbol[] = [];
  // The head circle (or the head rim) places the hands; failing those, a face drawn with its outline.
  const headSymbol = sign.symbols.find((s) => s.base === 0x2ff || s.base === 0x300) ?? sign.symbols.find((s) => classify(s.base)?.category === 'head');
  const head = headSymbol ? glyphCentre(headSymbol) : undefined;
  const frame: PageFrame = { head, radius: headSymbol?.base === 0x2ff || headSymbol?.base === 0x300 ? glyphSize(headSymbol)[0] / 2 : HEAD_RADIUS, named: new Set(), namers: [], limbs: [], starred: new Set() };

  for (const s of sign.symbols) {
    const c = classify(s.base);
    if (!c) {
      plan.notAnimated.push({ key: s.key, reason: 'not an ISWA symbol' });
      continue;
    }
    const place = PLACE_SYMBOLS.get(s.base);
    if (place) {
      // The face interpreter still sees the head circle (it sides one-sided face parts by it).
      if (place.places.length === 0) plan.places.push({ key: s.key, as: place.what });
      else frame.namers.push({ symbol: s, places: place.places });
      for (const p of place.places) frame.named.add(p);
    }
    if (s.base >= LIMB_RANGE.first && s.base <= LIMB_RANGE.last) {
      frame.limbs.push(s);
      continue;
    }
    if (isHandshapeBase(s.base)) handSymbols.push(s);
    else if (c.category === 'head') plan.face.push(s);
    else if (c.category === 'body') plan.body.push(s);
    else if (c.category === 'punctuation') plan.pause = PAUSES[s.base] ?? 0.3;
    else if (c.category === 'location') plan.notAnimated.push({ key: s.key, reason: 'location symbols index a sign in dictionaries; the hand symbols already place the hands' });
  }

  // Which hand: x relative to the head (or the hands' middle) first, the mirror flag second.
  const refX = head?.x ?? (handSymbols.length > 1 ? handSymbols.reduce((a, s) => a + glyphCentre(s).x, 0) / handSymbols.length : 500);
  const sideOf = (s: SignSymbol): HandSide => {
    const x = glyphCentre(s).x;
    const mirrored = s.rotation >= 8;
    if (handSymbols.length === 1) return mirrored && x < refX ? 'l' : 'r';
    if (x > refX + 3) return 'r';
    if (x < refX - 3) return 'l';
    return mirrored ? 'l' : 'r';
  };
  // Reading order (top to bottom) gives the start shape first and a changed shape after it.
  const reading = [...handSymbols].sort((a, b) => a.y - b.y);
  const firsts = new Map<HandSide, SignSymbol>();
  for (const s of reading) if (!firsts.has(sideOf(s))) firsts.set(sideOf(s), s);
  for (const s of sign.symbols) {
    if (!CONTACTS.has(s.base)) continue;
    const star = glyphCentre(s);
    const near = (['r', 'l'] as const).filter((h) => firsts.has(h)).sort((a, b) => boxDistance(star, firsts.get(a)!) - boxDistance(star, firsts.get(b)!))[0];
    if (near) frame.starred.add(near);
  }
  for (const s of reading) {
    const side = sideOf(s);
    const { finger, palm } = handOrientation(s.fill, s.rotation, s.base);
    // A hand a star is by touches where the star says, with the part it names: its glyph is read at
    // its centre; a hand held off the skin also by the edge that faces the face (handPlace).
    const hand: HandPlan = { side, symbol: s, base: s.base, finger, palm, at: handPlace(body, s, head, frame.radius, frame.named, !frame.starred.has(side)), then: [] };
    const first = plan.hands[side];
    if (!first) plan.hands[side] = hand;
    else first.then.push(hand);
  }
  const dynamics: [SignSymbol, DynamicsMeaning, number | undefined][] = [];
  for (const s of sign.symbols) {
    const movement = MOVEMENTS.get(s.base);
    if (movement) {
      if (movement.k === 0) {
        plan.notAnimated.push({ key: s.key, reason: 'an arrowhead qualifies the arrow it is drawn on; that arrow gives the movement' });
        continue;
      }
      plan.movements.push(movementPlan(s, movement, plan));
      continue;
    }
    const contact = CONTACTS.get(s.base);
    if (contact) {
      const c = contactPlan(s, contact, plan, body, frame);
      if (c) plan.contacts.push(c);
      else plan.notAnimated.push({ key: s.key, reason: 'contact without a hand symbol' });
      continue;
    }
    const dynamic = DYNAMICS.get(s.base);
    if (dynamic) dynamics.push([s, dynamic.meaning, dynamic.duration]);
  }
  readPlaces(plan, body, frame);
  const moving = plan.movements.length > 0 || Boolean(plan.hands.r?.then.length || plan.hands.l?.then.length);
  for (const [s, meaning, duration] of dynamics) {
    if (!moving) {
      plan.notAnimated.push({ key: s.key, reason: 'a dynamics or timing mark with no movement to time' });
      continue;
    }
    if (duration) plan.duration = duration;
    // Every meaning is handled here (a new one fails to compile at `never`).
    switch (meaning) {
      case 'fast':
      case 'slow':
        break; // the duration above
      case 'tense':
      case 'relaxed':
      case 'gradual':
        plan.easing = meaning;
        break;
      case 'simultaneous-alternating':
        plan.alternation = 'alternating';
        break;
      case 'every-other-time':
        plan.alternation = 'uneven';
        break;
      case 'simultaneous':
        if (plan.movements.every((m) => m.hands.length < 2) && plan.movements.length < 2) {
          plan.notAnimated.push({ key: s.key, reason: 'simultaneous: only one hand moves, so there is nothing to synchronise' });
        }
        break;
      default:
        meaning satisfies never;
    }
  }
  if (plan.movements.some((m) => m.row.alternating) && plan.alternation === 'together') plan.alternation = 'alternating';
  return plan;
}

function movementPlan(s: SignSymbol, row: NonNullable<ReturnType<typeof MOVEMENTS.get>>, plan: SignPlan): MovementPlan {
  const { angle, mirrored } = pageAngle(s.rotation);
  let direction: Vec3;
  let normal: Vec3; // toward the signer's eye, perpendicular to the plane
  if (row.plane === 'floor') {
    direction = pageDirection(angle, 'floor');
    normal = [0, 1, 0];
  } else {
    direction = pageDirection(angle, 'wall');
    normal = [0, 0, -1];
    if (row.plane === 'diagonal-away' || row.plane === 'diagonal-towards') {
      direction = unit([direction[0], direction[1], row.plane === 'diagonal-away' ? 1 : -1]);
    }
  }
  // Which hand: arrow fill 0 right, 1 left, 2 both as a unit (fills 3–5 repeat 0–2 for the glyph
  // variants that have them); finger movements act on every hand present.
  const present = (['r', 'l'] as const).filter((h) => plan.hands[h]);
  const byFill: HandSide[] = [(['r'] as HandSide[]), (['l'] as HandSide[]), (['r', 'l'] as HandSide[])][s.fill % 3]!;
  let hands = MOVEMENT_SHAPES[row.shape].fingers ? present : byFill.filter((h) => plan.hands[h]);
  if (hands.length === 0) hands = present.length ? [present[0]!] : ['r'];
  return { symbol: s, row, hands, direction, side: unit(cross(normal, direction)), turn: mirrored ? -1 : 1 };
}

/**
 * What a contact star touches, and with which hand (docs/signwriting-conventions.md, "Contacts").
 * The touching hand is the one whose glyph is nearest the star. With two hands, a star drawn
 * between them or on the other hand's glyph (or a "between" contact) is hand to hand; a star on a
 * limb drawn is on the other arm; any other star is on the body: read against the head circle when
 * one is drawn, else on the trunk where the hand is written.
 */
function contactPlan(s: SignSymbol, row: NonNullable<ReturnType<typeof CONTACTS.get>>, plan: SignPlan, body: BodyLandmarks, frame: PageFrame): ContactPlan | undefined {
  const hands = (['r', 'l'] as const).filter((h) => plan.hands[h]);
  if (hands.length === 0) return undefined;
  const star = glyphCentre(s);
  const toStar = (h: HandSide) => boxDistance(star, plan.hands[h]!.symbol);
  const fromHand = (h: HandSide) => {
    const c = glyphCentre(plan.hands[h]!.symbol);
    return { x: star.x - c.x, y: star.y - c.y };
  };
  const nearest = hands.reduce((best, h) => (toStar(h) < toStar(best) ? h : best), hands[0]!);
  if (hands.length === 2) {
    const other: HandSide = nearest === 'r' ? 'l' : 'r';
    const a = glyphCentre(plan.hands[nearest]!.symbol);
    const b = glyphCentre(plan.hands[other]!.symbol);
    const ab = { x: b.x - a.x, y: b.y - a.y };
    const len2 = Math.max(1, ab.x * ab.x + ab.y * ab.y);
    const t = ((star.x - a.x) * ab.x + (star.y - a.y) * ab.y) / len2;
    const across = Math.abs((star.x - a.x) * ab.y - (star.y - a.y) * ab.x) / Math.sqrt(len2);
    // Two hands drawn apart with a star by one of them touch the body; drawn together (glyphs
    // within half a hand's width) they touch each other — with a head drawn, when the star is
    // between them (else it marks a place on the head or body).
    const gap = boxGap(plan.hands[nearest]!.symbol, plan.hands[other]!.symbol);
    // A star by each hand, on its far side from the other (ASL LOVE: fists crossed on the chest):
    // each hand touches the body.
    const eachOwn = !frame.head && frame.starred.has(other) && t < 0;
    const between = row.between || toStar(other) <= ON_GLYPH || (gap < HANDS_TOGETHER && !eachOwn && (!frame.head || (t > 0.2 && t < 1.1 && across < 18)));
    const limb = frame.limbs.find((l) => boxDistance(star, l) <= ON_GLYPH);
    if (limb && !between) {
      plan.places.push({ key: limb.key, as: `the ${other === 'r' ? 'right' : 'left'} arm, touched by the ${nearest === 'r' ? 'right' : 'left'} hand` });
      return { symbol: s, row, hand: nearest, from: fromHand(nearest), target: { kind: 'hand', side: other, arm: true } };
    }
    // Hand to hand: the right hand moves to the left unless only the left is near the star.
    if (between) {
      const mover: HandSide = row.between ? 'r' : nearest;
      return { symbol: s, row, hand: mover, from: fromHand(mover), target: { kind: 'hand', side: mover === 'r' ? 'l' : 'r' } };
    }
  }
  if (!frame.head) return { symbol: s, row, hand: nearest, from: fromHand(nearest), target: { kind: 'place', place: trunkPlaceNear(body, plan.hands[nearest]!.at) } };
  const namer = frame.namers.find((n) => boxDistance(star, n.symbol) <= frame.radius);
  const place = pagePlace(star, frame.head, frame.radius, namer ? new Set(namer.places) : frame.named);
  if (namer) plan.places.push({ key: namer.symbol.key, as: `the place touched: ${place.name}` });
  return { symbol: s, row, hand: nearest, from: fromHand(nearest), target: { kind: 'place', place: place.name } };
}

/**
 * After the contacts: a touch drawn on both hands (a star by each, each hand touching the other) is
 * one touch, made by the right hand; place symbols no contact used place the nearest hand at their
 * place (a NOSE or FOREHEAD CONTACT symbol with no star is itself the touch); limbs not touched are
 * the arms of the hands drawn.
 */
function readPlaces(plan: SignPlan, body: BodyLandmarks, frame: PageFrame): void {
  const rToL = plan.contacts.find((c) => c.hand === 'r' && c.target.kind === 'hand' && !c.target.arm);
  const lToR = plan.contacts.find((c) => c.hand === 'l' && c.target.kind === 'hand' && !c.target.arm);
  if (rToL && lToR) {
    plan.contacts.splice(plan.contacts.indexOf(lToR), 1);
    plan.places.push({ key: lToR.symbol.key, as: 'the same touch of the two hands, drawn by the other hand' });
  }
  const used = new Set(plan.places.map((p) => p.key));
  for (const n of frame.namers) {
    if (used.has(n.symbol.key)) continue;
    const hands = (['r', 'l'] as const).filter((h) => plan.hands[h]);
    if (hands.length === 0) continue;
    const c = glyphCentre(n.symbol);
    const hand = hands.reduce((best, h) => (boxDistance(c, plan.hands[h]!.symbol) < boxDistance(c, plan.hands[best]!.symbol) ? h : best), hands[0]!);
    const name = n.places.length > 1 ? n.places.find((p) => p.startsWith(`${hand}_`)) ?? n.places[0]! : n.places[0]!;
    const row = CONTACTS.get(0x205)!;
    if (/CONTACT/.test(PLACE_SYMBOLS.get(n.symbol.base)!.what) && !plan.contacts.some((k) => k.hand === hand)) {
      plan.contacts.push({ symbol: n.symbol, row, hand, target: { kind: 'place', place: name } });
      plan.places.push({ key: n.symbol.key, as: `a touch of ${name}` });
      continue;
    }
    const place = body.places.get(name);
    if (place && !plan.contacts.some((k) => k.hand === hand)) plan.hands[hand]!.at = add(place.at, scale(place.normal, OFF_SKIN));
    plan.places.push({ key: n.symbol.key, as: `the place of the ${hand === 'r' ? 'right' : 'left'} hand: ${name}` });
  }
  const anyHand = Boolean(plan.hands.r || plan.hands.l);
  for (const l of frame.limbs) {
    if (plan.places.some((p) => p.key === l.key)) continue;
    if (anyHand) plan.places.push({ key: l.key, as: 'an arm drawn: the arm of the hand at its end, placed by the hand symbol' });
    else plan.notAnimated.push({ key: l.key, reason: 'a limb drawn with no hand symbol: no arm to place (limb symbols alone are MovementWriting stick-figure segments)' });
  }
}
