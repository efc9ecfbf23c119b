#!/usr/bin/env bash
# Installs whatever Debian (and, once the report lands, npm) packages seatsim needs and are missing.
# A no-op when everything is there. Shared by `make demo` and `make test` (the `deps` target).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
mapfile -t pkgs < <(grep -vE '^\s*(#|$)' "$here/debian-packages.txt" | awk '{print $1}')
missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "deps: installing ${missing[*]}"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "deps: all Debian packages present"
fi

# npm: the report front end (web/: uPlot, three.js, esbuild, playwright-core; versions pinned by
# web/package-lock.json). `npm ci` runs only when web/node_modules is missing or older than the
# lock file, so this is a no-op when up to date. Nothing is downloaded at run time: the bundle is
# compiled into seatsim, and the browser test uses Debian's chromium (never a downloaded one).
web="$here/../web"
if [[ -f "$web/package-lock.json" ]]; then
  if ! command -v npm >/dev/null 2>&1; then
    echo "deps: installing nodejs npm"
    SUDO=""
    if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -qq
    $SUDO apt-get install -y -qq --no-install-recommends nodejs npm
  fi
  stamp="$web/node_modules/.package-lock.json"  # written by npm ci
  if [[ ! -f "$stamp" || "$web/package-lock.json" -nt "$stamp" ]]; then
    echo "deps: npm ci in web/"
    (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
  else
    echo "deps: web/node_modules up to date"
  fi
fi
