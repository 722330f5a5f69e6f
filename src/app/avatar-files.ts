// An avatar's two files (the glTF binary and its profile), fetched once per name. The default
// avatar's are fetched from the page's first script, and index.html preloads them
// (<link rel="preload" as="fetch" crossorigin>): a plain same-origin fetch() — mode cors,
// credentials same-origin — is the request such a preload serves, so the download starts with the
// HTML and is not made twice. The glb's face morphs are a file of their own (`<name>.morphs.bin`,
// fetched by avatarFile after the first draw: src/avatar/load.ts LoadOptions.morphsAfter).
import type { AvatarProfile } from '../avatar/profile.ts';

export interface AvatarFiles {
  glb: ArrayBuffer;
  profile: AvatarProfile;
}

const fetched = new Map<string, Promise<AvatarFiles>>();
const ok = (r: Response, file: string) => (r.ok ? r : Promise.reject(new Error(`${file}: HTTP ${r.status}`)));

/** Example: await avatarFiles('ada') → { glb: ArrayBuffer(…), profile: { name: 'ada', … } } */
export function avatarFiles(name: string): Promise<AvatarFiles> {
  let files = fetched.get(name);
  if (!files) {
    const url = (ext: string) => `${import.meta.env.BASE_URL}avatars/${name}.${ext}`;
    files = Promise.all([
      fetch(url('glb')).then((r) => ok(r, `${name}.glb`)).then((r) => r.arrayBuffer()),
      fetch(url('json')).then((r) => ok(r, `${name}.json`)).then((r) => r.json() as Promise<AvatarProfile>),
    ]).then(([glb, profile]) => ({ glb, profile }));
    // A failed download is tried again when the avatar is chosen again.
    files.catch(() => fetched.delete(name));
    fetched.set(name, files);
  }
  return files;
}

const named = new Map<string, Promise<ArrayBuffer>>();

/** A file an avatar's glb names by uri (relative to the glb: its face morphs), fetched once per page;
 * LoadOptions.file. Example: await avatarFile('ada.morphs.bin') → ArrayBuffer(200300). */
export function avatarFile(uri: string): Promise<ArrayBuffer> {
  let file = named.get(uri);
  if (!file) {
    file = fetch(new URL(uri, new URL(`${import.meta.env.BASE_URL}avatars/`, location.href)))
      .then((r) => ok(r, uri))
      .then((r) => r.arrayBuffer());
    file.catch(() => named.delete(uri));
    named.set(uri, file);
  }
  return file;
}
