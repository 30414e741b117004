#!/usr/bin/env bash
# bad input: a non-zero exit and one clear line on stderr naming what is wrong.
set -u
hbal=$1
repo=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '<mujoco>\n  <worldbody>\n    <body name="a">\n  </worldbody>\n' > "$tmp/broken.xml"
fail=0

# expect_error DESCRIPTION PATTERN COMMAND...: exits non-zero, one stderr line matching PATTERN
expect_error() {
  local what=$1 pattern=$2
  shift 2
  local err
  err=$("$@" 2>&1 >/dev/null)
  local code=$?
  local lines
  lines=$(printf '%s\n' "$err" | grep -c .)
  if [ $code -eq 0 ]; then echo "FAIL $what: exit 0"; fail=1; return; fi
  if [ $code -ge 128 ]; then echo "FAIL $what: crashed (exit $code)"; fail=1; return; fi
  if [ "$lines" -ne 1 ]; then echo "FAIL $what: $lines lines: $err"; fail=1; return; fi
  if ! grep -q -- "$pattern" <<<"$err"; then echo "FAIL $what: '$err' lacks '$pattern'"; fail=1; return; fi
  echo "ok   $what: $err"
}

model="$repo/mjcf/humanoid.xml"
expect_error "missing mjcf" "nothere.xml" "$hbal" info "$tmp/nothere.xml"
expect_error "malformed mjcf" "Line number=3" "$hbal" info "$tmp/broken.xml"
expect_error "unknown body" "left_hoof" "$hbal" info "$model" --contacts left_hoof
expect_error "unknown body lists names" "left_foot" "$hbal" info "$model" --contacts left_hoof
expect_error "unknown pose" "crouch" "$hbal" info "$model" --contacts left_foot --pose crouch
expect_error "no box sole" "box" "$hbal" info "$model" --contacts left_hand
expect_error "push without contacts" "--contacts" "$hbal" info "$model" --push chest
expect_error "push unknown body" "chestt" "$hbal" info "$model" --contacts left_foot,right_foot --push chestt
expect_error "push zero direction" "direction" "$hbal" info "$model" --contacts left_foot,right_foot --push chest --push-direction 0,0
expect_error "push nan duration" "duration" "$hbal" info "$model" --contacts left_foot,right_foot --push chest --push-duration nan
expect_error "ik target without contacts" "--contacts" "$hbal" info "$model" --com-shift 0,0.11,0
expect_error "ik target out of reach" "com" "$hbal" info "$model" --contacts left_foot,right_foot --pose upright --com-shift 0,0.5,0
expect_error "push com off one sole" "outside" "$hbal" info "$model" --contacts left_foot --pose upright --push chest

# derive and modes
feet=left_foot,right_foot
out="$tmp/model.json"
expect_error "k = 0" "1..26" "$hbal" derive "$model" --pose upright --contacts $feet --order 0 -o "$out"
expect_error "k > rank" "1..26" "$hbal" derive "$model" --pose upright --contacts $feet --order 27 -o "$out"
expect_error "derive unknown pose" "crouch" "$hbal" derive "$model" --pose crouch --contacts $feet -k 2 -o "$out"
expect_error "derive unknown body" "left_hoof" "$hbal" derive "$model" --contacts left_hoof -k 2 -o "$out"
printf '[0, 0, 0.84]' > "$tmp/short.json"
expect_error "qpos file too short" "short.json" "$hbal" derive "$model" --qpos-file "$tmp/short.json" --contacts $feet -k 2 -o "$out"
python3 -c "import sys; print('[' + ', '.join(['NaN'] + ['0'] * 38) + ']')" > "$tmp/nan.json"
expect_error "qpos file with NaN" "nan.json" "$hbal" derive "$model" --qpos-file "$tmp/nan.json" --contacts $feet -k 2 -o "$out"
python3 -c "import sys; print('[' + ', '.join(['null'] + ['0'] * 38) + ']')" > "$tmp/null.json"
expect_error "qpos file with null" "entry 0" "$hbal" derive "$model" --qpos-file "$tmp/null.json" --contacts $feet -k 2 -o "$out"
expect_error "odd sample count" "samples" "$hbal" derive "$model" --pose upright --contacts $feet -k 2 --samples 5 -o "$out"
if [ -e "$out" ] || ls "$tmp"/model.json.tmp >/dev/null 2>&1; then
  echo "FAIL a failed derive left $out behind"; fail=1
fi
expect_error "modes missing file" "nothere.json" "$hbal" modes "$tmp/nothere.json"
printf '{"mjcf": "x.xml"}' > "$tmp/partial.json"
expect_error "modes partial file" "contacts" "$hbal" modes "$tmp/partial.json"
exit $fail
