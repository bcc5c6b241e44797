#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""A faulty serial line for the PIL fault tests (tests/pil/test_pil_m7_faults.sh): relays bytes
between a plant that connects to LISTEN (a Unix socket this script creates) and the emulated
target's UART at UPSTREAM (QEMU's socket chardev), and damages them on the way, deterministically:
--corrupt-every N changes the N-th, 2N-th, ... byte of each direction into another character
(a hex digit stays a hex digit: the frame's syntax survives and the transfer's CRC-32 must catch
it; other characters break the line), --drop-every M loses every M-th byte (the line no longer
parses), and --mute-fsw-after B passes only the first B bytes from the target (an FSW that goes
silent: the plant must abort naming the frame). Counts go to stderr at the end.
usage: serial_relay.py LISTEN UPSTREAM [--corrupt-every N] [--drop-every M] [--mute-fsw-after B]
"""
import argparse
import os
import select
import socket
import sys
import time

HEX = b"0123456789ABCDEF"


class Damage:
    def __init__(self, corrupt_every, drop_every, pass_bytes):
        self.corrupt_every, self.drop_every, self.pass_bytes = corrupt_every, drop_every, pass_bytes
        self.n = self.corrupted = self.dropped = 0

    def apply(self, data):
        out = bytearray()
        for b in data:
            self.n += 1
            if self.pass_bytes is not None and self.n > self.pass_bytes:
                self.dropped += 1
                continue
            if self.drop_every and self.n % self.drop_every == 0:
                self.dropped += 1
                continue
            if self.corrupt_every and self.n % self.corrupt_every == 0:
                self.corrupted += 1
                b = HEX[(HEX.index(b) + 1) % 16] if b in HEX else (b ^ 0x40)
            out.append(b)
        return bytes(out)


def connect(path, timeout_s):
    deadline = time.monotonic() + timeout_s
    while True:
        s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        try:
            s.connect(path)
            return s
        except OSError:
            s.close()
            if time.monotonic() > deadline:
                sys.exit(f"serial_relay: no target socket at {path}")
            time.sleep(0.02)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("listen")
    ap.add_argument("upstream")
    ap.add_argument("--corrupt-every", type=int, default=0)
    ap.add_argument("--drop-every", type=int, default=0)
    ap.add_argument("--mute-fsw-after", type=int, default=None)
    ap.add_argument("--timeout", type=float, default=300.0)
    a = ap.parse_args()
    target = connect(a.upstream, 30.0)
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    if os.path.exists(a.listen):
        os.unlink(a.listen)
    server.bind(a.listen)
    server.listen(1)
    server.settimeout(30.0)
    plant, _ = server.accept()
    to_fsw = Damage(a.corrupt_every, a.drop_every, None)
    to_plant = Damage(a.corrupt_every, a.drop_every, a.mute_fsw_after)
    deadline = time.monotonic() + a.timeout
    peers = {plant: (target, to_fsw), target: (plant, to_plant)}
    while peers and time.monotonic() < deadline:
        ready, _, _ = select.select(list(peers), [], [], 1.0)
        for s in ready:
            data = s.recv(65536)
            other, damage = peers[s]
            if data:
                other.sendall(damage.apply(data))
            else:  # half-close: what is queued still reaches the other side (QEMU's Stop)
                other.shutdown(socket.SHUT_WR)
                del peers[s]
    print(f"serial_relay: to the FSW {to_fsw.n} bytes, {to_fsw.corrupted} changed, "
          f"{to_fsw.dropped} dropped; to the plant {to_plant.n} bytes, {to_plant.corrupted} "
          f"changed, {to_plant.dropped} dropped", file=sys.stderr)
    plant.close()
    target.close()
    os.unlink(a.listen)
    return 0


if __name__ == "__main__":
    sys.exit(main())
