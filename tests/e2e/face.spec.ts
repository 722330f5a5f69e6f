import { expect, test, type Page } from '@playwright/test';
import { writeFileSync, mkdirSync } from 'node:fs';
import { pauseClockSoon, settled, stubViteClient, warmUpApp } from './warm-up.ts';

// The face as a viewer sees it, rendered by the app in Chromium. For a representative set of head and
// face symbols (one per part: eyebrows, eyes, gaze, cheeks, nose, mouth, teeth, tongue, breath, head
// tilt/turn/nod) the Face camera shows the sign at its strongest frame and at rest; the picture must
// change in that part's region of the image (not only a FAP value). A mouthed Greek gloss moves the
// lips. The mouth's width as drawn (its corner sites projected by the app's camera) is at least 40 px
// in a 640 px tall view in the Face, Hands and default signing (Front) views, on both avatars. A contact sheet of the faces goes to test-results/screens/face-symbols.png.

test.use({ viewport: { width: 1280, height: 1000 } });

/** Symbol (fill 0, rotation 0 unless given), what it is, and the sites whose picture region must change. */
const SYMBOLS: { key: string; what: string; sites: string[]; half?: number }[] = [
  { key: 'S30a00', what: 'eyebrows up', sites: ['forehead'] },
  { key: 'S31600', what: 'eyes closed', sites: ['l_eye', 'r_eye'] },
  // The gaze moves only the irises: a square the size of an eye (a twentieth of the view's height).
  { key: 'S32100', what: 'gaze up', sites: ['l_eye', 'r_eye'], half: 1 / 20 },
  { key: 'S32a00', what: 'cheeks puffed', sites: ['l_cheek', 'r_cheek'] },
  { key: 'S33300', what: 'nose wrinkled', sites: ['nose_tip'] },
  { key: 'S33e00', what: 'smile', sites: ['mouth'] },
  { key: 'S34700', what: 'mouth open oval', sites: ['mouth'] },
  { key: 'S36100', what: 'teeth shown', sites: ['mouth'] },
  { key: 'S35900', what: 'tongue out', sites: ['mouth', 'chin'] },
  { key: 'S33900', what: 'breath in', sites: ['mouth'] },
  { key: 'S30200', what: 'head tilt', sites: ['nose_tip', 'forehead'] },
  { key: 'S30500', what: 'head turn', sites: ['nose_tip', 'l_cheek'] },
  { key: 'S30100', what: 'head nod (wall plane)', sites: ['nose_tip', 'chin'] },
];

async function open(page: Page, hash: string) {
  await stubViteClient(page);
  await page.clock.install();
  await page.goto(`/${hash}`);
  await page.waitForFunction(() => document.body.dataset.clip !== undefined && window.__app?.jointPosition('mouth') !== null, null, { timeout: 30_000 });
  // The face morphs are fetched after the first draw (public/avatars/<name>.morphs.bin): every face
  // picture below is taken once they are attached, so the face moving shows they work when they arrive.
  await page.waitForFunction(() => document.body.dataset.avatarMorphs !== undefined, null, { timeout: 30_000 });
  await pauseClockSoon(page);
}

/** Types notation into the editor and waits for its clip (the editor reads 150 ms after typing). */
async function sign(page: Page, text: string) {
  const before = await page.evaluate(() => document.body.dataset.clip);
  await page.locator('#notation').fill(text);
  await page.clock.runFor(300);
  await expect.poll(() => page.evaluate((b) => document.body.dataset.clip !== b && (window.__app.playback.clip?.spans.length ?? 0) > 0, before), { timeout: 30_000 }).toBe(true);
}

async function show(page: Page, frame: number) {
  await page.getByRole('slider', { name: 'Timeline (frame)' }).fill(String(frame));
  await page.clock.runFor(100);
}

/** The frame of the first sign where the face parameters are largest (FAPs in FAPU, head BAPs in 1e-5 rad / 100). */
const strongestFrame = (page: Page) =>
  page.evaluate(() => {
    const clip = window.__app.playback.clip!;
    const span = clip.spans[0]!;
    let best = span.start;
    let most = -1;
    for (let f = span.start; f < span.end; f++) {
      let s = 0;
      for (let i = 2; i < 68; i++) s += Math.abs(clip.fap[f * 68 + i]!);
      for (let i = 47; i < 72; i++) s += Math.abs(clip.bap[f * 186 + i]!) / 100;
      if (clip.visemes && clip.visemes[f * 4]! > 0) s += 100;
      if (s > most) [most, best] = [s, f];
    }
    return best;
  });

/** Keeps the view's pixels in the page as the reference (rest) picture; returns a small copy (PNG data URL). */
const keepRest = (page: Page) =>
  page.evaluate(() => {
    const view = document.querySelector<HTMLCanvasElement>('#view')!;
    const c = document.createElement('canvas');
    [c.width, c.height] = [view.width, view.height];
    const ctx = c.getContext('2d')!;
    ctx.drawImage(view, 0, 0);
    (window as unknown as { __rest: ImageData }).__rest = ctx.getImageData(0, 0, c.width, c.height);
    const small = document.createElement('canvas');
    // The middle square of the view, where the Face camera puts the face.
    const side = Math.min(view.width, view.height);
    [small.width, small.height] = [220, 220];
    small.getContext('2d')!.drawImage(view, (view.width - side) / 2, (view.height - side) / 2, side, side, 0, 0, 220, 220);
    return small.toDataURL('image/png');
  });

/**
 * Against the rest picture: per point (CSS px), the fraction of pixels in a square around it (half
 * side `part` of the view's height, a sixth unless told) whose colour changed by more than 30 (sum of |ΔRGB|); and a small
 * copy of the picture now.
 */
const compare = (page: Page, points: [number, number][], part = 1 / 6) =>
  page.evaluate(([points, part]) => {
    const view = document.querySelector<HTMLCanvasElement>('#view')!;
    const c = document.createElement('canvas');
    [c.width, c.height] = [view.width, view.height];
    const ctx = c.getContext('2d')!;
    ctx.drawImage(view, 0, 0);
    const now = ctx.getImageData(0, 0, c.width, c.height).data;
    const rest = (window as unknown as { __rest: ImageData }).__rest.data;
    const scale = view.width / view.clientWidth;
    const half = c.height * part;
    const fractions = points.map(([px, py]) => {
      const [cx, cy] = [px * scale, py * scale];
      let n = 0;
      let moved = 0;
      for (let y = Math.max(0, Math.round(cy - half)); y < Math.min(c.height, Math.round(cy + half)); y++)
        for (let x = Math.max(0, Math.round(cx - half)); x < Math.min(c.width, Math.round(cx + half)); x++) {
          const i = (y * c.width + x) * 4;
          n++;
          if (Math.abs(now[i]! - rest[i]!) + Math.abs(now[i + 1]! - rest[i + 1]!) + Math.abs(now[i + 2]! - rest[i + 2]!) > 30) moved++;
        }
      return n ? moved / n : 0;
    });
    const small = document.createElement('canvas');
    // The middle square of the view, where the Face camera puts the face.
    const side = Math.min(view.width, view.height);
    [small.width, small.height] = [220, 220];
    small.getContext('2d')!.drawImage(view, (view.width - side) / 2, (view.height - side) / 2, side, side, 0, 0, 220, 220);
    return { fractions, url: small.toDataURL('image/png') };
  }, [points, part] as const);

const project = (page: Page, names: string[]) => page.evaluate((names) => Object.fromEntries(names.map((n) => [n, window.__app.project(n)!])), names);
const mouthWidth = async (page: Page) => {
  const p = await project(page, ['l_mouth_corner', 'r_mouth_corner']);
  return Math.hypot(p.l_mouth_corner![0] - p.r_mouth_corner![0], p.l_mouth_corner![1] - p.r_mouth_corner![1]);
};

test.beforeAll(({ browser }) => warmUpApp(browser));

test('every face part shown: the Face camera sees each representative symbol change its region of the picture', async ({ page }) => {
  test.setTimeout(240_000);
  const sheet: { what: string; rest: string; peak: string; change: number }[] = [];
  const results: Record<string, number> = {};
  await open(page, '');
  await page.getByRole('button', { name: 'Face', exact: true }).click();
  for (const s of SYMBOLS) {
    await sign(page, `M518x518${s.key}482x482`);
    const peak = await strongestFrame(page);
    await show(page, 0);
    const rest = await keepRest(page);
    // The region: a square around each site's place at rest, a third of the view's height wide.
    const at = await project(page, s.sites);
    await show(page, peak);
    const now = await compare(page, s.sites.map((n) => at[n]!), s.half);
    const change = Math.max(...now.fractions);
    results[`${s.key} ${s.what}`] = Math.round(change * 1000) / 10;
    sheet.push({ what: `${s.key} ${s.what}`, rest, peak: now.url, change });
  }
  console.log(`changed pixels in the part's region (%): ${JSON.stringify(results)}`);
  // The contact sheet: rest and strongest frame side by side for each symbol, labelled.
  await page.setContent('<canvas id="sheet"></canvas>');
  const png = await page.evaluate(async (sheet) => {
    const load = (src: string) => new Promise<HTMLImageElement>((ok) => { const i = new Image(); i.onload = () => ok(i); i.src = src; });
    const W = 220;
    const cols = 4;
    const first = await load(sheet[0]!.rest);
    const H = Math.round((first.height / first.width) * W);
    const c = document.getElementById('sheet') as HTMLCanvasElement;
    c.width = cols * (2 * W + 10);
    c.height = Math.ceil(sheet.length / cols) * (H + 24);
    const ctx = c.getContext('2d')!;
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, c.width, c.height);
    ctx.font = '13px sans-serif';
    for (const [k, e] of sheet.entries()) {
      const x = (k % cols) * (2 * W + 10);
      const y = Math.floor(k / cols) * (H + 24);
      ctx.drawImage(await load(e.rest), x, y + 18, W, H);
      ctx.drawImage(await load(e.peak), x + W, y + 18, W, H);
      ctx.fillStyle = '#000';
      ctx.fillText(`${e.what} (${(e.change * 100).toFixed(1)} %)`, x + 4, y + 13);
    }
    return c.toDataURL('image/png');
  }, sheet);
  mkdirSync('test-results/screens', { recursive: true });
  writeFileSync('test-results/screens/face-symbols.png', Buffer.from(png.split(',')[1]!, 'base64'));
  // At least 2 % of the region's pixels change for every part.
  const faint = Object.entries(results).filter(([, pct]) => pct < 2);
  expect(faint).toEqual([]);
});

test('mouthing: off for ASL and its dictionary not loaded; turned on, the glosses get a viseme track; on by default for Greek Sign Language', async ({ page }) => {
  const requests: string[] = [];
  page.on('request', (r) => requests.push(r.url()));
  await open(page, '');
  const box = page.getByRole('checkbox', { name: 'Mouth the glosses' });
  await expect(box).not.toBeChecked();
  expect(await page.evaluate(() => window.__app.playback.clip!.visemes)).toBeUndefined();
  expect(requests.filter((u) => u.includes('cmu-pronouncing-dictionary'))).toEqual([]);
  // Glosses come with SPML entries (the dictionary format): the chin sign glossed "hello".
  await box.check();
  await sign(page, '<spml><entry id="1"><term>M518x529S14c20481x471S27106503x489</term><term>hello</term></entry></spml>');
  expect(requests.filter((u) => u.includes('cmu-pronouncing-dictionary')).length).toBeGreaterThan(0);
  const selects = await page.evaluate(() => {
    const clip = window.__app.playback.clip!;
    const out: number[] = [];
    for (let f = 0; f < clip.frameCount; f++) if ((clip.visemes?.[f * 4] ?? -1) >= 0) out.push(clip.visemes![f * 4]!);
    return out.filter((v, i) => i === 0 || v !== out[i - 1]);
  });
  // "hello": HH AH L OW → A: n_l Q U
  expect(selects).toEqual([10, 8, 13, 14]);
  const languages = await page.evaluate(() => [...document.querySelectorAll<HTMLOptionElement>('#language option')].map((o) => o.value));
  if (languages.includes('gss')) {
    await page.locator('#language').selectOption('gss');
    await expect(box).toBeChecked();
  }
});

// Signs for the signing view: ASL "father" (the thumb of the open hand on the forehead, fingertips
// above the head) and a flat hand drawn low under the head circle, in front of the stomach
// (tests/unit/interpret/places.test.ts reads that height as the stomach).
const FATHER = 'AS14c20S20600S30007M539x518S30007482x483S14c20516x468S20600491x471';
const STOMACH = 'M560x620S2ff00482x483S15a00493x551';
const RIGHT_HAND = ['r_wrist', ...['thumb', 'index', 'middle', 'ring', 'pinky'].map((f) => `r_${f}_distal_tip`)];

for (const who of ['ada', 'ben'] as const) {
  test(`${who}: the mouth is large enough to read, ≥ 40 px wide in a 640 px tall view — in the Front signing view with signs at the forehead and the stomach, and in Hands and Face`, async ({ page }) => {
    await open(page, '');
    if (who === 'ben') {
      const before = await page.evaluate(() => window.__app.playback.clip);
      await page.getByRole('combobox', { name: 'Avatar' }).selectOption('ben');
      await expect.poll(() => page.evaluate((b) => window.__app.playback.clip !== b && window.__app.jointPosition('mouth') !== null, before), { timeout: 30_000 }).toBe(true);
      await settled(page);
    }
    // A 640 px tall view (4:3), as on a laptop.
    await page.evaluate(() => {
      const v = document.querySelector<HTMLCanvasElement>('#view')!;
      v.style.height = '640px';
      v.style.width = '853px';
    });
    await page.clock.runFor(100);
    const widths: Record<string, number> = {};
    for (const preset of ['Front', 'Hands', 'Face'] as const) {
      await page.getByRole('button', { name: preset, exact: true }).click();
      await page.clock.runFor(100);
      expect(await page.evaluate(() => document.querySelector<HTMLCanvasElement>('#view')!.clientHeight)).toBe(640);
      widths[preset] = await mouthWidth(page);
      if (preset === 'Face') await page.locator('.stage').screenshot({ path: `test-results/screens/camera-face-${who}.png` });
    }
    // The default signing view follows the signs (src/player/framing.ts): the sign at the forehead
    // (its touch, the last frame) and the one at the stomach (its middle) keep the mouth readable
    // and the hand, the face from the forehead to the chin in the picture.
    await page.getByRole('button', { name: 'Front', exact: true }).click();
    const outside: string[] = [];
    for (const [name, fsw] of [['forehead', FATHER], ['stomach', STOMACH]] as const) {
      await sign(page, fsw);
      const span = await page.evaluate(() => window.__app.playback.clip!.spans[0]!);
      await show(page, name === 'forehead' ? span.end - 1 : Math.floor((span.start + span.end) / 2));
      widths[`Front, sign at the ${name}`] = await mouthWidth(page);
      const at = await project(page, [...RIGHT_HAND, 'forehead', 'chin']);
      for (const [n, [x, y]] of Object.entries(at)) if (x < 0 || y < 0 || x > 853 || y > 640) outside.push(`${name}: ${n} at ${x.toFixed(0)},${y.toFixed(0)}`);
      await page.locator('.stage').screenshot({ path: `test-results/screens/front-640-${name}-${who}.png` });
    }
    console.log(`${who}: mouth width in a 640 px tall view (px): ${JSON.stringify(Object.fromEntries(Object.entries(widths).map(([k, w]) => [k, Math.round(w * 10) / 10])))}`);
    // The Front view as it was (12 cm over the head to the waist) drew ada's mouth 34 px wide and ben's 37.
    for (const [view, w] of Object.entries(widths)) expect(w, view).toBeGreaterThanOrEqual(40);
    expect(outside).toEqual([]);
  });
}
