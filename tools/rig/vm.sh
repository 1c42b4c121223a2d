#!/bin/sh
# tools/rig/vm.sh test|bench — the live rig on a real vcan interface.
#
# This machine's kernel has no CAN (docs/PLATFORM.md), so the rig runs
# in the HAL's qemu guest (tools/vcan/run.sh prepares the kernel and the base
# initramfs; VCAN_PREPARE_ONLY=1 makes it stop there). The run archive holds
# the static landing binary, rig-check, SYNTHETIC trial logs made here by
# rig-trial, and tools/rig/scenarios.sh, which the guest's /init runs.
#   test   the rig's vcan tests; the guest's offline run of the e2e trial is
#          also compared, here, with this host's own (the guest checks its
#          live run against its offline runs, tools/rig/scenarios.sh)
#   bench  landing bench-rig --backend vcan for BENCH_SECONDS (default 60)
# On a host whose kernel has CAN the scenarios run here on vcanrig0.
# Ends with "vcan-rig: N passed, N failed".
set -u
MODE=${1:-test}
BUILD=${BUILD:-build}
BENCH_SECONDS=${BENCH_SECONDS:-60}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
V=$BUILD/vcan
C=$V/cache
W=$BUILD/rig-vm
LANDING=$BUILD/landing
TIMEOUT_S=${RIG_VM_TIMEOUT_S:-$((2 * BENCH_SECONDS + 300))}
start=$(date +%s)
# RIG_VM_HOG=N: N busy loops on this machine for the whole run (tools/vcan/hog.sh)
. "$root/tools/vcan/hog.sh"
start_hogs vcan-rig "${RIG_VM_HOG:-0}"
P=0
F=0
ok() { P=$((P + 1)); echo "ok   $1"; }
bad() { F=$((F + 1)); echo "FAIL $1"; }
finish() {
    echo "vcan-rig: wall time $(($(date +%s) - start)) s"
    echo "vcan-rig: $P passed, $F failed"
    [ "$F" -eq 0 ]
    exit $?
}
die() {
    bad "$*"
    finish
}
for f in "$LANDING" "$BUILD/tools/rig-trial" "$BUILD/tools/rig-check" "$V/landing-static" "$V/rig-check-static"; do
    [ -x "$f" ] || die "missing $f (make rig-tools)"
done

# ---- the SYNTHETIC trials (rig-trial; each has a .txt sidecar saying so) ----
rm -rf "$W"
mkdir -p "$W/test/profiles"
T=$W/test
"$BUILD/tools/rig-trial" --landings 2 --td handspring --td-landings 2 --td-v-down 5.5 "$T/e2e.log" || die "rig-trial e2e"
"$BUILD/tools/rig-trial" --landings 1 "$T/link.log" || die "rig-trial link"
"$BUILD/tools/rig-trial" --landings 1 --burst 450:8 "$T/burst.log" || die "rig-trial burst"
sed 's/^rcvbuf_bytes = .*/rcvbuf_bytes = 0 ; test: the kernel default buffer, so a full-speed canplayer overflows it/' \
    "$root/data/rig/handspring-emg.ini" >"$T/profiles/small-rcvbuf.ini"
sed 's/^forecast_every = .*/forecast_every = 0 ; bench: the loop and the live model only/' \
    "$root/data/rig/bench.ini" >"$T/profiles/bench-no-forecast.ini"
cp "$V/landing-static" "$T/landing"
cp "$V/rig-check-static" "$T/rig-check"
cp "$here/scenarios.sh" "$T/scenarios.sh"
if [ "$MODE" = bench ]; then echo "bench $BENCH_SECONDS" >"$T/mode"; else echo test >"$T/mode"; fi
# this host's offline run of the e2e trial (compared with what the guest's candump saw)
"$LANDING" rig --offline "$T/e2e.log" --profile handspring-emg --pred-out "$W/host-offline.log" --events /dev/null ||
    die "host offline run"

summarise() { # summarise LOG
    log=$1
    plan=$(grep -aoE '^VCAN-PLAN [0-9]+' "$log" | head -n 1 | awk '{print $2}')
    n=0
    for s in $(grep -aoE '^vcan-rig-[a-z0-9]+: [0-9]+ passed, [0-9]+ failed' "$log" |
        sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\1:\2/'); do
        P=$((P + ${s%%:*}))
        F=$((F + ${s##*:}))
        n=$((n + 1))
    done
    [ -n "$plan" ] || plan=1
    if [ "$n" -lt "$plan" ]; then
        bad "only $n of $plan steps reported (crash or timeout?)"
    fi
    grep -aq '^VCAN-EXIT 0' "$log" || bad "the scenarios did not exit 0"
    if [ "$MODE" = test ]; then
        awk '/^RIG-PRED-BEGIN/{on=1; next} /^RIG-PRED-END/{on=0} on' "$log" | tr -d '\r' >"$W/guest-candump.log"
        if "$BUILD/tools/rig-check" compare "$W/guest-candump.log" "$W/host-offline.log"; then
            ok "e2e: the guest's offline prediction frames equal this host's offline run bit for bit"
        else
            bad "e2e: the guest's offline prediction frames differ from this host's offline run"
        fi
    fi
}

# ---- a host kernel with CAN: run here -------------------------------------------
if "$V/vcan-guest" probe 2>/dev/null && ip link add dev vcanrig0 type vcan 2>/dev/null; then
    echo "vcan-rig: host kernel has CAN; running on vcanrig0"
    ip link set vcanrig0 up
    mkdir -p "$W/tmp"
    (cd "$T" && sh ./scenarios.sh vcanrig0 "$(cd "$W/tmp" && pwd)"; echo "VCAN-EXIT $?") 2>&1 | tee "$W/host.log"
    ip link del vcanrig0 2>/dev/null
    summarise "$W/host.log"
    finish
fi

# ---- the qemu guest ---------------------------------------------------------------
VCAN_PREPARE_ONLY=1 BUILD=$BUILD sh "$root/tools/vcan/run.sh" >"$W/prepare.log" 2>&1 ||
    { cat "$W/prepare.log"; die "tools/vcan/run.sh could not prepare the guest"; }
[ -s "$C/vmlinux" ] && [ -s "$V/base.cpio" ] || die "no guest kernel / base initramfs after preparing"
# a sanitizer build is dynamic: bring its libraries and loader along
for lib in $(ldd "$T/landing" "$T/rig-check" 2>/dev/null | grep -oE '/[^ ]+\.so[^ ]*' | sort -u); do
    mkdir -p "$W$(dirname "$lib")"
    cp -L "$lib" "$W$lib"
done
(cd "$W" && find test $(ls -d lib lib64 usr 2>/dev/null) | cpio -o -H newc --quiet) >"$W/run.cpio" || die "cpio failed"
cat "$V/base.cpio" "$W/run.cpio" >"$W/initrd.cpio"
echo "vcan-rig: booting the guest (qemu TCG) for '$MODE'"
# the bench gets two virtual CPUs (multi-threaded TCG): the producer thread stands for the bus
SMP=1
[ "$MODE" = bench ] && SMP=2
timeout "$TIMEOUT_S" qemu-system-x86_64 -M pc -accel tcg -cpu max -m 1024 -smp $SMP -no-reboot \
    -display none -vga none -serial stdio -monitor none -nic none \
    -kernel "$C/vmlinux" -initrd "$W/initrd.cpio" \
    -append "console=ttyS0 panic=-1 quiet" </dev/null 2>&1 | tee -p "$W/serial.log" |
    grep -av '^(1[0-9]*\.[0-9]*) ' # the prediction frames are long: kept in the log, not echoed
summarise "$W/serial.log"
finish
