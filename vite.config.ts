import { createReadStream, existsSync, statSync } from 'node:fs';
import { extname, join, normalize } from 'node:path';
import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

// The export tests load .wrl/.x3d files in the x_ite browser, which fetches its components relative
// to its own script: its dist folder is served as plain static files under /x_ite/ (dev server only).
function serveXite(): Plugin {
  const root = join(process.cwd(), 'node_modules/x_ite/dist');
  const types: Record<string, string> = { '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css', '.json': 'application/json', '.wasm': 'application/wasm' };
  return {
    name: 'serve-x_ite',
    apply: 'serve',
    configureServer(server) {
      server.middlewares.use('/x_ite', (req, res, next) => {
        const file = normalize(join(root, decodeURIComponent((req.url ?? '/').split('?')[0]!)));
        if (!file.startsWith(root) || !existsSync(file) || !statSync(file).isFile()) return next();
        res.setHeader('Content-Type', types[extname(file)] ?? 'application/octet-stream');
        createReadStream(file).pipe(res);
      });
    },
  };
}

/** index.html asks for the first view's code with the page (<link rel="modulepreload">): the stage
 * (three.js) and the avatar's loader are dynamic imports of the first script (src/app/main.ts), so
 * without this their download starts only once that script has been fetched and run — on a real
 * network a round trip or more later. Only their chunks and what they import; the chunks the first
 * script imports statically have their own preload already, and what comes after the first draw
 * (fonts, dictionaries, curves, exporters) is not asked for early. */
function preloadFirstView(modules: string[]): Plugin {
  let base = '/';
  return {
    name: 'preload-first-view',
    apply: 'build',
    configResolved(config) {
      base = config.base;
    },
    transformIndexHtml: {
      order: 'post',
      handler(_html, { bundle }) {
        if (!bundle) return;
        const chunks = Object.values(bundle).filter((c) => c.type === 'chunk');
        const byName = new Map(chunks.map((c) => [c.fileName, c]));
        const preloaded = new Set(chunks.filter((c) => c.isEntry).flatMap((c) => [c.fileName, ...c.imports]));
        const files = new Set<string>();
        const add = (name: string) => {
          if (files.has(name) || preloaded.has(name) || !byName.has(name)) return;
          files.add(name);
          byName.get(name)!.imports.forEach(add);
        };
        for (const c of chunks) if (modules.some((m) => c.facadeModuleId?.endsWith(m))) add(c.fileName);
        return [...files].map((file) => ({ tag: 'link', attrs: { rel: 'modulepreload', crossorigin: '', href: base + file }, injectTo: 'head' as const }));
      },
    },
  };
}

// The app is a static site: everything runs in the browser, synthesis in a module Web Worker.
// No source maps are shipped: the sources are in the repository, not on the kiosk.
export default defineConfig({
  plugins: [
    serveXite(),
    preloadFirstView(['/src/player/stage.ts', '/src/avatar/load.ts']),
    // The offline kiosk: a Workbox service worker precaches the app, its Worker, the SignWriting
    // fonts, both avatars and the bundled dictionary (in the JS). 'prompt': a new deployment waits
    // until the visitor accepts it (src/app/pwa.ts), so old and new files never mix on one page.
    VitePWA({
      registerType: 'prompt',
      injectRegister: false,
      manifest: {
        name: 'SignWriting avatar',
        short_name: 'Signing',
        description: 'Type words or write SignWriting; a 3D avatar signs them.',
        start_url: './',
        display: 'standalone',
        background_color: '#f4f6f8',
        theme_color: '#1a5fb4',
        icons: [
          { src: 'icons/icon-192.png', sizes: '192x192', type: 'image/png' },
          { src: 'icons/icon-512.png', sizes: '512x512', type: 'image/png', purpose: 'any maskable' },
        ],
      },
      workbox: {
        // woff2: the SignWriting fonts' chunks (public/fonts/, 610 files of 0.8–18.5 kB, 3.3 MB), all
        // precached for the kiosk by the worker once installed, after the first view; a visitor's page
        // itself fetches only the chunks of the signs it shows.
        globPatterns: ['**/*.{js,css,html,woff2,glb,bin,json,png,svg,webmanifest}'],
        // An avatar is up to 1.8 MB: all must be precached.
        maximumFileSizeToCacheInBytes: 12 * 1024 * 1024,
        // Only the site: the element and the package built beside it are not the app's.
        globIgnores: ['element/**', 'lib/**'],
        navigateFallback: 'index.html',
        cleanupOutdatedCaches: true,
      },
    }),
  ],
  worker: { format: 'es' },
  build: { target: 'es2022', sourcemap: false },
  server: { host: '127.0.0.1' },
});
