#!/bin/sh
# tools/vcan/scenarios.sh IFACE TMPDIR — the vcan integration tests, run in
# the qemu guest (by init.sh) or on a host whose kernel has CAN (by run.sh).
# Expects ./vcan-guest and ./trial.log (the synthetic 60 s trial, interface
# name can0 in the log) in the current directory. Each step prints a
# "vcan-NAME: N passed, N failed" line; the exit status is non-zero if any
# step failed.
iface=$1
tmp=$2
rc=0
asan_steps=0
[ -x ./vcan-guest-asan ] && asan_steps=5
# the runner checks that this many summaries arrive
# clockstep steps the wall clock: only in the qemu guest, never on a host (run.sh sets VCAN_HOST)
clock_steps=1
[ "${VCAN_HOST:-0}" = 1 ] && clock_steps=0
echo "VCAN-PLAN $((7 + clock_steps + asan_steps))"
step() {
    echo "VCAN-STEP $*"
    ./vcan-guest "$@" || rc=1
}
echo "VCAN-STEP roundtrip $iface 10000"
./vcan-guest roundtrip "$iface" 10000 | tee "$tmp/roundtrip.out" || rc=1
# the emulator's speed (frames/s): the timed replay keeps a pace it can hold
speed=$(sed -n 's/^VCAN-SPEED \([0-9]*\)$/\1/p' "$tmp/roundtrip.out")
step burst "$iface" 2000
# the rig's configuration: a 4 MB receive buffer (SO_RCVBUFFORCE)
step replay "$iface" trial.log timed "$tmp/recorded-timed.log" 4194304 "${speed:-0}"
# as fast as canplayer can send, default buffer: losses are expected and must all be counted
step replay "$iface" trial.log fast "$tmp/recorded-fast.log"
step candump "$iface" "$tmp/sent.log" 2000
step errors "$iface"
step link "$iface"
# it steps the guest's wall clock (+5 s, then -10 s): after the steps that keep a pace
if [ "$clock_steps" -eq 1 ]; then step clockstep "$iface"
else echo "vcan: clockstep skipped on a host (it would step this machine's wall clock)"; fi
if [ "$asan_steps" -gt 0 ]; then
    # the SocketCAN backend itself under ASan + UBSan (a dynamic build with its runtimes)
    export ASAN_OPTIONS=abort_on_error=1:detect_leaks=1
    for s in "roundtrip $iface 2000" "burst $iface 2000" "candump $iface $tmp/sent-asan.log 300" "errors $iface" "link $iface"; do
        echo "VCAN-STEP asan $s"
        # shellcheck disable=SC2086
        ./vcan-guest-asan $s >"$tmp/asan.out" 2>&1
        r=$?
        sed 's/^vcan-\([a-z-]*\): /vcan-asan-\1: /' "$tmp/asan.out"
        [ "$r" -eq 0 ] || { echo "vcan-guest-asan $s: exit $r"; rc=1; }
    done
fi
exit $rc
