#!/bin/sh
# SPDX-License-Identifier: Apache-2.0
# guest_smoke.sh: proves SocketCAN works where tests/vcan/run_in_vm.sh runs its guest scripts
# (POSIX sh; busybox ash in the VM, dash natively). Checks: vcan0/vcan1 are up CAN FD vcan
# interfaces; AF_CAN raw sockets carry classic (11- and 29-bit IDs, 0 and 8 bytes) and CAN FD
# (12 and 64 bytes, BRS flag) frames byte for byte (cansend -> candump); the buses are separate;
# a `candump -L` log of a mixed cangen burst replays with canplayer onto vcan1 frame for frame;
# the interfaces' TX counters (ip -statistics) match the frames sent.
# Prints one "ok"/"FAIL" line per check; exits 1 if any check failed.
set -u
w=$(mktemp -d)
fails=0 checks=0
ok() { checks=$((checks + 1)); echo "ok   $*"; }
fail() { checks=$((checks + 1)); fails=$((fails + 1)); echo "FAIL $*"; }
check() { # check DESCRIPTION COMMAND...: ok if COMMAND succeeds
  d=$1
  shift
  if "$@"; then ok "$d"; else fail "$d"; fi
}
# wait_receivers IFACE N: until N CAN sockets are bound to IFACE (the kernel's receive lists), so
# that no frame is sent before its listener exists. 10 s at most.
wait_receivers() {
  tries=0
  while [ "$(cat /proc/net/can/rcvlist_* 2>/dev/null | grep -cE "^ +$1 +[0-9A-F]+ ")" -lt "$2" ]; do
    tries=$((tries + 1))
    if [ "$tries" -gt 200 ]; then
      echo "no CAN receiver on $1 after 10 s"
      return 1
    fi
    sleep 0.05
  done
}
# frames LOG: the frames of a candump -L log without time and interface; the CAN FD flags nibble
# without CANFD_FDF (0x4), which kernels >= 6.0 set on received FD frames.
is_vcan() { grep -qE '^ +link/can' "$1" && grep -qE '^ +vcan ' "$1"; } # is_vcan IP_DETAILS_OUTPUT
frames() {
  awk '$1 ~ /^\(/ { f = $3; i = index(f, "##")
    if (i > 0) { d = index("0123456789ABCDEF", substr(f, i + 2, 1)) - 1
      if (d >= 4 && d % 8 >= 4) d -= 4
      f = substr(f, 1, i + 1) substr("0123456789ABCDEF", d + 1, 1) substr(f, i + 3) }
    print f }' "$1"
}

echo "smoke: mode ${EDL_VCAN_MODE:-unknown}, kernel $(uname -r)"
for i in vcan0 vcan1; do
  ip -details link show dev "$i" > "$w/link" 2>&1
  check "$i: up" grep -qE '[<,]UP[,>]' "$w/link"
  check "$i: CAN FD MTU (72)" grep -q ' mtu 72 ' "$w/link"
  check "$i: a CAN link of kind vcan" is_vcan "$w/link"
done
# tx_packets IFACE: the interface's transmitted-frame counter
tx_packets() { ip -statistics link show dev "$1" | awk 'p { print $2; exit } $1 == "TX:" { p = 1 }'; }
tx0=$(tx_packets vcan0)
tx1=$(tx_packets vcan1)

# Raw sockets: classic and FD frames, byte for byte.
fd64=$(i=0; while [ $i -lt 64 ]; do printf '%02X' $(((i * 37 + 11) % 256)); i=$((i + 1)); done)
cat > "$w/sent" << FRAMES
123#DEADBEEF01020304
100#
1F334455#1122334455667788
456##1$fd64
0AB##0112233445566778899AABBCC
FRAMES
candump -L -n 5 -T 5000 vcan0 > "$w/rx.log" &
dump=$!
candump -L -n 1 -T 5000 vcan1 > "$w/rx1.log" &
dump1=$!
if wait_receivers vcan0 1 && wait_receivers vcan1 1; then
  while read -r f; do cansend vcan0 "$f" || fail "cansend vcan0 $f"; done < "$w/sent"
  cansend vcan1 7FF#0B # marker: ends the vcan1 listener, must be the only frame it sees
fi
wait "$dump"
wait "$dump1"
frames "$w/rx.log" > "$w/got"
check "raw sockets: 5 classic/FD frames received byte for byte" cmp -s "$w/sent" "$w/got"
cmp -s "$w/sent" "$w/got" || { echo "sent:"; cat "$w/sent"; echo "received:"; cat "$w/got"; }
check "vcan1 sees nothing sent on vcan0" test "$(frames "$w/rx1.log")" = "7FF#0B"

# Record a mixed burst (11/29-bit IDs, classic/FD, BRS/ESI, RTR) and replay it onto vcan1.
n=200
candump -L -n $n -T 5000 vcan0 > "$w/rec.log" &
dump=$!
wait_receivers vcan0 1 && cangen vcan0 -m -n $n -g 0 -p 100
wait "$dump"
check "candump -L recorded $n cangen frames" test "$(frames "$w/rec.log" | wc -l)" -eq $n
candump -L -n $n -T 5000 vcan1 > "$w/replay.log" &
dump=$!
wait_receivers vcan1 1 && canplayer -I "$w/rec.log" -t -g 0 vcan1=vcan0
wait "$dump"
frames "$w/rec.log" > "$w/a"
frames "$w/replay.log" > "$w/b"
check "canplayer replay onto vcan1 gives the same $n frames" cmp -s "$w/a" "$w/b"
grep -q '##' "$w/a" && grep -q '#R' "$w/a" && grep -qE '^[0-9A-F]{8}#' "$w/a"
check "the burst mixed CAN FD, RTR and 29-bit frames" test $? -eq 0
check "interface counters: vcan0 sent 5 + $n frames, vcan1 1 + $n" \
  test "$(($(tx_packets vcan0) - tx0))" -eq $((5 + n)) -a "$(($(tx_packets vcan1) - tx1))" -eq $((1 + n))

rm -rf "$w"
echo "smoke: $checks checks, $fails failed"
[ "$fails" -eq 0 ]
