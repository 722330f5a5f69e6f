// The "Save as" buttons for the signs themselves (data-save: fsw, swml, svg, png): the file is made
// from the signs read (export.ts, loaded on first use) and named from their glosses.
import type { Sign } from '../notation/types.ts';
import { later } from './later.ts';

/** The file name's stem: up to four glosses joined by '-', letters and digits of any script kept,
 * anything else '_'. Example: baseName([{ gloss: 'hello' }, { gloss: 'my name' }]) → 'hello-my_name' */
export function baseName(signs: readonly Pick<Sign, 'gloss'>[]): string {
  return (signs.map((s) => s.gloss).filter(Boolean).slice(0, 4).join('-') || 'signs').replace(/[^\p{L}\p{N}-]+/gu, '_');
}

/** Wires every [data-save] button under `root`; `say` is the page's status line. */
export function setupSignSaving(root: ParentNode, signs: () => readonly Sign[], say: (text: string) => void): void {
  for (const button of root.querySelectorAll<HTMLButtonElement>('[data-save]'))
    button.addEventListener('click', async () => {
      const shown = signs();
      if (shown.length === 0) return say('No sign to save.');
      const kind = button.dataset.save;
      const name = `${baseName(shown)}.${kind}`;
      const { download, toFsw, toSwml, toSvg, toPng } = await later.exports();
      if (kind === 'fsw') download(name, toFsw(shown));
      else if (kind === 'swml') download(name, toSwml(shown), 'application/xml');
      else if (kind === 'svg') download(name, toSvg(shown), 'image/svg+xml');
      else download(name, await toPng(shown));
      say(`Saved ${name}.`);
    });
}
