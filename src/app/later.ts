// The parts of the page the first view does not need, each a chunk of its own fetched on first use
// (the page asks for them once the avatar is drawn, src/app/first-view.ts): the dictionaries panel
// (bundled lexicon, IndexedDB store), the word choices, sign pictures (SignWriting glyph metrics),
// the animation curves, and the savers and exporters.

/** A loader that loads once and hands every caller the same promise. */
const once = <T>(load: () => Promise<T>) => {
  let loading: Promise<T> | undefined;
  return () => (loading ??= load());
};

export const later = {
  dictionaries: once(() => import('./dictionaries.ts')),
  words: once(() => import('./words.ts')),
  pictures: once(() => import('./sign-picture.ts')),
  plots: once(() => import('./plots.ts')),
  exports: once(async () => {
    const [files, mesh, pose, formats] = await Promise.all([import('./export.ts'), import('../export/avatar-data.ts'), import('../export/pose.ts'), import('../export/formats.ts')]);
    return { ...files, ...mesh, ...pose, ...formats };
  }),
};
