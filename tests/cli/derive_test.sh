#!/usr/bin/env bash
# hbal derive writes MODEL.json with the keys of the format, and hbal modes reads it back.
set -u
hbal=$1
repo=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$hbal" derive "$repo/mjcf/humanoid.xml" --pose upright --contacts left_foot,right_foot \
  --order 5 -o "$tmp/model.json" || { echo "derive failed"; exit 1; }
python3 - "$tmp/model.json" <<'PY' || exit 1
import json, sys
m = json.load(open(sys.argv[1]))
keys = ["mjcf", "contacts", "qpos0", "tau0", "nv", "rank", "singular_values", "k", "Sigma", "U",
        "G", "C", "A", "B", "sampling"]
missing = [k for k in keys if k not in m]
assert not missing, f"missing keys {missing}"
assert m["nv"] == 38 and m["rank"] == 26 and m["k"] == 5
assert len(m["qpos0"]) == 39 and len(m["tau0"]) == 32 and len(m["singular_values"]) == 38
assert len(m["U"]) == 38 and all(len(row) == 5 for row in m["U"])
assert len(m["A"]) == 10 and len(m["B"]) == 10 and len(m["B"][0]) == 5
for key in ["N", "magnitude", "seed", "G_fit_residual"]:
    assert key in m["sampling"], key
print("model.json ok")
PY
modes=$("$hbal" modes "$tmp/model.json") || { echo "modes failed"; exit 1; }
echo "$modes"
[ "$(grep -c '^mode ' <<<"$modes")" -eq 5 ] || { echo "expected 5 modes"; exit 1; }
# mode 1 moves the com along x, mode 2 along y (the unit direction's component above 0.9)
grep -E '^mode 1:.*along \([+-]0\.9[0-9]{2} ' <<<"$modes" >/dev/null || { echo "mode 1 not along x"; exit 1; }
grep -E '^mode 2:.*along \([+-]0\.[0-9]{3} [+-](0\.9[0-9]{2}|1\.000) ' <<<"$modes" >/dev/null || {
  echo "mode 2 not along y"; exit 1; }
# the same command gives the same file: deterministic
"$hbal" derive "$repo/mjcf/humanoid.xml" --pose upright --contacts left_foot,right_foot \
  --order 5 -o "$tmp/again.json" >/dev/null
cmp -s "$tmp/model.json" "$tmp/again.json" || { echo "derive is not deterministic"; exit 1; }
# the paper's fig. 2: one png of the five modes, and a clear error for a folder that is not there
"$hbal" modes "$tmp/model.json" --render "$tmp/modes.png" >/dev/null || { echo "modes --render failed"; exit 1; }
python3 - "$tmp/modes.png" <<'PY' || exit 1
import struct, sys
data = open(sys.argv[1], "rb").read()
assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a png"
width, height = struct.unpack(">II", data[16:24])
# five panels drawn: a few hundred pixels each way and more than blank-image bytes
assert width > 500 and height > 300 and len(data) > 20000, (width, height, len(data))
print("modes.png ok", width, height, len(data))
PY
err=$("$hbal" modes "$tmp/model.json" --render "$tmp/no/such/dir/modes.png" 2>&1 >/dev/null) && {
  echo "modes --render into a missing folder succeeded"; exit 1; }
grep -q "no/such/dir" <<<"$err" || { echo "error does not name the path: $err"; exit 1; }
[ -z "$(find "$tmp" -name '.hbal-tmp.*' -o -name '*.tmp*')" ] || { echo "temporary files left"; exit 1; }
# issue 34, item 12: without --pose or --qpos-file derive took qpos0 without saying so
out=$("$hbal" derive "$repo/mjcf/humanoid.xml" --contacts left_foot,right_foot --order 2 \
  -o "$tmp/default.json") || { echo "derive without --pose failed"; exit 1; }
grep -qx "pose default: the model's qpos0 (no --pose or --qpos-file)" <<<"$out" ||
  { echo "derive without --pose does not say its pose: $out"; exit 1; }
out=$("$hbal" derive "$repo/mjcf/humanoid.xml" --pose upright --contacts left_foot,right_foot \
  --order 2 -o "$tmp/upright.json")
grep -q "^pose default" <<<"$out" && { echo "derive --pose upright says default"; exit 1; }
echo "ok"
