#!/usr/bin/env bash
# Runs clang-tidy-14 (checks: the top-level .clang-tidy; every finding is an error) on the C++ files
# a change touches; tools/check.sh runs it in its stage "Format and lint".
# Usage: tools/scripts/lint.sh [build-dir]        (default build/release, configured: it needs
#                                                   the build's compile_commands.json)
# The change: the files that differ between the commit ${MRCR_LINT_BASE:-HEAD~1} and the working
# tree (so on a branch, MRCR_LINT_BASE=main lints everything the branch changed; untracked files
# are not part of it until they are added). On a shallow clone without that commit nothing is
# linted, and the script says so.
# Which translation units: every changed .cpp that the build compiles; for a changed .hpp, one
# .cpp of the build that includes it (the first by name), whose run reports the header's findings
# (.clang-tidy's HeaderFilterRegex); a header no compiled file includes is skipped, with a note.
# The whole tree takes about two CPU hours (some 40 s a file), too long for the gate; run it with
#   run-clang-tidy-14 -p build/release -j2 '/(engine|heuristics|parallel|instances|experiments|tests|tools)/'
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/release}
base=${MRCR_LINT_BASE:-HEAD~1}
db="$build/compile_commands.json"
[ -f "$db" ] || { echo "lint.sh: no $db (configure first: cmake --preset release)" >&2; exit 2; }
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

root=$(pwd -P)
# The build's translation units, relative to the source root.
mapfile -t units < <(python3 -c '
import json, os, sys
root = sys.argv[2]
for e in json.load(open(sys.argv[1])):
    f = os.path.normpath(os.path.join(e["directory"], e["file"]))
    if f.startswith(root + "/"):
        print(f[len(root) + 1:])
' "$db" "$root" | sort -u)
declare -A compiled=()
for u in "${units[@]}"; do compiled[$u]=1; done

selected=()
declare -A chosen=()
for f in "${changed[@]}"; do
  unit=
  case "$f" in
    *.cpp)
      if [ -n "${compiled[$f]:-}" ]; then unit=$f
      else echo "lint.sh: skipped $f: the build in $build does not compile it"; fi ;;
    *.hpp)
      for u in "${units[@]}"; do
        if grep -qF "#include \"$f\"" "$u"; then unit=$u; break; fi
      done
      if [ -z "$unit" ]; then echo "lint.sh: skipped $f: no file the build compiles includes it"
      else echo "lint.sh: $f through $unit"; fi ;;
  esac
  if [ -n "$unit" ] && [ -z "${chosen[$unit]:-}" ]; then
    chosen[$unit]=1
    selected+=("$unit")
  fi
done
if [ ${#selected[@]} -eq 0 ]; then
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
regex=$(printf '%s\n' "${selected[@]}" | sed 's/[.[\*^$()+?{}|]/\\&/g; s|^|^'"$root"'/|; s|$|$|' | paste -sd'|')
jobs=$(nproc)
if ! run-clang-tidy-14 -quiet -p "$build" -j "$jobs" "$regex"; then
  echo "lint.sh: clang-tidy found problems (above); fix them or, where a finding is wrong, say why:" \
       "// NOLINT(check-name): reason" >&2
  exit 1
fi
echo "lint.sh: no findings"
