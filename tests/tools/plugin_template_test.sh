#!/usr/bin/env bash
# Installs lam into a temporary prefix, builds examples/plugin_template against it with
# find_package(lam), and loads the plugin with the installed lamrun.
set -euo pipefail
build_dir=$1
source_dir=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

cmake --install "$build_dir" --prefix "$tmp/prefix" > "$tmp/install.log"
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$source_dir/examples/plugin_template" -B "$tmp/build" -G Ninja -DCMAKE_PREFIX_PATH="$tmp/prefix" \
      "${launcher[@]}" > "$tmp/configure.log"
cmake --build "$tmp/build" > "$tmp/build.log"

lamrun=$tmp/prefix/bin/lamrun
out=$("$lamrun" plugins --plugin-path "$tmp/build")
grep -qE "primitive +nod +.*liblam_nod.so" <<<"$out" || { echo "FAIL: the plugin was not found"; echo "$out"; exit 1; }

printf 'action nodding {\n  category with_main_support / main_only\n  roles manipulator, main, main_support\n  sec {\n    manipulator, main : N T N\n    main, main_support : T T T\n  }\n  primitives {\n    1: arm_move(main), nod(depth = 3 cm)\n    2: nod(duration = 2 cm)\n  }\n}\n' > "$tmp/nod.act"
out=$("$lamrun" check --plugin-path "$tmp/build" "$tmp/nod.act" 2>&1) && { echo "FAIL: a length as duration was accepted"; exit 1; }
grep -q "nod.act:10:12: error: 'duration' must be a time, not a length" <<<"$out" || { echo "FAIL: $out"; exit 1; }

# The installed lamrun finds the installed library beside it, and nothing else, when the source
# tree is out of the way.
share=$tmp/prefix/share/lam/actions
[[ -f $share/std.act ]] || { echo "FAIL: std.act was not installed"; exit 1; }
"$lamrun" show put_on_top > /dev/null
# A run from the installed library alone: the robots' models came with their .act files.
LAM_ACT_PATH=$share:$tmp/prefix/share/lam/robots "$lamrun" "$source_dir/examples/library/shake.act" \
  --out "$tmp/run" -q || { echo "FAIL: a run with the installed robots"; exit 1; }
echo "1 passed, 0 failed"
