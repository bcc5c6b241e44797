#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Which libm functions make a target's runs differ from the host's (docs/embedded.md): the libm
# probe on the host (x86-64 glibc) and on the target (m7: newlib in the emulated Cortex-M7;
# aarch64: arm64 glibc under qemu-aarch64), compared result by result. Prints, per function, how
# many of the probe's arguments give another result and the largest difference in units in the
# last place; fails unless the functions that differ are exactly EXPECTED (a comma-separated
# list, the one docs/embedded.md names).
# usage: test_libm.sh m7|aarch64 HOST_PROBE TARGET_PROBE OUT_DIR EXPECTED
set -euo pipefail
target=$1 host=$2 probe=$3 out=$4 expected=$5
rm -rf "$out"
mkdir -p "$out"
"$host" >"$out/host.txt"
if [ "$target" = m7 ]; then
  timeout 120 qemu-system-arm -M mps2-an500 -display none -monitor none \
    -semihosting-config enable=on,target=native -kernel "$probe" -serial null \
    -chardev "file,id=console,path=$out/target.txt" -serial chardev:console
else
  timeout 120 qemu-aarch64 "$probe" >"$out/target.txt"
fi
python3 - "$out/host.txt" "$out/target.txt" "$expected" "$target" <<'PY'
import struct, sys
def load(path):
    rows = {}
    for line in open(path):
        f = line.split()
        if len(f) == 3:
            rows[(f[0], int(f[1]))] = int(f[2], 16)
    return rows
host, m7 = load(sys.argv[1]), load(sys.argv[2])
if set(host) != set(m7):
    sys.exit("FAIL: the probe's runs have different lines (did the target finish?)")
def ordered(bits):  # IEEE-754 bits as integers in the order of the values: ULP distance
    return bits if bits < 1 << 63 else (1 << 63) - bits
stats = {}
for key, h in host.items():
    n, worst = stats.get(key[0], (0, 0))
    d = abs(ordered(h) - ordered(m7[key]))
    stats[key[0]] = (n + (d != 0), max(worst, d))
differ = sorted(k for k, (n, _) in stats.items() if n)
for name, (n, worst) in sorted(stats.items()):
    total = sum(1 for k in host if k[0] == name)
    print(f"libm: {name:6} {n:5} of {total} results differ" + (f", by at most {worst} ulp" if n else ""))
want = sorted(x for x in sys.argv[3].split(",") if x)
print(f"libm: {sys.argv[4]} differs from the host in: " + (", ".join(differ) or "nothing"))
if differ != want:
    print(f"FAIL: expected differences in {', '.join(want) or 'nothing'}")
    sys.exit(1)
PY
