// The moment the visitor first sees the avatar, and what waits for it. The page draws the avatar at
// rest before anything the first view does not need arrives (SignWriting fonts, the dictionaries,
// curves, exporters, the service worker's precache): those start from `firstView`, so they never
// compete with the avatar's download, decoding and shader compiling.
// performance.mark('avatar-first-draw') is set once, right after the first renderer.render with the
// avatar in the scene (bench/site.ts and tests/e2e/speed.spec.ts read it); body[data-avatar-drawn]
// says the same to a test. bench/site.ts also reads 'first-view:script' (this module is evaluated
// with the page's first script) and the stage's own marks (src/player/stage.ts) to say where the
// time before the draw goes.
performance.mark('first-view:script');

let open: () => void = () => undefined;
/** Resolves when the avatar has been drawn, or once it is known that none will be. */
export const firstView = new Promise<void>((resolve) => (open = resolve));

/** Call after a draw with the avatar in the scene; only the first call marks. */
export function avatarDrawn(): void {
  if (document.body.dataset.avatarDrawn !== undefined) return;
  performance.mark('avatar-first-draw');
  document.body.dataset.avatarDrawn = '';
  open();
}

/** No avatar will be drawn (no WebGL, the avatar failed to load): the rest of the page loads anyway. */
export function noAvatar(): void {
  open();
}
