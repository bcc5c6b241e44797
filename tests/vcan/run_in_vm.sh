#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# run_in_vm.sh: runs a POSIX-sh test script where SocketCAN virtual buses (vcan0, vcan1) exist.
# The host kernel of the CI machines has no CAN (socket(PF_CAN) fails with EAFNOSUPPORT), so
# by default the script boots the Debian kernel (/boot/vmlinuz-<ver> + its can, can-raw, can-dev,
# vcan modules) under qemu-system-x86_64 (KVM if /dev/kvm is usable, TCG otherwise) with an
# initramfs holding busybox, can-utils, the given binaries with their shared libraries (at their
# host paths) and read-only copies of SRC/{scenarios,data,tests} (at their host paths), runs the
# script there and exits with the script's status. With --host-native, a host kernel that has
# vcan runs the script natively instead. See tests/vcan/README.md.
#
# Usage: run_in_vm.sh --src SRC_DIR --guest-script GUEST.sh [--bin BINARY]... [--file PATH]...
#          [--env NAME=VALUE]... [--out DIR] [--timeout S] [--mem MB] [--smp N] [--host-native]
#          [-- GUEST_ARGS...]
# Exit status: the guest script's status; 1 (with a message naming the cause) if the VM never
# reported one (timeout, kernel panic, missing module, vcan not creatable); 2 for bad usage.
# Debugging (environment): EDL_VCAN_KEEP=1 keeps the work dir (initramfs, console log);
# EDL_VCAN_SHELL=1 gives an interactive busybox shell on the console after the script;
# EDL_VCAN_VERBOSE=1 prints the whole console (kernel messages too); EDL_VCAN_FORCE_VM=1 ignores
# --host-native; EDL_VCAN_KERNEL=<ver> picks the kernel; EDL_VCAN_QEMU_EXTRA adds QEMU options;
# EDL_VCAN_BZIMAGE=1 boots the vmlinuz instead of the extracted vmlinux, cached in
# EDL_VCAN_CACHE (default ~/.cache/edl-vcan); EDL_VCAN_ACCEL=kvm|tcg forces the accelerator.
set -euo pipefail

prog=run_in_vm
die() {
  echo "$prog: error: $*" >&2
  exit 1
}
usage() {
  sed -n '/^# Usage:/,/^# Exit status/p' "$0" | sed '$d; s/^# \{0,1\}//' >&2
  exit 2
}

src="" guest="" timeout_s=180 mem_mb=512 smp=2 host_native=0 out_dir=""
bins=() files=() envs=()
while [ $# -gt 0 ]; do
  case "$1" in
  --src) src=${2:?--src needs a directory}; shift 2 ;;
  --bin) bins+=("${2:?--bin needs a file}"); shift 2 ;;
  --file) files+=("${2:?--file needs a path}"); shift 2 ;;
  --guest-script) guest=${2:?--guest-script needs a file}; shift 2 ;;
  --env) envs+=("${2:?--env needs NAME=VALUE}"); shift 2 ;;
  --out) out_dir=${2:?--out needs a directory}; shift 2 ;;
  --timeout) timeout_s=${2:?--timeout needs seconds}; shift 2 ;;
  --mem) mem_mb=${2:?--mem needs MB}; shift 2 ;;
  --smp) smp=${2:?--smp needs a count}; shift 2 ;;
  --host-native) host_native=1; shift ;;
  --) shift; break ;;
  -h | --help) usage ;;
  *) echo "$prog: unknown argument '$1'" >&2; usage ;;
  esac
done
guest_args=("$@")
[ -n "$src" ] && [ -n "$guest" ] || usage
[ -d "$src" ] || die "--src '$src' is not a directory"
[ -f "$guest" ] || die "--guest-script '$guest' not found"
for n in "$timeout_s" "$mem_mb" "$smp"; do
  [[ $n =~ ^[1-9][0-9]*$ ]] || die "'$n' is not a positive integer (--timeout/--mem/--smp)"
done
for e in ${envs[@]+"${envs[@]}"}; do
  [[ $e =~ ^[A-Za-z_][A-Za-z0-9_]*= ]] || die "--env '$e' is not NAME=VALUE"
done
src=$(realpath "$src")
guest=$(realpath "$guest")
for i in "${!bins[@]}"; do
  [ -f "${bins[$i]}" ] && [ -x "${bins[$i]}" ] || die "--bin '${bins[$i]}' is not an executable file"
  bins[$i]=$(realpath "${bins[$i]}")
done
for i in "${!files[@]}"; do
  [ -e "${files[$i]}" ] || die "--file '${files[$i]}' does not exist"
  files[$i]=$(realpath "${files[$i]}")
done
if [ -n "$out_dir" ]; then
  mkdir -p "$out_dir"
  out_dir=$(realpath "$out_dir")
fi

now() { echo "${EPOCHREALTIME/,/.}"; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }
t_start=$(now)

# The environment the guest script sees (both modes; then per mode EDL_VCAN_MODE, EDL_VCAN_OUT,
# EDL_VCAN_IFS, PATH in the VM; then the --env settings, which win).
guest_env=(
  "HOME=/tmp" "TMPDIR=/tmp" "LC_ALL=C" "EDL_DATA_DIR=$src/data" "EDL_SOURCE_DIR=$src"
  "ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}" "UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}"
)

# ---------------------------------------------------------------- host-native mode
# vcan usable on the host: vcan0 exists and is up (prepared by an administrator), or we may create
# it (vcan module present and CAP_NET_ADMIN). Interfaces we create are removed afterwards.
native_created=()
native_cleanup() {
  for i in ${native_created[@]+"${native_created[@]}"}; do ip link del dev "$i" 2>/dev/null || true; done
}
host_vcan_ready() {
  command -v ip > /dev/null || return 1
  if ip link show dev vcan0 2> /dev/null | grep -q 'link/can' &&
    ip link show dev vcan0 | grep -q '[<,]UP[,>]'; then
    return 0
  fi
  modprobe vcan 2> /dev/null || true
  ip link add dev edlvcanprobe type vcan 2> /dev/null || return 1
  ip link del dev edlvcanprobe
  trap native_cleanup EXIT
  for i in vcan0 vcan1; do
    if ! ip link show dev "$i" > /dev/null 2>&1; then
      ip link add dev "$i" type vcan && native_created+=("$i")
    fi
    ip link set dev "$i" up
  done
}
if [ "$host_native" = 1 ] && [ "${EDL_VCAN_FORCE_VM:-0}" != 1 ] && host_vcan_ready; then
  echo "$prog: mode=native (host kernel $(uname -r) has vcan)"
  scratch=$(mktemp -d "${TMPDIR:-/tmp}/edl-vcan-native.XXXXXX")
  vcan_out=${out_dir:-$scratch/out}
  mkdir -p "$vcan_out"
  set +e
  ifs=""
  for i in vcan0 vcan1; do
    if ip link show dev "$i" 2> /dev/null | grep -q '[<,]UP[,>]'; then ifs="$ifs${ifs:+ }$i"; fi
  done
  (cd "$src" && exec env "${guest_env[@]}" HOME="$scratch" TMPDIR="$scratch" EDL_VCAN_IFS="$ifs" \
    EDL_VCAN_MODE=native EDL_VCAN_OUT="$vcan_out" ${envs[@]+"${envs[@]}"} sh "$guest" ${guest_args[@]+"${guest_args[@]}"} < /dev/null)
  status=$?
  set -e
  rm -rf "$scratch"
  echo "$prog: mode=native status=$status total=$(elapsed "$t_start" "$(now)") s"
  exit "$status"
fi

# ---------------------------------------------------------------- kernel selection
modules_wanted=(can can-raw can-dev vcan)           # required
modules_optional=(can-bcm can-gw can-isotp vxcan)   # loaded when the kernel has them
kver_has_vcan() { [ -r "/boot/vmlinuz-$1" ] && grep -qE '(^|/)vcan\.ko(\.xz|\.zst|\.gz)?:' "/lib/modules/$1/modules.dep" 2> /dev/null; }
if [ -n "${EDL_VCAN_KERNEL:-}" ]; then
  kver=$EDL_VCAN_KERNEL
  kver_has_vcan "$kver" || die "EDL_VCAN_KERNEL=$kver: need readable /boot/vmlinuz-$kver and vcan.ko in /lib/modules/$kver"
else
  kver=""
  for k in $(for f in /boot/vmlinuz-*; do [ -e "$f" ] && echo "${f#/boot/vmlinuz-}"; done | sort -rV); do
    if kver_has_vcan "$k"; then kver=$k; break; fi
  done
  [ -n "$kver" ] || die "no /boot/vmlinuz-<ver> with vcan.ko under /lib/modules/<ver> (install linux-image-amd64: scripts/bootstrap)"
fi
for t in qemu-system-x86_64 busybox cpio gzip ldd; do
  command -v "$t" > /dev/null || die "'$t' not found (scripts/bootstrap installs it)"
done
busybox_bin=$(command -v busybox)
ldd "$busybox_bin" > /dev/null 2>&1 && die "$busybox_bin is dynamically linked; install busybox-static"

# ---------------------------------------------------------------- initramfs
work=$(mktemp -d "${TMPDIR:-/tmp}/edl-vcan.XXXXXX")
qemu_pid=""
cleanup() {
  if [ -n "$qemu_pid" ]; then kill "$qemu_pid" 2> /dev/null || true; fi
  if [ "${EDL_VCAN_KEEP:-0}" = 1 ]; then
    echo "$prog: kept $work (initrd.gz, root/, console.log)" >&2
  else
    rm -rf "$work"
  fi
}
trap cleanup EXIT
trap 'exit 143' TERM INT
root=$work/root
mkdir -p "$root"/{bin,sbin,usr/bin,usr/sbin,proc,sys,dev,tmp,run,etc,vcan/modules}

cp "$busybox_bin" "$root/bin/busybox"
# Guest scripts run under dash (Debian's /bin/sh) as natively: busybox ash would run its own
# applets (ip, timeout, ...) even where PATH has the real tools. Fallback: busybox sh.
# The other applet links are made by /init (busybox --install -s keeps existing files).
elfs=()
dash_bin=$(command -v dash 2> /dev/null || true)
if [ -n "$dash_bin" ]; then
  elfs+=("$dash_bin")
  [ "$dash_bin" = /bin/dash ] || ln -s "$dash_bin" "$root/bin/dash"
  ln -s dash "$root/bin/sh"
else
  echo "$prog: warning: no dash on the host; guest scripts run under busybox sh" >&2
  ln -s busybox "$root/bin/sh"
fi
# iproute2 (busybox ip can create vcan but has no -details/-statistics) and can-utils
for t in ip candump cansend canplayer cangen canbusload cansequence canfdtest cangw log2asc; do
  for d in /usr/sbin /usr/bin /sbin /bin; do
    if [ -x "$d/$t" ]; then elfs+=("$d/$t"); break; fi
  done
done
elfs+=(${bins[@]+"${bins[@]}"})
# Their shared libraries and the dynamic loader, per ldd (one call for all files).
ldd_out=$(LC_ALL=C ldd "${elfs[@]}" 2>&1) || true
missing=$(awk '/=> not found/ { print $1 }' <<< "$ldd_out" | sort -u | tr '\n' ' ')
[ -z "$missing" ] || die "shared libraries not found on the host (ldd): $missing"
mapfile -t libs < <(awk '$2 == "=>" && $3 ~ /^\// { print $3 } $1 ~ /^\// && $1 !~ /:$/ { print $1 }' <<< "$ldd_out" | sort -u)
# Everything at its host path (dereferenced); the source tree's fixtures; extra files.
cp -L --parents "${elfs[@]}" ${libs[@]+"${libs[@]}"} "$guest" "$root"
# (cp -a --parents fails on coreutils 9.1 when the parent folders are new: one cp per item)
mkdir -p "$root$src"
for d in scenarios data tests; do
  if [ -d "$src/$d" ]; then cp -a "$src/$d" "$root$src/"; fi
done
for f in ${files[@]+"${files[@]}"}; do
  mkdir -p "$root$(dirname "$f")"
  cp -aL "$f" "$root$f"
done

# Kernel modules in dependency order (modules.dep lists each module's dependencies).
moddir=/lib/modules/$kver
mapfile -t mods < <(awk -F': *' -v want="${modules_wanted[*]}" -v opt="${modules_optional[*]}" '
  { n = $1; sub(/.*\//, "", n); sub(/\.ko(\.xz|\.zst|\.gz)?$/, "", n); path[n] = $1; deps[$1] = $2 }
  function visit(p, a, i, k) {
    if (p in seen) return
    seen[p] = 1
    k = split(deps[p], a, " ")
    for (i = 1; i <= k; i++) visit(a[i])
    print p
  }
  END {
    k = split(want, w, " ")
    for (i = 1; i <= k; i++) if (w[i] in path) visit(path[w[i]]); else print "MISSING " w[i]
    k = split(opt, o, " ")
    for (i = 1; i <= k; i++) if (o[i] in path) visit(path[o[i]])
  }' "$moddir/modules.dep")
: > "$root/vcan/modules.order"
for rel in "${mods[@]}"; do
  [[ $rel != MISSING* ]] || die "kernel $kver has no module ${rel#MISSING }.ko in $moddir/modules.dep"
  base=$(basename "$rel")
  base=${base%.ko*}.ko
  case "$rel" in
  *.ko.xz) xz -dc "$moddir/$rel" > "$root/vcan/modules/$base" ;;
  *.ko.zst) zstd -qdc "$moddir/$rel" > "$root/vcan/modules/$base" ;;
  *.ko.gz) gzip -dc "$moddir/$rel" > "$root/vcan/modules/$base" ;;
  *) cp "$moddir/$rel" "$root/vcan/modules/$base" ;;
  esac
  echo "$base" >> "$root/vcan/modules.order"
done

# Guest configuration: environment, working directory, arguments (shell-quoted), debug switches.
{
  printf 'export PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin\n'
  printf 'export EDL_VCAN_MODE=vm EDL_VCAN_OUT=/tmp/edl-vcan-out EDL_VCAN_IFS="vcan0 vcan1"\n'
  for e in "${guest_env[@]}" ${envs[@]+"${envs[@]}"}; do printf 'export %q\n' "$e"; done
  printf 'vcan_src=%q\n' "$src"
  printf 'vcan_guest=%q\n' "$guest"
  printf 'vcan_ro_dirs=%q\n' "$(for d in scenarios data tests; do [ -d "$src/$d" ] && printf '%s ' "$src/$d"; done)"
  printf 'vcan_shell=%q\n' "${EDL_VCAN_SHELL:-0}"
  printf 'vcan_collect_out=%q\n' "$([ -n "$out_dir" ] && echo 1 || echo 0)"
  printf 'set --'
  for a in ${guest_args[@]+"${guest_args[@]}"}; do printf ' %q' "$a"; done
  printf '\n'
} > "$root/vcan/config"

cat > "$root/init" << 'EOF'
#!/bin/busybox sh
# /init of the EDL-HIL vcan initramfs (generated by tests/vcan/run_in_vm.sh).
/bin/busybox --install -s # applet links; does not replace the real binaries copied in
export PATH=/usr/sbin:/usr/bin:/sbin:/bin
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev 2>/dev/null
mkdir -p /dev/pts /dev/shm
mount -t devpts devpts /dev/pts
mount -t tmpfs -o mode=1777 shm /dev/shm
chmod 1777 /tmp # rootfs is already a tmpfs; no mount over /tmp, which would hide host files there
echo 1 > /proc/sys/kernel/printk  # only emergencies interleave with the script's output
halt_vm() { sync; poweroff -f; sleep 60; }
setup_fail() { echo "EDL-VCAN-ERROR $*"; dmesg | tail -n 8 | sed 's/^/EDL-VCAN-KMSG|/'; halt_vm; }
. /vcan/config
while read -r m; do
  insmod "/vcan/modules/$m" || setup_fail "insmod $m failed"
done < /vcan/modules.order
ip link set dev lo up
for i in $EDL_VCAN_IFS; do
  ip link add dev "$i" type vcan || setup_fail "ip link add dev $i type vcan failed"
  ip link set dev "$i" up || setup_fail "ip link set $i up failed"
done
for d in $vcan_ro_dirs; do mount --bind "$d" "$d" && mount -o remount,bind,ro "$d" "$d"; done
mkdir -p "$EDL_VCAN_OUT"
cd "$vcan_src" || setup_fail "no $vcan_src"
echo "EDL-VCAN-READY $(cut -d' ' -f1 /proc/uptime)"
mkfifo /tmp/.edl-vcan-output
(while IFS= read -r l || [ -n "$l" ]; do printf 'EDL-VCAN| %s\n' "$l"; done < /tmp/.edl-vcan-output) &
reader=$!
/bin/sh "$vcan_guest" "$@" < /dev/null > /tmp/.edl-vcan-output 2>&1
status=$?
# Processes the script left running keep the output pipe open: name them, then end them.
n=0
while kill -0 "$reader" 2>/dev/null && [ "$n" -lt 20 ]; do sleep 0.1; n=$((n + 1)); done
if kill -0 "$reader" 2>/dev/null; then
  echo "EDL-VCAN| [run_in_vm] the script left processes running; killing them:"
  ps -o pid,args | grep -vE '^ *(PID|1) |\[| /init$|ps -o|grep -vE' | sed 's/^/EDL-VCAN| [run_in_vm]   /'
  kill -TERM -1 2>/dev/null; sleep 1; kill -KILL -1 2>/dev/null
fi
wait
if [ "$status" != 0 ]; then
  dmesg | grep -E '[Oo]ut of memory|oom-kill|segfault|general protection|BUG|WARNING|Call Trace|Kernel panic' |
    tail -n 40 | sed 's/^/EDL-VCAN-KMSG|/'
fi
if [ "$vcan_collect_out" = 1 ]; then
  echo "EDL-VCAN-OUT-BEGIN"
  tar -C "$EDL_VCAN_OUT" -czf - . | base64
  echo "EDL-VCAN-OUT-END"
fi
echo "EDL-VCAN-EXIT $status $(cut -d' ' -f1 /proc/uptime)"
if [ "$vcan_shell" = 1 ]; then
  echo "EDL-VCAN: debug shell (exit or Ctrl-D powers off)"
  setsid cttyhack sh -l
fi
halt_vm
EOF
chmod 755 "$root/init"

(cd "$root" && find . -mindepth 1 | LC_ALL=C sort | cpio -o -H newc --quiet -R 0:0) | gzip -1 > "$work/initrd.gz"
initrd_mb=$(awk -v b="$(stat -c %s "$work/initrd.gz")" 'BEGIN { printf "%.1f", b / 1048576 }')
root_mb=$(du -sm "$root" | cut -f1)

# ---------------------------------------------------------------- kernel image
# Under TCG the bzImage's own XZ decompressor costs ~3 s per boot, so the uncompressed ELF vmlinux
# is extracted once on the host (cached, keyed by kernel version and vmlinuz time) and booted
# through its PVH entry point. Falls back to the bzImage if no payload decompresses to an ELF.
extract_vmlinux() { # extract_vmlinux VMLINUZ OUT: first xz/zstd/gzip payload that is an ELF
  local magic off tool
  for magic in '\xfd7zXZ\x00:xz -dcq --single-stream' '\x28\xb5\x2f\xfd:zstd -dcq' '\x1f\x8b\x08:gzip -dcq'; do
    tool=${magic#*:}
    command -v "${tool%% *}" > /dev/null || continue
    for off in $(LC_ALL=C grep -obUaP "${magic%%:*}" "$1" 2> /dev/null | cut -d: -f1); do
      tail -c "+$((off + 1))" "$1" | $tool > "$2" 2> /dev/null
      [ "$(head -c 4 "$2" | od -An -c | tr -d ' ')" = '177ELF' ] && return 0
    done
  done
  return 1
}
kernel_img=/boot/vmlinuz-$kver
cache=${EDL_VCAN_CACHE:-${XDG_CACHE_HOME:-${HOME:-/tmp}/.cache}/edl-vcan}
vmlinux=$cache/vmlinux-$kver
if [ "${EDL_VCAN_BZIMAGE:-0}" != 1 ]; then
  if [ -s "$vmlinux" ] && [ "$vmlinux" -nt "$kernel_img" ]; then
    kernel_img=$vmlinux
  elif mkdir -p "$cache" 2> /dev/null && extract_vmlinux "$kernel_img" "$vmlinux.$$"; then
    mv -f "$vmlinux.$$" "$vmlinux" # atomic: parallel tests may extract at the same time
    kernel_img=$vmlinux
  elif extract_vmlinux "$kernel_img" "$work/vmlinux"; then
    kernel_img=$work/vmlinux
  fi
  rm -f "$vmlinux.$$"
fi
t_built=$(now)
echo "$prog: mode=vm kernel=$kver ($kernel_img) initramfs=${initrd_mb} MB (${root_mb} MB unpacked)," \
  "prepared in $(elapsed "$t_start" "$t_built") s"

# ---------------------------------------------------------------- boot
# KVM when /dev/kvm is usable (EDL_VCAN_ACCEL=tcg|kvm forces one). Some hosts, themselves
# virtual machines, offer a /dev/kvm whose nested KVM cannot emulate every instruction the
# guest kernel uses ("KVM internal error ... emulation failure"): the boot then stops that run
# and retries it under TCG, and a marker in the cache makes later runs on this host and kernel
# go to TCG at once.
kvm_marker=$cache/kvm-failed-host-$(uname -r)-guest-$kver
accel_name=tcg
if [ -w /dev/kvm ] && [ -r /dev/kvm ] && [ ! -e "$kvm_marker" ]; then accel_name=kvm; fi
case "${EDL_VCAN_ACCEL:-auto}" in
auto) ;;
kvm | tcg) accel_name=$EDL_VCAN_ACCEL ;;
*) die "EDL_VCAN_ACCEL must be auto, kvm or tcg (not '$EDL_VCAN_ACCEL')" ;;
esac
console=$work/console.log
fifo=$work/console.fifo
verbose=${EDL_VCAN_VERBOSE:-0}

# Boots the guest once under $accel_name; sets status, t_ready, guest_ready, guest_end, errors,
# qemu_rc, kvm_failed and t_end.
boot_guest() {
  local accel=(-accel tcg -cpu max)
  if [ "$accel_name" = kvm ]; then accel=(-accel kvm -cpu host); fi
  local qemu=(qemu-system-x86_64 "${accel[@]}" -m "$mem_mb" -smp "$smp" -nodefaults -no-reboot
    -kernel "$kernel_img" -initrd "$work/initrd.gz"
    -append "console=ttyS0 quiet loglevel=3 panic=-1 mitigations=off")
  # shellcheck disable=SC2206 # word splitting wanted: extra QEMU options for debugging
  qemu+=(${EDL_VCAN_QEMU_EXTRA:-})
  if [ "${EDL_VCAN_SHELL:-0}" = 1 ]; then
    echo "$prog: EDL_VCAN_SHELL=1: console on this terminal (Ctrl-A X quits QEMU)"
    "${qemu[@]}" -nographic -serial mon:stdio
    exit 0
  fi
  : > "$console"
  rm -f "$fifo"
  mkfifo "$fifo"
  timeout -k 5 "$timeout_s" "${qemu[@]}" -display none -monitor none -serial stdio < /dev/null > "$fifo" 2>&1 &
  qemu_pid=$!
  status="" t_ready="" guest_ready="" guest_end="" errors=() in_out=0 kvm_failed=0
  : > "$work/out.b64"
  while IFS= read -r line; do
    line=${line//$'\r'/}
    printf '%s\n' "$line" >> "$console"
    if [ "$in_out" = 1 ]; then
      if [ "$line" = EDL-VCAN-OUT-END ]; then in_out=0; else printf '%s\n' "$line" >> "$work/out.b64"; fi
      continue
    fi
    case "$line" in
    "EDL-VCAN| "*) printf '%s\n' "${line#EDL-VCAN| }" ;;
    "EDL-VCAN|"*) printf '%s\n' "${line#EDL-VCAN|}" ;;
    EDL-VCAN-READY*)
      t_ready=$(now)
      guest_ready=${line#EDL-VCAN-READY }
      echo "$prog: guest ready: boot $(elapsed "$t_built" "$t_ready") s host wall (${guest_ready} s guest uptime), accel=$accel_name smp=$smp"
      ;;
    EDL-VCAN-EXIT*)
      read -r _ status guest_end <<< "$line"
      ;;
    EDL-VCAN-OUT-BEGIN) in_out=1 ;;
    EDL-VCAN-ERROR*) errors+=("${line#EDL-VCAN-ERROR }"); echo "$prog: guest: ${line#EDL-VCAN-ERROR }" >&2 ;;
    EDL-VCAN-KMSG\|*) echo "$prog: kernel: ${line#EDL-VCAN-KMSG|}" >&2 ;;
    *"KVM internal error"* | *"emulation failure"*)
      if [ "$accel_name" = kvm ] && [ -z "$t_ready" ] && [ "$kvm_failed" = 0 ]; then
        kvm_failed=1
        kill "$qemu_pid" 2>/dev/null || true # the vCPU is stopped for good: do not wait
      fi
      ;;
    *) if [ "$verbose" = 1 ]; then printf '[console] %s\n' "$line"; fi ;;
    esac
  done < "$fifo"
  qemu_rc=0
  wait "$qemu_pid" || qemu_rc=$?
  qemu_pid=""
  t_end=$(now)
}

boot_guest
if [ "$kvm_failed" = 1 ] && [ "${EDL_VCAN_ACCEL:-auto}" = auto ]; then
  echo "$prog: KVM could not run the guest on this host (emulation failure); booting again under TCG" >&2
  mkdir -p "$cache" && : > "$kvm_marker" || true
  accel_name=tcg
  t_built=$(now)
  boot_guest
fi

if [ -n "$out_dir" ] && [ -s "$work/out.b64" ]; then
  base64 -d "$work/out.b64" | tar -xzf - -C "$out_dir" || die "could not unpack the guest's output files into $out_dir"
fi
if [ -z "$status" ]; then
  echo "$prog: error: the VM ended without an EDL-VCAN-EXIT line (qemu exit code $qemu_rc)" >&2
  if [ ${#errors[@]} -gt 0 ]; then
    echo "$prog: cause: guest setup failed: ${errors[*]}" >&2
  elif [ "$qemu_rc" = 124 ] || [ "$qemu_rc" = 137 ]; then
    echo "$prog: cause: timeout after $timeout_s s (QEMU killed)$([ -z "$t_ready" ] && echo ' before the guest finished booting')" >&2
  elif grep -q 'Kernel panic' "$console"; then
    echo "$prog: cause: kernel panic: $(grep -m1 'Kernel panic' "$console")" >&2
  elif [ ! -s "$console" ]; then
    echo "$prog: cause: no console output at all: the kernel did not boot (too little --mem for kernel + initramfs?)" >&2
  elif [ -z "$t_ready" ]; then
    echo "$prog: cause: the guest never reached the test script (see the console below)" >&2
  else
    echo "$prog: cause: the guest stopped while the script ran (see the console below)" >&2
  fi
  echo "$prog: last console lines:" >&2
  tail -n 25 "$console" | sed 's/^/  | /' >&2
  exit 1
fi
script_s="?"
if [ -n "$guest_ready" ] && [ -n "$guest_end" ]; then script_s=$(elapsed "$guest_ready" "$guest_end"); fi
echo "$prog: mode=vm status=$status script=${script_s} s (guest clock) total=$(elapsed "$t_start" "$t_end") s"
exit "$status"
