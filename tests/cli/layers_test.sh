#!/usr/bin/env bash
# the stages' layering (docs/code_map.md): a file of src/STAGE includes only its own stage and
# the stages before it (model → reduction → qp → control → scenario → render → study → the
# public library humanoid_balance → cli); no command includes another command's header; every
# file of src/cli stays short (issue 40).
set -u
repo=$2
order=(model reduction qp control scenario render study humanoid_balance cli)
fail=0
rank() { local i; for i in "${!order[@]}"; do [ "${order[$i]}" = "$1" ] && echo "$i" && return; done; echo -1; }
cd "$repo/src" || exit 1
while IFS= read -r file; do
  stage=${file%%/*}
  own=$(rank "$stage")
  [ "$own" -ge 0 ] || { echo "FAIL $file: src/$stage is not a stage"; fail=1; continue; }
  while IFS= read -r included; do
    used=${included%%/*}
    if [ "$(rank "$used")" -gt "$own" ]; then
      echo "FAIL $file includes $included: $used comes after $stage"; fail=1
    fi
    # a command's header is for main.cc alone
    if [[ $included == cli/*_command.h && $file != cli/main.cc &&
          ${file%.cc} != "${included%.h}" ]]; then
      echo "FAIL $file includes another command's header $included"; fail=1
    fi
  done < <(sed -n 's/^#include "\([a-z_]*\/[^"]*\)".*/\1/p' "$file")
done < <(find . -name '*.h' -o -name '*.cc' | sed 's|^\./||' | grep -v '^CMakeLists')
# "about 150 lines": 160 at most
for file in cli/*.h cli/*.cc; do
  lines=$(wc -l < "$file")
  if [ "$lines" -gt 160 ]; then echo "FAIL src/$file has $lines lines (about 150 at most)"; fail=1; fi
done
[ $fail -eq 0 ] && echo "ok   every include follows the stages' order; src/cli is thin"
exit $fail
