#!/usr/bin/env bash
# runs that are safe (issue 16, items 3 and 4): an output path a shell would mangle, one run per
# folder (a lock), no stale files from the previous run (the manifest), and SIGINT / SIGTERM
# leaving no temporary behind, here or in /tmp. and runs that cannot be tricked (issue 34): an
# output path ffmpeg would read as an option or a protocol, a manifest.json hbal did not write,
# files that look like temporaries, a full disk, SIGHUP.
set -u
hbal=$1
repo=$2
scenario=$repo/scenarios/push_shoulder_k5.yaml
tmp=$(mktemp -d "${TMPDIR:-/tmp}/hbal_safe_runs.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/check.sh"
# the exit status a run into FOLDER should have: 0 iff its summary says passed
expected() {
  python3 -c 'import json, sys; sys.exit(0 if json.load(open(sys.argv[1]))["passed"] else 1)' \
    "$1/summary.json" 2>/dev/null
  echo $?
}
# temporaries of hbal and its children: .hbal-tmp.PID.N.NAME (and the old .NAME.tmp.PID[.N])
temporaries() { find "$1" -name '.hbal-tmp.*' -o -name '*.tmp*'; }
# what /tmp holds that a run could have left there (ffmpeg's old log, a temporary)
tmp_litter() { ls -A /tmp | grep -E 'ffmpeg|\.tmp\.' | sort; }
small=(--set render.width=160 --set render.height=120)

# 1. injection: a quote, a space, $(...), a semicolon and a non-ascii letter in --out; the
# plots and the video are made from it as it is, and nothing is run
mkdir "$tmp/cwd"
out="$tmp/Bob's runs; \$(touch PWNED) \$(touch x) é"
(cd "$tmp/cwd" && "$hbal" run "$scenario" --set duration=0.3 --set render.snapshot_every=0.1 \
  "${small[@]}" --out "$out") > "$tmp/inject.log" 2>&1
code=$?
check "injection: exit status $code is the scenario's" test "$code" -eq "$(expected "$out")"
for f in summary.json trajectory.csv q.png forces.png com.png joints.png filmstrip.png \
  video.mp4 snapshots/t_00.00.png; do
  check "injection: writes $f" test -s "$out/$f"
done
check "injection: no warning (the plots ran)" test -z "$(grep -i warning "$tmp/inject.log")"
check "injection: video.mp4 is an mp4 (ftyp box)" \
  python3 -c "import sys; sys.exit(open(sys.argv[1], 'rb').read(8)[4:] != b'ftyp')" "$out/video.mp4"
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
  -of csv=p=0 "$out/video.mp4")
check "injection: video.mp4 decodes, 9 frames at 30 fps for 0.3 s ($frames)" test "$frames" = 9
check "injection: nothing named PWNED or x was made" \
  test -z "$(find "$tmp" "$PWD" -maxdepth 2 \( -name PWNED -o -name x \) 2>/dev/null)"
check "injection: no temporary left" test -z "$(temporaries "$tmp")"

# 2. lock: a second run into a folder in use exits 1 at once with one line; the first is fine
lock=$tmp/lock
"$hbal" run "$scenario" --set duration=0.6 --no-plots --out "$lock" > "$tmp/first.log" 2>&1 &
first=$!
# its manifest is written just after it takes the lock
for _ in $(seq 600); do [ -e "$lock/manifest.json" ] && break; sleep 0.05; done
err=$("$hbal" run "$scenario" --set duration=0.3 --no-render --no-plots --out "$lock" 2>&1 \
  >/dev/null)
code=$?
check "lock: the second run exits 1 ($code)" test $code -eq 1
check "lock: with one line naming the folder ($err)" \
  test "$err" = "hbal: error: $lock: another run is using this folder"
check "lock: the first run was still running when the second had exited" kill -0 $first
wait $first
code=$?
check "lock: the first run completes with its scenario's status ($code)" \
  test "$code" -eq "$(expected "$lock")"
check "lock: the first run's video is whole" test -s "$lock/video.mp4"
check "lock: the first run's summary covers its 0.6 s" python3 -c "
import json, sys; sys.exit(json.load(open('$lock/summary.json'))['duration'] != 0.6)"

# 3. stale files: a rerun removes what the previous run wrote, and only that
stale=$tmp/stale
"$hbal" run "$scenario" --set duration=0.8 --set render.snapshot_every=0.1 "${small[@]}" \
  --out "$stale" > "$tmp/stale1.log" 2>&1
check "stale: the 0.8 s run made 8 snapshots and the plots" \
  test "$(ls "$stale/snapshots" | wc -l)" -eq 8 -a -s "$stale/q.png"
echo "mine" > "$stale/notes.txt"
echo "mine" > "$stale/snapshots/mine.txt"
"$hbal" run "$scenario" --set duration=0.3 --set render.snapshot_every=0.1 "${small[@]}" \
  --no-plots --out "$stale" > "$tmp/stale2.log" 2>&1
check "stale: the 0.3 s rerun has no snapshot after 0.3 s ($(ls "$stale/snapshots" | xargs))" \
  test "$(ls "$stale/snapshots" | xargs)" = "mine.txt t_00.00.png t_00.10.png t_00.20.png"
check "stale: a --no-plots rerun removes the old plots" test ! -e "$stale/q.png"
check "stale: the manifest lists what the rerun wrote" python3 -c "
import json, sys
files = json.load(open('$stale/manifest.json'))['files']
want = {'summary.json', 'report.html', 'trajectory.csv', 'video.mp4', 'filmstrip.png',
        'snapshots/', 'snapshots/t_00.00.png', 'snapshots/t_00.10.png', 'snapshots/t_00.20.png'}
sys.exit(set(files) != want)"
"$hbal" run "$scenario" --set duration=0.3 --no-render --no-plots --out "$stale" \
  > "$tmp/stale3.log" 2>&1
check "stale: a --no-render rerun removes the old video, filmstrip and snapshots" \
  test ! -e "$stale/video.mp4" -a ! -e "$stale/filmstrip.png" -a \
  -z "$(ls "$stale/snapshots" | grep png)"
check "stale: the user's files survive" \
  test "$(cat "$stale/notes.txt" "$stale/snapshots/mine.txt" | xargs)" = "mine mine"
check "stale: no temporary left" test -z "$(temporaries "$stale")"

# 4. signals: SIGINT, SIGTERM and SIGHUP (issue 34, item 10: exit 129 and a temporary left) at
# 1 s into a rendered run: 130, 143 and 129, no temporary left in the folder or in /tmp, no
# child left running, and the folder takes the next run. HUP at its default (env): under a
# nohup'ed test hbal rightly ignores it
sig=$tmp/signal
litter_before=$(tmp_litter)
for signal in INT:130 TERM:143 HUP:129; do
  name=${signal%:*}
  want=${signal#*:}
  env --default-signal=HUP "$hbal" run "$scenario" --out "$sig" > "$tmp/sig_$name.log" 2>&1 &
  pid=$!
  sleep 1
  # and until it renders: a snapshot written and ffmpeg's temporary video open, so the
  # handler has a child to stop and a temporary to remove
  for _ in $(seq 600); do
    ls -A "$sig" 2>/dev/null | grep -q "^\.hbal-tmp\.$pid\.[0-9]*\.video\.mp4$" &&
      ls "$sig/snapshots" 2>/dev/null | grep -q png && break
    sleep 0.05
  done
  kill -$name $pid
  wait $pid
  code=$?
  check "SIG$name: exit $want ($code)" test $code -eq "$want"
  check "SIG$name: no temporary left in the folder ($(temporaries "$sig" | xargs))" \
    test -z "$(temporaries "$sig")"
  check "SIG$name: no ffmpeg or python left running" test -z "$(pgrep -f -- "$sig")"
done
check "signals: nothing left in /tmp" test "$(tmp_litter)" = "$litter_before"
"$hbal" run "$scenario" --set duration=0.3 --no-render --no-plots --out "$sig" \
  > "$tmp/sig_next.log" 2>&1
code=$?
check "signals: the next run into the folder runs ($code)" test "$code" -eq "$(expected "$sig")"
check "signals: and removes the interrupted run's snapshots" test ! -e "$sig/snapshots"
# under nohup (SIGHUP ignored) a hangup does not end the run
env --ignore-signal=HUP "$hbal" run "$scenario" --set duration=1 --no-render --no-plots \
  --out "$tmp/nohup" > "$tmp/nohup.log" 2>&1 &
pid=$!
for _ in $(seq 600); do [ -e "$tmp/nohup/manifest.json" ] && break; sleep 0.05; done
kill -HUP $pid
wait $pid
code=$?
check "SIGHUP under nohup: the run completes with its scenario's status ($code)" \
  test "$code" -eq "$(expected "$tmp/nohup")" -a -s "$tmp/nohup/trajectory.csv"

# 5. ffmpeg's output (issue 34, item 4): a relative --out of "-dash" was read as an option, of
# "tcp:127.0.0.1:9999" as a protocol (ffmpeg opened a connection), so were pipe:1, file:x,
# http:x and concat:a. each is a folder of the working directory with its whole video
mkdir "$tmp/names"
for name in -dash pipe:1 tcp:127.0.0.1:9 file:x http:x concat:a; do
  (cd "$tmp/names" && "$hbal" run "$scenario" --set duration=0.3 "${small[@]}" --no-plots \
     --out "$name") > "$tmp/names.log" 2>&1
  code=$?
  check "--out $name: exit status $code is the scenario's" \
    test "$code" -eq "$(expected "$tmp/names/$name")"
  frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries \
    stream=nb_read_frames -of csv=p=0 "$tmp/names/$name/video.mp4" 2>&1)
  check "--out $name: its video.mp4 decodes, 9 frames ($frames)" test "$frames" = 9
done
check "--out names: no temporary left" test -z "$(temporaries "$tmp/names")"

# 6. a manifest.json hbal did not write (issue 34, item 5): its files were deleted. now the run
# refuses the folder with one line and nothing in it changes
web=$tmp/web
mkdir "$web"
echo "mine" > "$web/precious.txt"
echo "mine" > "$web/index.html"
echo '{"name": "my webapp", "files": ["precious.txt", "index.html"]}' > "$web/manifest.json"
cp "$web/manifest.json" "$tmp/web_manifest.json"
err=$("$hbal" run "$scenario" --set duration=0.3 --no-render --no-plots --out "$web" 2>&1 \
  >/dev/null)
code=$?
check "foreign manifest: exit 1 ($code)" test $code -eq 1
want="hbal: error: $web/manifest.json: not a manifest of hbal (no \"written_by\": \"hbal\"); give"
want="$want another output folder, or remove it to reuse this one"
check "foreign manifest: one line naming it ($err)" test "$err" = "$want"
check "foreign manifest: its files survive" \
  test "$(cat "$web/precious.txt" "$web/index.html" | xargs)" = "mine mine"
check "foreign manifest: it is untouched, nothing added" \
  test "$(ls -A "$web" | xargs)" = "index.html manifest.json precious.txt" -a \
  "$(cat "$web/manifest.json")" = "$(cat "$tmp/web_manifest.json")"

# 7. files that look like temporaries of a dead process (issue 34, item 6: deleted by the first
# run into the folder) stay; hbal's own, of a run killed outright (SIGKILL), go
sh -c 'exit 0' &
dead=$!
wait $dead
look=$tmp/lookalikes
mkdir -p "$look/snapshots"
users=(.backup.tmp.999999 .vimrc.tmp.4000000.1 snapshots/.holiday.tmp.123456 ".notes.tmp.$dead"
       ".video.mp4.tmp.$dead.3" "snapshots/.t_00.00.png.tmp.$dead")
for name in "${users[@]}"; do echo "mine" > "$look/$name"; done
"$hbal" run "$scenario" --set duration=0.3 "${small[@]}" --no-plots --out "$look" \
  > "$tmp/look.log" 2>&1 &
pid=$!
for _ in $(seq 600); do
  ls -A "$look" | grep -q "^\.hbal-tmp\.$pid\.[0-9]*\.video\.mp4$" && break
  sleep 0.05
done
kill -KILL $pid
wait $pid 2>/dev/null
# its ffmpeg ends at the end of its input
for _ in $(seq 600); do [ -z "$(pgrep -f -- "$look")" ] && break; sleep 0.05; done
killed=$(ls -A "$look" | grep -c "^\.hbal-tmp\.$pid\.")
check "lookalikes: the killed run left its temporaries ($killed)" test "$killed" -ge 1
"$hbal" run "$scenario" --set duration=0.3 "${small[@]}" --no-plots --out "$look" \
  > "$tmp/look2.log" 2>&1
for name in "${users[@]}"; do
  check "lookalikes: the user's $name survives" test "$(cat "$look/$name")" = "mine"
done
left=$(ls -A "$look" "$look/snapshots" | grep hbal-tmp | xargs)
check "lookalikes: the killed run's temporaries are gone ($left)" test -z "$left"

# 8. a full disk (issue 34, item 8): ffmpeg exited 0 after its faststart pass and a video cut
# short (4096 bytes, no moov box) was renamed into place; a plot failing was a warning and exit
# 0 with plots missing. a rendered 0.3 s run into a tmpfs of each size here, from too small for
# the first snapshot to ample, each in a mount namespace of its own (root; else skipped with a
# line): exit 0 with every file or 1 with one line, and whatever is there whole
# (tests/cli/whole_run.py). the sizes are many because the run's writes race (video, snapshots,
# trajectory): where one fills the disk varies by a few kB from run to run
disk=$tmp/disk
mkdir "$disk"
if unshare -m sh -c "mount -t tmpfs -o size=64k tmpfs '$disk'" 2>/dev/null; then
  failed=0
  for size in 360 400 $(seq 440 8 600) 640 720 4096; do
    unshare -m sh -c 'mount -t tmpfs -o size="$1k" tmpfs "$2" || exit 99
      "$3" run "$4" --set duration=0.3 --set render.snapshot_every=0.1 --set render.width=160 \
        --set render.height=120 --out "$2/out" > /dev/null 2> "$5/err"
      code=$?
      echo $code > "$5/code"
      /usr/bin/python3 "$6" "$2/out" $code "$5/err" 9 300 > "$5/problems"' \
      _ "$size" "$disk" "$hbal" "$scenario" "$tmp" "$repo/tests/cli/whole_run.py"
    code=$(cat "$tmp/code")
    [ -s "$tmp/err" ] && failed=$((failed + 1))
    check "full disk of $size kB: exit $code $(head -c 160 "$tmp/err") ($(xargs < "$tmp/problems"))" \
      test ! -s "$tmp/problems"
  done
  check "full disk: some sizes were too small ($failed), the largest was not ($(cat "$tmp/err"))" \
    test "$failed" -ge 3 -a ! -s "$tmp/err"
else
  echo "skip full disk: no tmpfs mount in a mount namespace of our own here (needs root)"
fi
# hbal check's index.html: its own replaced, one it did not write (a file, a fifo) refused
# before any run, left as it was
root=$tmp/check_root
"$hbal" check "$scenario" --set duration=0.2 --out-root "$root" > /dev/null 2>&1
check "check: index.html links the run's report" grep -q 'href="push_shoulder_k5/report.html"' \
  "$root/index.html"
echo "<!-- stale -->" >> "$root/index.html"
"$hbal" check "$scenario" --set duration=0.2 --out-root "$root" > /dev/null 2>&1
status=$?
check "check: a rerun replaces its own index.html (exit $status)" \
  bash -c "[ $status -ne 2 ] && grep -q 'content=\"hbal\"' '$root/index.html' &&
           ! grep -q 'stale' '$root/index.html'"
echo "<html>mine</html>" > "$root/index.html"
"$hbal" check "$scenario" --set duration=0.2 --out-root "$root" > /dev/null 2> "$tmp/index.err"
check "check: an index.html hbal did not write is one line, kept ($(cat "$tmp/index.err"))" \
  test "$(cat "$root/index.html")" = "<html>mine</html>" -a "$(wc -l < "$tmp/index.err")" -eq 1
rm "$root/index.html" && mkfifo "$root/index.html"
timeout 60 "$hbal" check "$scenario" --set duration=0.2 --out-root "$root" > /dev/null \
  2> "$tmp/index.err"
status=$?
check "check: a fifo as index.html is one line, no wait (exit $status: $(cat "$tmp/index.err"))" \
  test $status -eq 1 -a -p "$root/index.html" -a "$(wc -l < "$tmp/index.err")" -eq 1
exit $fail
