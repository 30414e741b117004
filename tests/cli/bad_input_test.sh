#!/usr/bin/env bash
# bad input: exit code 1 and exactly one line on stderr, `hbal: error: ...`, naming the file and
# line, the key, the option or the value at fault (each pattern is specific to its case); and a
# failing command leaves nothing behind: no output file, folder or temporary.
set -u
hbal=$1
repo=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
in=$tmp/in      # the inputs
work=$tmp/work  # the working directory and every output: empty after each failing command
mkdir -p "$in" "$work"
fail=0
cases=0

# expect_error DESCRIPTION PATTERN COMMAND...: run in $work, exit 1, one stderr line starting
# `hbal: error: ` and holding PATTERN (a fixed string), nothing written to $work or $in
expect_error() {
  local what=$1 pattern=$2
  shift 2
  cases=$((cases + 1))
  local before err code lines
  before=$(ls -A "$in")
  err=$(cd "$work" && "$@" 2>&1 >/dev/null)
  code=$?
  lines=$(printf '%s\n' "$err" | grep -c .)
  if [ $code -ne 1 ]; then echo "FAIL $what: exit $code (not 1): $err"; fail=1; return; fi
  if [ "$lines" -ne 1 ]; then echo "FAIL $what: $lines lines: $err"; fail=1; return; fi
  case $err in
    "hbal: error: "*) ;;
    *) echo "FAIL $what: no 'hbal: error: ' prefix: $err"; fail=1; return ;;
  esac
  if ! grep -qF -- "$pattern" <<<"$err"; then
    echo "FAIL $what: '$err' lacks '$pattern'"; fail=1; return
  fi
  if [ -n "$(ls -A "$work")" ]; then
    echo "FAIL $what: left $(ls -A "$work" | tr '\n' ' ')"; fail=1
    rm -rf "${work:?}"/* "$work"/.[!.]* 2>/dev/null
    return
  fi
  if [ "$(ls -A "$in")" != "$before" ]; then echo "FAIL $what: wrote beside its input"; fail=1; return; fi
  echo "ok   $what: ${err:0:300}"
}

model=$repo/mjcf/humanoid.xml
feet=left_foot,right_foot
long=$tmp/$(printf 'a%.0s' $(seq 1 5000))  # one name over NAME_MAX, a path over PATH_MAX

# --help is no error: the help on stdout, exit 0
help=$("$hbal" --help 2>&1)
if [ $? -ne 0 ] || ! grep -q "Subcommands:" <<<"$help"; then echo "FAIL hbal --help"; fail=1; fi
help=$("$hbal" limit -h 2>&1)
if [ $? -ne 0 ] || ! grep -q "bisect one key" <<<"$help"; then echo "FAIL hbal limit -h"; fail=1; fi

# the argument parser: one line naming the command and the option or value, exit 1
expect_error "no command" "no command given; the commands: info, derive" "$hbal"
expect_error "unknown command" "unknown command 'fly'" "$hbal" fly
expect_error "unknown top-level option" "unknown option '--fly'" "$hbal" --fly
expect_error "info without mjcf" "info: mjcf is required" "$hbal" info
expect_error "info unknown option" "info: the following arguments were not expected: red --colour" \
  "$hbal" info "$model" --colour red
expect_error "info extra argument" "info: the following argument was not expected: extra.xml" \
  "$hbal" info "$model" extra.xml
expect_error "info --com-shift of two numbers" "info: --com-shift: At least 3 required but received 2" \
  "$hbal" info "$model" --com-shift 1,2
expect_error "derive -k not an integer" "derive: could not convert: --order = two" \
  "$hbal" derive "$model" --contacts $feet -k two -o "$work/m.json"
expect_error "derive without -o" "derive: --output is required" \
  "$hbal" derive "$model" --contacts $feet -k 2
expect_error "derive unknown method" "derive: --method: foo not in {sampled,analytic}" \
  "$hbal" derive "$model" --contacts $feet -k 2 --method foo -o "$work/m.json"
expect_error "derive negative seed" "derive: --seed must be an integer >= 0 (at most 2^64 - 1), not '-1'" \
  "$hbal" derive "$model" --pose upright --contacts $feet -k 2 --seed -1 -o "$work/m.json"
expect_error "derive seed past 2^64" "not '99999999999999999999999'" \
  "$hbal" derive "$model" --pose upright --contacts $feet -k 2 --seed 99999999999999999999999 \
  -o "$work/m.json"
expect_error "modes without file" "modes: model is required" "$hbal" modes
expect_error "run two scenarios" "run: the following argument was not expected: b.yaml" \
  "$hbal" run a.yaml b.yaml
expect_error "run --set without value" "run: --set: 1 required TEXT missing" "$hbal" run a.yaml --set
expect_error "check without scenarios" "check: scenarios is required" "$hbal" check
expect_error "limit LOW not a number" "limit: could not convert: low = abc" \
  "$hbal" limit a.yaml 'duration={}' abc 0.3
expect_error "limit without HIGH" "limit: high is required" "$hbal" limit a.yaml 'duration={}' 1

# paths: over the OS limit, empty
expect_error "mjcf path over PATH_MAX" "aaaa.xml: cannot open file" "$hbal" info "$long.xml"
expect_error "scenario path over PATH_MAX" "aaaa.yaml: cannot open file: File name too long" \
  "$hbal" run "$long.yaml"
expect_error "derive -o over PATH_MAX" "aaaa.json: path too long" \
  "$hbal" derive "$model" --pose upright --contacts $feet -k 2 -o "$long.json"
expect_error "qpos file over PATH_MAX" "aaaa.json: cannot open file" \
  "$hbal" derive "$model" --qpos-file "$long.json" --contacts $feet -k 2 -o "$work/m.json"
expect_error "derive empty -o" "derive: -o is empty: name a file" \
  "$hbal" derive "$model" --pose upright --contacts $feet -k 2 -o ''
expect_error "modes empty --render" "modes: --render is empty: name a PNG file" \
  "$hbal" modes nothere.json --render ''

# mjcf, bodies and poses
printf '<mujoco>\n  <worldbody>\n    <body name="a">\n  </worldbody>\n' > "$in/broken.xml"
expect_error "missing mjcf" "nothere.xml: cannot open file" "$hbal" info "$in/nothere.xml"
expect_error "malformed mjcf" "broken.xml: XML parse error 14: Error=XML_ERROR_MISMATCHED_ELEMENT ErrorID=14 (0xe) Line number=3" \
  "$hbal" info "$in/broken.xml"
expect_error "unknown body" "unknown body 'left_hoof'" "$hbal" info "$model" --contacts left_hoof
expect_error "unknown body lists the bodies" "; bodies: pelvis, left_thigh, left_shin, left_foot" \
  "$hbal" info "$model" --contacts left_hoof
expect_error "unknown pose" "unknown pose 'crouch'; poses: upright, default" \
  "$hbal" info "$model" --contacts left_foot --pose crouch
printf '<mujoco>\n  <worldbody>\n    <geom type="plane" size="1 1 0.1"/>\n    <body name="ghost" pos="0 0 0.1">\n      <freejoint/>\n      <geom type="sphere" size="0.1" contype="0" conaffinity="0"/>\n    </body>\n  </worldbody>\n</mujoco>\n' > "$in/ghost.xml"
expect_error "contact body without a collision geom" "contact body 'ghost' has no collision geom (contype or conaffinity non-zero) to define its sole: add one, or name contact sites for it" \
  "$hbal" info "$in/ghost.xml" --contacts ghost
expect_error "contact body whose sole is off the floor" "--contacts at pose default: contact body 'left_hand' is 0.668 m above the floor" \
  "$hbal" info "$model" --contacts left_hand
expect_error "info contact body off the floor" "--contacts at pose upright: contact body 'chest' is 0.980 m above the floor" \
  "$hbal" info "$model" --pose upright --contacts chest
expect_error "derive contact body off the floor" "contact body 'chest' is 0.980 m above the floor" \
  "$hbal" derive "$model" --pose upright --contacts chest -k 2 -o "$work/m.json"
# a model in which no two feet can be found (one leg): what needs contacts says how to name them
cat > "$in/one_leg.xml" <<'XML'
<mujoco><worldbody><geom type="plane" size="5 5 0.1"/>
  <body name="hopper" pos="0 0 0.6"><freejoint/><geom type="capsule" size="0.05" fromto="0 0 0 0 0 0.3"/>
    <body name="leg"><joint name="knee" axis="0 1 0"/><geom type="capsule" size="0.04" fromto="0 0 0 0 0 -0.5"/></body>
  </body></worldbody><actuator><motor joint="knee"/></actuator></mujoco>
XML
expect_error "push without feet" "cannot tell the feet: 1 bodies reach within 3 cm" \
  "$hbal" info "$in/one_leg.xml" --push hopper
expect_error "push unknown body" "unknown body 'chestt'" \
  "$hbal" info "$model" --contacts $feet --push chestt
expect_error "push zero direction" "the push direction must be a non-zero horizontal vector" \
  "$hbal" info "$model" --contacts $feet --push chest --push-direction 0,0
expect_error "push nan duration" "--push-duration must be a positive number of seconds, not nan" \
  "$hbal" info "$model" --contacts $feet --push chest --push-duration nan
expect_error "ik target without feet" "name the contact bodies with --contacts A,B" \
  "$hbal" info "$in/one_leg.xml" --com-shift 0,0.11,0
expect_error "ik target out of reach" "com_shift [0, 0.5, 0] cannot be reached with left_foot, right_foot fixed" \
  "$hbal" info "$model" --contacts $feet --pose upright --com-shift 0,0.5,0
expect_error "push com off one sole" "no tip bound for --push chest: the com is outside the support polygon of left_foot" \
  "$hbal" info "$model" --contacts left_foot --pose upright --push chest

# derive's numbers
expect_error "k = 0" "order k = 0 is out of range 1..26" \
  "$hbal" derive "$model" --pose upright --contacts $feet --order 0 -o "$work/m.json"
expect_error "k > rank" "order k = 27 is out of range 1..26" \
  "$hbal" derive "$model" --pose upright --contacts $feet --order 27 -o "$work/m.json"
expect_error "odd sample count" "samples = 5 must be even and at least 2k = 4" \
  "$hbal" derive "$model" --pose upright --contacts $feet -k 2 --samples 5 -o "$work/m.json"
# 2e9 samples would end in std::bad_alloc
expect_error "too many samples" "derive: --samples must be at most 10000" \
  "$hbal" derive "$model" --pose upright --contacts $feet -k 2 --samples 2000000000 \
  -o "$work/m.json"

# qpos files
printf '[0, 0, 0.84]' > "$in/short.json"
expect_error "qpos file too short" "short.json: must be a json array of nq = 39 numbers" \
  "$hbal" derive "$model" --qpos-file "$in/short.json" --contacts $feet -k 2 -o "$work/m.json"
python3 -c "print('[' + ', '.join(['NaN'] + ['0'] * 38) + ']')" > "$in/nan.json"
mkdir "$in/folder"
# a folder opens as a stream, and its first read throws std::ios_base::failure
expect_error "qpos file is a folder" "folder: is a folder, not a file" \
  "$hbal" derive "$model" --qpos-file "$in/folder" --contacts $feet -k 2 -o "$work/m.json"
expect_error "qpos file with NaN" "nan.json: not valid json: [json.exception.parse_error.101] parse error at line 1, column 2" \
  "$hbal" derive "$model" --qpos-file "$in/nan.json" --contacts $feet -k 2 -o "$work/m.json"
python3 -c "print('[' + ', '.join(['0'] * 7 + ['null'] + ['0'] * 31) + ']')" > "$in/null.json"
expect_error "qpos file with null" "null.json: entry 7 is not a finite number" \
  "$hbal" derive "$model" --qpos-file "$in/null.json" --contacts $feet -k 2 -o "$work/m.json"
python3 -c "print('[' + ', '.join(['0'] * 3 + ['1e999'] + ['0'] * 35) + ']')" > "$in/big.json"
expect_error "qpos file with 1e999" "big.json: entry 3 is not a finite number ([json.exception.out_of_range.406] number overflow parsing '1e999')" \
  "$hbal" derive "$model" --qpos-file "$in/big.json" --contacts $feet -k 2 -o "$work/m.json"

# MODEL.json
"$hbal" derive "$model" --pose upright --contacts $feet -k 2 -o "$tmp/model.json" >/dev/null
python3 - "$tmp/model.json" "$in" <<'PY'
import json, sys
model = json.load(open(sys.argv[1]))
def write(name, change):
    m = json.loads(json.dumps(model))
    change(m)
    open(sys.argv[2] + '/' + name, 'w').write(json.dumps(m))
write('partial.json', lambda m: m.pop('contacts'))
write('k_huge.json', lambda m: m.__setitem__('k', 4294967298))  # int would wrap it to 2
write('u_null.json', lambda m: m['U'][3].__setitem__(1, None))
write('dof_short.json', lambda m: m.__setitem__('dof_names', ['a']))
text = json.dumps(model)
open(sys.argv[2] + '/eps_big.json', 'w').write(text.replace('"epsilon": ', '"epsilon": 1e999, "x": '))
open(sys.argv[2] + '/cut.json', 'w').write(text[:300])
PY
expect_error "modes missing file" "nothere.json: cannot open file" "$hbal" modes "$in/nothere.json"
expect_error "MODEL.json is a folder" "folder: is a folder, not a file" "$hbal" modes "$in/folder"
expect_error "modes --render a folder" "modes: --render $in/folder is a folder: name a PNG file" \
  "$hbal" modes "$tmp/model.json" --render "$in/folder"
expect_error "modes missing key" "partial.json: missing key 'contacts'" "$hbal" modes "$in/partial.json"
expect_error "modes integer past int" "k_huge.json: 'k' must be an integer in the range of an int" \
  "$hbal" modes "$in/k_huge.json"
expect_error "modes null in U" "u_null.json: 'U' holds a non-number" "$hbal" modes "$in/u_null.json"
expect_error "modes short dof_names" "dof_short.json: 'dof_names' must have nv = 38 names" \
  "$hbal" modes "$in/dof_short.json"
expect_error "modes 1e999" "eps_big.json: 'epsilon' holds a number out of range" \
  "$hbal" modes "$in/eps_big.json"
expect_error "modes cut short" "cut.json: not valid json: [json.exception.parse_error.101] parse error at line 1, column 301" \
  "$hbal" modes "$in/cut.json"

# scenarios: the file and line, or the --set that was given
cat > "$in/base.yaml" <<YAML
name: base
robot: $model
duration: 0.3
controllers:
  - name: balance
    contacts: [left_foot, right_foot]
    order: 2
pushes:
  - {body: chest, force: [100, 0, 0], start: 0.1, end: 0.2}
render: {width: 320, height: 240, video: true}
YAML
# variant NAME SED: base.yaml changed by one sed expression
variant() { sed -e "$2" "$in/base.yaml" > "$in/$1.yaml"; }
run() { "$hbal" run "$@" --no-render --no-plots --out "$work/out"; }
variant unknown_key '3a gravity: 9.81'
expect_error "scenario unknown key" "unknown_key.yaml:4: unknown key 'gravity'" run "$in/unknown_key.yaml"
variant wrong_type 's/duration: 0.3/duration: long/'
expect_error "scenario wrong type" "wrong_type.yaml:3: 'duration' must be a number" run "$in/wrong_type.yaml"
variant duplicate '3a name: other'
expect_error "scenario key given twice" "duplicate.yaml:4: key 'name' given twice (first at line 1)" \
  run "$in/duplicate.yaml"
variant late_push 's/start: 0.1, end: 0.2/start: 0.3, end: 0.4/'
expect_error "push at the end of the run" "late_push.yaml:9: the push starts at 0.3 s, when the run has ended (duration 0.3 s)" \
  run "$in/late_push.yaml"
variant short 's/duration: 0.3/duration: 1e-4/'
expect_error "duration under 10 steps" "short.yaml:3: 'duration' must be at least 0.01 s (10 steps of 1 ms), not 1e-4" \
  run "$in/short.yaml"
expect_error "duration over 1e5 s" "base.yaml: 'duration' must be at most 1e5 s, not 1e12 (with --set duration=1e12)" \
  run "$in/base.yaml" --set duration=1e12
variant gen_key "s|robot: .*|robot: {generate: {toe: 0.3}}|"
expect_error "generated robot, unknown parameter" "gen_key.yaml:2: unknown key 'toe'" \
  run "$in/gen_key.yaml"
variant gen_range "s|robot: .*|robot: {generate: {foot_length: 0.05}}|"
expect_error "generated robot, sole too short" "gen_range.yaml:2: robot design: foot_length = 0.05 is outside [0.08, 0.6]" \
  run "$in/gen_range.yaml"
expect_error "generated robot, soles overlap" "robot design: stance = 0.09 makes the soles overlap (foot_width 0.1)" \
  run "$in/base.yaml" --set "robot={generate: {stance: 0.09}}"
expect_error "robot generator, mass out of range" "robot design: mass = 5 is outside [20, 200]" \
  "$hbal" robot --mass 5 -o robot.xml
expect_error "robot generator, heel past the toe" "robot design: heel = 0.3 puts the ankle beyond the toe (foot_length 0.22)" \
  "$hbal" robot --heel 0.3 -o robot.xml
expect_error "robot generator, no -o" "robot: --output is required" "$hbal" robot --mass 70
# studies: the file and line, or the option
cat > "$in/study.yaml" <<YAML
name: s
scenario: base.yaml
axes:
  - {name: k, set: controllers.0.order, values: [2, 5]}
YAML
svariant() { sed -e "$2" "$in/study.yaml" > "$in/$1.yaml"; }
study() { "$hbal" study "$@" --out "$work/out"; }
expect_error "study file missing" "nothing.yaml: cannot open file" study "$in/nothing.yaml"
svariant s_key '1a colour: red'
expect_error "study unknown key" "s_key.yaml:2: unknown key 'colour' in a study" study "$in/s_key.yaml"
svariant s_values 's/, values: \[2, 5\]//'
expect_error "study axis without values" "s_values.yaml:4: an axis needs exactly one of 'values' and 'range'" \
  study "$in/s_values.yaml"
svariant s_bisect '$a bisect: {set: "pushes.0.force=[{}, 0, 0]", low: 300, high: 100}'
expect_error "study bisection low above high" "s_bisect.yaml:5: 'bisect' needs low < high" \
  study "$in/s_bisect.yaml"
svariant s_place '$a bisect: {set: "pushes.0.force=[{}, {angle}, 0]", low: 1, high: 2}'
expect_error "study placeholder of no axis" "s_place.yaml:5: '{angle}' names no axis" \
  study "$in/s_place.yaml"
svariant s_figure '$a figure: {type: line, x: force}'
expect_error "study figure over no axis" "s_figure.yaml:5: the figure's axis 'force' is no axis of the study" \
  study "$in/s_figure.yaml"
expect_error "study --points not a range" "study: --points must be I:J (whole numbers, I < J), not '3-5'" \
  study "$in/study.yaml" --points 3-5
expect_error "study --dry-run without --slurm" "study: --dry-run goes with --slurm" \
  study "$in/study.yaml" --dry-run
variant seed '7a\    seed: -1'
expect_error "negative seed" "seed.yaml:8: 'seed' must not be negative" run "$in/seed.yaml"
variant samples '7a\    samples: 2000000000'
expect_error "too many samples in a scenario" "samples.yaml:8: 'samples' must be at most 10000" \
  run "$in/samples.yaml"
variant odd 's/width: 320/width: 321/'
expect_error "odd width with video" "odd.yaml:10: 'width' must be even for the video (video: true), not 321" \
  run "$in/odd.yaml"
variant fps 's/video: true/video: true, fps: 25/'
expect_error "fps not 30 or 60" "fps.yaml:10: 'fps' must be 30 or 60" run "$in/fps.yaml"
variant inf_force 's/force: \[100/force: [.inf/'
expect_error "infinite force" "inf_force.yaml:9: 'force' must be finite, not .inf" run "$in/inf_force.yaml"
expect_error "bad --set path" "base.yaml: --set tuning.kp=3: the scenario has no key 'tuning'" \
  run "$in/base.yaml" --set tuning.kp=3
expect_error "bad --set yaml" "base.yaml: --set duration=[1: the value is not yaml: end of sequence flow not found" \
  run "$in/base.yaml" --set 'duration=[1'
expect_error "--set NaN" "base.yaml: 'duration' must be finite, not .nan (with --set duration=.nan)" \
  run "$in/base.yaml" --set duration=.nan
expect_error "--set key given twice" "--set expect={upright: true, upright: false}: key 'upright' given twice" \
  run "$in/base.yaml" --set 'expect={upright: true, upright: false}'
expect_error "--set not UTF-8" $'--set name=x\xff: not valid UTF-8' run "$in/base.yaml" --set $'name=x\xff'
# found when the run starts, against the robot: the line of the controller or push
variant push_body 's/body: chest/body: torso/'
expect_error "unknown push body" "push_body.yaml:9: $model: unknown body 'torso'" \
  run "$in/push_body.yaml"
variant pose '6a\    nominal_pose: crouch'
expect_error "unknown pose in a scenario" "pose.yaml:5: controller 'balance': $model: unknown pose 'crouch'" \
  run "$in/pose.yaml"
variant rank 's/order: 2/order: 27/'
expect_error "order above the rank" "rank.yaml:5: controller 'balance': order k = 27 is out of range 1..26" \
  run "$in/rank.yaml"
variant chest 's/\[left_foot, right_foot\]/[chest]/'
expect_error "contact body off the floor" "chest.yaml:5: controller 'balance': at the initial pose: contact body 'chest' is 0.980 m above the floor (its sole must touch it, within 5 mm)" \
  run "$in/chest.yaml"
variant shin 's/\[left_foot, right_foot\]/[left_shin, right_foot]/'
expect_error "contact body with its sole off the floor" "shin.yaml:5: controller 'balance': at the initial pose: contact body 'left_shin' is 0.087 m above the floor (its sole must touch it, within 5 mm)" \
  run "$in/shin.yaml"
expect_error "empty --out" "run: --out is empty: name an output folder" \
  "$hbal" run "$in/base.yaml" --out ''
expect_error "empty --out-root" "check: --out-root is empty: name an output folder" \
  "$hbal" check "$in/base.yaml" --out-root ''
expect_error "--out over PATH_MAX" "aaaa: cannot create folder: File name too long" \
  "$hbal" run "$in/base.yaml" --no-render --out "$long"
# an existing --out-root: the run's folder in it goes again (a new root is left behind, empty)
mkdir "$tmp/root"
expect_error "check names the broken file" "chest.yaml:5: controller 'balance': at the initial pose: contact body 'chest'" \
  "$hbal" check "$in/chest.yaml" --out-root "$tmp/root"
if [ -n "$(ls -A "$tmp/root")" ]; then echo "FAIL check left $(ls -A "$tmp/root")"; fail=1; fi
expect_error "sweep without {}" "'duration' must be KEY=VALUE with {} where the value goes" \
  "$hbal" sweep "$in/base.yaml" duration 1 --out-root "$work/root"
expect_error "sweep late push" "base.yaml:9: the push starts at 0.05 s" \
  "$hbal" sweep "$in/base.yaml" 'pushes.0.start={}' 0.05 --set duration=0.05 --out-root "$work/root"
expect_error "limit LOW above HIGH" "limit: LOW must be below HIGH, both finite" \
  "$hbal" limit "$in/base.yaml" 'duration={}' 2 1 --out-root "$work/root"

# issue 34: the hostile inputs that got through (each case reproduced on 616bdae)
# 1. an MJCF without actuators: SIGSEGV in FactorsOf (holding_torque.cc), a temporary left
sed '/<actuator>/,/<\/actuator>/d' "$model" > "$in/noact.xml"
expect_error "derive, no actuators" "noact.xml: the model has no actuators: a pose is held by their torques" \
  "$hbal" derive "$in/noact.xml" --pose upright --contacts $feet -k 2 -o "$work/m.json"
expect_error "info --contacts, no actuators" "noact.xml: the model has no actuators" \
  "$hbal" info "$in/noact.xml" --contacts $feet --pose upright
variant noact "s|robot: .*|robot: $in/noact.xml|"
expect_error "run, no actuators" "noact.yaml:5: controller 'balance': the model has no actuators" \
  run "$in/noact.yaml"
# 2. a FIFO for an input file blocked forever (timeout: the test's guard, not its measure)
mkfifo "$in/fifo"
variant fifo_robot "s|robot: .*|robot: $in/fifo|"
expect_error "FIFO as the MJCF" "fifo: is a FIFO, not a regular file" timeout 60 "$hbal" info "$in/fifo"
expect_error "FIFO as the robot" "fifo_robot.yaml: robot: $in/fifo: is a FIFO, not a regular file" \
  timeout 60 "$hbal" run "$in/fifo_robot.yaml" --no-render --no-plots --out "$work/out"
expect_error "FIFO as MODEL.json" "fifo: is a FIFO, not a regular file" timeout 60 "$hbal" modes "$in/fifo"
expect_error "FIFO as --qpos-file" "fifo: is a FIFO, not a regular file" \
  timeout 60 "$hbal" derive "$model" --qpos-file "$in/fifo" --contacts $feet -k 2 -o "$work/m.json"
expect_error "FIFO as the scenario" "fifo: is a FIFO, not a regular file" timeout 60 "$hbal" run "$in/fifo"
expect_error "FIFO as the study" "fifo: is a FIFO, not a regular file" timeout 60 "$hbal" study "$in/fifo"
expect_error "a device as the MJCF" "/dev/zero: is a character device, not a regular file" \
  timeout 60 "$hbal" info /dev/zero
# 12. an unreadable file said "bad file: F" with no reason, or was an internal error
expect_error "scenario that cannot be read" "/proc/self/mem: cannot read file: Input/output error" \
  "$hbal" run /proc/self/mem
# unreadable: as another user when root (root reads any file), the folders left passable
cp "$in/base.yaml" "$in/locked.yaml"
cp "$in/study.yaml" "$in/locked_study.yaml"
chmod 000 "$in/locked.yaml" "$in/locked_study.yaml"
as_user=()
if [ "$(id -u)" -eq 0 ]; then
  chmod 711 "$tmp" "$in" && chmod 777 "$work"
  as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups)
fi
expect_error "unreadable scenario" "locked.yaml: cannot open file: Permission denied" \
  "${as_user[@]}" "$hbal" run "$in/locked.yaml"
expect_error "unreadable study" "locked_study.yaml: cannot open file: Permission denied" \
  "${as_user[@]}" "$hbal" study "$in/locked_study.yaml" --out "$work/out"
# 3. an output that is a device node, a FIFO or a symbolic link was replaced by a regular file
# (exit 0); the node made here, not /dev/full itself: the test may run on a broken build
targets=$tmp/targets
mkdir "$targets"
mkfifo "$targets/fifo"
ln -s "$targets/elsewhere.xml" "$targets/link"
kinds="fifo:-p link:-L"
if mknod "$targets/full" c 1 7 2>/dev/null; then kinds="$kinds full:-c"; fi
for kind in $kinds; do
  name=${kind%:*}
  expect_error "robot -o $name" "$targets/$name: is a " "$hbal" robot -o "$targets/$name"
  expect_error "derive -o $name" "$targets/$name: is a " \
    "$hbal" derive "$model" --pose upright --contacts $feet -k 2 -o "$targets/$name"
  expect_error "info --save-pose $name" "hbal replaces only a regular file" \
    "$hbal" info "$model" --contacts $feet --pose upright --save-pose "$targets/$name"
  if ! test "${kind#*:}" "$targets/$name"; then echo "FAIL $name was replaced"; fail=1; fi
done
want="fifo link"
if [ -e "$targets/full" ]; then want="fifo full link"; fi
if [ "$(ls -A "$targets" | xargs)" != "$want" ]; then
  echo "FAIL a temporary or the link's target left: $(ls -A "$targets" | xargs)"; fail=1
fi
# 7. manifest.json a folder: exit 2, "internal error: basic_filebuf::underflow"
mkdir -p "$in/mfolder/manifest.json"
expect_error "manifest.json is a folder" "mfolder/manifest.json: is a folder, not a file; give another output folder" \
  "$hbal" run "$in/base.yaml" --no-render --no-plots --out "$in/mfolder"
# 9. a rendered run with a bad robot or camera left a new folder holding manifest.json
printf '<mujoco>\n  <include file="loop.xml"/>\n</mujoco>\n' > "$in/loop.xml"
printf '<mujoco>\n  <worldbody>\n    <body name="a" pos="0 0 1">\n      <freejoint/>\n      <body name="b"><joint type="hinge"/></body>\n    </body>\n  </worldbody>\n</mujoco>\n' > "$in/massless.xml"
sed 's|<freejoint[^>]*/>||' "$model" > "$in/nofree.xml"  # its keyframe then the wrong size
: > "$in/empty.xml"
echo "not xml" > "$in/text.xml"
# (mujoco's own words where they are the same in 2.2.2 and 3.5.0: its empty file, include loop
# and keyframe messages differ, so those are matched on what both say)
for robot in "nothere.xml:cannot open file: No such file or directory" \
             "empty.xml:" "folder:is a folder, not a file" \
             "text.xml:XML parse error 8" "loop.xml:XML Error: File '" \
             "massless.xml:Error: mass and inertia of moving bodies must be larger than mjMINVAL" \
             "nofree.xml:Error: "; do
  file=${robot%%:*}
  variant "r_${file%.xml}" "s|robot: .*|robot: $in/$file|"
  expect_error "rendered run, robot $file" "$in/$file: ${robot#*:}" \
    "$hbal" run "$in/r_${file%.xml}.yaml" --no-plots --out "$work/out"
done
variant camera 's/render: {/render: {camera: top, /'
expect_error "rendered run, unknown camera" "camera.yaml:10: render: unknown camera 'top'; cameras: side, front, free" \
  "$hbal" run "$in/camera.yaml" --no-plots --out "$work/out"
expect_error "study --slurm --dry-run, refused --time" "slurm partition and time may hold only" \
  study "$in/study.yaml" --slurm --dry-run --time '1:00;rm'
expect_error "study --slurm --dry-run, refused --partition" "slurm partition and time may hold only" \
  study "$in/study.yaml" --slurm --dry-run --partition 'a b'
# 12. --tools-dir or HBAL_TOOLS_DIR without the scripts: a warning after the run, exit 0
expect_error "--tools-dir that is none" "--tools-dir $tmp/nothere: no plot_run.py there" \
  "$hbal" run "$in/base.yaml" --tools-dir "$tmp/nothere" --out "$work/out"
expect_error "HBAL_TOOLS_DIR that is none" "$tmp/nothere/plot_run.py: no such plot script" \
  env HBAL_TOOLS_DIR="$tmp/nothere" "$hbal" run "$in/base.yaml" --no-render --out "$work/out"
# 12. silent or unclear
# (on a model whose feet are found, the found ones are the contacts: derive_test.sh)
expect_error "info --qpos-file without feet" "name the contact bodies with --contacts A,B" \
  "$hbal" info "$in/one_leg.xml" --qpos-file "$in/short.json"
expect_error "info --save-pose without feet" "name the contact bodies with --contacts A,B" \
  "$hbal" info "$in/one_leg.xml" --save-pose "$work/pose.json"
variant huge_order 's/order: 2/order: 1000000000/'
expect_error "order 1e9" "huge_order.yaml:7: 'order' must be at most 4999, not 1000000000" \
  run "$in/huge_order.yaml"
variant big_duration 's/duration: 0.3/duration: 1e400/'
expect_error "duration 1e400" "big_duration.yaml:3: 'duration' is out of range: 1e400 is past the largest double" \
  run "$in/big_duration.yaml"
cat "$in/base.yaml" > "$in/window.yaml"
printf 'expect:\n  recovered: true\n  recovery: {window: 1}\n' >> "$in/window.yaml"
expect_error "recovery.window longer than the run" "window.yaml:13: 'recovery.window' of 1 s is longer than the run (duration 0.3 s)" \
  run "$in/window.yaml"
expect_error "--set --out X" "run: --set: '--out' is an option, not KEY=VALUE" \
  "$hbal" run "$in/base.yaml" --set --out "$work/out"

echo "$cases cases"
if [ "$cases" -lt 40 ]; then echo "FAIL only $cases cases"; fail=1; fi
exit $fail
