#!/usr/bin/env bash
# builds and runs the benchmarks; prints a markdown table of medians, the ratios of issue 21 (all
# from this one run) and writes bench/results.json. extra arguments go to google benchmark
# (e.g. --benchmark_filter=Phi). HBAL_BUILD_DIR=DIR builds and runs in DIR (default build/,
# through tools/build.sh; with HBAL_MUJOCO_ROOT set, against that mujoco: docs/speed.md#mujoco-35)
# and HBAL_BENCH_OUT=FILE writes FILE instead of bench/results.json.
# one core (taskset -c 0) for everything but what runs on threads: the rendered shoulder push
# (its render threads, llvmpipe's and ffmpeg's) and the two-thread derivation get every core.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
build=${HBAL_BUILD_DIR:-build}
if [ "$build" = build ]; then
  tools/build.sh
else
  root=()
  [ -z "${HBAL_MUJOCO_ROOT:-}" ] || root=(-DHBAL_MUJOCO_ROOT="$(realpath "$HBAL_MUJOCO_ROOT")")
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "${root[@]}" > /dev/null
  cmake --build "$build" -j "$(nproc)" --target hbal hbal_bench > /dev/null
fi
out=${HBAL_BENCH_OUT:-bench/results.json}
threaded='BM_ShoulderPushRealtime/render|BM_DeriveModel/k:5/threads:2'
one_core=$(mktemp bench/results.XXXXXX.json)
all_cores=$(mktemp bench/results.XXXXXX.json)
trap 'rm -f "$one_core" "$all_cores"' EXIT
flags=(--benchmark_repetitions=10 --benchmark_report_aggregates_only=true
       --benchmark_out_format=json)
taskset -c 0 "$build/hbal_bench" "${flags[@]}" --benchmark_filter="-($threaded)" \
  --benchmark_out="$one_core" "$@" > /dev/null
taskset -c "0-$(($(nproc) - 1))" "$build/hbal_bench" "${flags[@]}" \
  --benchmark_filter="$threaded" --benchmark_out="$all_cores" "$@" > /dev/null
python3 - "$one_core" "$all_cores" "$out" <<'PY'
import json, sys
one, every = (json.load(open(p)) for p in sys.argv[1:3])
data = one
for b in every["benchmarks"]:
    b["cores"] = every["context"].get("num_cpus")
data["benchmarks"] += every["benchmarks"]
context = data["context"]
info = {}
for line in open("/proc/cpuinfo"):
    key, _, value = line.partition(":")
    info.setdefault(key.strip(), value.strip())
machine = (f"{info.get('model name', '?')} (family {info.get('cpu family', '?')} model "
           f"{info.get('model', '?')}), {context.get('num_cpus')} cpus at "
           f"{context.get('mhz_per_cpu')} MHz; load average {context.get('load_avg')}; "
           f"{context.get('date')}")
print(f"machine: {machine}")
print("one core (taskset -c 0) but for the rows marked 'all cores'\n")
standard = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads",
            "iterations", "real_time", "cpu_time", "time_unit", "aggregate_name",
            "aggregate_unit", "family_index", "per_family_instance_index", "error_occurred",
            "error_message", "cores"}
# wall time (real_time) is what the issue asks; cpu time shows what other load on the core took
print("| benchmark | median wall | median cpu | unit | counters |")
print("| --- | --- | --- | --- | --- |")
medians = {}
for b in data["benchmarks"]:
    if b.get("aggregate_name") == "median":
        medians[b["run_name"]] = b
        counters = ", ".join(f"{k} {v:.3g}" for k, v in b.items() if k not in standard)
        where = " (all cores)" if "cores" in b else ""
        print(f"| {b['run_name']}{where} | {b['real_time']:.3g} | {b['cpu_time']:.3g} | "
              f"{b['time_unit']} | {counters} |")

# issue 21's done-when, from the medians above
scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}
def micros(name, key="real_time"):
    b = medians.get(name)
    return b[key] * scale[b["time_unit"]] if b else None
def counter(name, key):
    b = medians.get(name)
    return b.get(key) if b else None
step = micros("BM_MjStep")
tick = micros("BM_ControllerTick/active_set/iterations:3000")
phi = micros("BM_PhiAtOnePose")
rows = []
def ratio(a, b):
    return a / b if a is not None and b else None
# the medians' wall times, and their cpu times' ratio: a core shared with other work lengthens
# the wall times of one benchmark more than another's
step_cpu = micros("BM_MjStep", "cpu_time")
def of(a, b, a_cpu):
    if a is None or not b:
        return ""
    cpu = f"; cpu {a_cpu / step_cpu:.3g}" if a_cpu is not None and step_cpu else ""
    return f" ({a:.3g} / {b:.3g} µs{cpu})"
tick_cpu = micros("BM_ControllerTick/active_set/iterations:3000", "cpu_time")
phi_cpu = micros("BM_PhiAtOnePose", "cpu_time")
# the tick reading mj_step1's kinematics and dynamics (BalanceController::Step(d, true)), as a
# loop calling mj_step1, the controller, then mj_step2 does: (mj_step1 + tick) − mj_step1
step1 = micros("BM_MjStep1Then/nothing/iterations:3000")
step1_tick = micros("BM_MjStep1Then/shared_tick/iterations:3000")
shared = step1_tick - step1 if step1 is not None and step1_tick is not None else None
step1_cpu = micros("BM_MjStep1Then/nothing/iterations:3000", "cpu_time")
step1_tick_cpu = micros("BM_MjStep1Then/shared_tick/iterations:3000", "cpu_time")
shared_cpu = (step1_tick_cpu - step1_cpu
              if step1_cpu is not None and step1_tick_cpu is not None else None)
# the tick as the run loop calls it (src/scenario/simulation.cc): the goal, the tick a run pays
# (issue 21 asks for the kinematics shared with mj_step where the loop allows); then on its own,
# redoing mujoco's position and velocity stages, for comparison
rows.append(("tick as the run loop calls it (mj_step1's kinematics shared) / mj_step",
             ratio(shared, step), "<=", 0.5, "", of(shared, step, shared_cpu)))
rows.append(("tick on its own (its own kinematics) / mj_step", ratio(tick, step), "info", None,
             "", of(tick, step, tick_cpu)))
rows.append(("Φ / mj_step", ratio(phi, step), "<=", 0.5, "", of(phi, step, phi_cpu)))
render = "BM_ShoulderPushRealtime/render/iterations:1/repeats:3/manual_time"
plain = "BM_ShoulderPushRealtime/no_render/iterations:1/repeats:5/manual_time"
rows.append(("shoulder push rendered, real-time factor (all cores)",
             counter(render, "realtime_factor"), ">=", 1.0, "x", ""))
rows.append(("shoulder push without rendering, real-time factor", counter(plain, "realtime_factor"),
             ">=", 25.0, "x", ""))
# the unrendered goal's ceiling on this machine: the push's own physics steps alone, then with
# the controller's ticks (every step until the fall) at the tick goal, 0.5 mj_step each
physics = "BM_ShoulderPushPhysics/iterations:1/repeats:5/manual_time"
ceiling = counter(physics, "realtime_factor")
ticks = counter(physics, "ticks")
simulated = counter(physics, "simulated")
rows.append(("  its physics steps alone (torques replayed; no controller, recorders, set-up)",
             ceiling, None, None, "x", ""))
if ceiling and ticks and simulated and step:
    with_ticks = simulated / (simulated / ceiling + ticks * 0.5 * step * 1e-6)
    rows.append((f"  those plus {ticks:.0f} ticks at 0.5 mj_step each, nothing else", with_ticks,
                 None, None, "x", ""))
for threads, where in ((1, ""), (2, ", all cores")):
    value = micros(f"BM_DeriveModel/k:5/threads:{threads}")
    rows.append((f"deriving k = 5, {threads} thread{'s' if threads > 1 else ''}{where}",
                 value / 1e3 if value is not None else None, "<=", 5.0, " ms", ""))
print("\nissue 21, medians of this run (wall time; cpu time's ratio beside it):")
print("| ratio | value | goal | met |")
print("| --- | --- | --- | --- |")
summary = {}
for name, value, op, goal, unit, detail in rows:
    if op is None or op == "info":  # a bound or a comparison beside a goal, not a goal itself
        if value is not None:
            label = "(ceiling)" if op is None else "(for comparison)"
            print(f"| {name} | {value:.3g}{unit}{detail} | {label} | - |")
        continue
    if value is None:
        print(f"| {name} | - | {op} {goal:g}{unit} | not run |")
        continue
    met = value <= goal if op == "<=" else value >= goal
    summary[name] = {"value": value, "goal": f"{op} {goal:g}{unit}", "met": met}
    print(f"| {name} | {value:.3g}{unit}{detail} | {op} {goal:g}{unit} | {'yes' if met else 'no'} |")
data["machine"] = machine
data["issue_21"] = summary
with open(sys.argv[3], "w") as f:
    json.dump(data, f, indent=2)
    f.write("\n")
PY

# memory bounded in duration (issue 16): the peak resident memory of a 600 s --no-render run
# within 1.5 times that of a 6 s one (the trajectory streams to disk, timings are histograms)
memory_dir=$(mktemp -d "$build/bench_memory.XXXXXX")
trap 'rm -rf "$one_core" "$all_cores" "$memory_dir"' EXIT
peak_kb() {
  /usr/bin/time -f "%M" -o "$memory_dir/rss" taskset -c 0 "$build/hbal" run \
    scenarios/stand_k2.yaml --no-render --no-plots --set duration="$1" --out "$memory_dir/run_$1" \
    > /dev/null 2>&1
  cat "$memory_dir/rss"
}
short=$(peak_kb 6)
long=$(peak_kb 600)
python3 - "$short" "$long" <<'PY'
import sys
short, long = int(sys.argv[1]), int(sys.argv[2])
ratio = long / short
print(f"\npeak resident memory, stand_k2 --no-render: 6 s {short / 1024:.1f} MiB, "
      f"600 s {long / 1024:.1f} MiB, ratio {ratio:.3f} (limit 1.5)")
sys.exit(0 if ratio <= 1.5 else 1)
PY

# study throughput (issue 19): tests/studies/small.yaml's 8 points (0.5 s runs), points per
# second with -j 1, -j 2 and through the local slurm cluster (when it can start), the median of
# three each, in this one run; ratios to -j 1
study_dir=$(mktemp -d "$build/bench_study.XXXXXX")
chmod 755 "$study_dir"  # munge wants every folder above its socket searchable by all
trap 'rm -rf "$one_core" "$all_cores" "$memory_dir" "$study_dir"' EXIT
seconds() {  # COMMAND...: its wall time in s
  local start end
  start=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  end=$(date +%s.%N)
  python3 -c "print($end - $start)"
}
study=tests/studies/small.yaml
local_times() {
  for _ in 1 2 3; do
    seconds "$build/hbal" study "$study" -j "$1" --force --no-figure --out "$study_dir/j$1"
  done
}
slurm_times() {
  eval "$(tools/slurm-local.sh start "$study_dir/cluster" 2>/dev/null)" || return 0
  for i in 1 2 3; do
    seconds "$build/hbal" study "$study" --slurm --wait --no-figure --out "$study_dir/slurm$i"
  done
  tools/slurm-local.sh stop "$study_dir/cluster" > /dev/null 2>&1 || true
}
j1=$(local_times 1 | tr '\n' ' ')
j2=$(local_times 2 | tr '\n' ' ')
sl=$(slurm_times | tr '\n' ' ')
python3 - "$j1" "$j2" "$sl" <<'PY'
import statistics, sys
points = 8
rows = [("-j 1", sys.argv[1]), ("-j 2", sys.argv[2]),
        ("slurm (local cluster, 2 cpus)", sys.argv[3])]
base = None
print("\nstudy throughput, tests/studies/small.yaml (8 points of 0.5 s runs), median of 3:")
print("| how | wall s | points/s | against -j 1 |")
print("| --- | --- | --- | --- |")
for name, text in rows:
    times = [float(t) for t in text.split()]
    if not times:
        print(f"| {name} | - | - | (slurm could not start) |")
        continue
    wall = statistics.median(times)
    rate = points / wall
    base = base or rate
    print(f"| {name} | {wall:.2f} | {rate:.2f} | {rate / base:.2f} |")
PY
