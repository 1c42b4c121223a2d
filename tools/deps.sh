#!/bin/sh
# tools/deps.sh MODE — make sure the build/test tools are installed.
# On a fresh Debian 12 machine (as root) it installs what is missing with
# apt-get; otherwise it says what is missing and stops. Nothing here is
# needed by the product itself (libc and SocketCAN only).
mode=${1:-test}
need=""
have() { command -v "$1" >/dev/null 2>&1; }
want() { # want COMMAND PACKAGE
    have "$1" || need="$need $2"
}
want cc gcc
want make make
case "$mode" in
test|check|all)
    want arm-none-eabi-gcc gcc-arm-none-eabi
    want qemu-system-arm qemu-system-arm
    want qemu-system-x86_64 qemu-system-x86
    want candump can-utils
    want cpio cpio
    want xz xz-utils
    [ -x /bin/busybox ] || [ -x /usr/bin/busybox ] || need="$need busybox-static"
    want valgrind valgrind
    want clang clang # tests/sh/target.sh: the determinism test builds with clang too
    # tests/sh/import.sh and tests/sh/interop.sh: Debian's python3 with these modules (never the product's)
    [ -x /usr/bin/python3 ] || need="$need python3"
    /usr/bin/python3 -c 'import xlrd' 2>/dev/null || need="$need python3-xlrd"
    /usr/bin/python3 -c 'import can' 2>/dev/null || need="$need python3-can"
    # the pinned cantools copy (tests/vendor/python/README.md) needs these from Debian
    for m in bitstruct:python3-bitstruct diskcache:python3-diskcache crccheck:python3-crccheck \
             typing_extensions:python3-typing-extensions; do
        /usr/bin/python3 -c "import ${m%%:*}" 2>/dev/null || need="$need ${m#*:}"
    done
    ;;
esac
case "$mode" in
check|all)
    want cppcheck cppcheck
    want clang clang
    ;;
esac
if [ "$mode" = programs ]; then
    # make bench-programs only (whole-program instruction counts; a test tool)
    want qemu-x86_64 qemu-user
fi
if [ "$mode" = mujoco ]; then
    # make bench-mujoco only (a test tool; nothing else uses MuJoCo)
    [ -f /usr/include/mujoco/mujoco.h ] || need="$need libmujoco-dev"
fi
if [ "$mode" = fuzz ] || [ "$mode" = all ]; then
    want clang clang
    [ -n "$(ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a 2>/dev/null)" ] || need="$need libclang-rt-14-dev"
fi
[ -z "$need" ] && exit 0
echo "deps: missing packages:$need"
if [ "$(id -u)" -ne 0 ] || ! have apt-get; then
    echo "deps: run as root on Debian (apt-get install$need), or install them yourself" >&2
    exit 1
fi
export DEBIAN_FRONTEND=noninteractive
# another install running (a `make test` and a `make check` started side by
# side on a fresh machine both come here): wait up to 10 min for its lock
# instead of failing at once (it did, ninth session)
lock="-o DPkg::Lock::Timeout=600"
# shellcheck disable=SC2086
apt-get $lock update -qq >/dev/null 2>&1 || apt-get $lock update
# shellcheck disable=SC2086
apt-get $lock install -y -qq --no-install-recommends $need >/dev/null 2>&1 || apt-get $lock install -y --no-install-recommends $need
