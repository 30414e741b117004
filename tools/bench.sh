#!/usr/bin/env bash
# builds and runs the benchmarks on one core; prints a markdown table of medians and writes
# bench/results.json. extra arguments go to google benchmark (e.g. --benchmark_filter=Phi).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
tools/build.sh
out=bench/results.json
tmp=$(mktemp bench/results.XXXXXX.json)
taskset -c 0 build/hbal_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true \
  --benchmark_out="$tmp" --benchmark_out_format=json "$@" > /dev/null
mv "$tmp" "$out"
python3 - "$out" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
context = data["context"]
cpu = context.get("host_name", "?")
print(f"machine: {context.get('num_cpus')} cpus at {context.get('mhz_per_cpu')} MHz, "
      f"pinned to one core; {context.get('date')}")
print()
print("| benchmark | median | unit |")
print("| --- | --- | --- |")
for b in data["benchmarks"]:
    if b.get("aggregate_name") == "median":
        print(f"| {b['run_name']} | {b['real_time']:.3g} | {b['time_unit']} |")
PY
