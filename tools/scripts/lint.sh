#!/usr/bin/env bash
# Runs clang-tidy-14 (checks: the top-level .clang-tidy; every finding is an error) on the C++ files
# a change touches; tools/check.sh runs it in its stage "Format and lint".
# Usage: tools/scripts/lint.sh [build-dir]   or   tools/scripts/lint.sh --all (the whole tree)
#   build-dir: a configured build whose compile_commands.json names each .cpp (not a unity build,
#   whose database holds only the unity_*.cxx files, so no changed file would be linted). Default:
#   build/lint, the Release preset with CMAKE_UNITY_BUILD=OFF, configured here (no compiling).
# The change: the files that differ between the commit ${MRCR_LINT_BASE:-HEAD~1} and the working
# tree (so on a branch, MRCR_LINT_BASE=main lints everything the branch changed; untracked files
# are not part of it until they are added). On a shallow clone without that commit nothing is
# linted, and the script says so.
# Which translation units: every changed .cpp that the build compiles; for a changed .hpp, one
# .cpp of the build that includes it (the first by name), whose run reports the header's findings
# (.clang-tidy's HeaderFilterRegex); a header no compiled file includes is skipped, with a note.
# The whole tree: tools/scripts/lint.sh --all. File by file it would take about two CPU hours
# (some 40 s a file, nearly all of it parsing the same Boost, Eigen, json, CLI11 and Catch2
# headers), so --all lints a unity build instead (build/lint-unity, the units of the gate's unity
# about 31 units): each .cpp is then an included file of its unit, and .clang-tidy's
# HeaderFilterRegex reports its findings like a header's. About 9 CPU minutes. Two checks see the
# unity files themselves and are left out of that run: bugprone-suspicious-include (a unity file
# includes .cpp files by design; no .cpp of ours includes another) and clang's warning about
# GCC's -Wno-subobject-linkage, which the compile database carries.
set -euo pipefail
cd "$(dirname "$0")/../.."
if [ "${1:-}" = "--all" ]; then
  build=build/lint-unity
  cmake --preset release -B "$build" -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=8 >/dev/null
  mapfile -t generated < <(ninja -C "$build" -t targets all 2>/dev/null | sed -n 's/^\(generated\/[^:]*\): .*/\1/p')
  [ ${#generated[@]} -eq 0 ] || ninja -C "$build" "${generated[@]}" >/dev/null
  units=$(python3 -c "import json, sys; print(len(json.load(open(sys.argv[1]))))" "$build/compile_commands.json")
  echo "lint.sh --all: clang-tidy on the whole tree, $units units of $build"
  if ! run-clang-tidy-14 -quiet -p "$build" -j "$(nproc)" -checks=-bugprone-suspicious-include \
       -extra-arg=-Wno-unknown-warning-option; then
    echo "lint.sh --all: clang-tidy found problems (above)" >&2
    exit 1
  fi
  echo "lint.sh --all: no findings in $units units"
  exit 0
fi
build=${1:-build/lint}
base=${MRCR_LINT_BASE:-HEAD~1}
db="$build/compile_commands.json"
if [ $# -eq 0 ]; then
  cmake --preset release -B "$build" -DCMAKE_UNITY_BUILD=OFF >/dev/null
fi
[ -f "$db" ] || { echo "lint.sh: no $db (configure first: cmake --preset release -B $build -DCMAKE_UNITY_BUILD=OFF)" >&2; exit 2; }
if grep -q '/Unity/unity_' "$db"; then
  echo "lint.sh: $db is of a unity build (it names no .cpp file); give a build configured with -DCMAKE_UNITY_BUILD=OFF" >&2
  exit 2
fi
command -v clang-tidy-14 >/dev/null && command -v run-clang-tidy-14 >/dev/null ||
  { echo "lint.sh: clang-tidy-14 or run-clang-tidy-14 not found (tools/scripts/install-deps.sh --with-lint)" >&2; exit 2; }
if ! git rev-parse -q --verify "$base^{commit}" >/dev/null; then
  echo "lint.sh: no commit $base here (a shallow clone?): no change to lint, nothing linted"
  exit 0
fi

mapfile -t changed < <(git diff --name-only --diff-filter=d "$base" -- \
  'engine/*' 'heuristics/*' 'parallel/*' 'instances/*' 'experiments/*' 'tests/*' 'tools/*' |
  grep -E '\.(cpp|hpp)$' || true)
if [ ${#changed[@]} -eq 0 ]; then
  echo "lint.sh: no C++ file changed since $base: nothing to lint"
  exit 0
fi

# The translation units: each changed .cpp that the build compiles; for a changed .hpp, the
# first compiled .cpp (by name) that includes it, directly or through other project headers.
mapfile -t selected < <(python3 - "$db" "${changed[@]}" <<'PY'
import json, os, re, sys
db, changed = sys.argv[1], sys.argv[2:]
root = os.getcwd()
units = sorted({os.path.relpath(os.path.normpath(os.path.join(e["directory"], e["file"])), root)
                for e in json.load(open(db))})
units = [u for u in units if not u.startswith("..")]
include = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)
includers = {}  # project file -> the project files that include it directly
def scan(f):
    try:
        text = open(f, encoding="utf-8", errors="replace").read()
    except OSError:
        return
    for h in include.findall(text):
        includers.setdefault(h, set()).add(f)
for d in ("engine", "heuristics", "parallel", "instances", "experiments", "tests", "tools"):
    for dirpath, _, names in os.walk(d):
        for n in names:
            if n.endswith((".cpp", ".hpp")):
                scan(os.path.join(dirpath, n))
compiled = set(units)
chosen = []
for f in changed:
    unit = None
    if f.endswith(".cpp"):
        if f in compiled:
            unit = f
        else:
            print(f"lint.sh: skipped {f}: the build does not compile it", file=sys.stderr)
    else:
        seen, frontier = {f}, [f]
        while frontier and unit is None:
            reached = sorted(set().union(*(includers.get(h, set()) for h in frontier)) - seen)
            hits = [u for u in reached if u in compiled]
            if hits:
                unit = hits[0]
            seen.update(reached)
            frontier = [h for h in reached if h.endswith(".hpp")]
        if unit is None:
            print(f"lint.sh: skipped {f}: no file the build compiles includes it", file=sys.stderr)
        else:
            print(f"lint.sh: {f} through {unit}", file=sys.stderr)
    if unit and unit not in chosen:
        chosen.append(unit)
print("\n".join(chosen))
PY
)
if [ ${#selected[@]} -eq 0 ] || [ -z "${selected[0]}" ]; then
  echo "lint.sh: none of the ${#changed[@]} changed C++ files is compiled by the build: nothing linted"
  exit 0
fi

# Headers CMake generates (build/*/generated, e.g. the viewer's embedded page) must exist for
# clang-tidy to parse the units that include them; they are cheap to make.
if [ -f "$build/build.ninja" ]; then
  mapfile -t generated < <(ninja -C "$build" -t targets all 2>/dev/null | sed -n 's/^\(generated\/[^:]*\): .*/\1/p')
  [ ${#generated[@]} -eq 0 ] || ninja -C "$build" "${generated[@]}" >/dev/null
fi

echo "lint.sh: clang-tidy on ${#selected[@]} files (changed since $base): ${selected[*]}"
root=$(pwd -P)
regex=$(printf '%s\n' "${selected[@]}" | sed 's/[.[\*^$()+?{}|]/\\&/g; s|^|^'"$root"'/|; s|$|$|' | paste -sd'|')
jobs=$(nproc)
if ! run-clang-tidy-14 -quiet -p "$build" -j "$jobs" "$regex"; then
  echo "lint.sh: clang-tidy found problems (above); fix them or, where a finding is wrong, say why:" \
       "// NOLINT(check-name): reason" >&2
  exit 1
fi
echo "lint.sh: no findings"
