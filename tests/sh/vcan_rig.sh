#!/bin/sh
# tests/sh/vcan_rig.sh — the live rig on a real vcan interface (= make
# rig-vm-test): end to end canplayer -> rig -> candump, bit-equal to the
# offline run in the guest and on this host; interface down/up, kernel
# drops, bus errors, a burst, SIGINT (tools/rig/vm.sh, tools/rig/scenarios.sh).
# It runs under two CPU hogs (RIG_VM_HOG=2, as tests/sh/vcan.sh): the live
# run is judged against what the rig received, each loss counted. Its last
# line is "vcan-rig: N passed, N failed".
BUILD=${BUILD:-build} RIG_VM_HOG=${RIG_VM_HOG:-2} exec sh tools/rig/vm.sh test
