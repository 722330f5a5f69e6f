import { expect, test, type Page } from '@playwright/test';
import { stubViteClient } from './warm-up.ts';

// The exported files read back by real readers in Chromium: VRML97 in the x_ite browser.

const DEG = Math.PI / 180;
const angle = (a: number[], b: number[]) => 2 * Math.acos(Math.min(1, Math.abs(a[0]! * b[0]! + a[1]! * b[1]! + a[2]! * b[2]! + a[3]! * b[3]!)));


async function open(page: Page, query = ''): Promise<void> {
  await stubViteClient(page);
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`/tests/e2e/harness/x3d.html${query}`);
  await page.waitForFunction(() => document.body.dataset.ready === '1' || document.body.dataset.error !== undefined, null, { timeout: 90_000 });
  expect(await page.evaluate(() => document.body.dataset.error ?? null)).toBeNull();
  expect(errors).toEqual([]);
}

// The first page load lets Vite optimize dependencies (it reloads the page once if it finds new ones).
test.beforeAll(async ({ browser }) => {
  test.setTimeout(120_000);
  const page = await browser.newPage();
  await page.goto('/tests/e2e/harness/x3d.html');
  await page.waitForFunction(() => document.body?.dataset.ready === '1' || document.body?.dataset.error !== undefined, null, { timeout: 90_000 }).catch(() => undefined);
  await page.close();
});

for (const [format, title] of [['vrml', 'VRML97'], ['x3d', 'X3D (HAnimHumanoid with skinning)']] as const) test.describe(`${title} in x_ite`, () => {
  test.setTimeout(180_000);

  test('joint rotations read back from x_ite match the clip within 1° at sampled frames', async ({ page }) => {
    await open(page, `?format=${format}`);
    const { frameCount, animatedJoints } = await page.evaluate(() => ({ frameCount: window.x3dHarness.frameCount, animatedJoints: window.x3dHarness.animatedJoints }));
    expect(animatedJoints.length).toBeGreaterThan(10);
    expect(animatedJoints).toContain('r_shoulder');
    for (const f of [0, Math.floor(frameCount / 3), Math.floor((2 * frameCount) / 3), frameCount - 1]) {
      await page.evaluate((fr) => window.x3dHarness.setFrame(fr), f);
      const rotations = await page.evaluate((fr) => window.x3dHarness.rotations(fr), f);
      for (const r of rotations) expect(angle(r.read, r.expected), `${r.joint} at frame ${f}`).toBeLessThan(1 * DEG);
      for (const joint of ['r_wrist', 'l_wrist', 'r_index3', 'skullbase']) {
        const w = await page.evaluate(([j, fr]) => window.x3dHarness.world(j as string, fr as number), [joint, f] as const);
        expect(angle(w.read, w.expected), `${joint} world rotation at frame ${f} vs the three.js avatar`).toBeLessThan(1 * DEG);
      }
    }
  });

  test('the face moves: its points at the most expressive frame differ from the first frame', async ({ page }) => {
    await open(page, `?format=${format}`);
    await page.evaluate(() => window.x3dHarness.setFrame(0));
    const rest = await page.evaluate(() => window.x3dHarness.facePoints());
    expect(rest.length).toBeGreaterThan(0);
    const f = await page.evaluate(() => window.x3dHarness.faceFrame());
    await page.evaluate((fr) => window.x3dHarness.setFrame(fr), f);
    const moved = await page.evaluate(() => window.x3dHarness.facePoints());
    let most = 0;
    for (let i = 0; i < rest.length; i += 3) most = Math.max(most, Math.hypot(moved[i]! - rest[i]!, moved[i + 1]! - rest[i + 1]!, moved[i + 2]! - rest[i + 2]!));
    // VRML: metres, a visible millimetre at least; X3D: a displacer's weight (0–1) changes by 0.05.
    expect(most).toBeGreaterThan(format === 'vrml' ? 0.001 : 0.05);
  });

  test('clicking the avatar starts the animation (TouchSensor → TimeSensor)', async ({ page }) => {
    await open(page, `?format=${format}`);
    expect(await page.evaluate(() => window.x3dHarness.clockActive())).toBe(false);
    const box = (await page.locator('#world').boundingBox())!;
    await page.mouse.click(box.x + box.width / 2, box.y + box.height * 0.45);
    await expect.poll(() => page.evaluate(() => window.x3dHarness.clockActive()), { timeout: 5000 }).toBe(true);
    await page.locator('#world').screenshot({ path: `test-results/screens/export-${format}-x_ite.png` });
  });
});

// The seams of the VRML97 split at a bent pose, in x_ite: ASL sorry (fist: fingers closed, rubbing the
// chest: elbow bent), made in Node by the same exporter the page uses.
test.describe('VRML97 seams in x_ite', () => {
  test.setTimeout(240_000);
  const SORRY = 'M518x530S1f700494x500S21100484x492'; // as in harness/vrml-seams-node.ts

  /** The sign exported in Node (tests/e2e/harness/vrml-seams-node.ts, run by tsx). */
  async function nodeExport(seams: 'keyed' | 'rigid'): Promise<{ wrl: string; bent: number; last: number; wrist: number[]; elbow: number[]; elbowAngle: number }> {
    const { execFileSync } = await import('node:child_process');
    return JSON.parse(execFileSync('npx', ['tsx', 'tests/e2e/harness/vrml-seams-node.ts', seams], { maxBuffer: 256 * 1024 * 1024, encoding: 'utf8' }));
  }

  /** A CoordinateInterpolator's value at fraction t, linear between keys (VRML97). */
  function coordinatesAt(wrl: string, name: string, t: number): number[] {
    const m = new RegExp(`DEF ${name} CoordinateInterpolator \\{ key \\[ ([^\\]]*) \\] keyValue \\[ ([^\\]]*) \\]`).exec(wrl)!;
    const key = m[1]!.trim().split(/\s+/).map(Number);
    const all = m[2]!.trim().split(/[\s,]+/).map(Number);
    const n = all.length / key.length;
    let i = 0;
    while (i < key.length - 2 && key[i + 1]! < t) i++;
    const u = key.length < 2 ? 0 : Math.min(1, Math.max(0, (t - key[i]!) / (key[i + 1]! - key[i]!)));
    return Array.from({ length: n }, (_, k) => all[i * n + k]! + (all[Math.min(i + 1, key.length - 1) * n + k]! - all[i * n + k]!) * u);
  }

  /** Loads a world made in Node into the page's x_ite, with close-up Viewpoints: in front of the right
   * wrist, and from the avatar's right side (turned −90° about y) at the right elbow. */
  async function show(page: Page, { wrl, wrist, elbow }: { wrl: string; wrist: number[]; elbow: number[] }) {
    const closeup = `DEF seam_closeup Viewpoint { description "right hand" position ${wrist[0]} ${wrist[1]} ${wrist[2]! + 0.25} }\n` +
      `DEF seam_side Viewpoint { description "right elbow from the side" position ${elbow[0]! - 0.45} ${elbow[1]} ${elbow[2]} orientation 0 1 0 -1.5708 }\n`;
    await page.evaluate(async (text) => {
      const browser = (window as unknown as { X3D: { getBrowser(s: string): { createX3DFromString(t: string): Promise<unknown>; replaceWorld(s: unknown): Promise<void> } } }).X3D.getBrowser('#world');
      await browser.replaceWorld(await browser.createX3DFromString(text));
    }, wrl + closeup);
  }

  /** Sets every interpolator of a world to fraction t and lets x_ite route the values (two frames). */
  const setFraction = (page: Page, wrl: string, t: number) => page.evaluate(async ([names, fraction]) => {
    const scene = (window as unknown as { X3D: { getBrowser(s: string): { currentScene: { getNamedNode(n: string): Record<string, unknown> } } } }).X3D.getBrowser('#world').currentScene;
    for (const n of names as string[]) scene.getNamedNode(n).set_fraction = fraction;
    for (let i = 0; i < 2; i++) await new Promise((r) => requestAnimationFrame(r));
  }, [[...wrl.matchAll(/DEF (\w+) \w+Interpolator/g)].map((m) => m[1]!), t] as const);

  const view = (page: Page, name: string | null) => page.evaluate((n) => {
    const scene = (window as unknown as { X3D: { getBrowser(s: string): { currentScene: { getNamedNode(n: string): Record<string, unknown> } } } }).X3D.getBrowser('#world').currentScene;
    if (n) scene.getNamedNode(n).set_bind = true;
  }, name);
  /** Binds the named Viewpoint, lets x_ite draw twice and saves the picture. */
  const snapshot = async (page: Page, viewpoint: string, file: string) => {
    await view(page, viewpoint);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await page.locator('#world').screenshot({ path: `test-results/screens/${file}.png` });
  };

  test('at the most bent frame a seam point x_ite holds is where Node keyed it; screenshots of the bent arm, keyed and rigid', async ({ page }) => {
    const keyed = await nodeExport('keyed');
    expect(keyed.elbowAngle).toBeGreaterThan(60 * DEG);
    await open(page, `?format=vrml&fsw=${encodeURIComponent(SORRY)}`);
    // The page made the same file from the same sign.
    expect(await page.evaluate(() => window.x3dHarness.size)).toBe(keyed.wrl.length);
    await show(page, keyed);
    const t = keyed.bent / keyed.last;
    await setFraction(page, keyed.wrl, t);
    // The seam point that moves most between the first frame and this one.
    let best = { name: '', coord: '', index: -1, moved: 0, expected: [] as number[] };
    for (const m of keyed.wrl.matchAll(/DEF (seam_(\d+)) CoordinateInterpolator/g)) {
      const at = coordinatesAt(keyed.wrl, m[1]!, t);
      const start = coordinatesAt(keyed.wrl, m[1]!, 0);
      for (let i = 0; i < at.length; i += 3) {
        const moved = Math.hypot(at[i]! - start[i]!, at[i + 1]! - start[i + 1]!, at[i + 2]! - start[i + 2]!);
        if (moved > best.moved) best = { name: m[1]!, coord: `seam_coord_${m[2]}`, index: i / 3, moved, expected: at.slice(i, i + 3) };
      }
    }
    expect(best.moved, 'a seam point moves in its segment').toBeGreaterThan(0.005);
    const read = await page.evaluate(([coord, index]) => {
      const scene = (window as unknown as { X3D: { getBrowser(s: string): { currentScene: { getNamedNode(n: string): { point: { x: number; y: number; z: number }[] } } } } }).X3D.getBrowser('#world').currentScene;
      const p = scene.getNamedNode(coord as string).point[index as number]!;
      return [p.x, p.y, p.z];
    }, [best.coord, best.index] as const);
    for (let k = 0; k < 3; k++) expect(Math.abs(read[k]! - best.expected[k]!), `${best.coord}[${best.index}] axis ${k} at frame ${keyed.bent}`).toBeLessThan(1e-5);
    await page.locator('#world').screenshot({ path: 'test-results/screens/export-vrml-seams-bent.png' });
    await snapshot(page, 'seam_closeup', 'export-vrml-seams-bent-closeup');
    await snapshot(page, 'seam_side', 'export-vrml-seams-bent-side');
    // The same pose with rigid segments, for comparison (its seams open at the elbow, wrist, knuckles).
    const rigid = await nodeExport('rigid');
    await show(page, rigid);
    await setFraction(page, rigid.wrl, rigid.bent / rigid.last);
    await snapshot(page, 'seam_closeup', 'export-vrml-seams-bent-closeup-rigid');
    await snapshot(page, 'seam_side', 'export-vrml-seams-bent-side-rigid');
  });
});

declare global {
  interface Window {
    x3dHarness: {
      frameCount: number;
      animatedJoints: string[];
      size: number;
      setFrame(f: number): Promise<void>;
      rotations(f: number): { joint: string; read: number[]; expected: number[] }[];
      world(joint: string, f: number): { read: number[]; expected: number[] };
      facePoints(): number[];
      faceFrame(): number;
      clockActive(): boolean;
    };
  }
}

test.describe('Save as in the app', () => {
  test.setTimeout(180_000);

  async function openApp(page: Page, text = 'hello my') {
    await stubViteClient(page);
    await page.goto(`/#text=${encodeURIComponent(text)}`);
    await page.waitForFunction(() => document.body.dataset.clip !== undefined && window.__app?.jointPosition('r_wrist') != null, null, { timeout: 90_000 });
  }

  async function saved(page: Page, label: string, file: string): Promise<Buffer> {
    await page.getByRole('button', { name: label, exact: true }).click();
    await expect(page.locator('#export-text')).toHaveText(new RegExp(`^${file.replace('.', '\\.')} is ready: [\\d.]+ (B|kB|MB)\\.$`), { timeout: 60_000 });
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: `Save ${file}` }).click()]);
    expect(download.suggestedFilename()).toBe(file);
    return Buffer.concat(await (await download.createReadStream()).toArray());
  }

  test('VRML, X3D, BAP, FAP, glTF and BVH: named from the glosses, size shown before saving', async ({ page }) => {
    // The face morphs (fetched after the first draw) held back until the first export is asked for:
    // the export waits for them, so the files carry the face.
    let release!: () => void;
    const held = new Promise<void>((r) => (release = r));
    await page.route('**/avatars/ada.morphs.bin', async (route) => {
      await held;
      await route.continue();
    });
    await openApp(page);
    expect(await page.evaluate(() => document.querySelector('#export-progress')!.hasAttribute('hidden'))).toBe(true);
    await page.getByRole('button', { name: 'VRML', exact: true }).click();
    await expect(page.locator('#export-progress')).toBeVisible(); // the export has started
    release();
    await expect(page.locator('#export-text')).toHaveText(/is ready/, { timeout: 60_000 });
    await page.locator('#export-progress').locator('..').screenshot({ path: 'test-results/screens/export-save-as.png' });
    const wrl = (await saved(page, 'VRML', 'hello-my.wrl')).toString();
    expect(wrl.startsWith('#VRML V2.0 utf8\n')).toBe(true);
    expect(wrl).toContain('DEF hanim_touch TouchSensor');
    const bap = (await saved(page, 'BAP', 'hello-my.bap')).toString();
    const fap = (await saved(page, 'FAP', 'hello-my.fap')).toString();
    const [, bapName, bapRate, bapFrames] = bap.split('\n')[0]!.split(' ');
    const [, fapName, fapRate, fapFrames] = fap.split('\n')[0]!.split(' ');
    expect([bapName, fapName]).toEqual(['hello-my.bap', 'hello-my.fap']);
    expect(fapRate).toBe(bapRate);
    expect(fapFrames).toBe(bapFrames);
    expect(Number(bapFrames)).toBe(await page.evaluate(() => window.__app.state.frameCount));
    const x3d = (await saved(page, 'X3D', 'hello-my.x3d')).toString();
    expect(x3d).toContain('<HAnimHumanoid ');
    const bvh = (await saved(page, 'BVH', 'hello-my.bvh')).toString();
    expect(bvh).toMatch(/^HIERARCHY\nROOT HumanoidRoot\n/);
    expect(bvh).toContain(`Frames: ${bapFrames}\n`);
    const glb = await saved(page, 'glTF', 'hello-my.glb');
    expect(glb.readUInt32LE(0)).toBe(0x46546c67); // 'glTF'
    expect(glb.readUInt32LE(8)).toBe(glb.length);
    // The face morphs the app attaches after the first draw (public/avatars/ada.morphs.bin) are in the file.
    const json = JSON.parse(glb.subarray(20, 20 + glb.readUInt32LE(12)).toString()) as { meshes: { extras?: { targetNames?: string[] } }[] };
    expect(json.meshes.flatMap((m) => m.extras?.targetNames ?? []), 'morph targets of the exported glTF').toContain('jawOpen');
  });

  /** Records every value the export bar shows (the value attribute reflects bar.value). */
  const watchBar = (page: Page) =>
    page.evaluate(() => {
      const bar = document.querySelector<HTMLProgressElement>('#export-bar')!;
      const w = window as unknown as { barValues: number[] };
      w.barValues = [];
      new MutationObserver(() => bar.hasAttribute('value') && w.barValues.push(bar.value)).observe(bar, { attributes: true, attributeFilter: ['value'] });
    });
  const barValues = (page: Page) => page.evaluate(() => (window as unknown as { barValues: number[] }).barValues);

  test('the bar shows the Worker\'s progress: it advances through fractions to the end, and the page draws frames meanwhile', async ({ page }) => {
    await openApp(page);
    await watchBar(page);
    await page.getByRole('button', { name: 'VRML', exact: true }).click();
    // Mid-export the page still answers and draws (the export runs in the Worker).
    await expect.poll(async () => (await barValues(page)).length, { timeout: 30_000 }).toBeGreaterThan(0);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(r)));
    await expect(page.locator('#export-text')).toHaveText(/^hello-my\.wrl is ready/, { timeout: 60_000 });
    const values = await barValues(page);
    const between = values.filter((v) => v > 0 && v < 1);
    expect(between.length, `bar values ${values.join(' ')}`).toBeGreaterThan(10); // 1 % steps: many in between
    for (let i = 1; i < values.length; i++) expect(values[i]!).toBeGreaterThan(values[i - 1]!);
    expect(values.at(-1)).toBe(1);
  });

  test('an export can be cancelled: the Worker\'s work is ended, nothing is saved, the next export works', async ({ page }) => {
    // A long text (one sentence twelve times): its VRML takes seconds, long enough to cancel midway.
    await openApp(page, Array(12).fill('hello my name is you thank you please').join(' '));
    let downloads = 0;
    page.on('download', () => downloads++);
    const engineWorkers = () => page.workers().filter((w) => w.url().includes('worker'));
    expect(engineWorkers()).toHaveLength(1);
    const busy = engineWorkers()[0]!;
    const ended = new Promise<void>((r) => busy.once('close', () => r()));
    await watchBar(page);
    await page.getByRole('button', { name: 'VRML', exact: true }).click();
    await expect.poll(async () => (await barValues(page)).length, { timeout: 30_000 }).toBeGreaterThan(0);
    await page.locator('#export-cancel').click();
    const at = (await barValues(page)).at(-1)!;
    expect(at, 'cancelled midway').toBeLessThan(1);
    await expect(page.locator('#export-progress')).toBeHidden();
    // The Worker running the export was terminated (its work stopped), within 10 s.
    await Promise.race([ended, new Promise((_, fail) => setTimeout(() => fail(new Error('the busy Worker was not ended by Cancel')), 10_000))]);
    const shown = (await barValues(page)).length;
    await page.waitForTimeout(1000);
    expect((await barValues(page)).length, 'no progress after cancel').toBe(shown);
    await expect(page.locator('#export-progress')).toBeHidden();
    expect(downloads).toBe(0);
    // The page stays responsive and a fresh Worker makes the next file.
    expect(await page.evaluate(() => new Promise<number>((r) => requestAnimationFrame(r)))).toBeGreaterThan(0);
    await expect.poll(() => engineWorkers().length).toBe(1);
    expect(engineWorkers()[0]).not.toBe(busy);
    await page.getByRole('button', { name: 'BVH', exact: true }).click();
    await expect(page.locator('#export-text')).toHaveText(/\.bvh is ready/, { timeout: 60_000 });
    const file = /^(\S+\.bvh) is ready/.exec((await page.locator('#export-text').textContent())!)![1]!;
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: `Save ${file}` }).click()]);
    expect(Buffer.concat(await (await download.createReadStream()).toArray()).toString()).toMatch(/^HIERARCHY\n/);
    expect(downloads).toBe(1);
    expect(await page.locator('#status').textContent()).not.toMatch(/stopped|restarted|started again/);
  });

  test('Video: a WebM of the clip\'s duration (±1 frame) that Chromium plays', async ({ page }) => {
    await openApp(page);
    const { frameCount, frameRate } = await page.evaluate(() => ({ frameCount: window.__app.state.frameCount, frameRate: window.__app.playback.clip!.frameRate }));
    const webm = await saved(page, 'Video', 'hello-my.webm');
    expect(webm.length).toBeGreaterThan(1000);
    // Played in a blank page: the app's CSP (media-src 'self') rightly refuses blob: media.
    const player = await page.context().newPage();
    const { duration, width, moved } = await player.evaluate(async (b64) => {
      const video = document.createElement('video');
      video.muted = true;
      video.src = URL.createObjectURL(new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'video/webm' }));
      await new Promise((r, j) => ((video.onloadedmetadata = r), (video.onerror = () => j(new Error('Chromium cannot read the video')))));
      // Decoded pictures at the start and two thirds in differ: the avatar moves in the video.
      const canvas = document.createElement('canvas');
      canvas.width = video.videoWidth;
      canvas.height = video.videoHeight;
      const ctx = canvas.getContext('2d')!;
      const picture = async (t: number) => {
        video.currentTime = t;
        await new Promise((r) => (video.onseeked = r));
        ctx.drawImage(video, 0, 0);
        return ctx.getImageData(0, 0, canvas.width, canvas.height).data;
      };
      const a = await picture(0);
      const b = await picture((video.duration * 2) / 3);
      let moved = 0;
      for (let i = 0; i < a.length; i += 4) if (Math.abs(a[i]! - b[i]!) > 40) moved++;
      await video.play();
      video.pause();
      return { duration: video.duration, width: video.videoWidth, moved: moved / (a.length / 4) };
    }, webm.toString('base64'));
    expect(width).toBeGreaterThan(100);
    expect(moved).toBeGreaterThan(0.001); // a share of the pixels: the arms moved
    // N frames of 1/frameRate each.
    const seconds = frameCount / frameRate;
    expect(Math.abs(duration - seconds), `video ${duration} s, clip ${seconds} s`).toBeLessThanOrEqual(1 / frameRate);
  });
});
