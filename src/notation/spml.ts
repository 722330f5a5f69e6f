import { Report } from './diagnostic.ts';
import { formatFsw } from './format.ts';
import { readFsw } from './fsw.ts';
import type { Diagnostic } from '../diagnostic.ts';
import type { Sign } from './types.ts';
import { checkChildren, elements, parseXml, textOf, textOffset, type XmlElement, type XmlLimits } from './xml.ts';

/** One SPML dictionary entry. The entry's `<video>` (HTML embed markup written by anyone) is never
 * read, so it cannot reach a page; `<png>`, `<svg>` and `<gif>` pictures are not read either. */
export interface SpmlEntry {
  id: string;
  /** The entry's sign written again as FSW from the read sign (box form, no sort prefix): never
   * the term's own text, which may carry anything after a valid start. */
  fsw?: string;
  /** The sign read from the first term, with `gloss` set to the first gloss. A term that is not
   * exactly one valid sign gives no sign (reported as `spml.bad-term`). */
  sign?: Sign;
  glosses: string[];
  text?: string;
  source?: string;
  /** Modification time, seconds since 1970. */
  mdt?: number;
  /** Diagnostics about this entry (also listed in the dictionary's diagnostics). */
  diagnostics: Diagnostic[];
}

export interface SpmlDictionary {
  /** The dictionary's own first `<term>` (e.g. 'Dictionary US'). */
  name?: string;
  entries: SpmlEntry[];
  diagnostics: Diagnostic[];
}

/** SPML 1.6 content model (spml_1.6.dtd) plus `gif`, which SignPuddle 1.5 exports still carry. */
const SPML_CHILDREN = ['term', 'text', 'png', 'svg', 'gif', 'src', 'entry'] as const;
const ENTRY_CHILDREN = ['term', 'text', 'png', 'svg', 'gif', 'video', 'src'] as const;
const KNOWN = new Set<string>([...SPML_CHILDREN, ...ENTRY_CHILDREN, 'spml']);

/** A term is taken as FSW when it starts like a sign box (optionally after a sort prefix). */
const FSW_START = /^(A(S[0-9a-f]{5})+)?[BLMR]\d{3}x\d{3}/;

/** SPML is large (the ASL puddle is 4 MB): allow 50 MB by default. */
export const SPML_MAX_LENGTH = 50_000_000;

/** Reads an SPML 1.6 dictionary (a SignPuddle export). Never throws.
 * @example parseSpml('<spml><entry id="8" mdt="1311464436"><term>M522x525S11541498x491</term><term><![CDATA[name]]></term></entry></spml>').entries[0]
 *   // → { id: '8', fsw: 'M522x525S11541498x491', glosses: ['name'], mdt: 1311464436, diagnostics: [],
 *   //     sign: { lane: 'M', max: [522, 525], symbols: [{ key: 'S11541', base: 0x115, fill: 4, rotation: 1, x: 498, y: 491 }], gloss: 'name' } } */
export function parseSpml(text: string, limits: XmlLimits = {}): SpmlDictionary {
  const report = new Report();
  const root = parseXml(text, report, { maxLength: SPML_MAX_LENGTH, ...limits });
  const entries: SpmlEntry[] = [];
  const spans: [number, number][] = [];
  let name: string | undefined;
  if (root && root.name !== 'spml') {
    report.error('spml.not-spml', `root element is <${root.name}>, not <spml>`, root.offset);
  } else if (root) {
    checkChildren(root, SPML_CHILDREN, KNOWN, report);
    const first = elements(root).find((e) => e.name === 'term');
    if (first) name = textOf(first).trim();
    for (const el of elements(root)) {
      if (el.name !== 'entry') continue;
      const start = report.diagnostics.length;
      entries.push(readEntry(el, report));
      spans.push([start, report.diagnostics.length]);
    }
  }
  const diagnostics = report.located(text);
  entries.forEach((e, i) => (e.diagnostics = diagnostics.slice(...spans[i]!)));
  return { ...(name ? { name } : {}), entries, diagnostics };
}

function readEntry(el: XmlElement, report: Report): SpmlEntry {
  checkChildren(el, ENTRY_CHILDREN, KNOWN, report);
  const children = elements(el);
  const terms = children.filter((c) => c.name === 'term');
  const entry: SpmlEntry = { id: el.attrs.get('id')?.value ?? '', glosses: [], diagnostics: [] };
  const mdt = el.attrs.get('mdt');
  if (mdt) {
    if (/^\d+$/.test(mdt.value.trim())) entry.mdt = Number(mdt.value);
    else report.warning('xml.bad-number', `entry mdt '${mdt.value}' is not a number of seconds; ignored`, mdt.offset);
  }
  const first = terms[0];
  const firstText = first ? textOf(first).trim() : '';
  let glossTerms = terms;
  if (first && FSW_START.test(firstText)) {
    glossTerms = terms.slice(1);
    const raw = textOf(first);
    const lead = raw.length - raw.trimStart().length;
    const errors = report.errorCount;
    const signs = readFsw(firstText, 0, firstText.length, report.at(textOffset(first) + lead));
    // Only the first term's start was checked above: the term is taken only when all of it is one
    // valid sign, so nothing after a valid start (markup, a second sign) travels with the entry.
    if (signs.length === 1 && report.errorCount === errors) {
      entry.sign = signs[0]!;
      entry.fsw = formatFsw(entry.sign);
    } else {
      const why = signs.length > 1 ? `holds ${signs.length} signs` : 'is not a valid FSW sign';
      report.error('spml.bad-term', `entry ${entry.id || '(no id)'}: its sign term ${why}; the entry is left without a sign`, textOffset(first));
    }
  } else {
    report.warning('spml.no-sign', `entry ${entry.id || '(no id)'} has no FSW term`, el.offset);
  }
  entry.glosses = glossTerms.map((t) => textOf(t).trim()).filter((g) => g);
  if (entry.sign && entry.glosses[0]) entry.sign.gloss = entry.glosses[0];
  const text = joined(children, 'text');
  if (text) entry.text = text;
  const source = joined(children, 'src');
  if (source) entry.source = source;
  return entry;
}

function joined(children: XmlElement[], name: string): string | undefined {
  const parts = children.filter((c) => c.name === name).map((c) => textOf(c).trim()).filter((t) => t);
  return parts.length ? parts.join('\n') : undefined;
}
