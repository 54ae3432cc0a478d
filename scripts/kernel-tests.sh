#!/usr/bin/env bash
# SocketCAN and libgpiod tests against a real Linux kernel.
#
# This machine's kernel has neither SocketCAN nor GPIO, and there is no KVM, so
# this boots Debian's own kernel (the version linux-image-amd64 points at)
# under qemu (TCG) with a tiny busybox initramfs, shares the host's /usr and
# the build folder over 9p, creates vcan0 and a gpio-sim chip, and runs
# tests/datalink/test_datalink_kernel inside with SVS_REQUIRE_KERNEL=1; then it
# replays sim/scenarios/kauai-princeville-can.toml over vcan0 (svs replay
# --can vcan0: CANaerospace through the kernel's SocketCAN, GDL90 and weather
# over loopback UDP), with the source tree and ../shared mounted read-only.
# bookworm's kernel lacks gpio-sim, so it is built out of tree from the
# matching linux-source package (see ../shared/notes/kernel-in-qemu.md).
# The guest also has a virtio-gpu display: svs run --kms draws on it through
# Mesa's GBM software path (kms_swrast) and page-flips every frame; the host
# grabs the screen with the qemu monitor's screendump and compares it with
# svs render's frame of the same pose (the golden tolerance), types q on the
# guest's keyboard (svs must quit by it, read through evdev), and checks the
# flip records of the run's timing.json (frames flipped = frames rendered).
# Under TCG a 320x240 frame takes ~1.5-2 s, so the 1 Hz clock misses every
# slot, and virtio-gpu completes a flip without waiting for a vblank: the flip
# intervals there are the render time, not a refresh period (SVS_KMS_RATE
# sets the rate).
#
#   bash scripts/kernel-tests.sh [BUILD_DIR]     (default build/release)
#
# Downloads (~210 MB, once) are cached in $SVS_KERNEL_CACHE (~/.cache/svs-kernel).
# Exit status: the test binary's, or non-zero if the guest did not report one,
# the CAN replay or the KMS run failed.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=$(realpath "${1:-build/release}")
BIN_REL=tests/datalink/test_datalink_kernel
[[ -x "$BUILD/$BIN_REL" ]] || { echo "kernel-tests: $BUILD/$BIN_REL not built"; exit 1; }
CACHE=${SVS_KERNEL_CACHE:-$HOME/.cache/svs-kernel}
# The guest's virtual screen: small, since llvmpipe under TCG is slow; the
# frame that, once captured, has surely been on screen; the frame rate.
KMS_W=320 KMS_H=240 KMS_READY_FRAME=10 KMS_RATE=${SVS_KMS_RATE:-1}
KMS_MODE=${KMS_W}x${KMS_H}
start=$(date +%s.%N)

KPKG=$(apt-cache depends linux-image-amd64 | awk '/Depends: linux-image-[0-9]/ {print $2; exit}')
KVER=${KPKG#linux-image-}
[[ -n "$KVER" ]] || { echo "kernel-tests: cannot find the kernel version of linux-image-amd64"; exit 1; }
KDIR=$CACHE/$KVER
mkdir -p "$KDIR"

SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO=sudo
if [[ ! -d /usr/src/linux-headers-$KVER ]]; then
  $SUDO apt-get install -y -qq --no-install-recommends "linux-headers-$KVER" >/dev/null
fi

# Kernel image and the modules we need.
# The stamp names the module set: a cache from before the DRM modules is re-extracted.
MODSTAMP=$KDIR/fs/.modules-can-9p-drm-evdev
if [[ ! -f $KDIR/vmlinuz || ! -f $MODSTAMP ]]; then
  (cd "$CACHE" && ls ${KPKG}_*.deb >/dev/null 2>&1 || apt-get download "$KPKG" >/dev/null 2>&1)
  rm -rf "$KDIR/fs" && mkdir -p "$KDIR/fs"
  dpkg-deb --fsys-tarfile "$CACHE"/${KPKG}_*.deb | tar -x -C "$KDIR/fs" --wildcards \
    './boot/vmlinuz-*' './lib/modules/*/modules.*' \
    './lib/modules/*/kernel/net/can/*' './lib/modules/*/kernel/drivers/net/can/*' \
    './lib/modules/*/kernel/fs/configfs/*' './lib/modules/*/kernel/drivers/virtio/*' \
    './lib/modules/*/kernel/net/9p/*' './lib/modules/*/kernel/fs/9p/*' \
    './lib/modules/*/kernel/fs/netfs/*' './lib/modules/*/kernel/fs/fscache/*' \
    './lib/modules/*/kernel/drivers/gpu/drm/drm.ko' './lib/modules/*/kernel/drivers/gpu/drm/drm_kms_helper.ko' \
    './lib/modules/*/kernel/drivers/gpu/drm/drm_shmem_helper.ko' './lib/modules/*/kernel/drivers/gpu/drm/virtio/*' \
    './lib/modules/*/kernel/drivers/input/evdev.ko'
  cp "$KDIR/fs/boot/vmlinuz-$KVER" "$KDIR/vmlinuz"
  touch "$MODSTAMP"
fi

# gpio-sim, out of tree, from the matching source (irq_to_desc is not exported).
GSIM=$KDIR/gpio-sim
if [[ ! -f $GSIM/gpio-sim.ko ]]; then
  SRCPKG=$(dpkg-query -W -f='${Depends}' "linux-headers-$KVER" 2>/dev/null | grep -o 'linux-headers-[0-9.]*-common' | head -1 || true)
  SRCVER=$(echo "$KVER" | grep -o '^[0-9]*\.[0-9]*')
  (cd "$CACHE" && ls linux-source-${SRCVER}_*.deb >/dev/null 2>&1 || apt-get download "linux-source-$SRCVER" >/dev/null 2>&1)
  rm -rf "$GSIM" && mkdir -p "$GSIM/src"
  dpkg-deb --fsys-tarfile "$CACHE"/linux-source-${SRCVER}_*.deb | tar -x -C "$GSIM/src" --wildcards './usr/src/linux-source-*.tar.xz'
  tar -xJf "$GSIM"/src/usr/src/linux-source-*.tar.xz -C "$GSIM/src" --wildcards --strip-components=1 \
    '*/drivers/gpio/gpio-sim.c' '*/drivers/gpio/gpiolib.h' '*/kernel/irq/irq_sim.c'
  cp "$GSIM/src/drivers/gpio/gpio-sim.c" "$GSIM/gpio-sim-main.c"
  cp "$GSIM/src/drivers/gpio/gpiolib.h" "$GSIM/"
  sed 's/handle_simple_irq(irq_to_desc(irqnum));/generic_handle_irq(irqnum);/' "$GSIM/src/kernel/irq/irq_sim.c" > "$GSIM/irq_sim.c"
  grep -q 'generic_handle_irq(irqnum);' "$GSIM/irq_sim.c" || { echo "kernel-tests: irq_sim.c patch did not apply"; exit 1; }
  printf 'obj-m := gpio-sim.o\ngpio-sim-y := gpio-sim-main.o irq_sim.o\n' > "$GSIM/Kbuild"
  make -s -C "/usr/src/linux-headers-$KVER" M="$GSIM" modules >"$GSIM/build.log" 2>&1 || { cat "$GSIM/build.log"; exit 1; }
  : "$SRCPKG"
fi

# Initramfs: static busybox, our modules (decompressed) in dependency order.
WORK=$(mktemp -d /tmp/svs-kernel.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
MODROOT=$WORK/modroot
mkdir -p "$MODROOT/lib/modules/$KVER/extra"
cp -a "$KDIR/fs/lib/modules/$KVER/." "$MODROOT/lib/modules/$KVER/"
cp "$GSIM/gpio-sim.ko" "$MODROOT/lib/modules/$KVER/extra/"
depmod -b "$MODROOT" "$KVER"
R=$WORK/root
mkdir -p "$R"/{dev,proc,sys,tmp,usr,build,modules,src,shared,etc,out}
# What the guest hands back (the KMS run's timing.json and log).
OUT=$WORK/out
mkdir -p "$OUT"
# Library symlinks that live in /etc (liblapack, libblas via update-alternatives).
cp -a /etc/alternatives "$R/etc/"
[[ -f /etc/ld.so.cache ]] && cp /etc/ld.so.cache "$R/etc/"
SRC=$(pwd)
SHARED=$(realpath -m "$SRC/../shared")
SHARE_ARGS=(-virtfs "local,path=$SRC,mount_tag=src,security_model=none,readonly=on")
[[ -d $SHARED ]] && SHARE_ARGS+=(-virtfs "local,path=$SHARED,mount_tag=shared,security_model=none,readonly=on")
cp /bin/busybox "$R/busybox"
ln -s usr/bin "$R/bin"; ln -s usr/sbin "$R/sbin"; ln -s usr/lib "$R/lib"; ln -s usr/lib64 "$R/lib64"
n=0
: > "$R/modules/order"
while read -r verb path _; do
  [[ $verb == insmod ]] || continue
  name=$(basename "$path"); name=${name%.xz}
  grep -qx "$name" "$R/modules/order.names" 2>/dev/null && continue
  echo "$name" >> "$R/modules/order.names"
  if [[ $path == *.xz ]]; then xz -dc "$path" > "$R/modules/$name"; else cp "$path" "$R/modules/$name"; fi
  echo "$name" >> "$R/modules/order"
  n=$((n + 1))
done < <(modprobe -a -d "$MODROOT" -S "$KVER" --show-depends configfs can can-raw can-dev vcan gpio-sim virtio_pci 9pnet_virtio 9p virtio-gpu evdev)

cat > "$R/init" <<INIT
#!/busybox sh
B=/busybox
\$B mount -t proc none /proc
\$B mount -t sysfs none /sys
\$B mount -t devtmpfs none /dev
\$B mount -t tmpfs none /tmp
for m in \$(\$B cat /modules/order); do \$B insmod /modules/\$m || echo "insmod \$m failed"; done
\$B mount -t 9p -o trans=virtio,version=9p2000.L,msize=512000,ro hostusr /usr
\$B mount -t 9p -o trans=virtio,version=9p2000.L,msize=512000 build /build
\$B mount -t 9p -o trans=virtio,version=9p2000.L,msize=512000,ro src /src
\$B mount -t 9p -o trans=virtio,version=9p2000.L,msize=512000,ro shared /shared 2>/dev/null || echo "guest: no ../shared"
\$B mount -t 9p -o trans=virtio,version=9p2000.L,msize=512000 out /out
/usr/bin/ip link set up lo
\$B mount -t configfs none /sys/kernel/config
/usr/bin/ip link add dev vcan0 type vcan && /usr/bin/ip link set up vcan0
G=/sys/kernel/config/gpio-sim/chip0
\$B mkdir \$G \$G/bank0 && echo 8 > \$G/bank0/num_lines && echo 1 > \$G/live
export SVS_GPIO_SIM_CHIP=\$(\$B cat \$G/bank0/chip_name)
dev=\$(\$B cat \$G/dev_name)
sim0=\$(\$B find /sys/devices/platform/\$dev -name sim_gpio0 | \$B head -1)
export SVS_GPIO_SIM_DIR=\$(\$B dirname "\$sim0")
export SVS_REQUIRE_KERNEL=1 PATH=/usr/bin:/usr/sbin HOME=/tmp
echo "guest: kernel \$(\$B uname -r), gpio-sim chip \$SVS_GPIO_SIM_CHIP at \$SVS_GPIO_SIM_DIR"
/build/$BIN_REL --gtest_color=no
echo "RESULT=\$?"
if [ -x /build/app/svs ] && [ -f /shared/data/dem/N22W160.hgt ]; then
  # Latency is measured on the virtual clock, so the emulated CPU (TCG, ~1 s a
  # frame at 160x120) does not change it: at 5 Hz it stays under 400 ms.
  /build/app/svs replay /src/sim/scenarios/kauai-princeville-can.toml --can vcan0 --size 160x120 --rate 5 \\
    --max-duration 6 --max-latency-ms 400 --out /tmp/replay-can
  echo "REPLAY=\$?"
else
  echo "REPLAY=skipped (no svs binary or no ../shared/data)"
fi
if [ -c /dev/dri/card0 ] && [ -x /build/app/svs ]; then
  # The still demo frame, full screen, flipped every frame. Once frame
  # $KMS_READY_FRAME is captured it has been on screen: the host is told to
  # grab the screen, then types q on the guest's PS/2 keyboard (qemu's
  # sendkey) and answers on ttyS1; svs, reading evdev, quits by that key. If it
  # does not within 60 s, SIGINT ends it (exit 130: the check fails).
  # qemu's virtio-gpu here is 2D only (no virgl), so GBM and EGL must both
  # take Mesa's kms_swrast (llvmpipe into dumb buffers).
  export GBM_ALWAYS_SOFTWARE=1 LIBGL_ALWAYS_SOFTWARE=1
  \$B mkdir -p /tmp/kms
  echo "guest: KMS run starts at \$(\$B cut -d' ' -f1 /proc/uptime) s"
  /build/app/svs run --kms --mode $KMS_MODE --config /src/tests/display/data/kms_screen.toml --frames 100000 \\
    --rate $KMS_RATE --capture-every $KMS_READY_FRAME --out-dir /tmp/kms > /out/kms-run.log 2>&1 &
  svs_pid=\$!
  while [ ! -f /tmp/kms/frame_$(printf %05d $KMS_READY_FRAME).png ] && \$B kill -0 \$svs_pid 2>/dev/null; do \$B sleep 0.2; done
  echo "KMS_SCREEN_READY"
  read -t 60 ack < /dev/ttyS1 || echo "guest: no answer from the host on ttyS1"
  i=0
  while \$B kill -0 \$svs_pid 2>/dev/null && [ \$i -lt 300 ]; do \$B sleep 0.2; i=\$((i + 1)); done
  \$B kill -INT \$svs_pid 2>/dev/null && echo "guest: svs did not quit by the q key"
  wait \$svs_pid
  kms_rc=\$?
  \$B grep -a "svs run: frames\|svs: KMS" /out/kms-run.log
  \$B cp /tmp/kms/timing.json /out/ 2>/dev/null
  echo "guest: KMS run ends at \$(\$B cut -d' ' -f1 /proc/uptime) s"
  echo "KMS=\$kms_rc"
else
  echo "KMS=skipped (no /dev/dri/card0 or no svs binary)"
fi
\$B poweroff -f
INIT
chmod +x "$R/init"
(cd "$R" && find . | cpio -o -H newc 2>/dev/null | gzip -1 > "$WORK/initrd.gz")

# The KMS run, judged on the host: svs quit by the q key (exit 0), every
# rendered frame flipped, and the grabbed screen equal to svs render's
# frame of the same config and size. Prints one line; non-zero on a failure.
check_kms() {
  local status=$1
  if [[ $status == skipped ]]; then
    echo "skipped"
    [[ "${CI:-}" == true ]] && { echo "kernel-tests: the KMS run must run on CI" >&2; return 1; }
    return 0
  fi
  if [[ $status != 0 ]]; then
    sed 's/^/  kms | /' "$OUT/kms-run.log" 2>/dev/null | tail -n 20 >&2
    echo "FAILED (svs run --kms exit ${status:-none}, expected 0: quit by the q key)"; return 1
  fi
  [[ -f $OUT/timing.json ]] || { echo "FAILED (no timing.json)"; return 1; }
  local stats
  stats=$(python3 - "$OUT/timing.json" <<'PY'
import json, sys
t = json.load(open(sys.argv[1]))
f = t.get("flips", {})
print(t["frames"], f.get("frames_flipped", 0), "%.2f" % f.get("interval_mean_ms", 0), "%.2f" % f.get("jitter_p99_ms", 0),
      "%.2f" % f.get("interval_max_ms", 0), "%.2f" % f.get("photon_p99_ms", 0), "%.0f" % t["rate_hz"],
      "%.2f" % f.get("flip_wait_mean_ms", 0), "%.2f" % f.get("flip_wait_p99_ms", 0), t["missed"], t["slots"])
PY
) || { echo "FAILED (timing.json unreadable)"; return 1; }
  local frames flipped mean jitter max photon hz wait wait99 missed slots
  read -r frames flipped mean jitter max photon hz wait wait99 missed slots <<<"$stats"
  local summary="$frames frames at $hz Hz ($missed of $slots slots missed), $flipped flipped, flip interval mean $mean ms, jitter p99 $jitter ms, max $max ms, photon p99 $photon ms, flip wait mean $wait ms, p99 $wait99 ms"
  [[ $frames -gt $KMS_READY_FRAME && $flipped == "$frames" ]] || { echo "FAILED ($summary)"; return 1; }
  [[ -s $SCREEN ]] || { echo "FAILED ($summary; no screendump)"; return 1; }
  "$BUILD/app/svs" render --config tests/display/data/kms_screen.toml --size "${KMS_W}x${KMS_H}" \
    -o "$WORK/render.png" >/dev/null || { echo "FAILED ($summary; svs render failed)"; return 1; }
  local match
  match=$("$BUILD/tests/display/svs_image_match" "$SCREEN" "$WORK/render.png") || { echo "FAILED ($summary; $match)"; return 1; }
  # SVS_KMS_SCREEN_PNG=FILE keeps the grabbed screen (docs/images/kms_screen.png is one).
  if [[ -n ${SVS_KMS_SCREEN_PNG:-} ]]; then oiiotool --nosoftwareattrib "$SCREEN" -o "$SVS_KMS_SCREEN_PNG" >&2 || return 1; fi
  echo "ok ($summary; screen vs svs render: ${match#svs_image_match: })"
}

LOG=$WORK/console.log
MON=$WORK/monitor.sock
TTY1=$WORK/ttyS1.sock
SCREEN=$WORK/screen.ppm
set +e
# -display none -vga none: the virtio-gpu is the only (and so the first) graphic console, the one screendump grabs.
timeout 600 qemu-system-x86_64 -m 1024 -smp 2 -display none -vga none -no-reboot -nic none \
  -serial stdio -serial "unix:$TTY1,server=on,wait=off" -monitor "unix:$MON,server=on,wait=off" \
  -device "virtio-gpu-pci,xres=$KMS_W,yres=$KMS_H" \
  -kernel "$KDIR/vmlinuz" -initrd "$WORK/initrd.gz" -append 'console=ttyS0 quiet panic=-1' \
  -virtfs local,path=/usr,mount_tag=hostusr,security_model=none,readonly=on \
  -virtfs "local,path=$OUT,mount_tag=out,security_model=none" \
  -virtfs "local,path=$BUILD,mount_tag=build,security_model=none" "${SHARE_ARGS[@]}" </dev/null >"$LOG" 2>&1 &
qpid=$!
# The screen is grabbed while svs shows its frame (it restores the console's at exit).
while kill -0 "$qpid" 2>/dev/null; do
  if grep -aq KMS_SCREEN_READY "$LOG"; then
    python3 "$SRC/scripts/qemu_screendump.py" "$MON" "$SCREEN" "$TTY1" q || echo "kernel-tests: screendump failed"
    break
  fi
  sleep 0.2
done
wait "$qpid"
qrc=$?
set -e
tr -d '\r' < "$LOG" | grep -av '^\s*$' | sed 's/^/  | /' | tail -n 60
rc=$(grep -ao 'RESULT=[0-9]*' "$LOG" | tail -1 | cut -d= -f2 || true)
elapsed=$(echo "$(date +%s.%N) - $start" | bc)
if [[ -z "$rc" ]]; then
  echo "kernel-tests: the guest reported no result (qemu exit $qrc) after ${elapsed}s"
  exit 1
fi
replay=$(grep -ao 'REPLAY=[a-z0-9]*' "$LOG" | tail -1 | cut -d= -f2 || true)
kms=$(grep -ao 'KMS=[a-z0-9]*' "$LOG" | tail -1 | cut -d= -f2 || true)
kms_ok=0
kms_result=$(check_kms "$kms") || kms_ok=$?
echo "kernel-tests: $n modules, test exit $rc, CAN replay ${replay:-not run}, KMS ${kms_result}, ${elapsed}s in all"
[[ "$rc" == 0 ]] || exit "$rc"
[[ $kms_ok == 0 ]] || exit 1
case "$replay" in
  0) exit 0 ;;
  skipped) [[ "${CI:-}" == true ]] && { echo "kernel-tests: the CAN replay must run on CI"; exit 1; }; exit 0 ;;
  *) echo "kernel-tests: the CAN replay failed (${replay:-no result})"; exit 1 ;;
esac
