#!/usr/bin/env bash
# viewer-smoke.sh PARKFX IMAGE_CHECK OUT.png [XVFB_RUN]: opens the real viewer (GLFW window,
# ImGui panel) in a virtual X server, lets it draw 30 frames, takes a screenshot on exit and
# checks that the screenshot has the window's size and is not blank. The headless tests never
# touch the window code; this catches a viewer that crashes, hangs or shows nothing.
set -u

if [ $# -lt 3 ] || [ $# -gt 4 ]; then
    echo "usage: viewer-smoke.sh PARKFX IMAGE_CHECK OUT.png [XVFB_RUN]" >&2
    exit 2
fi
parkfx=$1
imageCheck=$2
out=$3
xvfbRun=${4:-xvfb-run}

for tool in "$parkfx" "$imageCheck"; do
    if [ ! -x "$tool" ]; then
        echo "viewer-smoke: FAIL: '$tool' is missing or not executable" >&2
        exit 1
    fi
done
if ! command -v "$xvfbRun" > /dev/null; then
    echo "viewer-smoke: FAIL: '$xvfbRun' not found (install xvfb)" >&2
    exit 1
fi

mkdir -p "$(dirname "$out")" || exit 1
rm -f "$out"

timeout 120 "$xvfbRun" -a -s "-screen 0 1024x768x24" \
    "$parkfx" view --size 800x600 --frames 30 --screenshot "$out"
rc=$?
if [ $rc -eq 124 ]; then
    echo "viewer-smoke: FAIL: the viewer did not quit within 120 s after --frames 30" >&2
    exit 1
fi
if [ $rc -ne 0 ]; then
    echo "viewer-smoke: FAIL: the viewer exited with status $rc" >&2
    exit 1
fi
if [ ! -s "$out" ]; then
    echo "viewer-smoke: FAIL: the viewer exited 0 but wrote no screenshot at '$out'" >&2
    exit 1
fi

if ! "$imageCheck" "$out" --size 800x600; then
    echo "viewer-smoke: FAIL: the screenshot '$out' failed the image check" >&2
    exit 1
fi
echo "viewer-smoke: ok ($out)"
