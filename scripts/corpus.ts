/**
 * Corpus check: reads every entry of ../shared/data/sgn4.spml (SignPuddle ASL) and every
 * fingerspelling alphabet in ../shared/data/fingerspelling/*.json with the project's readers, and
 * prints entries, signs read clean, diagnostics by code and milliseconds. Every well-formed FSW term
 * (FSW syntax; validity is what the readers check) must read clean, else exit 1.
 * Writes test-results/corpus.json = { passed, failed }, one check per dataset file, for .ci/run.
 * Without ../shared/data (a user's own clone) it says so and exits 0.
 */
import { existsSync, mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseFsw, parseSpml, type Diagnostic, type Sign } from '../src/notation/index.ts';
import { describeTally, synthesizeAll } from './synthesize-corpus.ts';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const data = path.resolve(root, '../shared/data');
const resultFile = path.join(root, 'test-results/corpus.json');

/** FSW sign syntax: optional sort prefix, box, spatial symbols. */
const WELL_FORMED = /^(A(S[123][0-9a-f]{2}[0-5][0-9a-f])+)?[BLMR]\d{3}x\d{3}(S[123][0-9a-f]{2}[0-5][0-9a-f]\d{3}x\d{3})*$/;

interface Failure {
  where: string;
  fsw: string;
  why: string[];
}

interface DatasetResult {
  name: string;
  terms: number;
  wellFormed: number;
  clean: number;
  codes: Map<string, number>;
  failures: Failure[];
}

function newResult(name: string): DatasetResult {
  return { name, terms: 0, wellFormed: 0, clean: 0, codes: new Map(), failures: [] };
}

function tally(result: DatasetResult, where: string, fsw: string, diagnostics: Diagnostic[]): void {
  result.terms++;
  const wellFormed = WELL_FORMED.test(fsw);
  if (wellFormed) result.wellFormed++;
  if (diagnostics.length === 0) {
    result.clean++;
    return;
  }
  for (const d of diagnostics) result.codes.set(d.code, (result.codes.get(d.code) ?? 0) + 1);
  if (wellFormed) result.failures.push({ where, fsw, why: diagnostics.map((d) => `${d.code}: ${d.message}`) });
}

function checkDictionary(file: string): DatasetResult & { entries: number; withoutSign: number; otherCodes: Map<string, number>; signs: Sign[]; labels: string[] } {
  const dict = parseSpml(readFileSync(file, 'utf8'));
  const signs = dict.entries.flatMap((e) => (e.sign ? [e.sign] : []));
  const labels = dict.entries.flatMap((e) => (e.sign ? [`entry ${e.id}`] : []));
  const result = { ...newResult(path.basename(file)), entries: dict.entries.length, withoutSign: 0, otherCodes: new Map<string, number>(), signs, labels };
  for (const e of dict.entries) {
    if (e.fsw === undefined) {
      result.withoutSign++;
      for (const d of e.diagnostics) result.otherCodes.set(d.code, (result.otherCodes.get(d.code) ?? 0) + 1);
      continue;
    }
    tally(result, `entry ${e.id}`, e.fsw, e.diagnostics);
  }
  return result;
}

function checkAlphabet(file: string): DatasetResult {
  const result = newResult(`fingerspelling/${path.basename(file)}`);
  let alphabet: Record<string, unknown>;
  try {
    alphabet = JSON.parse(readFileSync(file, 'utf8')) as Record<string, unknown>;
  } catch (e) {
    result.failures.push({ where: 'file', fsw: '', why: [`not JSON: ${(e as Error).message}`] });
    return result;
  }
  for (const [letter, variants] of Object.entries(alphabet)) {
    for (const fsw of strings(variants)) tally(result, `letter ${letter}`, fsw, parseFsw(fsw).diagnostics);
  }
  return result;
}

/** A letter maps to a list of FSW variants, or (ase.json) to { default: [...], variations: { name: [...] } }. */
function strings(value: unknown): string[] {
  if (typeof value === 'string') return [value];
  if (Array.isArray(value)) return value.flatMap(strings);
  if (value && typeof value === 'object') return Object.values(value).flatMap(strings);
  return [];
}

/** skipped: names of the checks not run (CI's summary lists them). */
function writeResult(passed: number, failed: number, skipped: string[] = []): void {
  mkdirSync(path.dirname(resultFile), { recursive: true });
  writeFileSync(resultFile, JSON.stringify({ passed, failed, skipped }) + '\n');
}

function codesLine(codes: Map<string, number>): string {
  return codes.size ? [...codes].map(([c, n]) => `${c} ${n}`).join(', ') : 'none';
}

function main(): number {
  if (!existsSync(data)) {
    console.log(`corpus: ${data} not found (not part of a user's clone); corpus check skipped`);
    writeResult(0, 0, [`corpus check (${data} not found)`]);
    return 0;
  }
  const t0 = performance.now();
  const results: DatasetResult[] = [];
  const skipped: string[] = [];
  const spml = path.join(data, 'sgn4.spml');
  if (!existsSync(spml)) skipped.push(`dictionary and synthesis (${spml} not found)`);
  else {
    const d = checkDictionary(spml);
    results.push(d);
    console.log(`${d.name}: ${d.entries} entries, ${d.terms} with an FSW term (${d.wellFormed} well-formed), ${d.withoutSign} without`);
    console.log(`  signs read clean: ${d.clean}; signs with diagnostics: ${d.terms - d.clean} (${codesLine(d.codes)})`);
    console.log(`  entries without a sign: ${codesLine(d.otherCodes)}`);
    // Every sign of the dictionary is synthesized too: zero exceptions is a check of its own.
    const synthesis = synthesizeAll(d.signs, d.labels);
    for (const line of describeTally(synthesis)) console.log(line);
    const failures = synthesis.exceptions.map((x) => ({ where: `sign ${x.sign}`, fsw: '', why: [x.message] }));
    results.push({ ...newResult(`${d.name} synthesis`), failures });
  }
  const fsDir = path.join(data, 'fingerspelling');
  if (!existsSync(fsDir)) skipped.push(`fingerspelling alphabets (${fsDir} not found)`);
  else {
    const files = readdirSync(fsDir).filter((f) => f.endsWith('.json')).sort();
    const alphabets = files.map((f) => checkAlphabet(path.join(fsDir, f)));
    results.push(...alphabets);
    const sum = (k: 'terms' | 'clean' | 'wellFormed') => alphabets.reduce((n, a) => n + a[k], 0);
    const codes = new Map<string, number>();
    for (const a of alphabets) for (const [c, n] of a.codes) codes.set(c, (codes.get(c) ?? 0) + n);
    console.log(`fingerspelling: ${alphabets.length} alphabets, ${sum('terms')} letter variants (${sum('wellFormed')} well-formed)`);
    console.log(`  read clean: ${sum('clean')}; with diagnostics: ${sum('terms') - sum('clean')} (${codesLine(codes)})`);
  }
  const ms = Math.round(performance.now() - t0);
  let failed = 0;
  for (const r of results) {
    if (r.failures.length === 0) continue;
    failed++;
    console.log(`FAIL ${r.name}: ${r.failures.length} well-formed FSW terms do not read clean`);
    for (const f of r.failures.slice(0, 50)) console.log(`  ${f.where}: ${f.fsw}\n    ${f.why.join('\n    ')}`);
  }
  writeResult(results.length - failed, failed, skipped);
  console.log(`corpus: ${results.length - failed} of ${results.length} dataset files clean, ${ms} ms`);
  return failed ? 1 : 0;
}

process.exitCode = main();
