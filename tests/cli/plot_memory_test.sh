#!/usr/bin/env bash
# issue 34, item 11: the plots of a 300 s run (tools/plot_run.py) within 300 MB of memory at
# their peak, as hbal itself stays flat in a run's length. the script read every row of
# trajectory.csv into python floats: 14 MB a simulated second, 3.7 GB for this run.
set -u
hbal=$1
repo=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/check.sh"

# the shoulder push for 300 s: the fall at about 1.1 s, then 299 s of the passive robot (the
# plots read the whole of it, and the controlled part again for joints.png); no pictures
"$hbal" run "$repo/scenarios/push_shoulder_k5.yaml" --set duration=300 --no-render --no-plots \
  --out "$tmp/run" > "$tmp/run.log" 2>&1
rows=$(($(wc -l < "$tmp/run/trajectory.csv") - 1))
check "the run wrote 300 s of 1 ms rows ($rows)" test "$rows" -ge 299999

# the peak resident size of the script, by GNU time (debian's time package, install-deps.sh).
# the address space capped at 2 GB as well: the old script's growth then ends in a MemoryError
# at once instead of taking the machine's memory
(
  ulimit -v 2000000
  /usr/bin/time -f "%M" -o "$tmp/peak" /usr/bin/python3 "$repo/tools/plot_run.py" "$tmp/run"
) > "$tmp/plot.log" 2>&1
code=$?
peak=$(tail -n 1 "$tmp/peak")
check "plot_run.py exits 0 ($code; $(tail -n 1 "$tmp/plot.log"))" test "$code" -eq 0
# 300 MB: the issue's bound; measured 157 MB (matplotlib and numpy themselves take ~80 MB)
check "plot_run.py's peak resident size ${peak} kB is under 300 MB" test "$peak" -lt 307200
for f in q q_fidelity forces com joints; do
  check "writes $f.png" test -s "$tmp/run/$f.png"
done
exit $fail
