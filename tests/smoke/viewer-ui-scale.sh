#!/usr/bin/env bash
# viewer-ui-scale.sh PARKFX [XVFB_RUN]: the viewer's panel follows the monitor's content scale
# and --ui-scale overrides it. Under Xvfb the content scale comes from the X resource Xft.dpi
# (96 = 1x); the viewer, run for a few frames, prints its panel's scale and the size of its
# screenshot button. At 192 dpi the button must be twice as large as at 96 dpi.
set -u

if [ $# -lt 1 ] || [ $# -gt 2 ]; then
    echo "usage: viewer-ui-scale.sh PARKFX [XVFB_RUN]" >&2
    exit 2
fi
parkfx=$1
xvfbRun=${2:-xvfb-run}
for tool in "$xvfbRun" xrdb; do
    if ! command -v "$tool" > /dev/null; then
        echo "viewer-ui-scale: FAIL: '$tool' not found (install xvfb and x11-xserver-utils)" >&2
        exit 1
    fi
done

# panel DPI [ARGS...]: the viewer's "panel: ..." line at that Xft.dpi.
panel() {
    local dpi=$1
    shift
    # -noreset: the resources set by xrdb stay when xrdb disconnects.
    timeout 120 "$xvfbRun" -a -s "-noreset -screen 0 1024x768x24" sh -c \
        'echo "Xft.dpi: $0" | xrdb -nocpp -merge && exec "$@"' "$dpi" \
        "$parkfx" view --preset park --size 640x400 --frames 3 "$@" | grep '^panel:'
}

# "panel: scale S, the screenshot button WxH px" -> "S H"
fields() {
    sed -E 's/^panel: scale ([0-9.]+), the screenshot button [0-9]+x([0-9]+) px$/\1 \2/'
}

one=$(panel 96 | fields)
two=$(panel 192 | fields)
forced=$(panel 192 --ui-scale 1.5 | fields)
echo "viewer-ui-scale: 96 dpi: ${one:-none}; 192 dpi: ${two:-none}; 192 dpi with --ui-scale 1.5: ${forced:-none}"

read -r s1 h1 <<< "$one"
read -r s2 h2 <<< "$two"
read -r s3 h3 <<< "$forced"
if [ -z "${h1:-}" ] || [ -z "${h2:-}" ] || [ -z "${h3:-}" ]; then
    echo "viewer-ui-scale: FAIL: the viewer did not report its panel" >&2
    exit 1
fi
ok=$(awk -v s1="$s1" -v h1="$h1" -v s2="$s2" -v h2="$h2" -v s3="$s3" -v h3="$h3" 'BEGIN {
    r = h2 / h1; f = h3 / h1
    print (s1 == 1 && s2 == 2 && s3 == 1.5 && r > 1.8 && r < 2.2 && f > 1.35 && f < 1.65) ? "yes" : "no"
}')
if [ "$ok" != yes ]; then
    echo "viewer-ui-scale: FAIL: expected scales 1, 2 and 1.5 with the button 2x and 1.5x as tall" >&2
    exit 1
fi
echo "viewer-ui-scale: ok"
