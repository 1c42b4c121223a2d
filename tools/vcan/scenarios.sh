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
step() {
    echo "VCAN-STEP $*"
    ./vcan-guest "$@" || rc=1
}
step roundtrip "$iface" 10000
# the rig's configuration: a 4 MB receive buffer (SO_RCVBUFFORCE)
step replay "$iface" trial.log timed "$tmp/recorded-timed.log" 4194304
# as fast as canplayer can send, default buffer: losses are expected and must all be counted
step replay "$iface" trial.log fast "$tmp/recorded-fast.log"
step candump "$iface" "$tmp/sent.log" 2000
step errors "$iface"
step link "$iface"
exit $rc
