#!/usr/bin/env bash
# Rewrites every citation of the specification's documents (which are not in the repository) to
# the repository's own documents (issue 16 item 2):
#
#   MODEL §N          -> docs/model.md §N        (the same section numbers)
#   AIRCRAFT          -> docs/aircraft.md
#   RENDERING         -> docs/rendering-stack.md
#   STYLE [§]N        -> docs/style.md §N
#   CONDITIONS        -> docs/conditions.md
#
# (each name followed by .md; a relative path in front, such as ../../shared/, goes too). The
# names are spelt with character classes below so that this file never cites them itself.
#
#   scripts/retarget-citations.sh [TREE]     (default: the repository holding this script)
#
# Idempotent: it only matches the upper-case names, which it never writes, so a second run
# changes nothing, and it never writes docs/docs/. It touches only files that hold a match.
# Files: what scripts/check-citations.cmake scans (*.cpp *.hpp *.h CMakeLists.txt *.cmake *.sh
# *.py *.yaml docs/*.md README.md), less build*/, out/, .git/, the failing fixture
# tests/docs/fixture/ and the two citation scripts; plus assets/models/aircraft.gltf, whose
# asset.extras repeat a citation that assets/generate_models.py writes (the generator test
# compares the two byte for byte, so both must change together).
#
# The changes are comments and documentation, and the few string literals that are citations
# themselves (two error messages' "expected a ... parameter", the sweep map's caption, the
# glTF's likeness note); no other program text holds these names.
set -euo pipefail
export LC_ALL=C  # bytes: the same matches whatever the locale (§ is two bytes in UTF-8)
root=$(cd "${1:-$(dirname "$0")/..}" && pwd)
cd "$root"

# Upper-case names as bracket expressions, so that no line here holds a citation.
M='[M]ODEL\.md' A='[A]IRCRAFT\.md' R='[R]ENDERING\.md' S='[S]TYLE\.md' C='[C]ONDITIONS\.md'
any="([M]ODEL|[A]IRCRAFT|[R]ENDERING|[S]TYLE|[C]ONDITIONS)\.md"

# One-off rewrites first (phrases that would read wrongly after the general rule), then
# relative paths to the specification's folder, then the bare names. With -z the file is one
# record: ^ is its start and [^...] also matches a line break.
script=$(cat <<EOF
s#\[\`$M\`\]\(docs/model-notes\.md\)#[\`docs/model.md\`](docs/model.md)#g
s#\($M, supplied with the\nproject's inputs\)#(docs/model.md, in this\nrepository)#g
s#[A-Za-z0-9_./-]*shared/$M#docs/model.md#g
s#[A-Za-z0-9_./-]*shared/$A#docs/aircraft.md#g
s#[A-Za-z0-9_./-]*shared/$R#docs/rendering-stack.md#g
s#[A-Za-z0-9_./-]*shared/$S#docs/style.md#g
s#[A-Za-z0-9_./-]*shared/$C#docs/conditions.md#g
s#(^|[^A-Za-z0-9_/])$M section ([0-9]+)#\1docs/model.md §\2#g
s#(^|[^A-Za-z0-9_/])$S (§)?([0-9]+)\b#\1docs/style.md §\3#g
s#(^|[^A-Za-z0-9_/])$M#\1docs/model.md#g
s#(^|[^A-Za-z0-9_/])$A#\1docs/aircraft.md#g
s#(^|[^A-Za-z0-9_/])$R#\1docs/rendering-stack.md#g
s#(^|[^A-Za-z0-9_/])$S#\1docs/style.md#g
s#(^|[^A-Za-z0-9_/])$C#\1docs/conditions.md#g
s#docs/docs/#docs/#g
EOF
)

changed=0
while IFS= read -r -d '' f; do
  grep -qE "$any" "$f" || continue
  # -z: the whole file is one record, so that a rule may span a line break.
  sed -E -z -i "$script" "$f"
  echo "retargeted: ${f#./}"
  changed=$((changed + 1))
done < <(find . \( -path ./.git -o -path './build*' -o -path ./out -o -path ./tests/docs/fixture \) -prune -o \
  -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name CMakeLists.txt -o -name '*.cmake' \
  -o -name '*.sh' -o -name '*.py' -o -name '*.yaml' -o -name README.md -o -path './docs/*.md' \
  -o -path ./assets/models/aircraft.gltf \) \
  ! -path ./scripts/retarget-citations.sh ! -path ./scripts/check-citations.cmake -print0 | sort -z)
echo "retarget-citations: $changed file(s) changed"
