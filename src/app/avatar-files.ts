// An avatar's two files (the glTF binary and its profile), fetched once per name. The default
// avatar's are fetched from the page's first script, and index.html preloads them
// (<link rel="preload" as="fetch" crossorigin>): a plain same-origin fetch() — mode cors,
// credentials same-origin — is the request such a preload serves, so the download starts with the
// HTML and is not made twice.
import type { AvatarProfile } from '../avatar/profile.ts';

export interface AvatarFiles {
  glb: ArrayBuffer;
  profile: AvatarProfile;
}

const fetched = new Map<string, Promise<AvatarFiles>>();

/** Example: await avatarFiles('ada') → { glb: ArrayBuffer(…), profile: { name: 'ada', … } } */
export function avatarFiles(name: string): Promise<AvatarFiles> {
  let files = fetched.get(name);
  if (!files) {
    const url = (ext: string) => `${import.meta.env.BASE_URL}avatars/${name}.${ext}`;
    const ok = (r: Response, file: string) => (r.ok ? r : Promise.reject(new Error(`${file}: HTTP ${r.status}`)));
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
