#!/usr/bin/env bash
# presets.sh PARKFX_EXE LINUX_PARKFX IMAGE_CHECK OUTDIR: parkfx.exe under wine renders every
# preset the Linux build lists, into a folder whose name has spaces and non-ASCII letters,
# and each image must be the Linux build's within the golden images' tolerance
# (parkfx_image_check --same-as); a preset file is read from that folder too. Then bad input: both builds must give the same exit code
# and the same message. Runs on the display (Xvfb) scripts/windows-test started.
set -u
if [ $# -ne 4 ]; then
    echo "usage: presets.sh PARKFX_EXE LINUX_PARKFX IMAGE_CHECK OUTDIR" >&2
    exit 2
fi
exe=$1
linux=$2
check=$3
out=$4/"Zażółć gęślą jaźń"
for tool in "$exe" "$linux" "$check"; do
    if [ ! -f "$tool" ]; then
        echo "presets: FAIL: '$tool' is missing (make windows builds the .exe, make build the rest)" >&2
        exit 1
    fi
done
rm -rf "$out"
mkdir -p "$out/linux" "$out/windows"
presets=$("$linux" list | awk '/^  [a-z0-9-]+ /{print $1}')
if [ -z "$presets" ]; then
    echo "presets: FAIL: '$linux list' named no preset" >&2
    exit 1
fi
failed=0
for p in $presets; do
    "$linux" render --preset "$p" --size 160x120 -o "$out/linux/$p.png" >/dev/null || {
        echo "presets: FAIL: the Linux build could not render $p" >&2
        failed=1
        continue
    }
    if ! wine "$exe" render --preset "$p" --size 160x120 -o "$out/windows/$p.png" >/dev/null; then
        echo "presets: FAIL: parkfx.exe render --preset $p exited with status $?" >&2
        failed=1
        continue
    fi
    "$check" "$out/windows/$p.png" --size 160x120 --same-as "$out/linux/$p.png" || failed=1
done

# A preset file read from that folder (an input path with spaces and non-ASCII letters).
cp "$(dirname "$0")/../../assets/presets/dof.json" "$out/głębia ostrości.json"
if ! wine "$exe" render --preset "$out/głębia ostrości.json" --size 160x120 \
    -o "$out/windows/dof-file.png" >/dev/null; then
    echo "presets: FAIL: parkfx.exe could not render the preset file '$out/głębia ostrości.json'" >&2
    failed=1
else
    "$check" "$out/windows/dof-file.png" --same-as "$out/linux/dof.png" || failed=1
fi

# Bad input: the same exit code and message (wine's console gives CR LF line ends).
same() {
    local want got wantRc gotRc
    want=$("$linux" "$@" 2>&1 >/dev/null)
    wantRc=$?
    wine "$exe" "$@" >/dev/null 2>"$out/stderr.txt"
    gotRc=$?
    got=$(tr -d '\r' <"$out/stderr.txt")
    if [ "$gotRc" != "$wantRc" ] || [ "$got" != "$want" ]; then
        echo "presets: FAIL: parkfx $*: Linux exits $wantRc with '$want'," \
             "parkfx.exe exits $gotRc with '$got'" >&2
        failed=1
    elif [ "$wantRc" = 0 ]; then
        echo "presets: FAIL: parkfx $* was expected to fail" >&2
        failed=1
    fi
}
same render --preset no-such-preset -o "$out/x.png"
same render --preset park --size 0x10 -o "$out/x.png"
same render --preset park --set ssao.radius=-4 -o "$out/x.png"
same render --preset park -o "$out/x.jpg"
same bench --frames 0
if [ $failed -ne 0 ]; then
    exit 1
fi
echo "presets: ok: $(echo "$presets" | wc -w) presets match the Linux build; bad input alike"
