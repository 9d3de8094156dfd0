#!/usr/bin/env bash
# Installs Foxglove's MCAP and OMG IDL libraries (the independent reader and decoder the tests
# compare groove's files with) from the npm registry into PREFIX/node_modules, with the machine's
# npm. Does nothing when they are there.
# usage: npm_install.sh PREFIX
set -euo pipefail
prefix=$1
packages=("@mcap/core@2" "@foxglove/omgidl-parser@1" "@foxglove/omgidl-serialization@1")
missing=()
for package in "${packages[@]}"; do
  [ -f "$prefix/node_modules/${package%@*}/package.json" ] || missing+=("$package")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "already in $prefix: ${packages[*]}"
  exit 0
fi
command -v node >/dev/null && command -v npm >/dev/null || { echo "FAIL: node and npm are needed (deploy/install-deps.sh installs them)"; exit 1; }
mkdir -p "$prefix"
npm install --no-audit --no-fund --prefix "$prefix" "${packages[@]}"
for package in "${packages[@]}"; do
  name=${package%@*}
  echo "installed $name $(node -p "require('$prefix/node_modules/$name/package.json').version")"
done
