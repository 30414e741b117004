#!/usr/bin/env bash
# configures and builds into build/ (Release); used by demo.sh, test.sh and bench.sh. prints a
# line every 10 % of the build; the whole output is in build/build.log.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build
log=build/build.log
if [ ! -f build/hbal ]; then
  echo "build: the first build takes about 10 minutes on 2 cores (later ones seconds)"
fi
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > "$log" 2>&1 || { cat "$log"; exit 1; }
# cmake's "[ NN%]" lines, one per 10 % step
progress() {
  local step=-1 line percent
  while IFS= read -r line; do
    printf '%s\n' "$line" >> "$log"
    if [[ $line =~ ^\[\ *([0-9]+)%\] ]]; then
      percent=${BASH_REMATCH[1]}
      if [ $((percent / 10)) -gt "$step" ]; then
        step=$((percent / 10))
        echo "build: ${percent}%"
      fi
    fi
  done
}
# pipefail: a failed build fails the pipeline
if ! cmake --build build -j "$(nproc)" 2>&1 | progress; then tail -n 60 "$log"; exit 1; fi
echo "build: ok (log in $log)"
