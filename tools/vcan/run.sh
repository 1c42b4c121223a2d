#!/bin/sh
# tools/vcan/run.sh — the HAL's integration tests on a real vcan interface.
#
# If this machine's kernel has CAN (vcan-guest probe), the scenarios run
# here on a temporary interface. Otherwise (the project's build machines,
# see docs/PLATFORM.md) a Debian kernel is booted under qemu (TCG)
# with an initramfs holding busybox, the can/vcan modules, can-utils and
# the static test binary; the guest's serial output carries the results.
#
# Downloads (the kernel .deb) and the extracted kernel are cached under
# $BUILD/vcan/cache. Needs: build/vcan/vcan-guest and build/vcan/trial-60s.log
# (make vcan-test builds them), qemu-system-x86, busybox(-static),
# can-utils, cpio, xz-utils (tools/deps.sh installs them).
# Prints the guest's output and ends with "vcan: N passed, N failed".
# VCAN_PREPARE_ONLY=1: only download/extract the kernel and build the base
# initramfs (steps 1-2), for other guest users (tools/rig/vm.sh), and exit 0.
set -u
here=$(cd "$(dirname "$0")" && pwd)
BUILD=${BUILD:-build}
V=$BUILD/vcan
C=$V/cache
GUEST=$V/vcan-guest
TRIAL=$V/trial-60s.log
STEPS=7                       # summaries scenarios.sh produces at least (it says VCAN-PLAN N)
TIMEOUT_S=${VCAN_TIMEOUT_S:-900}
mkdir -p "$C"
start=$(date +%s)

# VCAN_HOG=N: N busy loops on this machine for the whole run (tools/vcan/hog.sh)
. "$(dirname "$0")/hog.sh"
start_hogs vcan "${VCAN_HOG:-0}"

fail() {
    echo "vcan: $*"
    echo "vcan: 0 passed, 1 failed"
    exit 1
}

[ -x "$GUEST" ] || fail "missing $GUEST (run make vcan-test)"
[ -s "$TRIAL" ] || fail "missing $TRIAL (run make vcan-test)"

summarise() { # summarise LOG: add up the steps' summaries
    log=$1
    p=0
    f=0
    n=0
    plan=$(grep -aoE '^VCAN-PLAN [0-9]+' "$log" | head -n 1 | awk '{print $2}')
    [ -n "$plan" ] && [ "$plan" -gt "$STEPS" ] && STEPS=$plan
    for s in $(grep -aoE '^vcan-[a-z-]+: [0-9]+ passed, [0-9]+ failed' "$log" | sed -E 's/.*: ([0-9]+) passed, ([0-9]+) failed/\1:\2/'); do
        p=$((p + ${s%%:*}))
        f=$((f + ${s##*:}))
        n=$((n + 1))
    done
    if [ "$n" -lt "$STEPS" ]; then
        echo "vcan: only $n of $STEPS test steps reported (crash or timeout?)"
        f=$((f + STEPS - n))
    fi
    if ! grep -aq '^VCAN-EXIT 0' "$log"; then
        echo "vcan: the scenarios did not exit 0"
        [ "$f" -eq 0 ] && f=1
    fi
    echo "vcan: wall time $(( $(date +%s) - start )) s"
    echo "vcan: $p passed, $f failed"
    [ "$f" -eq 0 ]
}

# ---- host kernel with CAN ---------------------------------------------------
if [ "${VCAN_PREPARE_ONLY:-0}" != 1 ] && "$GUEST" probe 2>/dev/null && ip link add dev vcanhal0 type vcan 2>/dev/null; then
    echo "vcan: host kernel has CAN; running on vcanhal0"
    ip link set vcanhal0 up
    work=$(mktemp -d)
    cp "$GUEST" "$work/vcan-guest"
    [ -x "$GUEST-asan" ] && cp "$GUEST-asan" "$work/vcan-guest-asan"
    cp "$TRIAL" "$work/trial.log"
    cp "$here/scenarios.sh" "$work/"
    (cd "$work" && VCAN_HOST=1 sh ./scenarios.sh vcanhal0 "$work"; echo "VCAN-EXIT $?") 2>&1 | tee "$V/host.log"
    ip link del vcanhal0 2>/dev/null
    rm -rf "$work"
    summarise "$V/host.log"
    exit $?
fi

# ---- qemu guest -------------------------------------------------------------
for t in qemu-system-x86_64 cpio xz dpkg-deb apt-get candump canplayer cansend; do
    command -v "$t" >/dev/null 2>&1 || fail "missing tool $t (tools/deps.sh test installs it)"
done
BUSYBOX=""
for b in /bin/busybox /usr/bin/busybox; do
    [ -x "$b" ] && BUSYBOX=$b && break
done
[ -n "$BUSYBOX" ] || fail "missing busybox (apt-get install busybox-static)"

# 1. the kernel: the versioned package linux-image-amd64 depends on
if [ ! -s "$C/vmlinux" ] || [ ! -s "$C/modules/vcan.ko" ]; then
    pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | sed -n 's/.*Depends: \(linux-image-[0-9][^ ]*\).*/\1/p' | head -n 1)
    if [ -z "$pkg" ]; then
        apt-get update -qq >/dev/null 2>&1
        pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | sed -n 's/.*Depends: \(linux-image-[0-9][^ ]*\).*/\1/p' | head -n 1)
    fi
    [ -n "$pkg" ] || fail "cannot find the Debian kernel package (apt-cache depends linux-image-amd64)"
    deb=$(ls "$C/${pkg}"_*.deb 2>/dev/null | head -n 1)
    if [ -z "$deb" ]; then
        echo "vcan: downloading $pkg (cached in $C)"
        (cd "$C" && apt-get download "$pkg" >/dev/null 2>&1) || fail "apt-get download $pkg failed"
        deb=$(ls "$C/${pkg}"_*.deb 2>/dev/null | head -n 1)
    fi
    [ -n "$deb" ] || fail "no .deb for $pkg"
    rm -rf "$C/kroot" "$C/modules"
    mkdir -p "$C/kroot" "$C/modules"
    dpkg-deb -x "$deb" "$C/kroot" || fail "dpkg-deb -x $deb failed"
    vmlinuz=$(ls "$C"/kroot/boot/vmlinuz-* | head -n 1)
    for m in can can-raw can-dev vcan; do
        ko=$(find "$C/kroot/lib/modules" -name "$m.ko" | head -n 1)
        [ -n "$ko" ] || fail "module $m.ko not in $deb"
        cp "$ko" "$C/modules/"
    done
    # boot the uncompressed ELF (PVH): skips ~2.6 s of xz under TCG (docs/PLATFORM.md)
    off=$(LC_ALL=C grep -obUaP '\xFD7zXZ\x00' "$vmlinuz" | head -n 1 | cut -d: -f1)
    if [ -n "$off" ]; then
        tail -c +$((off + 1)) "$vmlinuz" | xz -dc >"$C/vmlinux.tmp" 2>/dev/null # exits 1 on trailing bytes
    fi
    if [ -s "$C/vmlinux.tmp" ] && [ "$(head -c 4 "$C/vmlinux.tmp" | od -An -c | tr -d ' ')" = "177ELF" ]; then
        mv "$C/vmlinux.tmp" "$C/vmlinux"
    else
        echo "vcan: could not extract the ELF kernel; booting the bzImage"
        cp "$vmlinuz" "$C/vmlinux"
    fi
    rm -rf "$C/kroot" "$C/vmlinux.tmp"
fi

# 2. the base initramfs: busybox, modules, can-utils with their libraries, /init
if [ ! -s "$V/base.cpio" ] || [ "$here/init.sh" -nt "$V/base.cpio" ]; then
    R=$V/root
    rm -rf "$R"
    mkdir -p "$R/bin" "$R/usr/bin" "$R/lib/modules" "$R/test"
    cp "$BUSYBOX" "$R/bin/busybox"
    cp "$C"/modules/*.ko "$R/lib/modules/"
    for t in canplayer candump cansend; do
        cp "$(command -v $t)" "$R/usr/bin/"
    done
    for lib in $(ldd "$BUSYBOX" "$(command -v canplayer)" "$(command -v candump)" "$(command -v cansend)" 2>/dev/null |
        grep -oE '/[^ ]+\.so[^ ]*' | sort -u); do
        mkdir -p "$R$(dirname "$lib")"
        cp -L "$lib" "$R$lib"
    done
    cp "$here/init.sh" "$R/init"
    chmod +x "$R/init"
    (cd "$R" && find . | cpio -o -H newc --quiet) >"$V/base.cpio" || fail "cpio failed"
fi

[ "${VCAN_PREPARE_ONLY:-0}" = 1 ] && exit 0

# 3. this run's archive: the test binary, the scenarios, the trial
RUN=$V/run
rm -rf "$RUN"
mkdir -p "$RUN/test"
cp "$GUEST" "$RUN/test/vcan-guest"
if [ -x "$GUEST-asan" ]; then
    # the sanitizer build is dynamic: bring its runtimes and loader along
    cp "$GUEST-asan" "$RUN/test/vcan-guest-asan"
    for lib in $(ldd "$GUEST-asan" | grep -oE '/[^ ]+\.so[^ ]*' | sort -u); do
        mkdir -p "$RUN$(dirname "$lib")"
        cp -L "$lib" "$RUN$lib"
    done
fi
cp "$here/scenarios.sh" "$RUN/test/"
cp "$TRIAL" "$RUN/test/trial.log"
(cd "$RUN" && find . | cpio -o -H newc --quiet) >"$V/run.cpio" || fail "cpio failed"
cat "$V/base.cpio" "$V/run.cpio" >"$V/initrd.cpio"

# 4. boot; the serial console carries the results
echo "vcan: booting $(basename "$(ls "$C"/*.deb 2>/dev/null | head -n 1)") under qemu (TCG)"
timeout "$TIMEOUT_S" qemu-system-x86_64 -M pc -accel tcg -cpu max -m 1024 -smp 1 -no-reboot \
    -display none -vga none -serial stdio -monitor none -nic none \
    -kernel "$C/vmlinux" -initrd "$V/initrd.cpio" \
    -append "console=ttyS0 panic=-1 quiet" </dev/null 2>&1 | tee -p "$V/serial.log"
summarise "$V/serial.log"
