#!/bin/bash
# Writes expected/ from cases.txt with the romscope given (ROMSCOPE=path): run once, with the
# implementation the outputs must stay identical to; the test (tests/app/golden_outputs_cli_test.cpp)
# compares every later build with them byte for byte.
set -euo pipefail
cd "$(dirname "$0")"
out=$(mktemp -d)
mkdir -p expected
while IFS=$'\t' read -r name args; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  eval "set -- ${args//@OUT@/$out}"
  code=0
  "$ROMSCOPE" "$@" 2>"$out/err" || code=$?
  cp "$out/$name" "expected/$name"
  { echo "exit $code"; sed "s|$out|@OUT@|g" "$out/err"; } >"expected/$name.err"
done <cases.txt
rm -rf "$out"
