#!/bin/sh
# tests/sh/vcan.sh — the vcan integration tests (= make vcan-test) inside
# make test: tools/vcan/run.sh boots a Debian kernel under qemu unless this
# host's kernel has CAN. It runs under two CPU hogs (VCAN_HOG=2: busy loops
# at the test's own priority, for the whole run) so that `make test` shows
# the suite holds on a loaded 2-core machine (issue 15: a timed replay
# failed 1 run in 40 on a busy machine and 0 in 40 idle). Its last line is
# "vcan: N passed, N failed".
BUILD=${BUILD:-build} VCAN_HOG=${VCAN_HOG:-2} exec sh tools/vcan/run.sh
