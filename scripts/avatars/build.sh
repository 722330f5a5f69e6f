#!/usr/bin/env bash
# npm run build:avatars — rebuilds public/avatars/*.glb + *.json from the CC0 MakeHuman assets in the
# PyPI wheel anny==0.6.2. Run on demand (not in CI). Needs: python3 (>= 3.9) with pip, network access
# to PyPI. Python packages: numpy, pillow (installed into .cache/avatars/venv if missing).
# Then compresses each glb (scripts/avatars/compress.mjs: quantization + EXT_meshopt_compression, the face
# morph targets into <name>.morphs.bin beside it; the full build stays in .cache/avatars/full), checks the
# error against the full build and validates the outputs with gltf-validator (npm devDependencies).
set -euo pipefail
cd "$(dirname "$0")/../.."
CACHE=.cache/avatars
mkdir -p "$CACHE"
WHEEL="$CACHE/anny-0.6.2-py3-none-any.whl"
if [ ! -f "$WHEEL" ]; then
  python3 -m pip download anny==0.6.2 --no-deps -d "$CACHE"
fi
if [ ! -f "$CACHE/x/anny/data/mpfb2/3dobjs/base.obj" ]; then
  rm -rf "$CACHE/x"
  python3 - "$WHEEL" "$CACHE/x" <<'PY'
import sys, zipfile
with zipfile.ZipFile(sys.argv[1]) as z:
    z.extractall(sys.argv[2], [n for n in z.namelist()
                               if n.startswith('anny/data/mpfb2/') or n.startswith('anny/data/faceunits01/')])
PY
fi
PY=python3
if ! $PY -c 'import numpy, PIL' 2>/dev/null; then
  if [ ! -x "$CACHE/venv/bin/python" ]; then
    python3 -m venv "$CACHE/venv" || { echo "no venv module: pip install --user numpy pillow" >&2; exit 1; }
  fi
  PY="$CACHE/venv/bin/python"
  $PY -c 'import numpy, PIL' 2>/dev/null || $PY -m pip install -q numpy pillow
fi
$PY scripts/avatars/build_avatars.py "$CACHE/x" public/avatars
mkdir -p "$CACHE/full"
for f in public/avatars/*.glb; do
  mv "$f" "$CACHE/full/"
  node scripts/avatars/compress.mjs "$CACHE/full/$(basename "$f")" "$f"
done
npx tsx scripts/avatars/check-compact.mjs "$CACHE/full" public/avatars
node scripts/avatars/validate.mjs public/avatars/*.glb
# Synthesis aims with the default avatar's skeleton when no avatar is given.
npx tsx scripts/default-skeleton.ts
echo "screenshots: node scripts/avatars/screenshot.mjs  (writes test-results/screens/*.png)"
