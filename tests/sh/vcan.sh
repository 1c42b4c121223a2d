#!/bin/sh
# tests/sh/vcan.sh — the vcan integration tests (= make vcan-test) inside
# make test: tools/vcan/run.sh boots a Debian kernel under qemu unless this
# host's kernel has CAN. Its last line is "vcan: N passed, N failed".
BUILD=${BUILD:-build} exec sh tools/vcan/run.sh
