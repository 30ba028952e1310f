#!/usr/bin/env bash
# The ParaView end-to-end check: pvpython opens what scree-postproc wrote (particles.pvd and
# bodies.pvd from `vtk`, piv.pvd of .vti files from `piv`), checks time steps, point counts and
# arrays, and renders a PNG (tests/paraview/paraview_check.py).
#
# Order (Debian 12): python3-paraview conflicts with python3-vtk9, which libvtk9-dev needs, so
# the two cannot be installed together. This script therefore
#   1. runs after scripts/test.sh has built and tested everything against libvtk9-dev;
#   2. makes its inputs with the built tools (tests/paraview/make_fixture.py, scree-gencase,
#      scree-postproc vtk and piv) before touching any package;
#   3. gets ParaView WITHOUT removing libvtk9-dev: apt installs `paraview` (pvpython and its
#      libraries; it conflicts with nothing) and xvfb, and python3-paraview (the conflicting
#      Python modules) is only downloaded and unpacked into BUILD/paraview-check/python3-paraview
#      and put first on pvpython's PYTHONPATH;
#   4. runs the check under its own Xvfb, and at the end makes sure libvtk9-dev is still installed
#      (reinstalling it if anything removed it), so later builds on this machine still work.
# A machine where ParaView cannot be had (no apt, no network, no root or sudo) prints
# "paraview-check: SKIPPED ..." and exits 0; a failed check exits 1.
#
# Usage: scripts/paraview-check.sh   (SCREE_BUILD_DIR: the build folder, default build/)
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${SCREE_BUILD_DIR:-$root/build}"
work="$build/paraview-check"
run="$work/run"
started=$(date +%s)
say() { echo "paraview-check: $*"; }
elapsed() { echo "$(($(date +%s) - started)) s"; }

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo > /dev/null && sudo -n true 2> /dev/null; then SUDO="sudo"; else SUDO="none"; fi
fi
apt_get() {
  [ "$SUDO" = none ] && return 1
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get "$@"
}
is_installed() { dpkg-query -W -f='${Status}' "$1" 2> /dev/null | grep -q "install ok installed"; }

# Whatever happens, leave libvtk9-dev installed (it is what scripts/test.sh builds against).
ensure_vtk_dev() {
  if command -v dpkg-query > /dev/null && ! is_installed libvtk9-dev; then
    say "libvtk9-dev is missing: reinstalling it for later builds"
    apt_get install -y -qq --no-install-recommends libvtk9-dev || say "ERROR: could not reinstall libvtk9-dev (run scripts/install-deps.sh)"
  fi
  if command -v dpkg-query > /dev/null; then
    say "libvtk9-dev $(is_installed libvtk9-dev && echo "is installed" || echo "is NOT installed")"
  fi
}
trap ensure_vtk_dev EXIT

for tool in "$build/postproc/scree-postproc" "$build/gencase/scree-gencase"; do
  if [ ! -x "$tool" ]; then
    say "no $tool: build first (bash scripts/test.sh)"
    exit 1
  fi
done

# 1. The inputs, with the tools built against libvtk9-dev.
mkdir -p "$work"
python3 "$root/tests/paraview/make_fixture.py" "$build" "$run" || { say "FAILED: make_fixture.py"; exit 1; }
"$build/postproc/scree-postproc" vtk "$run" --quiet || { say "FAILED: scree-postproc vtk"; exit 1; }
"$build/postproc/scree-postproc" piv "$run" --origin 0 0.125 0 --axis1 0.5 0 0 --axis2 0 0 0.3 \
  --window 0.04 --spacing 0.02 --thickness 0.03 > "$work/piv.log" ||
  { cat "$work/piv.log"; say "FAILED: scree-postproc piv"; exit 1; }
say "inputs ready in $run ($(elapsed))"

# 2. pvpython: the system's when it works, else paraview from apt plus a private
#    python3-paraview.
private_python="$work/python3-paraview/usr/lib/python3/dist-packages"
private_pvpython="$work/python3-paraview/usr/bin/pvpython"
# pvpython_works PVPYTHON PRIVATE_PATH: pvpython puts the system's dist-packages (VTK 9.1's
# vtkmodules) first, so a private python3-paraview goes in front of sys.path from inside
# (SCREE_PARAVIEW_PYTHONPATH, read by paraview_check.py too).
import_check='import os, sys
if os.environ.get("SCREE_PARAVIEW_PYTHONPATH"): sys.path.insert(0, os.environ["SCREE_PARAVIEW_PYTHONPATH"])
import paraview.simple'
pvpython_works() { SCREE_PARAVIEW_PYTHONPATH="$2" "$1" -c "$import_check" > /dev/null 2>&1; }
python_path=""
pvpython=pvpython
if command -v pvpython > /dev/null && pvpython_works pvpython ""; then
  say "using the installed pvpython"
else
  # pvbatch comes with the paraview package; pvpython and the Python modules with python3-paraview.
  if ! command -v pvbatch3.11 > /dev/null || ! command -v Xvfb > /dev/null; then
    if ! command -v apt-get > /dev/null || [ "$SUDO" = none ]; then
      say "SKIPPED: ParaView is not installed and apt-get (as root or with sudo) is not available"
      exit 0
    fi
    # Refuse any plan that would remove a package (libvtk9-dev above all).
    apt_get update -qq > /dev/null 2>&1
    plan=$(apt_get install -s --no-install-recommends paraview xvfb xauth 2>&1)
    if echo "$plan" | grep -q '^Remv'; then
      say "SKIPPED: installing paraview would remove: $(echo "$plan" | awk '/^Remv/ {print $2}' | tr '\n' ' ')"
      exit 0
    fi
    say "installing paraview xvfb xauth (apt, nothing removed)"
    if ! apt_get install -y -qq --no-install-recommends paraview xvfb xauth > "$work/apt.log" 2>&1; then
      tail -5 "$work/apt.log"
      say "SKIPPED: apt-get could not install paraview (no network?); see $work/apt.log"
      exit 0
    fi
    say "paraview installed ($(elapsed))"
  fi
  if [ ! -d "$private_python/paraview" ]; then
    rm -rf "$work/python3-paraview" "$work/download"
    mkdir -p "$work/download"
    # apt's _apt user must be able to write the download folder.
    chmod 777 "$work/download" 2> /dev/null || true
    if ! (cd "$work/download" && apt-get download python3-paraview > "$work/download.log" 2>&1); then
      tail -3 "$work/download.log"
      say "SKIPPED: could not download python3-paraview (no network?)"
      exit 0
    fi
    dpkg -x "$work"/download/python3-paraview_*.deb "$work/python3-paraview"
    rm -rf "$work/download"
  fi
  python_path="$private_python"
  pvpython="$private_pvpython"
  if ! pvpython_works "$pvpython" "$python_path"; then
    SCREE_PARAVIEW_PYTHONPATH="$python_path" "$pvpython" -c "$import_check" 2>&1 | tail -5
    say "FAILED: pvpython cannot import paraview.simple with $python_path"
    exit 1
  fi
  say "pvpython ready with the unpacked python3-paraview ($(elapsed))"
fi

# 3. The check, with an X server of its own for the screenshot: a plain Xvfb on a free display,
#    stopped on exit.
xvfb_pid=""
stop_xvfb() { [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2> /dev/null; xvfb_pid=""; }
trap 'stop_xvfb; ensure_vtk_dev' EXIT
if [ -z "${DISPLAY:-}" ] && command -v Xvfb > /dev/null; then
  for number in $(seq 90 130); do
    [ -e "/tmp/.X11-unix/X$number" ] || [ -e "/tmp/.X$number-lock" ] && continue
    Xvfb ":$number" -screen 0 1280x1024x24 -nolisten tcp > "$work/xvfb.log" 2>&1 &
    xvfb_pid=$!
    for _ in $(seq 50); do [ -e "/tmp/.X11-unix/X$number" ] && break; sleep 0.1; done
    if [ -e "/tmp/.X11-unix/X$number" ]; then export DISPLAY=":$number"; break; fi
    stop_xvfb
  done
  [ -n "${DISPLAY:-}" ] || say "no Xvfb display could be started (see $work/xvfb.log); the screenshot will fail"
fi
# The data checks need no display and run once. The screenshot does, and pvpython's X
# connection fails now and then on this machine (measured: 3 to 5 runs in 10 against one Xvfb,
# "bad X server connection", then SIGABRT, also with --no-mpi or -ac); only that crash is
# retried, 8 attempts at most, each said.
check_script="$root/tests/paraview/paraview_check.py"
png="$work/paraview_check.png"
rm -f "$png"
SCREE_PARAVIEW_PYTHONPATH="$python_path" "$pvpython" "$check_script" "$run" "$png" --data-only
status=$?
if [ $status -eq 0 ]; then
  for attempt in $(seq 8); do
    SCREE_PARAVIEW_PYTHONPATH="$python_path" "$pvpython" "$check_script" "$run" "$png" \
      --screenshot-only > "$work/screenshot.log" 2>&1
    status=$?
    if [ "$status" -ge 128 ] && grep -q "bad X server connection" "$work/screenshot.log"; then
      say "screenshot: pvpython lost its X connection (exit $status, attempt $attempt of 8)"
      continue
    fi
    grep -E "^(ok|FAIL|paraview_check)" "$work/screenshot.log"
    [ $status -eq 0 ] || tail -20 "$work/screenshot.log"
    break
  done
fi
stop_xvfb
if [ $status -eq 0 ]; then
  say "passed in $(elapsed) (screenshot $work/paraview_check.png)"
else
  say "FAILED (exit $status) after $(elapsed)"
fi
exit $status
