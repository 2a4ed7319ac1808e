#!/usr/bin/env bash
# Formats the tree's C++ files with clang-format-14 and the top-level .clang-format.
# Usage: tools/scripts/format.sh           rewrites every file in place
#        tools/scripts/format.sh --check   changes nothing; lists the files that are not formatted
#                                          and exits 1 if there are any (the gate's check)
# The files: *.cpp and *.hpp under the source folders below; build trees and the headers CMake
# generates (build/*/generated) are not sources and are left out.
# clang-format-14 is Debian 12's; tools/scripts/install-deps.sh --with-lint installs it. Its
# version is pinned because another version formats some constructs differently.
set -euo pipefail
cd "$(dirname "$0")/../.."
check=0
case "${1:-}" in
  --check) check=1 ;;
  "") ;;
  *) echo "format.sh: unknown option $1 (usage: format.sh [--check])" >&2; exit 2 ;;
esac
cf=${CLANG_FORMAT:-clang-format-14}
command -v "$cf" >/dev/null || { echo "format.sh: $cf not found (tools/scripts/install-deps.sh --with-lint)" >&2; exit 2; }
mapfile -d '' files < <(find engine heuristics parallel instances experiments tests tools \
  \( -name build -o -name generated \) -prune -o -type f \( -name '*.cpp' -o -name '*.hpp' \) -print0 | sort -z)
if [ "$check" = 0 ]; then
  printf '%s\0' "${files[@]}" | xargs -0 -n 50 "$cf" -i --style=file
  exit 0
fi
# --dry-run -Werror reports each unformatted spot as "file:line:col: error: code should be
# clang-formatted"; one process for all files is much faster than one per file.
rc=0
out=$(printf '%s\0' "${files[@]}" | xargs -0 "$cf" --dry-run -Werror --style=file 2>&1) || rc=$?
mapfile -t bad < <(sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' <<<"$out" | sort -u)
if [ "$rc" != 0 ] && [ ${#bad[@]} -eq 0 ]; then  # it failed for another reason: say which
  printf '%s\n' "$out" >&2
  echo "format.sh: $cf failed (exit $rc)" >&2
  exit 2
fi
if [ ${#bad[@]} -gt 0 ]; then
  echo "format.sh: ${#bad[@]} of ${#files[@]} files are not formatted (run tools/scripts/format.sh):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "format.sh: all ${#files[@]} C++ files are formatted"
