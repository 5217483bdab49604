#!/usr/bin/env bash
# The project's test command (README "Quick start", run by .ci/run on a fresh machine):
# installs camtool with its test, plot, cad and dask extras and the Debian packages below, then runs the
# whole suite.
set -euo pipefail
cd "$(dirname "$0")/.."
# Debian packages of the real clients the tests run what camtool writes through: LinuxCNC's
# rs274 (linuxcnc-uspace) reads every G-code program, LibreCAD (librecad) renders every drawing,
# FreeCAD (freecad) reads every solid; pdftoppm (poppler-utils) turns the rendered pages into
# images the tests look at.
missing=()
command -v rs274 >/dev/null 2>&1 || missing+=(linuxcnc-uspace)
command -v librecad >/dev/null 2>&1 || missing+=(librecad)
command -v freecadcmd >/dev/null 2>&1 || missing+=(freecad)
command -v pdftoppm >/dev/null 2>&1 || missing+=(poppler-utils)
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "installing ${missing[*]} ..."
    { apt-get update -qq >/dev/null &&
      DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; } ||
      echo "could not install ${missing[*]}: the tests that need them will be skipped" >&2
  else
    echo "${missing[*]} not found and cannot be installed here: the tests that need them will be skipped" >&2
  fi
fi
python3 -m pip install --quiet --disable-pip-version-check --root-user-action=ignore -e '.[test,plot,cad,dask]'
python3 -m pytest -q -n 2 "$@"  # both cores (pytest-xdist, in the test extra)
