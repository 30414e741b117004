#!/usr/bin/env bash
# the README as written: every repository path it or a page of docs/ names exists, every figure
# they show exists, its scenario example passes `hbal check`, its study example loads, and every
# hbal command of its shell blocks runs as written with the exit code it states (issue 22,
# items 1 and 2).
set -u
hbal=$1
repo=$2
readme=$repo/README.md
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

# paths in backticks or links: tools/x.sh, scenarios/paper/x.yaml, docs/x.md, ... (not the
# ones with placeholders: NAME, K, *, ..., {})
# (docs/ pages link figures as ../renders/figures/x.png: the pattern finds the repository path in it)
missing=$(for page in "$readme" "$repo"/docs/*.md; do
  grep -oE '(tools|scenarios|studies|mjcf|docs|bench|tests|src|renders/figures)/[A-Za-z0-9_./-]*[A-Za-z0-9_]' "$page" |
    grep -vE 'NAME|/K\b|\.\.\.|STUDY|TEST|TARGET|/x\.yaml|_test\.cc$' | sort -u |
    while read -r path; do
      [ -e "$repo/$path" ] || [ -e "$repo/$path.h" ] || [ -e "$repo/$path.cc" ] ||
        echo "${page#"$repo"/}: $path"
    done
done)
if [ -n "$missing" ]; then
  echo "FAIL the README or docs/ name paths that do not exist:"; echo "$missing"; fail=1
else
  echo "ok   every path the README and docs/*.md name exists"
fi

# the scenario example, in a tree where its relative robot path resolves
mkdir -p "$tmp/scenarios/paper"
ln -s "$repo/mjcf" "$tmp/mjcf"
for f in "$repo"/scenarios/*.yaml; do ln -s "$f" "$tmp/scenarios/"; done
python3 - "$readme" "$tmp" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
blocks = re.findall(r"```yaml\n(.*?)```", text, re.S)
scenario = [b for b in blocks if b.startswith("name:") and "controllers:" in b]
study = [b for b in blocks if b.startswith("name:") and ("axes:" in b or "points:" in b)]
open(sys.argv[2] + "/scenarios/paper/readme_example.yaml", "w").write(scenario[0])
open(sys.argv[2] + "/studies.yaml", "w").write(study[0].replace("../scenarios/", "scenarios/"))
PY
if "$hbal" check "$tmp/scenarios/paper/readme_example.yaml" --out-root "$tmp/out" > "$tmp/check.log" 2>&1; then
  echo "ok   the README's scenario example passes hbal check as written"
else
  echo "FAIL the README's scenario example:"; tail -5 "$tmp/check.log"; fail=1
fi
if "$hbal" study "$tmp/studies.yaml" --slurm --dry-run --out "$tmp/study" > "$tmp/study.log" 2>&1; then
  echo "ok   the README's study example loads ($(cat "$tmp/study.log"))"
else
  echo "FAIL the README's study example:"; cat "$tmp/study.log"; fail=1
fi
# every hbal command of the README's shell blocks, run as written from a folder holding the
# repository's scenarios, studies, models and test robots (runs without pictures: --no-render
# --no-plots; the study only written as a job script: its 26 points take minutes). the exit code
# each must give is the one the README states beside it: 1 for the 230 N push ("the run exits 1") and for
# the trunk push on 0.26 m soles (a file asserting robot A's fall), 0 for the rest
work=$tmp/work
mkdir -p "$work"
for d in scenarios studies mjcf tests; do ln -s "$repo/$d" "$work/$d"; done
python3 - "$readme" > "$tmp/commands" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
for block in re.findall(r"^```sh\n(.*?)^```", text, re.S | re.M):
    for line in block.splitlines():
        if line.startswith("build/hbal "): print(line)
PY
count=0
while IFS= read -r line; do
  count=$((count + 1))
  # the line's words as the shell would split them ($PWD expanded, quotes removed)
  mapfile -t words < <(cd "$work" && python3 -c '
import os, shlex, sys
print("\n".join(shlex.split(sys.argv[1].replace("$PWD", os.getcwd()))))' "$line")
  words=("${words[@]:1}")
  case "${words[0]}" in
    run) words+=(--no-render --no-plots) ;;
    study) words+=(--slurm --dry-run --out "$tmp/readme_study") ;;
  esac
  expected=0
  case "$line" in *"force=[230"*|*"generate: {foot_length: 0.26}"*) expected=1 ;; esac
  (cd "$work" && "$hbal" "${words[@]}") > "$tmp/cmd.log" 2>&1
  rc=$?
  if [ "$rc" -ne "$expected" ]; then
    echo "FAIL README command exits $rc, the README says $expected: $line"; tail -3 "$tmp/cmd.log"
    fail=1
  elif [ "${words[0]}" = limit ]; then
    # "about 205 N here": the bisection's 1 N tolerance plus 5 N of rounding in "about"
    limit=$(grep -oE 'largest survived [0-9.]+' "$tmp/cmd.log" | grep -oE '[0-9.]+$')
    if python3 -c "import sys; sys.exit(0 if abs(float('${limit:-0}') - 205) <= 6 else 1)"; then
      echo "ok   README: $line (largest survived $limit)"
    else
      echo "FAIL README says about 205 N, the limit is ${limit:-missing}: $line"; fail=1
    fi
  else
    echo "ok   README (exit $rc): $line"
  fi
done < "$tmp/commands"
if [ "$count" -lt 8 ]; then
  echo "FAIL found $count hbal commands in the README's shell blocks, expected at least 8"; fail=1
fi
exit $fail
