import { defineConfig } from 'vite';

// The pure core (src/index.ts: readers, synthesis, MPEG-4 files, exporters) as an ES module package
// entry, dist/lib/index.js, and the three.js avatar (src/avatar/index.ts: loading, binding,
// fbaAnimationClip) as signwriting-avatar/avatar, dist/lib/avatar.js; fast-xml-parser and three stay
// imports for the consumer to resolve (an embedder's three.js is the one its scene uses).
// Declarations come from tsconfig.lib.json (npm run build:lib).
export default defineConfig({
  publicDir: false,
  build: {
    target: 'es2022',
    sourcemap: false,
    outDir: 'dist/lib',
    emptyOutDir: true,
    lib: { entry: { index: 'src/index.ts', avatar: 'src/avatar/index.ts' }, formats: ['es'], fileName: (_format, name) => `${name}.js` },
    // @sutton-signwriting/core has no "exports" map (Node cannot import its subfolders): it is bundled.
    rollupOptions: { external: ['fast-xml-parser', /^three($|\/)/] },
  },
});
