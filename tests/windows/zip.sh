#!/usr/bin/env bash
# zip.sh ZIP OUTDIR: the zip make windows writes unpacks into a folder that has nothing
# else in it, and its parkfx.exe runs 'list' from another working directory, under wine.
set -u
zip=$1
out=$2/unpacked
if [ ! -f "$zip" ]; then
    echo "zip: FAIL: '$zip' is missing (make windows writes it)" >&2
    exit 1
fi
rm -rf "$out"
mkdir -p "$out"
unzip -q "$zip" -d "$out" || exit 1
exe=$(find "$out" -name parkfx.exe)
if [ -z "$exe" ]; then
    echo "zip: FAIL: no parkfx.exe in $zip" >&2
    exit 1
fi
listed=$(cd / && wine "$exe" list | tr -d '\r')
rc=$?
if [ $rc -ne 0 ] || ! grep -q '^  showcase ' <<<"$listed"; then
    echo "zip: FAIL: the unpacked parkfx.exe list exited $rc or named no showcase preset" >&2
    exit 1
fi
echo "zip: ok: $(unzip -Z1 "$zip" | tr '\n' ' ')"
