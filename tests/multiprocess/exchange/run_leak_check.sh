#!/usr/bin/env bash
# Proves that a DDS profile keeps traffic on loopback: runs the two-process exchange inside a
# network namespace created here, which besides `lo` has a veth interface with an address and a
# default route (the way eth0 looks on a real machine; its peer sits in a second, empty namespace),
# and counts the packets sent out of it.
#   expect = none: the profile must send 0 packets out of that interface (the localhost profiles)
#   expect = some: the profile must send some (groove_lan; shows that the check can fail)
# The namespace and the processes are removed on exit, also on failure. Without the rights to
# create namespaces the test reports itself skipped (CTest exit code 77), never a silent pass.
# usage: run_leak_check.sh GROOVE_EXCHANGE CONFIG PROFILES_FILE PROFILE none|some
set -euo pipefail
exe=$1 config=$2 profiles=$3 profile=$4 expect=$5
ns=groove-leak-$$
sink=groove-sink-$$

cleanup() {
  ip netns pids "$ns" 2>/dev/null | xargs -r kill -KILL 2>/dev/null || true
  ip netns del "$ns" 2>/dev/null || true
  ip netns del "$sink" 2>/dev/null || true
}
trap cleanup EXIT INT TERM

if ! ip netns add "$ns" 2>/dev/null; then
  echo "SKIPPED: cannot create a network namespace here (needs root and iproute2)"
  exit 77
fi
ip netns add "$sink"
ip -n "$ns" link set lo up
ip -n "$ns" link add eth-sim type veth peer name eth-sink netns "$sink"
# No IPv6 on it: the kernel's own neighbour discovery would count as traffic.
ip netns exec "$ns" sysctl -qw net.ipv6.conf.eth-sim.disable_ipv6=1
ip -n "$ns" addr add 10.231.77.1/24 dev eth-sim
ip -n "$sink" link set eth-sink up
ip -n "$ns" link set eth-sim up
ip -n "$ns" route add default dev eth-sim

sent_before=$(ip netns exec "$ns" cat /sys/class/net/eth-sim/statistics/tx_packets)
# Inside the namespace, with its own /dev/shm, both processes of the exchange.
ip netns exec "$ns" sh -c '
  mount -t tmpfs tmpfs /dev/shm
  export GROOVE_DDS_PROFILES_FILE="$3" GROOVE_DDS_PROFILE="$4" GROOVE_DOMAIN_ID=0
  "$1" --role command --config "$2" --set exchange.messages=200 > command.log 2>&1 &
  "$1" --role state --config "$2" --set exchange.messages=200 > state.log 2>&1
  state=$?
  wait $!
  exit $(( state != 0 ? state : $? ))
' sh "$exe" "$config" "$profiles" "$profile"
sent=$(( $(ip netns exec "$ns" cat /sys/class/net/eth-sim/statistics/tx_packets) - sent_before ))
cat command.log state.log
echo "packets sent out of the non-loopback interface with profile $profile: $sent"
case "$expect" in
  none) [ "$sent" -eq 0 ] || { echo "FAIL: $profile sent $sent packets outside loopback"; exit 1; } ;;
  some) [ "$sent" -gt 0 ] || { echo "FAIL: $profile sent nothing: the check would not see a leak"; exit 1; } ;;
esac
echo "PASS"
