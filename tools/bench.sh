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
info = {}
for line in open("/proc/cpuinfo"):
    key, _, value = line.partition(":")
    info.setdefault(key.strip(), value.strip())
print(f"machine: {info.get('model name', '?')} (family {info.get('cpu family', '?')} model "
      f"{info.get('model', '?')}), {context.get('num_cpus')} cpus at "
      f"{context.get('mhz_per_cpu')} MHz, pinned to one core; {context.get('date')}")
print()
standard = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads",
            "iterations", "real_time", "cpu_time", "time_unit", "aggregate_name",
            "aggregate_unit", "family_index", "per_family_instance_index", "error_occurred",
            "error_message"}
# wall time (real_time) is what the issue asks; cpu time shows what other load on the core took
print("| benchmark | median wall | median cpu | unit | counters |")
print("| --- | --- | --- | --- | --- |")
for b in data["benchmarks"]:
    if b.get("aggregate_name") == "median":
        counters = ", ".join(f"{k} {v:.3g}" for k, v in b.items() if k not in standard)
        print(f"| {b['run_name']} | {b['real_time']:.3g} | {b['cpu_time']:.3g} | "
              f"{b['time_unit']} | {counters} |")
PY
