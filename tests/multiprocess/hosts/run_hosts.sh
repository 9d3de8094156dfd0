#!/usr/bin/env bash
# The V-groove scenario split across simulated onboard computers. Each computer is a network
# namespace plus a mount namespace with its own /dev/shm (so shared memory cannot carry traffic
# between computers), connected to the others by a veth pair to a bridge that lives in a namespace
# of its own (the robot's LAN switch). Addresses 10.77.0.N exist only inside those namespaces; no
# packet reaches the machine's own interfaces. Each computer runs `groove-launch FILE --host NAME`
# with its UDPv4 bound to its LAN interface (lan0), and the verdict comes from the scenario's
# scenario.json (planning computer) and the report's summary.json:
#   passed, the crawl ended, no fall, slip within the limit, every desired GRF inside the pyramids.
# The hal/state -> wbc/command latency of the run (scenario and report) is printed and kept in
# latency.json.
#
# DISCOVERY
#   simple      groove_lan (deploy/dds/lan.xml): Simple discovery, SPDP multicast over the bridge
#   server      groove_ds_client (deploy/dds/discovery_server.xml): the primary server (id 0) on
#               the 1st computer (10.77.0.1:11811), the backup (id 1) on the 2nd (10.77.0.2:11811);
#               multicast is switched off on every computer's interface
#   server-env  groove_lan turned into a client by ROS_DISCOVERY_SERVER, with servers at addresses
#               the XML does not know: the primary (id 0) on the 3rd computer, 10.77.0.3:11900, is
#               down (never started), the backup (id 1) runs on the 2nd, 10.77.0.2:11901; multicast
#               off. groove-topic list uses a copy of discovery_server.xml with these addresses (Fast
#               DDS 2.9 has no ROS_SUPER_CLIENT).
#   one-host    every process in one namespace, without --host, on the launch's default profile
#               (groove_localhost): the one-computer reference for the latency
# MAKE_PKI (optional): DDS Security for every process with fresh artefacts from that script, with
#   groove_lan_udp instead of groove_lan (no shared memory) and, in one-host mode,
#   groove_localhost_secure instead of groove_localhost: both discover on one unicast port per
#   participant (deploy/dds/lan.xml and localhost.xml say why).
#
# Processes and namespaces are removed on exit, also on failure or interruption. Without the rights
# to create namespaces and mounts the test reports itself skipped (exit 77) with the reason.
# usage: run_hosts.sh BIN_DIR LAUNCH_FILE HOSTS DISCOVERY DOMAIN [MAKE_PKI]
#   HOSTS: comma-separated host groups of the launch file, in address order (10.77.0.1, .2, ...);
#   the group with the scenario is `planning` (the only one in one-host mode: any name).
#   GROOVE_HOSTS_DISTANCE_M (default 0.5): the crawl's length.
#   GROOVE_HOSTS_TIMEOUT_S (default 300): the whole test fails (and cleans up) after this long;
#   keep it below CTest's TIMEOUT, whose kill leaves no chance to clean up.
set -uo pipefail
bin=$1 launch_file=$2 hosts_csv=$3 discovery=$4 domain=$5 make_pki=${6:-}
distance=${GROOVE_HOSTS_DISTANCE_M:-0.5}
deadline=$((SECONDS + ${GROOVE_HOSTS_TIMEOUT_S:-300}))
deploy=$(cd "$(dirname "$0")/../../../deploy" && pwd)
IFS=, read -r -a hosts <<< "$hosts_csv"
work=$(pwd)
rm -rf run pki ./*.log topic_list.txt latency.json super_client.xml
tag=groove-$$
namespaces=()
declare -A anchor launcher

skip() { echo "SKIPPED: $*"; exit 77; }
fail() {
  echo "FAIL: $*"
  for log in "$work"/*.log; do [ -f "$log" ] && { echo "--- tail of $log"; tail -15 "$log"; }; done
  exit 1
}

cleanup() {
  for ns in "${namespaces[@]}"; do
    ip netns pids "$ns" 2>/dev/null | xargs -r kill -KILL 2>/dev/null
  done
  for ns in "${namespaces[@]}"; do ip netns del "$ns" 2>/dev/null; done
  true
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# ---- the computers --------------------------------------------------------------------------
# Namespaces of an earlier run of this script that was killed (its PID is gone).
for ns in $(ip netns list 2>/dev/null | awk '$1 ~ /^groove-[0-9]+-/ {print $1}'); do
  owner=${ns#groove-}
  owner=${owner%%-*}
  if ! kill -0 "$owner" 2>/dev/null; then
    ip netns pids "$ns" | xargs -r kill -KILL 2>/dev/null
    ip netns del "$ns"
  fi
done
ip netns add "$tag-lan" 2>/dev/null || skip "cannot create a network namespace here (needs root / CAP_SYS_ADMIN and iproute2)"
namespaces+=("$tag-lan")
ip -n "$tag-lan" link add br0 type bridge || fail "cannot create the LAN bridge"
ip -n "$tag-lan" link set br0 up
index=0
for host in "${hosts[@]}"; do
  index=$((index + 1))
  ns=$tag-$host
  ip netns add "$ns" || fail "cannot create namespace $ns"
  namespaces+=("$ns")
  ip -n "$ns" link set lo up
  if [ "$discovery" != one-host ]; then
    ip -n "$ns" link add lan0 type veth peer name "port$index" netns "$tag-lan" || fail "cannot create the veth of $host"
    # No IPv6: nothing but the run's own traffic on the LAN.
    ip netns exec "$ns" sysctl -qw net.ipv6.conf.lan0.disable_ipv6=1
    ip netns exec "$tag-lan" sysctl -qw "net.ipv6.conf.port$index.disable_ipv6=1"
    ip -n "$ns" addr add "10.77.0.$index/24" dev lan0
    ip -n "$tag-lan" link set "port$index" master br0 up
    ip -n "$ns" link set lan0 up
    case "$discovery" in server*) ip -n "$ns" link set lan0 multicast off ;; esac
  fi
  # The computer itself: a process holding the namespace's private /dev/shm, which every program of
  # this computer joins (nsenter), so they share memory with each other and with nobody else.
  ip netns exec "$ns" unshare --mount --propagation private \
    sh -c 'mount -t tmpfs -o size=512m,mode=1777 groove-shm /dev/shm && exec sleep 100000' &
  anchor[$host]=$!
  disown  # killed with its namespace by cleanup
done
for host in "${hosts[@]}"; do
  for _ in $(seq 50); do
    grep -q '^groove-shm /dev/shm tmpfs' "/proc/${anchor[$host]}/mounts" 2>/dev/null && break
    kill -0 "${anchor[$host]}" 2>/dev/null || skip "cannot mount a private /dev/shm in a mount namespace (unshare --mount)"
    sleep 0.1
  done
  grep -q '^groove-shm /dev/shm tmpfs' "/proc/${anchor[$host]}/mounts" || fail "no private /dev/shm on $host"
done
# `at HOST; "${on[@]}" COMMAND...` runs COMMAND on that computer (a simple command, so that `&`
# gives the PID of COMMAND itself: nsenter execs it).
at() { on=(nsenter --target "${anchor[$1]}" --mount --net --wd="$work" --); }

# ---- DDS set-up -----------------------------------------------------------------------------
unset ROS_DISCOVERY_SERVER ROS_SUPER_CLIENT FASTRTPS_DEFAULT_PROFILES_FILE GROOVE_DDS_SECURITY_DIR GROOVE_DDS_IDENTITY
export GROOVE_DOMAIN_ID=$domain
list_env=() list_options=()
declare -A servers  # log file -> PID
serve() {  # serve HOST ID ADDRESS PORT: a discovery server on that computer
  at "$1"
  "${on[@]}" fast-discovery-server -i "$2" -l "$3" -p "$4" > "server_$2.log" 2>&1 &
  servers[server_$2.log]=$!
}
case "$discovery" in
  simple)
    export GROOVE_DDS_PROFILES_FILE=$deploy/dds/lan.xml GROOVE_DDS_PROFILE=groove_lan GROOVE_DDS_INTERFACE=lan0 ;;
  server)
    export GROOVE_DDS_PROFILES_FILE=$deploy/dds/discovery_server.xml GROOVE_DDS_PROFILE=groove_ds_client
    export GROOVE_DDS_INTERFACE=lan0
    list_options=(--dds-profile groove_ds_super_client)
    serve "${hosts[0]}" 0 10.77.0.1 11811
    serve "${hosts[1]}" 1 10.77.0.2 11811 ;;
  server-env)
    [ "${#hosts[@]}" -ge 3 ] || fail "server-env needs three computers"
    export GROOVE_DDS_PROFILES_FILE=$deploy/dds/lan.xml GROOVE_DDS_PROFILE=groove_lan GROOVE_DDS_INTERFACE=lan0
    export ROS_DISCOVERY_SERVER="10.77.0.3:11900;10.77.0.2:11901"
    sed -e 's|<address>10.77.0.1</address><port>11811</port>|<address>10.77.0.3</address><port>11900</port>|' \
        -e 's|<address>10.77.0.2</address><port>11811</port>|<address>10.77.0.2</address><port>11901</port>|' \
        "$deploy/dds/discovery_server.xml" > super_client.xml
    list_options=(--dds-profiles-file "$work/super_client.xml" --dds-profile groove_ds_super_client)
    serve "${hosts[1]}" 1 10.77.0.2 11901 ;;
  one-host)
    unset GROOVE_DDS_PROFILES_FILE GROOVE_DDS_PROFILE GROOVE_DDS_INTERFACE ;;
  *) fail "unknown discovery mode '$discovery'" ;;
esac
for log in "${!servers[@]}"; do
  for _ in $(seq 100); do grep -q "Server is running" "$log" 2>/dev/null && break; sleep 0.1; done
  grep -q "Server is running" "$log" || fail "$log: the discovery server did not start"
done
if [ -n "$make_pki" ]; then
  "$make_pki" pki "$domain" > make_pki.log 2>&1 || fail "make-pki.sh failed"
  export GROOVE_DDS_SECURITY_DIR=$work/pki GROOVE_DDS_IDENTITY=launch
  # Under security every participant discovers on one unicast port (deploy/dds/lan.xml and
  # localhost.xml say why); across computers without shared memory.
  case "${GROOVE_DDS_PROFILE:-}" in
    groove_lan) export GROOVE_DDS_PROFILE=groove_lan_udp ;;
    "") export GROOVE_DDS_PROFILE=groove_localhost_secure ;;
  esac
  list_env+=(GROOVE_DDS_IDENTITY=recorder)
fi

# ---- the run --------------------------------------------------------------------------------
mkdir -p run
for host in "${hosts[@]}"; do
  if [ "$discovery" = one-host ]; then host_option=(); else host_option=(--host "$host"); fi
  at "$host"
  "${on[@]}" "$bin/groove-launch" "$launch_file" "${host_option[@]}" --out "run/$host" \
    --set "scenario.distance_m=$distance" > "$host.log" 2>&1 &
  launcher[$host]=$!
done
ending=planning
[ "$discovery" = one-host ] && ending=${hosts[0]}

# Discovery as an operator checks it (docs/deployment.md), from the computer with the scenario,
# once the bridge runs (it starts when all its readers are matched): every process of every
# computer must show up.
while [ $SECONDS -lt $deadline ]; do
  grep -q "activation received, starting at tick 0" ./*.log && break
  kill -0 "${launcher[$ending]}" 2>/dev/null || break
  sleep 0.1
done
grep -q "activation received, starting at tick 0" ./*.log || fail "the bridge did not start"
at "$ending"
"${on[@]}" env "${list_env[@]}" "$bin/groove-topic" list -v --wait 3 "${list_options[@]}" > topic_list.txt 2> topic_list.log

while kill -0 "${launcher[$ending]}" 2>/dev/null; do
  [ $SECONDS -lt $deadline ] || fail "the run did not end within ${GROOVE_HOSTS_TIMEOUT_S:-300} s"
  sleep 0.2
done
wait "${launcher[$ending]}"
code=$?
[ $code -eq 0 ] || fail "groove-launch --host $ending exited with $code"
# The other computers' groups must still be up (no process failed), then stop cleanly.
for host in "${hosts[@]}"; do
  [ "$host" = "$ending" ] && continue
  kill -0 "${launcher[$host]}" 2>/dev/null || { wait "${launcher[$host]}"; fail "the $host group ended by itself (exit $?)"; }
  kill -TERM "${launcher[$host]}"
done
for host in "${hosts[@]}"; do
  [ "$host" = "$ending" ] && continue
  wait "${launcher[$host]}"
  code=$?
  [ $code -eq 0 ] || fail "groove-launch --host $host exited with $code when stopped"
done

# ---- verdict --------------------------------------------------------------------------------
for log in "${!servers[@]}"; do
  kill -0 "${servers[$log]}" 2>/dev/null || { wait "${servers[$log]}"; fail "the discovery server of $log died (exit $?)"; }
done
sed -n '/^Participants/,/^Topics/p' topic_list.txt | sed '$d'
# The participants: the launch file's processes (groove-topic record joins as groove-topic-record).
expected=$(sed -n '/^processes:/,/^after:/s/^ *executable: *//p' "$launch_file" | sed 's/^groove-topic$/groove-topic-record/')
for name in $expected; do
  grep -q "^  $name " topic_list.txt || fail "groove-topic list on $ending does not show participant $name (topic_list.txt)"
done
# Bytes 3-4 of a GUID prefix identify the computer: Fast DDS must see as many as there are
# computers. (Under DDS Security the prefix is derived from the certificate instead.)
if [ -z "$make_pki" ]; then
  computers=$(sed -n '/^Participants/,/^Topics/p' topic_list.txt | awk '$1 ~ /^groove-/ {split($2, b, "."); print b[3] b[4]}' | sort -u | wc -l)
  [ "$computers" -eq "${#hosts[@]}" ] || fail "the participants' GUIDs name $computers computer(s), not ${#hosts[@]}"
fi
if [ "$discovery" != one-host ]; then
  for host in "${hosts[@]}"; do
    at "$host"
    sent=$("${on[@]}" cat /sys/class/net/lan0/statistics/tx_bytes)
    echo "$host: $sent bytes sent on its LAN interface"
    [ "$sent" -gt 100000 ] || fail "$host sent only $sent bytes: the run did not go over the LAN"
  done
fi
/usr/bin/python3 - "run/$ending" "$discovery" "$hosts_csv" <<'EOF' || fail "the scenario's outcome"
import json, sys
out, discovery, hosts = sys.argv[1:4]
verdict = json.load(open(f"{out}/scenario.json"))
s = verdict["summary"]
report = json.load(open(f"{out}/summary.json"))
checks = [
    ("passed", verdict["passed"] is True and verdict["violations"] == []),
    ("end", verdict["end"] == "crawl_ended"),
    ("fell", s["fell"] is False and report["fell"] is False),
    ("finite", s["finite"] is True),
    ("max_stance_slip_m", s["max_stance_slip_m"] <= 0.002),
    ("grf_inside_percent", s["grf_inside_percent"] == 100.0 and report["grf_inside_percent"] == 100.0),
    ("qp_failures", s["qp_failures"] == 0),
    ("latency samples", s["latency_hal_state_to_wbc_command_us"]["samples"] > 0.8 * s["ticks"]),
]
failed = [name for name, ok in checks if not ok]
scenario_latency = s["latency_hal_state_to_wbc_command_us"]
report_latency = report["latency_hal_state_to_wbc_command_us"]
print(f"scenario: passed {verdict['passed']}, end {verdict['end']}, ticks {s['ticks']}, distance {s['distance_m']:.3f} m, "
      f"fell {s['fell']}, max slip {s['max_stance_slip_m'] * 1000:.3f} mm, GRF inside {s['grf_inside_percent']} %, "
      f"wall {verdict['wall_time_s']} s")
line = lambda l: f"median {l['median']:.0f} us, p99 {l['p99']:.0f} us, max {l['max']:.0f} us ({l['samples']} samples)"
print(f"hal/state -> wbc/command latency [{discovery}, hosts {hosts}]: scenario {line(scenario_latency)}; "
      f"report {line(report_latency)}")
json.dump({"discovery": discovery, "hosts": hosts, "scenario": scenario_latency, "report": report_latency,
           "wall_time_s": verdict["wall_time_s"], "ticks": s["ticks"]}, open("latency.json", "w"), indent=1)
if failed:
    print("FAIL: " + ", ".join(failed))
    sys.exit(1)
EOF
echo "PASS: $(basename "$launch_file") ${distance} m over ${#hosts[@]} computer(s) ($hosts_csv), discovery $discovery${make_pki:+, DDS Security}"
