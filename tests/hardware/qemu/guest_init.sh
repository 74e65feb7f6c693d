#!/bin/busybox sh
# /init of the test initramfs: load the modules, mount the host's root (read-only) and the
# results share over 9p, chroot into the host root and run the guest test script there.
/bin/busybox --install -s /bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
while read -r m params; do
  insmod "/modules/$m" $params || echo "DRIFTLESS-GUEST: insmod $m failed"
done </modules.order
mount -t 9p -o trans=virtio,version=9p2000.L,ro,msize=262144 hostroot /host || echo "DRIFTLESS-GUEST: 9p hostroot mount failed"
mount -t 9p -o trans=virtio,version=9p2000.L,msize=262144 results "/host@RESULTS@" || echo "DRIFTLESS-GUEST: 9p results mount failed"
mount -t proc proc /host/proc
mount -t sysfs sys /host/sys
mount -t devtmpfs dev /host/dev
mount -t configfs configfs /host/sys/kernel/config
# Not when the build folder is under /tmp: the tmpfs would hide the test binaries.
[ "@TMP_TMPFS@" = 1 ] && mount -t tmpfs tmp /host/tmp
mount -t tmpfs run /host/run
chroot /host /bin/sh "@GUEST_SCRIPT@" "@RESULTS@" >"/host@RESULTS@/guest.log" 2>&1
echo "DRIFTLESS-GUEST-DONE"
sync
poweroff -f
