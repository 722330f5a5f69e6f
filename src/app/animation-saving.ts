// The "Save as" buttons for the animation (data-export: VRML, X3D, BAP, FAP, glTF, BVH, video) and
// their progress panel. Files are made in the Worker from the clip and the avatar's mesh data (read
// from the three.js scene once per avatar); video is recorded from the canvas while the clip plays
// once, at the player's current view. The exporters (export.ts, src/export/) load on first use.
import type { Avatar } from '../avatar/binding.ts';
import type { Engine } from '../engine/client.ts';
import type { AvatarData } from '../export/avatar-data.ts';
import type { FbaClip } from '../mpeg4/clip.ts';
import type { Playback } from '../player/playback.ts';
import type { View } from './avatar-view.ts';
import type { AnimationExportUi, AnimationFormat } from './export.ts';
import { later } from './later.ts';

export interface AnimationSaving {
  /** The clip shown and the glosses of its signs. */
  clip(): FbaClip | null;
  glosses(): (string | undefined)[];
  view: View;
  canvas: HTMLCanvasElement;
  playback: Playback;
  engine(): Engine;
  /** The page's status line. */
  say(text: string): void;
}

/** Wires every [data-export] button under `root` to the panel `ui`. */
export function setupAnimationSaving(root: ParentNode, ui: AnimationExportUi, page: AnimationSaving): void {
  let panel: ReturnType<Awaited<ReturnType<typeof later.exports>>['animationExports']> | undefined;
  const meshData = new WeakMap<Avatar, AvatarData>();
  const { playback, view } = page;
  for (const button of root.querySelectorAll<HTMLButtonElement>('[data-export]'))
    button.addEventListener('click', async () => {
      const { animationExports, recordVideo, avatarData, checkClip, exportName, FILE_FORMATS } = await later.exports();
      const exports = (panel ??= animationExports(ui));
      const format = button.dataset.export as AnimationFormat;
      const shown = page.clip();
      const { avatar: body, stage } = view;
      if (!shown || !body) return page.say('No animation to save yet.');
      const glosses = page.glosses();
      if (format === 'video') {
        // Filmed frame by frame at the player's current view; the player shows its frame again after.
        const shownFrame = playback.frame;
        const source = { canvas: page.canvas, frameRate: shown.frameRate, frameCount: shown.frameCount, showFrame: (f: number) => { body.applyFrame(shown, f); stage?.follow(shown, f); stage?.invalidate(); stage?.renderIfNeeded(); } };
        return void exports.run(exportName(glosses, 'webm'), 'video/webm', (progress, signal) => {
          checkClip(shown);
          playback.pause();
          return recordVideo(source, progress, signal).finally(() => playback.seek(shownFrame));
        });
      }
      const f = FILE_FORMATS[format];
      const name = exportName(glosses, f.extension);
      void exports.run(name, f.mime, async (progress, signal) => {
        let data = meshData.get(body);
        if (!data) {
          // The face morphs arrive after the first draw (src/avatar/load.ts); the files carry them.
          await (await import('../avatar/load.ts')).morphsLoaded(body);
          meshData.set(body, (data = avatarData(body))); // reads the rest pose: show the frame again
          body.applyFrame(shown, playback.frame);
          stage?.invalidate();
        }
        // Cancel ends the Worker's export at once (EngineCancelled, dropped by the panel).
        return page.engine().run('export', { format, clip: shown, avatar: data, name }, { onProgress: progress, signal });
      });
    });
}
