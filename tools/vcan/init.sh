#!/bin/busybox sh
# /init of the vcan test guest (tools/vcan/run.sh builds the initramfs).
# Loads the CAN modules, creates vcan0, runs the scenarios, prints a marker
# line with their exit status, and powers off.
/bin/busybox mkdir -p /proc /sys /dev /tmp /usr/bin /sbin
/bin/busybox mount -t proc proc /proc
/bin/busybox mount -t sysfs sys /sys
/bin/busybox mount -t devtmpfs dev /dev 2>/dev/null
/bin/busybox --install -s /bin
export PATH=/bin:/usr/bin:/sbin
for m in can can-raw can-dev vcan; do
    insmod /lib/modules/$m.ko || echo "VCAN-NOTE: insmod $m failed"
done
ip link add dev vcan0 type vcan && ip link set vcan0 up || echo "VCAN-NOTE: cannot create vcan0"
echo "VCAN-KERNEL $(uname -r)"
cd /test && sh ./scenarios.sh vcan0 /tmp
echo "VCAN-EXIT $?"
poweroff -f
