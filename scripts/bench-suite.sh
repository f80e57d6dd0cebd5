#!/bin/sh
# The benchmark runs docs/performance.md reports, into one directory:
#   scripts/bench-suite.sh OUTDIR [PARKFX]
# every preset at 800x600, 1920x1080 and 3840x2160 with the limit reference;
# every preset with culling off and on at 1920x1080; the relief walls' step
# counts; the all preset with the vertex-cache order off and on, and with the
# depth of field's own distance pass and the G-buffer's; every preset with the
# levels of detail off and on; the all preset at the assignment's 1 x 1 SSAO
# blocks; the start-up of all without the driver's shader cache, once with an
# empty program cache and once with it filled. Each run writes a readable table
# (.txt) and its JSON. With OLD_PARKFX (another build, e.g. before a change),
# every preset at 1920x1080 by it and by PARKFX, one after the other, and
# compare.txt: bench --compare of the two.
set -eu
out=${1:?usage: scripts/bench-suite.sh OUTDIR [PARKFX [OLD_PARKFX]]}
parkfx=${2:-build/release/parkfx}
old=${3:-}
mkdir -p "$out"
run() {
    name=$1
    shift
    echo "parkfx bench $* -> $out/$name.json"
    "$parkfx" bench "$@" --json "$out/$name.json" >"$out/$name.txt" 2>&1
}
run sizes --size 800x600,1920x1080,3840x2160 --frames 100 --warmup 20
run culling --size 1920x1080 --frames 100 --warmup 20 --no-limits --sweep render.culling=false,true
run relief --preset relief --size 1920x1080 --frames 60 --warmup 10 --no-limits \
    --sweep relief.linear_steps=4,8,16,32,64
run vertex-cache --preset all --size 1920x1080 --frames 60 --warmup 10 --no-limits \
    --sweep render.vertex_cache=false,true
run dof-distance --preset all --size 1920x1080 --frames 60 --warmup 10 --no-limits \
    --sweep dof.precision=8bit,gbuffer
run lod --size 1920x1080 --frames 60 --warmup 10 --no-limits --sweep render.lod=false,true
run defaults --preset all --size 1920x1080 --frames 100 --warmup 20 \
    --set ssao.block_x=1 --set ssao.block_y=1
# NVIDIA's switch for its shader cache; other drivers ignore it.
rm -rf "$out/program-cache"
export PARKFX_CACHE_DIR="$out/program-cache" __GL_SHADER_DISK_CACHE=0
for state in empty filled; do
    run "startup-$state" --preset all --size 1920x1080 --frames 3 --warmup 0 --no-limits
done
unset PARKFX_CACHE_DIR __GL_SHADER_DISK_CACHE
if [ -n "$old" ]; then
    "$old" bench --size 1920x1080 --frames 100 --warmup 20 --json "$out/old.json" \
        >"$out/old.txt" 2>&1
    run new --size 1920x1080 --frames 100 --warmup 20
    "$parkfx" bench --compare "$out/old.json" "$out/new.json" >"$out/compare.txt"
fi
"$parkfx" render --preset park --size 1920x1080 -o "$out/park.png" >/dev/null
echo "tables in $out/*.txt"
