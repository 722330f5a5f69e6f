// gltf-validator counts (errors, warnings, infos) of glTF/GLB files, with the external buffers they
// name (the avatars' <name>.morphs.bin) read from beside them, so those are validated too.
// Usage: node scripts/avatars/validate.mjs public/avatars/*.glb   — exits 1 when a file has errors.
import validator from 'gltf-validator';
import fs from 'node:fs';
import path from 'node:path';

let errors = 0;
for (const f of process.argv.slice(2)) {
  const r = await validator.validateBytes(new Uint8Array(fs.readFileSync(f)), {
    maxIssues: 50,
    externalResourceFunction: async (uri) => new Uint8Array(fs.readFileSync(path.join(path.dirname(f), decodeURIComponent(uri)))),
  });
  const external = r.info?.resources?.filter((x) => x.uri).map((x) => x.uri) ?? [];
  console.log(f, r.issues.numErrors, r.issues.numWarnings, r.issues.numInfos, external.length ? `(with ${external.join(', ')})` : '');
  for (const m of r.issues.messages.slice(0, 15)) console.log(' ', m.severity, m.code, m.message, m.pointer);
  errors += r.issues.numErrors;
}
if (errors) process.exit(1);
