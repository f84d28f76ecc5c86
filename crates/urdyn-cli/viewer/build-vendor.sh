#!/bin/sh
# Rebuilds assets/vendor/ from the pinned npm packages (package.json, package-lock.json).
# Run from this folder: `npm ci && npm run build`. The output is committed, so building urdyn
# needs neither npm nor a network.
set -eu
cd "$(dirname "$0")"
out=assets/vendor
rm -rf "$out" && mkdir -p "$out/katex/fonts"
npx esbuild vendor-entry.js --bundle --format=esm --minify --legal-comments=eof \
  --outfile="$out/three-bundle.js"
cp node_modules/three/LICENSE "$out/three-LICENSE.txt"
cp node_modules/katex/dist/katex.min.js node_modules/katex/dist/katex.min.css "$out/katex/"
cp node_modules/katex/dist/fonts/*.woff2 "$out/katex/fonts/"
cp node_modules/katex/LICENSE "$out/katex/LICENSE.txt"
