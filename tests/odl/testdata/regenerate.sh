#!/usr/bin/env bash
# Rewrites the golden expectations of the ODL tests from the current parser:
#   fail_*.expected  the rendered diagnostics of fail_*.ovl (what odl_check writes to stderr)
#   ok_*.expected    the description of ok_*.ovl (what odl_check writes to stdout)
# Usage: tests/odl/testdata/regenerate.sh [BUILD_DIR]   (default: build/dev)
# Build odl_check first (ninja -C BUILD_DIR odl_check), then review the diff.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
build="${1:-$root/build/dev}"
case "$build" in /*) ;; *) build="$PWD/$build" ;; esac
tool="$build/tests/odl/odl_check"
if [ ! -x "$tool" ]; then
  echo "regenerate.sh: $tool not found; build it with: ninja -C $build odl_check" >&2
  exit 2
fi

cd "$here"  # Files are named by their bare names in the expectations.
shopt -s nullglob
for f in fail_*.ovl; do
  status=0
  "$tool" "$f" >/dev/null 2>"${f%.ovl}.expected" || status=$?
  # A fail_ file shows at least one diagnostic; exit 0 is allowed for warnings alone.
  if [ "$status" -gt 1 ] || [ ! -s "${f%.ovl}.expected" ]; then
    echo "regenerate.sh: $f gave exit status $status and no diagnostics" >&2
    exit 1
  fi
done
for f in ok_*.ovl; do
  if ! "$tool" "$f" >"${f%.ovl}.expected"; then
    echo "regenerate.sh: $f is not valid" >&2
    exit 1
  fi
done
echo "regenerate.sh: rewrote $(ls fail_*.expected ok_*.expected | wc -l) expectations in $here"
