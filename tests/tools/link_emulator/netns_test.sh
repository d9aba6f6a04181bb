#!/usr/bin/env bash
# The link emulator between two network namespaces: round trip = 2 x delay, loss, and an outage from
# the control FIFO. Needs root, unshare and nsenter (util-linux); exits 77 (ctest: skipped) with the
# reason otherwise.
# Usage: netns_test.sh BIN_DIR
set -euo pipefail
bin=$1
if [[ $(id -u) != 0 ]]; then echo "SKIP: needs root (network namespaces, TUN)"; exit 77; fi
# Each host is the network namespace of a process that only waits (`unshare --net`): no `ip netns`
# mount is left behind, and the namespace goes when the process does.
dir=$(mktemp -d)
holders=()
emu=
cleanup() {
  [[ -n $emu ]] && kill "$emu" 2>/dev/null && wait "$emu" 2>/dev/null || true
  for p in "${holders[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$dir"
}
trap cleanup EXIT
new_ns() {  # -> sets ns to /proc/PID/ns/net of a new namespace
  unshare --net sleep 600 &
  holders+=($!)
  ns=/proc/$!/ns/net
  for _ in $(seq 50); do [[ $(readlink "$ns" 2>/dev/null) != $(readlink /proc/self/ns/net) ]] && return 0; sleep 0.02; done
  return 1
}
if ! new_ns 2>/dev/null; then echo "SKIP: cannot create network namespaces here (unshare --net)"; exit 77; fi
a=$ns
new_ns
b=$ns
in_ns() { local ns=$1; shift; nsenter "--net=$ns" "$@"; }
if ! in_ns "$a" true 2>/dev/null; then echo "SKIP: cannot enter a network namespace (nsenter)"; exit 77; fi
if [[ ! -c /dev/net/tun ]]; then echo "SKIP: no /dev/net/tun"; exit 77; fi
fail() { echo "FAIL: $*"; exit 1; }

start() {  # extra emulator options...
  [[ -n $emu ]] && { kill "$emu"; wait "$emu" 2>/dev/null || true; }
  "$bin/cinefleet-link-emulator" --host "a=$a=192.0.2.1" --host "b=$b=192.0.2.2" --control "$dir/ctl" \
    --stats "$dir/stats.json" "$@" > "$dir/emu.log" 2>&1 &
  emu=$!
  for _ in $(seq 50); do grep -q "link emulator up" "$dir/emu.log" && return; sleep 0.1; done
  cat "$dir/emu.log"; fail "the emulator did not come up"
}
probe() {  # count interval -> "sent N received M rtt_median_ms X rtt_max_ms Y"
  in_ns "$b" "$bin/cinefleet-udp-probe" echo 7400 "$(awk -v n="$1" -v i="$2" 'BEGIN { print n * i + 2 }')" &
  local echo_pid=$!
  sleep 0.3
  in_ns "$a" "$bin/cinefleet-udp-probe" ping 192.0.2.2 7400 "$1" "$2"
  wait "$echo_pid"
}
field() { awk -v k="$2" '{for (i = 1; i < NF; i++) if ($i == k) print $(i + 1)}' <<<"$1"; }

# 1. 50 ms each way: the round trip is 100 ms (plus scheduling), nothing lost.
start --delay 0.05
out=$(probe 20 0.05); echo "delay 50 ms: $out"
rtt=$(field "$out" rtt_median_ms); got=$(field "$out" received)
awk -v r="$rtt" 'BEGIN { exit !(r >= 99 && r <= 115) }' || fail "round trip $rtt ms, expected 100-115"
[[ $got == 20 ]] || fail "$got of 20 came back"

# 2. 20 % loss each way: about 36 % of round trips lost (1 - 0.8^2).
start --loss 0.2 --seed 7
out=$(probe 400 0.005); echo "loss 20 %: $out"
got=$(field "$out" received)
awk -v g="$got" 'BEGIN { exit !(g >= 216 && g <= 296) }' || fail "$got of 400 came back, expected 256 +- 40"

# 3. An outage from the control FIFO: nothing passes while it is down, everything after "up".
start
echo down > "$dir/ctl"; sleep 0.2
out=$(probe 10 0.02); echo "down: $out"
[[ $(field "$out" received) == 0 ]] || fail "packets passed a link that is down"
echo up > "$dir/ctl"; sleep 0.2
out=$(probe 10 0.02); echo "up: $out"
[[ $(field "$out" received) == 10 ]] || fail "the link did not come back"
kill "$emu"; wait "$emu" 2>/dev/null || true; emu=
grep -q '"a": {"sent_bytes": [1-9]' "$dir/stats.json" || fail "no counters: $(cat "$dir/stats.json")"
echo "PASS"
