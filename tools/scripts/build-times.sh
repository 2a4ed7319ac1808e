#!/usr/bin/env bash
# Where a build's time goes: configures PRESET (default release) into build/times-PRESET without
# ccache, builds TARGETS (default all) with every compile timed, and prints the build's wall and
# CPU seconds (user + sys; on a shared machine CPU / cores estimates the quiet wall time) and the
# heaviest translation units. Usage: tools/scripts/build-times.sh [PRESET [TARGET...]]
set -euo pipefail
cd "$(dirname "$0")/../.."
preset=${1:-release}; shift || true
dir=build/times-$preset
log=$PWD/$dir/compile-times.txt
launcher=$PWD/$dir/timed-compile.sh
rm -rf "$dir" && mkdir -p "$dir"
# The compiler launcher: one line "wall user sys object" per compile.
cat >"$launcher" <<LAUNCHER
#!/usr/bin/env bash
out=""; prev=""
for a in "\$@"; do [ "\$prev" = "-o" ] && out=\$a; prev=\$a; done
exec /usr/bin/time -a -o "$log" -f "%e %U %S \$out" "\$@"
LAUNCHER
chmod +x "$launcher"
cmake --preset "$preset" -B "$dir" -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" >/dev/null
/usr/bin/time -f '%e %U %S' -o "$dir/build-time.txt" cmake --build "$dir" -j"$(nproc)" ${1:+--target "$@"} >/dev/null
read -r wall user sys <"$dir/build-time.txt"
echo "build-times: $preset: wall $wall s, CPU $(awk "BEGIN{print $user + $sys}") s over $(wc -l <"$log") compiles"
echo "heaviest units (CPU s, object):"
awk '{printf "%8.1f  %s\n", $2 + $3, $4}' "$log" | sort -rn | head -"${TOP:-15}"
