#!/usr/bin/env bash
# check-layers.sh SOURCE_DIR | --self-test: fails (exit 1) when an #include or a link crosses
# the layers docs/architecture.md draws, naming each file and line:
#   - apps/viewer and apps/cli never include each other, and apps/common (below both)
#     includes neither, nor the dispatcher in apps/parkfx;
#   - the browser's page (apps/web) builds on the viewer, never on apps/cli, and nothing
#     else of apps/ includes it;
#   - nothing under src/ includes from apps/;
#   - src/gl, src/core and src/scene include nothing of src/render or src/effects;
#   - in apps/CMakeLists.txt parkfx_cli and parkfx_viewer do not link each other, and
#     parkfx_app links neither.
# The compiler cannot tell: every front end has the one include root apps/, and each layer
# of src/ sees all of src/. --self-test runs the checks on made-up trees, one per rule,
# so a check that stopped matching anything fails too.
set -u

# Prints "file:line: text" for each include under $1 whose path starts with one of the
# folders $2 (an extended regex alternation), "../" prefixes allowed.
includes() {
    grep -rnE --include='*.h' --include='*.hpp' --include='*.cpp' --include='*.inl' \
        "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"](\.\./)*($2)/" "$1"
}

# Prints the libraries target $2 links in CMake file $1, one per line (each
# target_link_libraries call joined across its lines).
linked() {
    awk -v target="$2" '
        /target_link_libraries[[:space:]]*\(/ { call = ""; open = 1 }
        open { call = call " " $0 }
        open && /\)/ {
            open = 0
            sub(/.*target_link_libraries[[:space:]]*\(/, "", call)
            sub(/\).*/, "", call)
            n = split(call, words, /[[:space:]]+/)
            first = ""
            for (i = 1; i <= n; ++i) {
                if (words[i] == "") continue
                if (first == "") { first = words[i]; continue }
                if (first == target) print words[i]
            }
        }' "$1"
}

check() {
    local root=$1
    local failed=0
    local dir
    for dir in apps/common apps/cli apps/viewer apps/parkfx apps/web src/gl src/core \
               src/scene src/render src/effects; do
        if [ ! -d "$root/$dir" ]; then
            echo "check-layers: FAIL: $root/$dir is missing (update the rules with the layout)"
            failed=1
        fi
    done
    if [ ! -f "$root/apps/CMakeLists.txt" ]; then
        echo "check-layers: FAIL: $root/apps/CMakeLists.txt is missing"
        failed=1
    fi
    [ $failed -eq 0 ] || return 1

    # rule: folder, forbidden include folders, why
    local rules=(
        "apps/viewer|cli|parkfx|web|the viewer includes the command-line front end or the page"
        "apps/cli|viewer|parkfx|web|the command-line front end includes the viewer or the page"
        "apps/common|cli|viewer|parkfx|web|apps/common, below both front ends, includes one"
        "apps/web|cli|parkfx|the browser's page includes the command-line front end"
        "src|apps|cli|viewer|common|parkfx|web|the engine includes from apps/"
        "src/gl|render|effects|src/gl includes from src/render or src/effects"
        "src/core|render|effects|src/core includes from src/render or src/effects"
        "src/scene|render|effects|src/scene includes from src/render or src/effects"
    )
    local rule from banned why hits
    for rule in "${rules[@]}"; do
        from=${rule%%|*}
        why=${rule##*|}
        banned=${rule#*|}
        banned=${banned%|*}
        # Only C++ files, and only lines that are an #include: a comment quoting a shader's
        # `#include "common/x.glsl"` is no include of apps/common.
        hits=$(includes "$root/$from" "$banned")
        if [ -n "$hits" ]; then
            echo "check-layers: FAIL: $why:"
            echo "$hits" | sed "s|^$root/|  |"
            failed=1
        fi
    done

    local cmake="$root/apps/CMakeLists.txt"
    local target other
    for target in parkfx_cli parkfx_viewer parkfx_app; do
        for other in parkfx_cli parkfx_viewer; do
            [ "$target" != "$other" ] || continue
            if linked "$cmake" "$target" | grep -qx "$other"; then
                echo "check-layers: FAIL: apps/CMakeLists.txt: $target links $other"
                failed=1
            fi
        done
    done
    return $failed
}

# A tree that keeps every rule, with one file per folder.
cleanTree() {
    local root=$1
    local dir
    for dir in apps/common apps/cli apps/viewer apps/parkfx apps/web src/gl src/core \
               src/scene src/render src/effects/glass; do
        mkdir -p "$root/$dir"
    done
    printf '#include "core/Params.h"\n' > "$root/apps/common/CommandLine.h"
    printf '#include "common/CommandLine.h"\n#include "render/Renderer.h"\n' \
        > "$root/apps/cli/Commands.cpp"
    printf '#include "common/FrontEnd.h"\n' > "$root/apps/viewer/Viewer.cpp"
    printf '#include "cli/Commands.h"\n#include "viewer/Viewer.h"\n' \
        > "$root/apps/parkfx/main.cpp"
    printf '#include "common/FrontEnd.h"\n#include "viewer/Viewer.h"\n' \
        > "$root/apps/web/WebMain.cpp"
    printf '#include "gl/Object.h"\n/// reads `#include "common/x.glsl"`\n' \
        > "$root/src/gl/Shader.h"
    printf '#include "core/Error.h"\n' > "$root/src/core/Params.cpp"
    printf '#include "core/Rng.h"\n' > "$root/src/scene/Park.cpp"
    printf '#include "scene/Scene.h"\n' > "$root/src/render/Renderer.h"
    printf '#include "render/Effect.h"\n' > "$root/src/effects/glass/Glass.cpp"
    cat > "$root/apps/CMakeLists.txt" <<'EOF'
add_library(parkfx_app STATIC common/CommandLine.cpp)
target_link_libraries(parkfx_app PUBLIC parkfx_engine PRIVATE CLI11::CLI11)
target_link_libraries(parkfx_cli PUBLIC parkfx_app PRIVATE parkfx_warnings)
target_link_libraries(parkfx_viewer PUBLIC parkfx_app parkfx_imgui_backends
                      PRIVATE parkfx_warnings)
target_link_libraries(parkfx PRIVATE parkfx_cli parkfx_viewer parkfx_app)
EOF
}

selfTest() {
    selfTestDir=$(mktemp -d) || return 1
    trap 'rm -rf "$selfTestDir"' EXIT
    local tmp=$selfTestDir
    local failed=0
    cleanTree "$tmp/clean"
    if ! check "$tmp/clean" > "$tmp/out"; then
        echo "check-layers: self-test FAIL: a clean tree fails:"
        cat "$tmp/out"
        failed=1
    fi
    # file | lines to add (printf %b) | what the message must say
    local cases=(
        'apps/viewer/Viewer.cpp|#include "cli/Commands.h"|the viewer includes'
        'apps/viewer/Viewer.cpp|  #  include <../cli/Commands.h>|the viewer includes'
        'apps/cli/Commands.cpp|#include "viewer/Viewer.h"|front end includes the viewer'
        'apps/viewer/Viewer.cpp|#include "web/Page.h"|the viewer includes'
        'apps/web/WebMain.cpp|#include "cli/Commands.h"|the browser'"'"'s page includes'
        'apps/common/CommandLine.h|#include "cli/Commands.h"|below both front ends'
        'src/render/Renderer.h|#include "common/CommandLine.h"|the engine includes'
        'src/gl/Shader.h|#include "render/Renderer.h"|src/gl includes'
        'src/core/Params.cpp|#include "effects/glass/Glass.h"|src/core includes'
        'src/scene/Park.cpp|#include "render/Settings.h"|src/scene includes'
        'apps/CMakeLists.txt|target_link_libraries(parkfx_viewer PRIVATE parkfx_cli)|viewer links'
        'apps/CMakeLists.txt|target_link_libraries(parkfx_cli PUBLIC\n    parkfx_viewer)|cli links'
        'apps/CMakeLists.txt|target_link_libraries(parkfx_app PUBLIC parkfx_cli)|app links'
    )
    local i=0 item file line expect
    for item in "${cases[@]}"; do
        i=$((i + 1))
        file=${item%%|*}
        expect=${item##*|}
        line=${item#*|}
        line=${line%|*}
        rm -rf "$tmp/case"
        cleanTree "$tmp/case"
        printf '%b\n' "$line" >> "$tmp/case/$file"
        if check "$tmp/case" > "$tmp/out"; then
            echo "check-layers: self-test FAIL: case $i passes: '$line' added to $file"
            failed=1
        elif ! grep -qF "$expect" "$tmp/out"; then
            echo "check-layers: self-test FAIL: case $i does not say '$expect':"
            cat "$tmp/out"
            failed=1
        fi
    done
    if [ $failed -eq 0 ]; then
        echo "check-layers: self-test ok (${#cases[@]} violations caught, the clean tree passes)"
    fi
    return $failed
}

if [ $# -ne 1 ]; then
    echo "usage: check-layers.sh SOURCE_DIR | --self-test" >&2
    exit 2
fi
if [ "$1" = "--self-test" ]; then
    selfTest
    exit $?
fi
if check "$1"; then
    echo "check-layers: ok"
    exit 0
fi
exit 1
