// Sums every runner's results into the one plain line CI reads last: "N passed, N failed" (skips listed above it).
// Sources: vitest's JSON report, Playwright's JSON report, the corpus check's JSON, and the exit
// codes of the steps (a step that failed without reporting a failing test counts as one failure,
// so a broken type-check or a crashed runner can never read as green).
// Skipped tests (mostly the checks against ../shared/data, absent in a user's own clone) are named
// one per line above the closing line, so a run that skipped them never reads as a full pass unseen.
import { existsSync, readFileSync } from 'node:fs';
import path from 'node:path';

const read = (file) => (existsSync(file) ? JSON.parse(readFileSync(file, 'utf8')) : undefined);
let passed = 0;
let failed = 0;
/** Skipped tests by where they stand ("runner: file › describe"), in report order: name → count. */
const skipped = new Map();
const skip = (where) => skipped.set(where, (skipped.get(where) ?? 0) + 1);

const steps = JSON.parse(process.argv[2] ?? '{}'); // { name: exitCode }

const vitest = read('test-results/vitest.json');
if (vitest) {
  passed += vitest.numPassedTests;
  failed += vitest.numFailedTests;
  // A test skipped by skipIf/skip has status "skipped"; a todo is also not run.
  for (const file of vitest.testResults) {
    for (const test of file.assertionResults) {
      if (test.status === 'skipped' || test.status === 'pending' || test.status === 'todo') {
        const titles = test.ancestorTitles.length ? test.ancestorTitles : [test.title];
        skip(`vitest: ${[path.relative(process.cwd(), file.name), ...titles].join(' › ')}`);
      }
    }
  }
}
const playwright = read('test-results/playwright.json');
if (playwright) {
  passed += playwright.stats.expected + playwright.stats.flaky;
  failed += playwright.stats.unexpected;
  // Suites nest (file › describe › …); each spec's tests carry Playwright's own verdict.
  const walk = (suite, titles) => {
    for (const spec of suite.specs ?? []) {
      for (const test of spec.tests ?? []) {
        if (test.status === 'skipped') skip(`playwright: ${[...titles, spec.title].join(' › ')}`);
      }
    }
    for (const child of suite.suites ?? []) walk(child, [...titles, child.title]);
  };
  for (const suite of playwright.suites ?? []) walk(suite, [suite.title]);
}
const corpus = read('test-results/corpus.json');
if (corpus) {
  passed += corpus.passed;
  failed += corpus.failed;
  for (const name of corpus.skipped ?? []) skip(`corpus: ${name}`);
}
const counted = { test: Boolean(vitest && playwright), corpus: Boolean(corpus) };
for (const [name, code] of Object.entries(steps)) {
  if (code !== 0 && (failed === 0 || !counted[name])) {
    console.log(`step "${name}" exited with ${code}`);
    failed += 1;
  }
}
if (passed + failed === 0) {
  console.log('no test ran');
  failed = 1;
}
const skippedCount = [...skipped.values()].reduce((a, b) => a + b, 0);
if (skippedCount) {
  console.log(`skipped (${skippedCount}):`);
  for (const [where, n] of skipped) console.log(`  ${where}${n > 1 ? ` (${n} tests)` : ''}`);
}
// CI reads the last line, exactly "N passed, N failed": the skipped count goes on the line above it.
console.log(`${skippedCount} skipped`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed > 0 ? 1 : 0);
