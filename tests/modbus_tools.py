"""Shared helpers for the Python Modbus tests driven by ctest: starting softcpm-hil, raw MBAP
frames, and the skip rule for a machine without Debian's python3-pymodbus.

Exit codes of every script: 0 passed, 1 failed, 77 skipped (ctest's SKIP_RETURN_CODE).
"""
import os
import signal
import socket
import struct
import subprocess
import sys
import time

SKIP = 77


def import_pymodbus():
    """Returns the pymodbus client module, or exits 77 with a message when it is missing on a
    developer machine. CI (SOFTCPM_REQUIRE_PYMODBUS=1, set by .ci/run) fails instead."""
    try:
        import pymodbus.client  # noqa: F401
        from pymodbus.client import ModbusTcpClient
        return ModbusTcpClient
    except ImportError as error:
        message = (f"python3-pymodbus is not importable by {sys.executable} ({error}); "
                   "scripts/setup-deps.sh installs it")
        if os.environ.get("SOFTCPM_REQUIRE_PYMODBUS") == "1":
            print("FAIL: " + message)
            sys.exit(1)
        print("SKIP: " + message)
        sys.exit(SKIP)


class Hil:
    """softcpm-hil as a child process on a free loopback port."""

    def __init__(self, path, *arguments):
        self.process = subprocess.Popen([path, "--port", "0", *arguments],
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.process.stdout.readline()
        prefix = "softcpm-hil listening on 127.0.0.1:"
        if not line.startswith(prefix):
            self.process.kill()
            raise RuntimeError(f"softcpm-hil did not start: {line!r} "
                               f"{self.process.stderr.read()!r}")
        self.port = int(line[len(prefix):])

    def stop(self):
        """SIGTERM, then SIGKILL after 3 s; returns (exit code, stderr)."""
        self.process.send_signal(signal.SIGTERM)
        try:
            self.process.wait(3)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        return self.process.returncode, self.process.stderr.read()


def mbap(transaction_id, pdu, unit=1, protocol=0, declared_length=None):
    """One request ADU; declared_length overrides the MBAP length field (unit id + PDU)."""
    length = len(pdu) + 1 if declared_length is None else declared_length
    return struct.pack(">HHHB", transaction_id, protocol, length, unit) + pdu


def read_reply(sock, timeout_s=2.0):
    """(transaction id, unit id, PDU) of the next reply, or None when none comes in time."""
    sock.settimeout(timeout_s)
    try:
        header = _read_exactly(sock, 7)
    except socket.timeout:
        return None
    transaction_id, protocol, length, unit = struct.unpack(">HHHB", header)
    if protocol != 0:
        raise AssertionError(f"reply with protocol id {protocol}")
    return transaction_id, unit, _read_exactly(sock, length - 1)


def _read_exactly(sock, count):
    data = b""
    while len(data) < count:
        chunk = sock.recv(count - len(data))
        if not chunk:
            raise AssertionError("connection closed by the server")
        data += chunk
    return data


class Checks:
    """Collects failures so that one run reports every broken rule."""

    def __init__(self):
        self.failures = []
        self.count = 0

    def expect(self, condition, what):
        self.count += 1
        print(("ok   " if condition else "FAIL ") + what)
        if not condition:
            self.failures.append(what)

    def exit(self):
        print(f"{self.count - len(self.failures)}/{self.count} checks passed")
        sys.exit(1 if self.failures else 0)


def now():
    return time.monotonic()
