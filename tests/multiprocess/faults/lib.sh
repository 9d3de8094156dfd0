# Shared by the fault tests (sourced): the processes of a lockstep groove run started by hand —
# so that any of them can be SIGKILLed and restarted — groove-mode requests, log waits, CPU use.
# The caller sets BIN (build/bin), TESTS (build/tests), CONFIG (deploy/config) and DOMAIN, and
# runs in its work folder: each start of process NAME logs to NAME.N.log (N = 1, 2, ...).
# Every process is on the test's DDS profile (faults_dds.xml: localhost only, 2 s lease), and
# logs Fast DDS's own warnings: what the shared-memory transport did with a killed process's
# ports is then in the logs when a restarted one is not discovered.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
export GROOVE_DOMAIN_ID=$DOMAIN GROOVE_DDS_PROFILES_FILE=$here/faults_dds.xml GROOVE_DDS_PROFILE=groove_faults
export GROOVE_DDS_LOG=warning

# CLOCK=realtime (not in CI: the results depend on the machine's timing) runs the bridge on the
# wall clock and the others with the input slack and timeouts of deploy/launch/vgroove-realtime.yaml.
CLOCK=${CLOCK:-lockstep}
realtime_set() {  # realtime_set COMPONENT: the real-time launch's settings of that component
  [ "$CLOCK" = realtime ] || return 0
  echo "--set $1.input_slack_ticks=5"
}

# Timeouts of the lockstep chain: a tick whose input does not come costs this much wall time
# (README "Faults": with a process dead the simulation advances one tick per timeout). Short, so
# the robot lowers itself in seconds; a live chain answers a tick in well under a millisecond.
LOCKSTEP_TIMEOUT_S=${LOCKSTEP_TIMEOUT_S:-0.02}
INPUT_TIMEOUT_S=${INPUT_TIMEOUT_S:-0.01}
TERRAIN=${TERRAIN:-terrain_vgroove50.yaml}

declare -A pid_of starts_of
log_of() { echo "$1.${starts_of[$1]:-0}.log"; }

# start NAME COMMAND...: runs COMMAND in the background, its output in the next NAME.N.log.
start() {
  local name=$1
  shift
  starts_of[$name]=$(( ${starts_of[$name]:-0} + 1 ))
  "$@" > "$(log_of "$name")" 2>&1 &
  pid_of[$name]=$!
}

stop_all() {
  local name
  for name in "${!pid_of[@]}"; do kill -TERM "${pid_of[$name]}" 2>/dev/null; done
  for _ in $(seq 50); do
    local alive=0
    for name in "${!pid_of[@]}"; do kill -0 "${pid_of[$name]}" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.1
  done
  for name in "${!pid_of[@]}"; do kill -KILL "${pid_of[$name]}" 2>/dev/null; done
  true
}
trap stop_all EXIT INT TERM

fail() {
  echo "FAIL: $*"
  local f
  for f in *.log; do echo "--- $f"; grep -E "WARN|ERROR| Warning\]| Error\]|stopping" "$f" | cut -c1-220 | tail -8; done
  exit 1
}

# await REGEX NAME SECONDS: waits (wall) for the extended regex in NAME's current log.
await() {
  local i
  for i in $(seq $(($3 * 10))); do
    grep -qE -- "$1" "$(log_of "$2")" && return 0
    sleep 0.1
  done
  fail "no '$1' in $(log_of "$2") within $3 s"
}

# kill_hard NAME: SIGKILL, reaped.
kill_hard() {
  kill -KILL "${pid_of[$1]}"
  wait "${pid_of[$1]}" 2>/dev/null
  unset "pid_of[$1]"
  echo "killed $1"
}

# stop_one NAME: SIGINT and wait for a clean exit (status 0).
stop_one() {
  kill -INT "${pid_of[$1]}"
  wait "${pid_of[$1]}" || fail "$1 exited with status $? on SIGINT"
  unset "pid_of[$1]"
}

mode() { "$BIN/groove-mode" "$@" --wait-s 20 >> mode.log 2>&1 || fail "groove-mode $* failed: $(tail -1 mode.log)"; }

# activate REASON: groove-mode activate until the bridge logs it. groove-mode publishes once any
# system/mode reader is matched, and the recorder is one: a request can reach only the recorder
# when the bridge has not discovered the new participant yet (a busy free-running bridge).
activate() {
  local before
  before=$(grep -c "activate requested by groove-mode ($1)" "$(log_of bridge)")
  for _ in $(seq 10); do
    mode activate --reason "$1"
    sleep 0.5
    [ "$(grep -c "activate requested by groove-mode ($1)" "$(log_of bridge)")" -gt "$before" ] && return 0
  done
  fail "the bridge never logged the activation '$1'"
}

# stand: groove-mode stand until the planner logs it (the same race with the recorder's reader).
stand() {
  local before
  before=$(grep -c "operator command 'stand'" "$(log_of planner)")
  for _ in $(seq 10); do
    mode stand
    sleep 0.5
    [ "$(grep -c "operator command 'stand'" "$(log_of planner)")" -gt "$before" ] && return 0
  done
  fail "the planner never logged the stand command"
}

# CPU seconds (user + system) a process has used.
cpu_s() { awk -v hz="$(getconf CLK_TCK)" '{ print ($14 + $15) / hz }' "/proc/$1/stat"; }

# The processes of the run. ESTIMATOR=1: the base state from groove-estimator (else ground truth).
# The recorder does not overwrite a recording: the one a previous run left in this folder goes.
start_recorder() { rm -f run.mcap; start recorder "$BIN/groove-topic" record -o run.mcap --all; }
start_estimator() {
  local timeout_s=$INPUT_TIMEOUT_S
  [ "$CLOCK" = realtime ] && timeout_s=0.002
  # shellcheck disable=SC2046
  start estimator "$BIN/groove-estimator" --config "$CONFIG/estimator.yaml" --set estimator.input_timeout_s="$timeout_s" \
    $(realtime_set estimator)
}
state_source() { [ "${ESTIMATOR:-1}" = 1 ] && echo estimator || echo ground-truth; }
start_planner() {
  start planner "$BIN/groove-planner" --config "$CONFIG/planner.yaml" --state-source "$(state_source)" \
    --set planner.input_timeout_s="$INPUT_TIMEOUT_S" $(realtime_set planner) "$@"
}
start_wbc() {
  start wbc "$BIN/groove-wbc" --config "$CONFIG/wbc.yaml" --state-source "$(state_source)" \
    --set wbc.input_timeout_s="$INPUT_TIMEOUT_S" $(realtime_set wbc)
}
# The simulated robot of the fault tests: hal/hyq/hyq.urdf with contact spheres under the trunk
# (its four bottom corners and its middle) and at the knees, so that a robot whose joints are only
# damped comes to rest on its belly and knees; hyq.urdf has contacts at the feet only, and a
# collapsing robot would sink through the terrain. The controllers keep their own hyq.urdf.
lying_robot_urdf() {
  python3 - "$CONFIG/../../hal/hyq/hyq.urdf" hyq_lying.urdf <<'PY'
import sys
text = open(sys.argv[1]).read()
def sphere(xyz, r):
    return f'    <collision><origin xyz="{xyz}"/><geometry><sphere radius="{r}"/></geometry></collision>\n'
trunk = "".join(sphere(f"{x} {y} -0.08", 0.06) for x in (0.35, -0.35) for y in (0.12, -0.12)) + sphere("0 0 -0.1", 0.06)
text = text.replace('<link name="trunk">\n', '<link name="trunk">\n' + trunk, 1)
for leg in ("lf", "rf", "lh", "rh"):
    tag = f'<link name="{leg}_lowerleg">\n'
    assert tag in text, tag
    text = text.replace(tag, tag + sphere("0 0 0", 0.04), 1)
open(sys.argv[2], "w").write(text)
PY
}

# start_bridge READERS [--set ...]: tick 0 once READERS hal/state readers are matched and the
# bridge has been activated (the same start every run).
start_bridge() {
  local readers=$1
  shift
  [ -f hyq_lying.urdf ] || lying_robot_urdf || fail "cannot write hyq_lying.urdf"
  local safety=()
  if [ -n "${SAFETY_DAMPING:-}" ]; then  # another damping gain of the safety layer (N m s/rad)
    sed -E "s/^( *damping_Nm_s_rad:).*/\1 $SAFETY_DAMPING/" "$CONFIG/../../hal/hyq/safety.yaml" > safety.yaml
    safety=(--set robot.safety="$PWD/safety.yaml")
  fi
  start bridge "$BIN/groove-bridge" --config "$CONFIG/bridge.yaml" --driver sim --clock "$CLOCK" \
    --set robot.urdf="$PWD/hyq_lying.urdf" "${safety[@]}" \
    --set sim.terrain="$TERRAIN" --set bridge.lockstep_timeout_s="$LOCKSTEP_TIMEOUT_S" \
    --set bridge.start_readers="$readers" --set bridge.start_on_activation=true "$@"
}

# start_crawl: recorder, estimator (ESTIMATOR=1), planner crawling from start-up, wbc, bridge;
# activated. Returns once the planner crawls.
start_crawl() {
  local readers=3
  start_recorder
  if [ "${ESTIMATOR:-1}" = 1 ]; then start_estimator; readers=4; fi
  start_planner --auto-start crawl
  start_wbc
  start_bridge $readers
  await "$CLOCK: controller and $readers hal/state reader" bridge 60
  activate "fault test"
  await "-> crawl" planner 60
}

# The bridge's watchdog limit in ticks (from its start-up line).
watchdog_ticks() { grep -oE "watchdog [0-9]+ ticks" "bridge.1.log" | grep -oE "[0-9]+"; }
