// The list of signs read: each drawn in SignWriting with its gloss (or its FSW when it has none),
// built a slice per task (chunks.ts); while the clip plays, the sign being signed is highlighted and
// scrolled into view. What an item says and when the highlight moves are plain functions and data
// (tests/unit/app/sign-list.test.ts); glosses may come from untrusted files: text only.
import { formatFsw } from '../notation/format.ts';
import type { Sign } from '../notation/types.ts';
import { renderInChunks } from './chunks.ts';

/** The name of sign `index` (timeline marks, the player): its gloss, or 'sign N'; '' past the end. */
export function glossOf(signs: readonly Sign[], index: number): string {
  const s = signs[index];
  return s ? (s.gloss ?? `sign ${index + 1}`) : '';
}

/** What a list item carries: the sign's FSW (data-fsw) and the text under its picture. */
export function signEntry(sign: Sign): { fsw: string; label: string } {
  const fsw = formatFsw(sign);
  return { fsw, label: sign.gloss ?? fsw };
}

/** Which sign is highlighted: -1 for none; `forget()` (a new clip) makes the next frame's sign,
 * even the same index, highlight again, since the list may have been built anew. */
export class Highlight {
  private shown = -1;
  /** True when `sign` is not the one shown, which it is from now on. */
  moveTo(sign: number): boolean {
    if (sign === this.shown) return false;
    this.shown = sign;
    return true;
  }
  forget(): void {
    this.shown = -2;
  }
}

export interface SignList {
  /** Builds the list; resolves true when all are drawn, false when a newer list took over. */
  render(signs: readonly Sign[], picture: (sign: Sign) => SVGSVGElement, current: () => boolean): Promise<boolean>;
  /** Highlights sign `sign` (-1: none), scrolled into view while `playing`. */
  show(sign: number, playing: boolean): void;
  /** A new clip: the next show() highlights again. */
  forget(): void;
}

export function signList(list: HTMLOListElement): SignList {
  const highlight = new Highlight();
  let highlighted: Element | undefined;
  /** After the frame is drawn, when the page's layout is there to read (reading it in the frame,
   * just after the highlight moved, would make the browser lay the page out for it). */
  const scrollTo = (item: Element) =>
    setTimeout(() => {
      if (item === highlighted && list.scrollHeight > list.clientHeight) item.scrollIntoView({ block: 'nearest' });
    });
  return {
    render: (signs, picture, current) =>
      renderInChunks(
        list,
        signs,
        (sign, index) => {
          const { fsw, label } = signEntry(sign);
          const item = document.createElement('li');
          item.dataset.fsw = fsw;
          item.dataset.index = String(index);
          item.append(picture(sign));
          const gloss = document.createElement('div');
          gloss.className = 'gloss';
          gloss.textContent = label;
          item.append(gloss);
          return item;
        },
        current,
      ),
    show(sign, playing) {
      if (!highlight.moveTo(sign)) return;
      highlighted?.classList.remove('current');
      highlighted?.removeAttribute('aria-current');
      highlighted = sign >= 0 ? list.children[sign] : undefined;
      if (!highlighted) return;
      highlighted.classList.add('current');
      highlighted.setAttribute('aria-current', 'step');
      if (playing) scrollTo(highlighted);
    },
    forget: () => highlight.forget(),
  };
}
