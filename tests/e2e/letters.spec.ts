import { mkdirSync, writeFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { ALPHABET_ASE, type AlphabetRow } from '../../tables/alphabet-ase.ts';
import { ALPHABET_GSS } from '../../tables/alphabet-gss.ts';

// A contact sheet of both bundled manual alphabets as the avatar signs them: each letter synthesized
// (as a fingerspelled letter, at the spelling place) in the page, its first frame posed in Chromium through
// the avatar harness and photographed close up from in front, then all of them on one page:
// test-results/screens/letters-ase.png and letters-gss.png: for each letter the symbol as written, the
// avatar from in front as a viewer facing the signer sees it, and the harness's close-up. They are for
// looking at: each letter must read as that letter to a signer.

const AVATAR = 'ada';
const CELL = 300; // px, one letter's picture

/** The dev server's client reloads the page whenever a watched file changes; other work in the tree
 * must not restart a sheet half way, so the page gets a client that does nothing. */
const QUIET_VITE_CLIENT = `const hot = { accept() {}, acceptExports() {}, dispose() {}, prune() {}, invalidate() {}, on() {}, off() {}, send() {}, data: {} };
export const createHotContext = () => hot;
export const updateStyle = () => {};
export const removeStyle = () => {};
export const injectQuery = (url) => url;`;

async function open(page: Page): Promise<void> {
  await page.route('**/@vite/client', (route) => route.fulfill({ contentType: 'text/javascript', body: QUIET_VITE_CLIENT }));
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  const ready = async () => {
    await page.waitForFunction(() => document.body.dataset.ready === '1' || document.body.dataset.error !== undefined, null, { timeout: 45_000 });
    expect(await page.evaluate(() => document.body.dataset.error ?? null)).toBeNull();
  };
  await page.goto(`/tests/e2e/harness/avatar.html?avatar=${AVATAR}`);
  await ready();
  // The first import of the synthesis modules may make the dev server optimise a dependency and
  // reload the page: synthesize once, and wait for the reloaded page if it did.
  try {
    await letterPose(page, ALPHABET_ASE[0]![1]);
  } catch {
    await page.waitForLoadState('load');
    await ready();
  }
  expect(errors).toEqual([]);
}

/** One letter's first frame, synthesized in the page (the library as the app runs it) for the
 * avatar's skeleton, as the harness poses it: BAP names in degrees (translations in mm). */
async function letterPose(page: Page, fsw: string): Promise<Record<string, number>> {
  return page.evaluate(
    async ({ fsw, avatar }) => {
      const { parseNotation } = await import(/* @vite-ignore */ '/src/notation/index.ts' as string);
      const { synthesize } = await import(/* @vite-ignore */ '/src/keyframes/synthesize.ts' as string);
      const { skeletonFromProfile } = await import(/* @vite-ignore */ '/src/avatar/profile.ts' as string);
      const { BAPS } = await import(/* @vite-ignore */ '/tables/bap.ts' as string);
      const profile = await (await fetch(`/avatars/${avatar}.json`)).json();
      const clip = synthesize(parseNotation(fsw).signs, { skeleton: skeletonFromProfile(profile), roles: ['letter'], holdFrames: 0 });
      const span = clip.spans[0];
      if (!span) throw new Error(`${fsw}: ${clip.diagnostics.map((d: { message: string }) => d.message).join('; ')}`);
      const pose: Record<string, number> = {};
      for (const bap of BAPS as { id: number; name: string; unit: string }[]) {
        const value = clip.bap[span.start * 186 + bap.id - 1];
        if (value !== 0) pose[bap.name] = bap.unit === 'mm' ? value : (value * 1e-5 * 180) / Math.PI;
      }
      return pose;
    },
    { fsw, avatar: AVATAR },
  );
}

async function sheet(page: Page, language: string, rows: readonly AlphabetRow[]): Promise<void> {
  await open(page);
  await page.evaluate((size) => window.avatarHarness.view('hand-r', size, size), CELL);
  const cells: { label: string; fsw: string; png: string }[] = [];
  for (const [char, fsw] of rows) {
    if (/\d/.test(char)) continue;
    const pose = await letterPose(page, fsw);
    await page.evaluate((p) => window.avatarHarness.pose(p), pose);
    expect(await page.evaluate(() => window.avatarHarness.coverage()), char).toBeGreaterThan(0.05);
    const png = await page.locator('#view').screenshot();
    const hand = fsw.match(/S1[0-9a-f]{2}[0-5][0-9a-f]|S20[0-4][0-5][0-9a-f]/)?.[0] ?? '';
    cells.push({ label: `${char.toUpperCase()}  ${hand}`, fsw, png: png.toString('base64') });
  }
  // One page of figures, photographed whole: the letter as written (drawn by the SignWriting font,
  // served by the dev server) beside the avatar's. Labels are set as text, never as markup.
  const sheetPage = await page.context().newPage();
  await sheetPage.route('**/@vite/client', (route) => route.fulfill({ contentType: 'text/javascript', body: QUIET_VITE_CLIENT }));
  await sheetPage.setViewportSize({ width: 3 * (2 * CELL + 130), height: 400 });
  await sheetPage.goto('/tests/e2e/harness/engine.html');
  const fronts = await sheetPage.evaluate(async ({ list, size, avatarName }) => {
    for (const [family, file] of [['SuttonSignWritingLine', 'Line'], ['SuttonSignWritingFill', 'Fill']] as const) {
      document.fonts.add(await new FontFace(family, `url(/node_modules/@sutton-signwriting/font-ttf/font/SuttonSignWriting${file}.ttf)`).load());
    }
    const ttf = (await import(/* @vite-ignore */ '/node_modules/@sutton-signwriting/font-ttf/index.mjs' as string)) as { fsw: { signSvg: (fsw: string) => string } };
    // The front view: what a viewer facing the signer sees, from 1.5 m at chin height, framed on the
    // hand (the harness's close-up looks from 0.2–0.6 m and a little above).
    const three = await import(/* @vite-ignore */ '/node_modules/three/build/three.module.js' as string);
    const { loadAvatar } = await import(/* @vite-ignore */ '/src/avatar/load.ts' as string);
    const { lightForSigning } = await import(/* @vite-ignore */ '/src/player/stage.ts' as string);
    const { parseNotation } = await import(/* @vite-ignore */ '/src/notation/index.ts' as string);
    const { synthesize } = await import(/* @vite-ignore */ '/src/keyframes/synthesize.ts' as string);
    const { handshapeOf } = await import(/* @vite-ignore */ '/src/interpret/handshape.ts' as string);
    const [glb, profile] = await Promise.all([fetch(`/avatars/${avatarName}.glb`).then((r) => r.arrayBuffer()), fetch(`/avatars/${avatarName}.json`).then((r) => r.json())]);
    const avatar = await loadAvatar(glb, profile, { file: (uri: string) => fetch(`/avatars/${uri}`).then((r) => r.arrayBuffer()) });
    const scene = new three.Scene();
    scene.background = new three.Color(0xd9dde3);
    lightForSigning(scene);
    scene.add(avatar.scene);
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = size;
    const renderer = new three.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    renderer.outputColorSpace = three.SRGBColorSpace;
    const camera = new three.PerspectiveCamera(14, 1, 0.05, 10);
    const front = (fsw: string) => {
      const clip = synthesize(parseNotation(fsw).signs, { skeleton: avatar.skeleton, roles: ['letter'], holdFrames: 0 });
      avatar.reset();
      avatar.applyFrame(clip, clip.spans[0].start);
      const hand = new three.Vector3().fromArray(avatar.jointPosition('r_palm')).lerp(new three.Vector3().fromArray(avatar.jointPosition('r_middle1')), 0.5);
      camera.position.set(0, avatar.jointPosition('chin')[1], 1.5);
      camera.lookAt(hand);
      renderer.render(scene, camera);
      return canvas.toDataURL('image/png');
    };
    document.body.replaceChildren();
    document.body.style.cssText = 'margin:0;background:#fff;font:16px sans-serif;display:flex;flex-wrap:wrap';
    const out: { label: string; fsw: string; png: string; fingers: Record<string, string>; thumb: string }[] = [];
    for (const c of list) {
      const figure = document.createElement('figure');
      figure.style.cssText = 'margin:4px;display:flex;flex-direction:column;align-items:center';
      const row = document.createElement('div');
      row.style.cssText = 'display:flex;align-items:center;gap:6px';
      const svg = new DOMParser().parseFromString(ttf.fsw.signSvg(c.fsw), 'image/svg+xml').documentElement;
      svg.setAttribute('width', '100');
      svg.removeAttribute('height');
      const seen = document.createElement('img');
      seen.src = front(c.fsw);
      const base = parseInt(/S(1[0-9a-f]{2}|20[0-4])/.exec(c.fsw)![1]!, 16);
      const shape = handshapeOf(base) as { fingers: Record<string, { state: string }>; thumb: { state: string } };
      out.push({ label: c.label, fsw: c.fsw, png: seen.src, fingers: Object.fromEntries(Object.entries(shape.fingers).map(([f, p]) => [f, p.state])), thumb: shape.thumb.state });
      const img = document.createElement('img');
      img.src = `data:image/png;base64,${c.png}`;
      row.append(document.importNode(svg, true), seen, img);
      const caption = document.createElement('figcaption');
      caption.textContent = c.label;
      figure.append(row, caption);
      document.body.append(figure);
    }
    return out;
  }, { list: cells, size: CELL, avatarName: AVATAR });
  // Each front view on its own, with the shape the table gives, for an independent reader
  // (scripts/letters-mediapipe.py).
  mkdirSync('test-results/screens/letters', { recursive: true });
  const manifest = fronts.map((f, i) => {
    const file = `${language}-${String(i + 1).padStart(2, '0')}.png`;
    writeFileSync(`test-results/screens/letters/${file}`, Buffer.from(f.png.split(',')[1]!, 'base64'));
    return { letter: f.label.split(' ')[0], fsw: f.fsw, file, fingers: f.fingers, thumb: f.thumb };
  });
  writeFileSync(`test-results/screens/letters/${language}.json`, JSON.stringify(manifest, null, 1));
  await sheetPage.screenshot({ path: `test-results/screens/letters-${language}.png`, fullPage: true });
  await sheetPage.close();
}

test('ASL manual alphabet: every letter, close up from in front', async ({ page }) => {
  test.setTimeout(180_000);
  await sheet(page, 'ase', ALPHABET_ASE);
});

test('Greek manual alphabet: every letter, close up from in front', async ({ page }) => {
  test.setTimeout(180_000);
  await sheet(page, 'gss', ALPHABET_GSS);
});

test('a fingerspelled letter is made beside the shoulder (full view)', async ({ page }) => {
  await open(page);
  await page.evaluate(() => window.avatarHarness.view('full', 720, 960));
  await page.evaluate((p) => window.avatarHarness.pose(p), await letterPose(page, ALPHABET_ASE[0]![1]));
  await page.locator('#view').screenshot({ path: 'test-results/screens/letters-place.png' });
});
