# SPDX-License-Identifier: Apache-2.0
"""A small client of edl-gds for the tests and the benchmark (docs/gds.md), standard library
only: starting the bridge and reading its URL, HTTP GETs answered in JSON, and a minimal
RFC 6455 WebSocket client (handshake, masked client frames, unmasked text frames from the
server; no extensions, no fragmentation beyond what the bridge sends)."""
import base64
import csv
import http.client
import json
import os
import re
import socket
import struct
import subprocess
import threading
import time


def start_bridge(binary, *args, env=None):
    """Starts edl-gds on a free port; returns (process, base URL)."""
    p = subprocess.Popen([binary, "--listen", "127.0.0.1:0", *args], stdout=subprocess.PIPE,
                         text=True, env=env)
    deadline = time.time() + 20
    while time.time() < deadline:
        line = p.stdout.readline()
        if not line:
            break
        m = re.search(r"(http://[0-9.]+:[0-9]+)/", line)
        if m:
            return p, m.group(1)
    p.kill()
    raise RuntimeError("edl-gds printed no URL (its stderr is above)")


def stop_bridge(p):
    p.terminate()
    try:
        rc = p.wait(timeout=10)
    except subprocess.TimeoutExpired:
        p.kill()
        raise RuntimeError("edl-gds did not stop on SIGTERM")
    return rc


def get(base, path, method="GET"):
    """(status, decoded JSON or None, raw body)."""
    host, port = base.split("//")[1].split(":")
    c = http.client.HTTPConnection(host, int(port), timeout=20)
    c.request(method, path)
    r = c.getresponse()
    body = r.read()
    c.close()
    try:
        return r.status, json.loads(body), body
    except ValueError:
        return r.status, None, body


class WebSocket:
    def __init__(self, base, path="/stream"):
        host, port = base.split("//")[1].split(":")
        self.sock = socket.create_connection((host, int(port)), timeout=20)
        key = base64.b64encode(os.urandom(16)).decode()
        self.sock.sendall((f"GET {path} HTTP/1.1\r\nHost: {host}:{port}\r\nUpgrade: websocket\r\n"
                           f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                           "Sec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: gds\r\n\r\n").encode())
        head = b""
        while b"\r\n\r\n" not in head:
            chunk = self.sock.recv(4096)
            if not chunk:
                raise RuntimeError("WebSocket handshake: connection closed")
            head += chunk
        head, self.buf = head.split(b"\r\n\r\n", 1)
        if b" 101 " not in head.split(b"\r\n")[0]:
            raise RuntimeError(f"WebSocket handshake refused: {head[:200]!r}")

    def _read(self, n):
        while len(self.buf) < n:
            chunk = self.sock.recv(65536)
            if not chunk:
                raise EOFError
            self.buf += chunk
        out, self.buf = self.buf[:n], self.buf[n:]
        return out

    def recv(self):
        """The next text message (str), or None when the server closed."""
        try:
            b0, b1 = self._read(2)
            n = b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._read(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._read(8))[0]
            data = self._read(n)
        except (EOFError, OSError):
            return None
        op = b0 & 0x0F
        if op == 8:
            return None
        if op in (9, 10):
            return self.recv()
        return data.decode()

    def send(self, text, opcode=1):
        data = text.encode() if isinstance(text, str) else text
        mask = os.urandom(4)
        n = len(data)
        head = bytes([0x80 | opcode])
        head += bytes([0x80 | n]) if n < 126 else bytes([0x80 | 126]) + struct.pack(">H", n)
        self.sock.sendall(head + mask + bytes(b ^ mask[i % 4] for i, b in enumerate(data)))

    def close(self):
        self.sock.close()


class Collector(threading.Thread):
    """Receives every frame of one WebSocket into a list, with its arrival wall time (ns)."""

    def __init__(self, base):
        super().__init__(daemon=True)
        self.ws = WebSocket(base)
        self.frames = []

    def run(self):
        while True:
            m = self.ws.recv()
            if m is None:
                return
            self.frames.append((time.time_ns(), json.loads(m)))


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(x) for x in r] for r in rows[1:]]


def close(a, b, rel=1e-9, abs_=1e-12):
    """The CSVs hold %.10g (plant/run/run_output.c): 10 significant digits, hence rel 1e-9
    (half an ulp of the tenth digit is 5e-10 of the value) and a floor for values near 0."""
    return abs(a - b) <= max(rel * max(abs(a), abs(b)), abs_)
