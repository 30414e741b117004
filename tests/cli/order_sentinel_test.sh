#!/usr/bin/env bash
# an outcome the paper ties to the model order must hang on it (issue 37): SCENARIO run with the
# order of its pair OTHER (the same push or pose at the other k, the other outcome) must FAIL its
# own expectations, as a judged run (exit 1, summary.json passed false), not an error. when the
# two files give the same order the test fails at once: a controller that ignores its order, or
# a pair that no longer differs in k, is caught.
#   order_sentinel_test.sh HBAL SCENARIO OTHER
set -u
hbal=$1
scenario=$2
other=$3
out=$(mktemp -d "${TMPDIR:-/tmp}/hbal_order_sentinel.XXXXXX")
trap 'rm -rf "$out"' EXIT
name=$(basename "$scenario" .yaml)

# the order of a scenario's controllers (the pairs have one each)
order_of() { grep -E '^ +order: *[0-9]+' "$1" | head -n 1 | sed -E 's/^ +order: *([0-9]+).*/\1/'; }
own=$(order_of "$scenario")
swapped=$(order_of "$other")
if [ -z "$own" ] || [ -z "$swapped" ]; then
  echo "FAIL $name: no order in $scenario or $other"; exit 1
fi
if [ "$own" = "$swapped" ]; then
  echo "FAIL $name: both scenarios are at order $own: the pair no longer tests the order"; exit 1
fi

"$hbal" check "$scenario" --out-root "$out" --set "controllers.*.order=$swapped" > "$out.log" 2>&1
code=$?
found=("$out"/*/summary.json)
summary=${found[0]}
if [ ! -f "$summary" ] || { [ $code -ne 0 ] && [ $code -ne 1 ]; }; then
  echo "FAIL $name: no verdict at order $swapped (exit $code)"; cat "$out.log"; rm -f "$out.log"
  exit 1
fi
rm -f "$out.log"
verdict=$(python3 - "$summary" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
failing = [e["name"] for e in s["expectations"] if not e["passed"]]
print(("failed" if not s["passed"] else "passed"), ",".join(failing) or "-")
PY
)
echo "$name at order $swapped (its own $own): $verdict"
case $verdict in
  failed*) echo "ok $name" ;;
  *) echo "FAIL $name: its outcome holds at order $swapped too: it does not depend on k"; exit 1 ;;
esac
