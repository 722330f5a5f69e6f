/**
 * Golden check of synthesis (not a timed test): synthesizes a fixed sample of clips and records, per
 * clip, a hash of its output (BAP/FAP rows, frame count, spans, viseme/expression tracks, diagnostics)
 * and the numbers that say how well it signs: the miss of every contact at its touching frames
 * (metres, as the arm solver reports it) and each palm's place on every frame (from the BAP rows
 * through forward kinematics, metres).
 *
 * Clips: ~500 single signs sampled evenly across the SignPuddle ASL dictionary (../shared/data,
 * read in place), ~40 three-sign sentences, some of them again with linear interpolation, and
 * fingerspelled words (letters from ../shared/data/fingerspelling, role 'letter', held 10 frames).
 *
 *   npx tsx scripts/synthesis-golden.ts record /tmp/golden.json
 *   npx tsx scripts/synthesis-golden.ts compare /tmp/golden.json
 *
 * compare prints how many clips changed, by how much (largest palm move, contact misses before and
 * after), and exits 1 when a contact misses more than 0.5 mm worse than recorded on any clip or a
 * clip's frame count changed.
 */
import { createHash } from 'node:crypto';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseFsw, parseSpml, type Sign } from '../src/notation/index.ts';
import { synthesize, type SynthesisOptions } from '../src/keyframes/synthesize.ts';
import { makeRig } from '../src/keyframes/rig.ts';
import { signFrames } from '../src/keyframes/sign-frames.ts';
import { handRotation, solveArm } from '../src/keyframes/arm-ik.ts';
import { interpretSign } from '../src/interpret/interpret.ts';
import { placeLetter, type TurnMiss } from '../src/interpret/fingerspelling-place.ts';
import { landmarks } from '../src/interpret/space.ts';
import { DEFAULT_SKELETON } from '../src/kinematics/default-skeleton.ts';
import { forwardKinematics, sitePosition } from '../src/kinematics/skeleton.ts';
import { jointRotation } from '../src/kinematics/bap-rotation.ts';
import { IDENTITY, type Quat } from '../src/kinematics/quat.ts';
import { BAP_COUNT, type FbaClip } from '../src/mpeg4/clip.ts';

/** Contact misses may grow by at most this on any clip, metres. */
const WORSE_ALLOWED = 0.0005;

const data = resolve(import.meta.dirname, '../../shared/data');
const [mode, file] = process.argv.slice(2);
if ((mode !== 'record' && mode !== 'compare') || !file) {
  console.log('usage: synthesis-golden.ts record|compare <file.json>');
  process.exit(2);
}
if (!existsSync(resolve(data, 'sgn4.spml'))) {
  console.log(`no ${data}/sgn4.spml: nothing to check`);
  process.exit(0);
}

interface ClipCase {
  name: string;
  signs: Sign[];
  options: SynthesisOptions;
}

const dictionary = parseSpml(readFileSync(resolve(data, 'sgn4.spml'), 'utf8')).entries.flatMap((e) => (e.sign ? [{ id: e.id, sign: e.sign }] : []));
const cases: ClipCase[] = [];
const SINGLES = 500;
for (let k = 0; k < SINGLES; k++) {
  const e = dictionary[Math.floor((k * dictionary.length) / SINGLES)]!;
  cases.push({ name: `sign ${e.id}`, signs: [e.sign], options: {} });
}
const SENTENCES = 40;
for (let k = 0; k < SENTENCES; k++) {
  // Three signs from far apart in the dictionary (a stride that is not a multiple of the singles').
  const pick = [0, 1, 2].map((j) => dictionary[(k * 2711 + j * 4099 + 17) % dictionary.length]!);
  const name = `sentence ${pick.map((e) => e.id).join('+')}`;
  cases.push({ name, signs: pick.map((e) => e.sign), options: {} });
  if (k % 4 === 0) cases.push({ name: `${name} linear`, signs: pick.map((e) => e.sign), options: { interpolation: 'linear' } });
}
const WORDS: [string, string][] = [
  ['ase.json', 'hello'],
  ['ase.json', 'jazz'],
  ['ase.json', 'quick'],
  ['ase.json', 'xyz'],
  ['gss.json', 'alpha'],
  ['bfi.json', 'mary'],
  ['gsg.json', 'hund'],
  ['fsl.json', 'bonjour'],
];
for (const [alphabetFile, word] of WORDS) {
  const alphabet = JSON.parse(readFileSync(resolve(data, 'fingerspelling', alphabetFile), 'utf8')) as Record<string, string[]>;
  const signs = [...word].flatMap((c) => {
    const fsw = alphabet[c]?.[0];
    const sign = fsw ? parseFsw(fsw).signs[0] : undefined;
    return sign ? [sign] : [];
  });
  const roles = signs.map(() => 'letter' as const);
  cases.push({ name: `spelled ${alphabetFile} ${word}`, signs, options: { roles, holds: signs.map(() => 10) } });
  cases.push({ name: `spelled ${alphabetFile} ${word} linear`, signs, options: { roles, holds: signs.map(() => 10), interpolation: 'linear' } });
}

const skeleton = DEFAULT_SKELETON;
const rig = makeRig(skeleton, landmarks(skeleton));
const rest = forwardKinematics(skeleton, skeleton.joints.map(() => IDENTITY));
// The same question synthesize() asks placeLetter (its turnMissOf).
const turnMiss: TurnMiss = (hand, at) => {
  const chain = rig.chains[hand.side];
  return solveArm(chain, rest, rig.palms[hand.side].offset, at, handRotation(chain, hand.finger, hand.palm)).turnMiss;
};

interface Record_ {
  hash: string;
  frames: number;
  /** Per sign of the clip, per contact: `hand part→target` and its miss (metres). */
  contacts: { sign: number; what: string; miss: number }[];
  /** Per frame, right then left palm centre, metres (6 numbers a frame, rounded to 1 µm). */
  palms: number[];
}

function hashClip(clip: FbaClip): string {
  const h = createHash('sha256');
  h.update(`${clip.frameCount}|${clip.frameRate}|${JSON.stringify(clip.spans)}|${JSON.stringify(clip.diagnostics)}`);
  for (const a of [clip.bap, clip.fap, clip.bapMask, clip.fapMask, clip.visemes, clip.expressions]) {
    h.update('|');
    if (a) h.update(new Uint8Array(a.buffer, a.byteOffset, a.byteLength));
  }
  return h.digest('hex');
}

function palmTrack(clip: FbaClip): number[] {
  const out: number[] = [];
  const local: Readonly<Quat>[] = skeleton.joints.map(() => IDENTITY);
  for (let f = 0; f < clip.frameCount; f++) {
    for (const d of rig.driven) local[d.index] = jointRotation(clip.bap, f * BAP_COUNT, d.baps);
    const pose = forwardKinematics(skeleton, local);
    for (const side of ['r', 'l'] as const) for (const v of sitePosition(skeleton, pose, rig.palms[side].site)) out.push(Math.round(v * 1e6) / 1e6);
  }
  return out;
}

function contactsOf(c: ClipCase): Record_['contacts'] {
  const out: Record_['contacts'] = [];
  c.signs.forEach((sign, index) => {
    try {
      const read = interpretSign(sign, rig.body);
      const plan = c.options.roles?.[index] === 'letter' ? placeLetter(read, rig.body, turnMiss) : read;
      if (Object.keys(plan.hands).length === 0) return;
      for (const r of signFrames(plan, rig, 10, index).contacts) out.push({ sign: index, what: `${r.hand} ${r.part}→${r.target}`, miss: r.miss });
    } catch {
      // synthesize() reports a sign that fails as a diagnostic; the hash holds it.
    }
  });
  return out;
}

const records = new Map<string, Record_>();
const t0 = performance.now();
for (const c of cases) {
  const clip = synthesize(c.signs, c.options);
  records.set(c.name, { hash: hashClip(clip), frames: clip.frameCount, contacts: contactsOf(c), palms: palmTrack(clip) });
}
console.log(`${records.size} clips synthesized and measured in ${Math.round(performance.now() - t0)} ms`);

if (mode === 'record') {
  writeFileSync(file, JSON.stringify(Object.fromEntries(records)));
  console.log(`recorded ${file}`);
  process.exit(0);
}

const golden = new Map(Object.entries(JSON.parse(readFileSync(file, 'utf8')) as Record<string, Record_>));
let changed = 0;
let worse = 0;
let better = 0;
let failed = false;
let largestMove = 0;
const lines: string[] = [];
for (const [name, was] of golden) {
  const now = records.get(name);
  if (!now) {
    lines.push(`  ${name}: missing now`);
    failed = true;
    continue;
  }
  if (now.hash === was.hash) continue;
  changed++;
  if (now.frames !== was.frames) {
    lines.push(`  ${name}: frames ${was.frames} → ${now.frames}`);
    failed = true;
    continue;
  }
  let move = 0;
  for (let i = 0; i < was.palms.length; i += 3) move = Math.max(move, Math.hypot(now.palms[i]! - was.palms[i]!, now.palms[i + 1]! - was.palms[i + 1]!, now.palms[i + 2]! - was.palms[i + 2]!));
  largestMove = Math.max(largestMove, move);
  const diffs: string[] = [];
  was.contacts.forEach((c, i) => {
    const n = now.contacts[i];
    if (!n || n.what !== c.what) {
      diffs.push(`contact ${c.what} → ${n?.what ?? 'none'}`);
      failed = true;
      return;
    }
    const d = n.miss - c.miss;
    if (Math.abs(d) < 1e-7 || (Number.isNaN(d) && Number.isNaN(c.miss) && Number.isNaN(n.miss))) return;
    if (d > 0) worse++;
    else better++;
    diffs.push(`${c.what} miss ${(c.miss * 1000).toFixed(2)} → ${(n.miss * 1000).toFixed(2)} mm`);
    if (!(d <= WORSE_ALLOWED)) failed = true;
  });
  lines.push(`  ${name}: palms move up to ${(move * 1000).toFixed(3)} mm${diffs.length ? `; ${diffs.join('; ')}` : ''}`);
}
console.log(`${changed} of ${golden.size} clips changed; largest palm move ${(largestMove * 1000).toFixed(3)} mm; contact misses worse on ${worse}, better on ${better} contacts`);
for (const l of lines) console.log(l);
if (failed) {
  console.log(`FAILED: a contact misses more than ${WORSE_ALLOWED * 1000} mm worse, a frame count or a touching part changed`);
  process.exit(1);
}
console.log(changed === 0 ? 'identical' : 'within the allowance');
