// Long lists (hundreds of terms or signs) are built a slice per task, so the page keeps answering
// input while they appear. A newer render cancels an older one through isCurrent.

/** Items built per task; each sign picture costs ~0.1–0.5 ms. */
const CHUNK = 20;

// A message round trip rather than setTimeout: it yields to input and rendering without the 4 ms
// clamp, and a test's fake clock does not hold it back. Posted from an animation frame callback,
// its task runs after that frame's style, layout and paint (player.ts: frameRendered).
const channel = new MessageChannel();
const waiting: (() => void)[] = [];
channel.port1.onmessage = () => waiting.shift()?.();
export const yieldToPage = (): Promise<void> =>
  new Promise<void>((resolve) => {
    waiting.push(resolve);
    channel.port2.postMessage(0);
  });

/** Replaces the list's children with build(item) for every item; resolves true when done, false
 * when a newer render took over. Example: await renderInChunks(ol, ['a'], (t) => li(t), () => true) → true */
export async function renderInChunks<T>(list: HTMLElement, items: readonly T[], build: (item: T, index: number) => HTMLElement, isCurrent: () => boolean): Promise<boolean> {
  list.replaceChildren();
  // Long lists skip layout of what is scrolled away (content-visibility in app.css).
  list.classList.toggle('long', items.length > 60);
  for (let start = 0; start < items.length; start += CHUNK) {
    if (start > 0) {
      await yieldToPage();
      if (!isCurrent()) return false;
    }
    const fragment = document.createDocumentFragment();
    for (let i = start; i < Math.min(items.length, start + CHUNK); i++) fragment.append(build(items[i]!, i));
    list.append(fragment);
  }
  return isCurrent();
}
