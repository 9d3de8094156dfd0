#!/usr/bin/env bash
# DDS Security with groove's artefacts: the exchange between a "bridge" and a "wbc" identity works
# encrypted; a commander whose permissions lack wbc/command, one with no identity, and one signed by
# another CA all fail to get a single command to the state side.
# usage: run_security_exchange.sh GROOVE_EXCHANGE CONFIG MAKE_PKI DOMAIN
set -uo pipefail
exe=$1 config=$2 make_pki=$3
export GROOVE_DOMAIN_ID=$4
pids=()
cleanup() { for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null; done; true; }
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$make_pki" pki "$GROOVE_DOMAIN_ID" > /dev/null
"$make_pki" foreign "$GROOVE_DOMAIN_ID" > /dev/null   # same names, another CA
secure() { GROOVE_DDS_SECURITY_DIR=$1 GROOVE_DDS_IDENTITY=$2 "${@:3}"; }

# 1. Authorised identities: the full exchange, encrypted.
secure pki wbc "$exe" --role command --config "$config" --set exchange.messages=500 > ok_command.log 2>&1 &
pids+=($!)
secure pki bridge "$exe" --role state --config "$config" --set exchange.messages=500 > ok_state.log 2>&1
code=$?
wait "${pids[-1]}"
[ $code -eq 0 ] && grep -q "exchange ok: 500 hal/state sent" ok_state.log || { fail "secure exchange"; cat ok_state.log ok_command.log; }

# 2-4. An intruder as the commander: the bridge side must never receive a wbc/command.
intruder() {  # name, then the command line of the intruding commander
  local name=$1
  shift
  "$@" --role command --config "$config" --set exchange.messages=500 --set exchange.discovery_timeout_s=4 > "${name}_command.log" 2>&1 &
  pids+=($!)
  secure pki bridge "$exe" --role state --config "$config" --set exchange.messages=500 \
    --set exchange.discovery_timeout_s=4 > "${name}_state.log" 2>&1
  local code=$?
  kill -TERM "${pids[-1]}" 2>/dev/null
  wait "${pids[-1]}" 2>/dev/null
  [ $code -ne 0 ] || fail "$name: the state side completed an exchange with an intruder"
  grep -q "no peer discovered" "${name}_state.log" || fail "$name: the state side saw a peer"
  grep -q "exchange ok" "${name}_state.log" && fail "$name: commands were accepted"
}
intruder no_permission env GROOVE_DDS_SECURITY_DIR=pki GROOVE_DDS_IDENTITY=estimator "$exe"
grep -q "cannot create a writer for 'wbc/command'" no_permission_command.log || fail "no_permission: writer was created"
intruder no_identity "$exe"
intruder foreign_ca env GROOVE_DDS_SECURITY_DIR=foreign GROOVE_DDS_IDENTITY=wbc "$exe"

[ $failures -eq 0 ] && echo "PASS: DDS security" || { echo "$failures check(s) failed"; exit 1; }
