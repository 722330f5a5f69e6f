// Synthesizes every sign of a list and tallies what a corpus check and the speed bench report:
// exceptions, symbols not animated (by base), contacts that miss (and why), signs with no warning,
// frames, milliseconds.
import { synthesize } from '../src/keyframes/synthesize.ts';
import { interpretSign } from '../src/interpret/interpret.ts';
import { landmarks } from '../src/interpret/space.ts';
import { DEFAULT_SKELETON } from '../src/kinematics/default-skeleton.ts';
import type { Sign } from '../src/notation/types.ts';

export interface SynthesisTally {
  signs: number;
  frames: number;
  ms: number;
  exceptions: { sign: number; message: string }[];
  /** Base (e.g. 'S2ff') → signs in which a symbol of it was not animated. */
  notAnimated: Map<string, number>;
  /** Signs with at least one contact (a hand touching a place or the other hand). */
  contactSigns: number;
  contactMisses: number;
  /** Why contacts miss ('out of reach', 'joint limit: …') → signs. */
  missReasons: Map<string, number>;
  /** A few missing signs per reason: sign index and message. */
  missExamples: Map<string, string[]>;
  /** Signs whose synthesis gave no warning: every symbol animated or read as a place, every
   * contact landing within 1 cm. */
  noWarning: number;
}

const EXAMPLES = Number(process.env.CORPUS_EXAMPLES ?? 5);

/** `labels[i]` names sign i in the examples (e.g. 'entry 3396'); default 'sign i'. */
export function synthesizeAll(signs: readonly Sign[], labels?: readonly string[]): SynthesisTally {
  const tally: SynthesisTally = { signs: signs.length, frames: 0, ms: 0, exceptions: [], notAnimated: new Map(), contactSigns: 0, contactMisses: 0, missReasons: new Map(), missExamples: new Map(), noWarning: 0 };
  const body = landmarks(DEFAULT_SKELETON);
  const t0 = performance.now();
  signs.forEach((sign, i) => {
    try {
      const clip = synthesize([sign]);
      tally.frames += clip.frameCount;
      if (interpretSign(sign, body).contacts.length > 0) tally.contactSigns++;
      const bases = new Set<string>();
      let missed = false;
      let warned = false;
      for (const d of clip.diagnostics) {
        warned = true;
        if (d.code === 'synth.failed') tally.exceptions.push({ sign: i, message: d.message });
        else if (d.code === 'synth.contact-miss') {
          if (!missed) {
            const reason = /\(([^)]*)\)$/.exec(d.message)?.[1] ?? 'unknown';
            tally.missReasons.set(reason, (tally.missReasons.get(reason) ?? 0) + 1);
            const list = tally.missExamples.get(reason) ?? [];
            if (list.length < EXAMPLES) list.push(`${labels?.[i] ?? `sign ${i}`}: ${d.message}`);
            tally.missExamples.set(reason, list);
          }
          missed = true;
        } else if (d.code === 'synth.not-animated') {
          const m = /(S[0-9a-f]{3})[0-5][0-9a-f] not animated/.exec(d.message);
          if (m) bases.add(m[1]!);
        }
      }
      if (missed) tally.contactMisses++;
      if (!warned) tally.noWarning++;
      for (const b of bases) tally.notAnimated.set(b, (tally.notAnimated.get(b) ?? 0) + 1);
    } catch (error) {
      tally.exceptions.push({ sign: i, message: error instanceof Error ? error.message : String(error) });
    }
  });
  tally.ms = performance.now() - t0;
  return tally;
}

const percent = (n: number, of: number) => `${of ? ((100 * n) / of).toFixed(1) : '0.0'} %`;

export function describeTally(t: SynthesisTally): string[] {
  const top = [...t.notAnimated].sort((a, b) => b[1] - a[1]);
  const landed = t.contactSigns - t.contactMisses;
  return [
    `  synthesized ${t.signs} signs, ${t.frames} frames, ${t.exceptions.length} exceptions, ${Math.round(t.ms)} ms (${((t.signs / t.ms) * 1000).toFixed(1)} signs/s)`,
    `  contact signs within 1 cm of the place: ${landed} of ${t.contactSigns} (${percent(landed, t.contactSigns)}; goal 95 %)`,
    `  signs with no warning: ${t.noWarning} of ${t.signs} (${percent(t.noWarning, t.signs)}; goal 95 %)`,
    `  contacts missing by more than 1 cm: ${t.contactMisses} signs, by reason: ${[...t.missReasons].sort((a, b) => b[1] - a[1]).map(([r, n]) => `${r} ${n}`).join('; ') || 'none'}`,
    ...[...t.missExamples].flatMap(([reason, list]) => [`    ${reason}, e.g.:`, ...list.map((l) => `      ${l}`)]),
    `  signs using symbols not animated, by base: ${top.map(([b, n]) => `${b} ${n}`).join(', ') || 'none'}`,
  ];
}
