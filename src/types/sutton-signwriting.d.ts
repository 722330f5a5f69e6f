// Types for the bare names of the two Sutton SignWriting packages. Both ship declarations (core.d.ts,
// index.d.ts) but their package.json names none for the package root, so TypeScript would see them as
// untyped. These ambient modules take the types from those files and leave the module itself alone:
// a tsconfig "paths" entry did the same for tsc but made tsx (esbuild) load the .d.ts as the module.
// The subpaths (@sutton-signwriting/core/convert, …) carry their own "types" and need nothing here.
declare module '@sutton-signwriting/core' {
  export * from '@sutton-signwriting/core/core.js';
}

declare module '@sutton-signwriting/font-ttf' {
  export * from '@sutton-signwriting/font-ttf/index.js';
}
