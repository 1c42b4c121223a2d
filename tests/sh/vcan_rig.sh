#!/bin/sh
# tests/sh/vcan_rig.sh — the live rig on a real vcan interface (= make
# rig-vm-test): end to end canplayer -> rig -> candump, bit-equal to the
# offline run in the guest and on this host; interface down/up, kernel
# drops, bus errors, a burst, SIGINT (tools/rig/vm.sh, tools/rig/scenarios.sh).
# Its last line is "vcan-rig: N passed, N failed".
BUILD=${BUILD:-build} exec sh tools/rig/vm.sh test
