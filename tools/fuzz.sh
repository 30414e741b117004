#!/usr/bin/env bash
# fuzzes the input readers: tools/fuzz.sh [SECONDS] [TARGET...]
# configures and builds build-fuzz/ with clang-14 (-DHBAL_FUZZ=ON: libFuzzer, ASan, UBSan), then
# runs each target (default: all of tests/fuzz/*_fuzz.cc) for SECONDS (default 600), one after
# another on one core, from its seed corpus tests/fuzz/corpus/TARGET/. new corpus entries go to
# build-fuzz/fuzz_out/TARGET/corpus, crash, leak and timeout inputs to build-fuzz/fuzz_out/TARGET/
# and the log to build-fuzz/fuzz_out/TARGET/fuzz.log; the committed corpus is not touched.
# exits 1 if any target found something. an input that runs longer than HBAL_FUZZ_TIMEOUT
# seconds (default 10) is a finding: raise it on a busy machine, where mjcf_step's derivations
# (threads of their own) can pass 10 s under ASan though they take 0.6 s alone. CI does not run this (tools/test.sh runs the
# corpora and tests/fuzz/regressions/ through the gcc build: fuzz_regressions_test).
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
seconds=${1:-600}
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for source in tests/fuzz/*_fuzz.cc; do
    name=$(basename "$source" .cc)
    targets+=("${name%_fuzz}")
  done
fi

# clang and its sanitizer runtimes: only this script needs them, so install-deps.sh does not
need=()
for p in clang-14 libclang-rt-14-dev; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    need+=("$p")
  fi
done
if [ ${#need[@]} -gt 0 ]; then
  echo "fuzz: installing ${need[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then
    sudo_cmd=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${need[@]}"
fi

build=build-fuzz
mkdir -p "$build"
log=$build/build.log
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DHBAL_FUZZ=ON "${launcher[@]}" > "$log" 2>&1 || { cat "$log"; exit 1; }
binaries=()
for t in "${targets[@]}"; do binaries+=("${t}_fuzz"); done
nice -n 10 cmake --build "$build" -j 2 --target "${binaries[@]}" >> "$log" 2>&1 ||
  { tail -n 60 "$log"; exit 1; }
echo "fuzz: built ${binaries[*]} (log in $log)"

# longest input per target: a scenario file or MODEL.json is a few kB, an mjcf robot 5-13 kB
max_len() {
  case "$1" in
    model_io) echo 65536 ;;
    mjcf_step) echo 16384 ;;
    *) echo 8192 ;;
  esac
}
# the tokens of its format (libFuzzer -dict)
dict() {
  case "$1" in
    model_io) echo "$repo/tests/fuzz/model_io.dict" ;;
    mjcf_step) echo "$repo/tests/fuzz/mjcf.dict" ;;
    *) echo "$repo/tests/fuzz/yaml.dict" ;;
  esac
}

found=0
for t in "${targets[@]}"; do
  out=$repo/$build/fuzz_out/$t
  mkdir -p "$out/corpus"
  echo "fuzz: $t for ${seconds} s (log in $out/fuzz.log)"
  status=0
  # -jobs=1: one worker in a child process, output in fuzz-0.log of the working folder
  (cd "$out" && nice -n 10 "$repo/$build/fuzz/${t}_fuzz" -max_total_time="$seconds" \
     -max_len="$(max_len "$t")" -dict="$(dict "$t")" -timeout="${HBAL_FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 \
     -jobs=1 -workers=1 -print_final_stats=1 -artifact_prefix="$out/" \
     "$out/corpus" "$repo/tests/fuzz/corpus/$t" > "$out/fuzz.log" 2>&1) || status=$?
  cat "$out"/fuzz-*.log >> "$out/fuzz.log" 2> /dev/null && rm -f "$out"/fuzz-*.log
  grep -E '^stat::number_of_executed_units|^Done [0-9]+ runs' "$out/fuzz.log" | tail -n 2 || true
  if [ "$status" -ne 0 ] || ls "$out"/crash-* "$out"/leak-* "$out"/timeout-* "$out"/oom-* \
       > /dev/null 2>&1; then
    echo "fuzz: $t FOUND something: see $out/fuzz.log and the inputs in $out/"
    found=1
  fi
done
exit "$found"
