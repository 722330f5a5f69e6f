import { expect, test, type Page } from '@playwright/test';
import { pauseClockSoon, settled, stubViteClient, warmUpApp } from './warm-up.ts';

// What the viewer frames. The front preset frames the signing space — the head, both elbows and the
// signing hands — so the hands are large, at a size that keeps the mouth readable (face.spec.ts): it
// follows the signs up and down (src/player/framing.ts), so the navel is at or under the bottom edge;
// the hands preset comes closer and keeps the face in the picture for signs made at the head. Points of the avatar are projected into the view by the
// app's own camera (window.__app.project); the top of the head, which is no joint, is read off the
// picture (the first row of the view that is not background).
//
// How large is large: the hand (its wrist and five fingertips, the two farthest apart as drawn) must
// span at least 19 % of the view's height — 120 px in a 640 px tall view. A finger is about a ninth of that length wide, so at
// 120 px each finger is some 13 px across: enough to tell fingers held together (B, U, H) from
// spread ones (V, W, 5), which at the old framing (about 95 px, whole arms' span on each side) blurred
// into one another. Time is Playwright's fake clock, as in app.spec.ts.

test.use({ viewport: { width: 1280, height: 1000 } });

const HAND_SPAN = 0.19; // of the view's height

// ASL "father" (the thumb of the open hand at the forehead) and a two-handed sign at the chest
// with both elbows out: flat hands, palms toward the signer and fingers up, moving apart 14 cm.
const FATHER = 'AS14c20S20600S30007M539x518S30007482x483S14c20516x468S20600491x471';
const WIDE = 'M560x560S2ff00482x483S15a00520x530S15a08455x530S22c06540x550S22c12440x550';

async function open(page: Page, fsw: string) {
  await stubViteClient(page);
  await page.clock.install();
  await page.goto(`/#fsw=${encodeURIComponent(fsw)}`);
  await page.waitForFunction(() => document.body.dataset.clip !== undefined && window.__app?.jointPosition('r_wrist') !== null, null, { timeout: 30_000 });
  await expect.poll(() => page.evaluate(() => window.__app.playback.clip?.spans.length ?? 0), { timeout: 30_000 }).toBeGreaterThan(0);
  await pauseClockSoon(page);
}

async function show(page: Page, preset: 'Front' | 'Side' | 'Hands', frame: number) {
  await page.getByRole('button', { name: preset, exact: true }).click();
  await page.getByRole('slider', { name: 'Timeline (frame)' }).fill(String(frame));
  await page.clock.runFor(100);
}

/** The view's size (CSS px) and where the named points are drawn in it. */
async function projected(page: Page, names: string[]) {
  return page.evaluate((names) => {
    const view = document.querySelector<HTMLCanvasElement>('#view')!;
    return { width: view.clientWidth, height: view.clientHeight, at: Object.fromEntries(names.map((n) => [n, window.__app.project(n)!])) };
  }, names);
}

/** Names of the points drawn outside the view (with a margin of `margin` px). */
const outside = (v: Awaited<ReturnType<typeof projected>>, margin = 0) =>
  Object.entries(v.at).flatMap(([n, [x, y]]) => (x < margin || y < margin || x > v.width - margin || y > v.height - margin ? [`${n} at ${x.toFixed(0)},${y.toFixed(0)}`] : []));

const HAND_POINTS = ['wrist', 'thumb_distal_tip', 'index_distal_tip', 'middle_distal_tip', 'ring_distal_tip', 'pinky_distal_tip'];
const handPoints = (side: 'l' | 'r') => HAND_POINTS.map((p) => `${side}_${p}`);
/** The hand's extent in the picture: the farthest apart two of its wrist and fingertips are drawn. */
const handSpan = (v: Awaited<ReturnType<typeof projected>>, side: 'l' | 'r') => {
  const points = handPoints(side).map((n) => v.at[n]!);
  return Math.max(...points.flatMap(([ax, ay]) => points.map(([bx, by]) => Math.hypot(bx - ax, by - ay))));
};

/** The first and last rows of the view (CSS px) where the avatar is drawn, not the background. */
async function figureRows(page: Page): Promise<{ top: number; bottom: number; height: number }> {
  return page.evaluate(() => {
    const view = document.querySelector<HTMLCanvasElement>('#view')!;
    const copy = document.createElement('canvas');
    copy.width = view.width;
    copy.height = view.height;
    const ctx = copy.getContext('2d')!;
    ctx.drawImage(view, 0, 0);
    const { data } = ctx.getImageData(0, 0, copy.width, copy.height);
    // The stage's background is #dfe4ea; the figure is anything clearly different from it.
    const figure = (row: number) => {
      for (let x = 0; x < copy.width; x++) {
        const i = (row * copy.width + x) * 4;
        if (Math.abs(data[i]! - 0xdf) + Math.abs(data[i + 1]! - 0xe4) + Math.abs(data[i + 2]! - 0xea) > 40) return true;
      }
      return false;
    };
    let top = 0;
    while (top < copy.height && !figure(top)) top++;
    let bottom = copy.height - 1;
    while (bottom > top && !figure(bottom)) bottom--;
    const scale = view.clientHeight / copy.height;
    return { top: top * scale, bottom: bottom * scale, height: view.clientHeight };
  });
}

test.beforeAll(({ browser }) => warmUpApp(browser));

for (const who of ['ada', 'ben'] as const) {
  test(`${who}, front: the head, both elbows and the hands fill the view, down to about the navel; the hands are large`, async ({ page }) => {
    await open(page, WIDE);
    if (who === 'ben') {
      const before = await page.evaluate(() => window.__app.playback.clip);
      await page.getByRole('combobox', { name: 'Avatar' }).selectOption('ben');
      await expect.poll(() => page.evaluate((b) => window.__app.playback.clip !== b && window.__app.jointPosition('r_wrist') !== null, before), { timeout: 30_000 }).toBe(true);
      await settled(page);
    }
    const span = await page.evaluate(() => window.__app.playback.clip!.spans[0]!);
    const names = ['forehead', 'chin', 'l_elbow', 'r_elbow', ...handPoints('l'), ...handPoints('r')];
    const frames = [span.start, Math.floor((span.start + span.end) / 2), span.end - 1];
    const spans: number[] = [];
    for (const [i, frame] of frames.entries()) {
      await show(page, 'Front', frame);
      const v = await projected(page, names);
      // Everything of the signing space is in the view, the elbows with a margin.
      expect(outside(v, 4), `frame ${frame}`).toEqual([]);
      spans.push(handSpan(v, 'r'), handSpan(v, 'l'));
      if (i === 1) await page.locator('.stage').screenshot({ path: `test-results/screens/camera-front-${who}.png` });
    }
    // The head is not cut at the top, and the view is not mostly empty above it.
    const rows = await figureRows(page);
    const v = await projected(page, ['navel']);
    console.log(`${who} front: view ${v.width}×${v.height} px, head top at ${rows.top.toFixed(0)} px, navel at ${v.at.navel![1].toFixed(0)} px, hands span ${spans.map((s) => s.toFixed(0)).join(', ')} px (≥ ${(HAND_SPAN * v.height).toFixed(0)})`);
    expect(rows.top).toBeGreaterThan(2);
    // Above it only the room a hand at the forehead needs (ABOVE_HEAD, 12 cm in stage.ts).
    expect(rows.top).toBeLessThan(0.16 * v.height);
    // The navel is near or under the bottom: the view spends no height on the legs.
    expect(v.at.navel![1]).toBeGreaterThan(0.9 * v.height);
    for (const s of spans) expect(s).toBeGreaterThan(HAND_SPAN * v.height);
  });
}

test('front follows the signs until the viewer turns the camera; it then stays where they put it, and Front follows again', async ({ page }) => {
  await open(page, FATHER);
  const span = await page.evaluate(() => window.__app.playback.clip!.spans[0]!);
  const mid = Math.floor((span.start + span.end) / 2);
  /** Where the navel is drawn at rest (frame 0) and in the middle of the sign (CSS px). */
  const navelAt = async () => {
    const at: number[][] = [];
    for (const frame of [0, mid]) {
      await page.getByRole('slider', { name: 'Timeline (frame)' }).fill(String(frame));
      await page.clock.runFor(100);
      at.push((await projected(page, ['navel'])).at.navel!);
    }
    return at;
  };
  await show(page, 'Front', 0);
  const following = await navelAt();
  // A sign at the forehead: the camera rises for it (framing.ts), so the body is drawn lower.
  expect(following[1]![1]! - following[0]![1]!).toBeGreaterThan(5);

  // An orbit drag on the view (more than a click's 5 px, so no replay).
  const box = (await page.locator('#view').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2, { steps: 6 });
  await page.mouse.up();
  await page.clock.runFor(100);
  const turned = await navelAt();
  // The view did turn: the shoulder, off the axis it turns about, is drawn elsewhere.
  const shoulder = (await projected(page, ['l_shoulder'])).at.l_shoulder!;
  await show(page, 'Front', mid);
  const shoulderFront = (await projected(page, ['l_shoulder'])).at.l_shoulder!;
  expect(Math.abs(shoulder[0]! - shoulderFront[0]!)).toBeGreaterThan(5);
  expect(Math.hypot(turned[1]![0]! - turned[0]![0]!, turned[1]![1]! - turned[0]![1]!)).toBeLessThan(0.5);

  const again = await navelAt();
  expect(Math.abs(again[0]![1]! - following[0]![1]!)).toBeLessThan(0.5);
  expect(Math.abs(again[1]![1]! - following[1]![1]!)).toBeLessThan(0.5);
});

test('hands: a sign at the forehead keeps the whole face in view, the hand larger than in front', async ({ page }) => {
  await open(page, FATHER);
  const span = await page.evaluate(() => window.__app.playback.clip!.spans[0]!);
  const names = ['forehead', 'nose_tip', 'mouth', 'chin', 'l_cheek', 'r_cheek', ...handPoints('r')];
  const spans: Record<string, number> = {};
  for (const preset of ['Front', 'Hands'] as const) {
    // The touch: the last frame of the sign, where the thumb is on the forehead.
    await show(page, preset, span.end - 1);
    const v = await projected(page, names);
    expect(outside(v, 4), preset).toEqual([]);
    spans[preset] = handSpan(v, 'r');
    await page.locator('.stage').screenshot({ path: `test-results/screens/camera-${preset.toLowerCase()}-father.png` });
  }
  const rows = await figureRows(page);
  console.log(`father: hand spans ${spans.Front!.toFixed(0)} px in front, ${spans.Hands!.toFixed(0)} px in hands; head top at ${rows.top.toFixed(0)} px`);
  // The top of the head is in the picture too.
  expect(rows.top).toBeGreaterThan(2);
  expect(spans.Hands!).toBeGreaterThan(spans.Front! * 1.15);
});

test('side: the head, the waist and the hands reaching forward are in view', async ({ page }) => {
  await open(page, WIDE);
  const span = await page.evaluate(() => window.__app.playback.clip!.spans[0]!);
  await show(page, 'Side', Math.floor((span.start + span.end) / 2));
  const v = await projected(page, ['forehead', 'chin', 'navel', ...handPoints('l'), ...handPoints('r')]);
  expect(outside(v, 4)).toEqual([]);
  expect((await figureRows(page)).top).toBeGreaterThan(2);
  await page.locator('.stage').screenshot({ path: 'test-results/screens/camera-side.png' });
});
