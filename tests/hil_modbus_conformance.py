#!/usr/bin/python3
"""softcpm-hil answers as the Modbus specification says, checked with an independent client
(Debian's python3-pymodbus) and with raw MBAP frames for what a well-behaved client never
sends. Run by ctest: hil_modbus_conformance.py PATH_TO_SOFTCPM_HIL. See docs/modbus-hil.md.
"""
import shutil
import socket
import statistics
import struct
import subprocess
import sys

from modbus_tools import Checks, Hil, import_pymodbus, mbap, now, read_reply

ModbusTcpClient = import_pymodbus()
from pymodbus.pdu import ExceptionResponse  # noqa: E402


def exception_code(response):
    return response.exception_code if isinstance(response, ExceptionResponse) else None


def main(hil_path):
    checks = Checks()
    hil = Hil(hil_path)
    try:
        client = ModbusTcpClient("127.0.0.1", port=hil.port, timeout=2, retries=0)
        checks.expect(client.connect(), "pymodbus connects")
        with_client(client, checks)
        client.close()
        raw_frames(hil.port, checks)
    finally:
        code, stderr = hil.stop()
    checks.expect(code == 0, f"softcpm-hil exits 0 on SIGTERM (got {code})")
    checks.expect("dropped a frame" in stderr and "protocol id is not 0" in stderr,
                  "softcpm-hil logs the frame it dropped for its protocol id")
    checks.exit()


def with_client(client, checks):
    inputs = client.read_input_registers(0, 16, slave=1)
    checks.expect(not inputs.isError() and len(inputs.registers) == 16,
                  "FC04 reads the 16 input registers")
    checks.expect(inputs.registers[9] == 1, "input register 9 is map version 1")
    checks.expect(inputs.registers[6] & 0b1001 == 0b1001, "status: ready and simulator")
    holding = client.read_holding_registers(0, 4, slave=1)
    checks.expect(not holding.isError() and holding.registers[3] == 100,
                  "FC03 reads the holding registers; watchdog default 100 ms")
    checks.expect(not client.write_register(2, 7, slave=1).isError(), "FC06 writes register 2")
    checks.expect(client.read_input_registers(10, 1, slave=1).registers == [7],
                  "input register 10 echoes the write counter")
    checks.expect(not client.write_registers(2, [8, 100], slave=1).isError(),
                  "FC16 writes registers 2..3")
    checks.expect(client.read_input_registers(10, 1, slave=1).registers == [8],
                  "the echo follows FC16")
    rw = client.readwrite_registers(read_address=2, read_count=2, write_address=2,
                                    write_registers=[9], slave=1)
    checks.expect(not rw.isError() and rw.registers == [9, 100],
                  "FC23 writes before it reads")

    # Functions this map does not serve: 01, not 02.
    for name, response in [
        ("FC01 read coils", client.read_coils(0, 1, slave=1)),
        ("FC02 read discrete inputs", client.read_discrete_inputs(0, 1, slave=1)),
        ("FC05 write coil", client.write_coil(0, True, slave=1)),
        ("FC15 write coils", client.write_coils(0, [True, False], slave=1)),
        ("FC22 mask write register", client.mask_write_register(0, 0xFFFF, 0, slave=1)),
    ]:
        code = exception_code(response)
        checks.expect(code == 1, f"{name}: exception 01 (got {code})")

    # Bad quantities: 03; addresses outside the map: 02.
    for name, response, expected in [
        ("FC04 count 126", client.read_input_registers(0, 126, slave=1), 3),
        ("FC04 count 0", client.read_input_registers(0, 0, slave=1), 3),
        ("FC03 count 0", client.read_holding_registers(0, 0, slave=1), 3),
        ("FC04 registers 15..16", client.read_input_registers(15, 2, slave=1), 2),
        ("FC03 register 4", client.read_holding_registers(4, 1, slave=1), 2),
        ("FC06 register 4", client.write_register(4, 1, slave=1), 2),
        ("FC16 registers 3..4", client.write_registers(3, [1, 2], slave=1), 2),
        ("FC16 count 124 (over-long)", client.write_registers(0, [0] * 124, slave=1), 3),
    ]:
        code = exception_code(response)
        checks.expect(code == expected, f"{name}: exception 0{expected} (got {code})")
    after = client.read_input_registers(0, 16, slave=1)
    checks.expect(not after.isError(), "the connection survives every exception")


def raw_frames(port, checks):
    sock = socket.create_connection(("127.0.0.1", port), timeout=2)
    sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    read16 = struct.pack(">BHH", 0x04, 0, 16)

    # Unknown function codes are answered at once, and the stream stays in step: a request
    # sent right behind one gets its own reply.
    delays = []
    for i in range(10):
        start = now()
        sock.sendall(mbap(100 + i, bytes([0x41, 0, 0, 0, 1])) + mbap(200 + i, read16))
        first = read_reply(sock)
        delays.append(now() - start)
        second = read_reply(sock)
        checks.expect(first == (100 + i, 1, bytes([0xC1, 0x01])),
                      f"unknown FC 0x41 #{i}: exception 01 with its transaction id")
        checks.expect(second is not None and second[0] == 200 + i and second[2][:2] == b"\x04\x20",
                      f"the FC04 behind it #{i} gets its own reply")
    median = statistics.median(delays)
    print(f"unknown-code reply delay: median {median * 1e3:.2f} ms, max {max(delays) * 1e3:.2f} ms")
    # The old server stalled 500 ms on each; a median of 100 ms leaves a wide margin for load.
    checks.expect(median < 0.1, f"unknown codes answered at once (median {median * 1e3:.1f} ms)")

    # Codes >= 0x80 are exception codes: the reply keeps the high bit, never wraps to 0x01.
    sock.sendall(mbap(300, bytes([0x81, 0, 0, 0, 1])))
    checks.expect(read_reply(sock) == (300, 1, bytes([0x81, 0x01])),
                  "FC 0x81: reply code 0x81 with exception 01")
    sock.sendall(mbap(301, bytes([0xFF])))
    checks.expect(read_reply(sock) == (301, 1, bytes([0xFF, 0x01])),
                  "FC 0xFF: reply code 0xFF with exception 01")

    # Not Modbus (protocol id 1): no reply; the next request is answered.
    sock.sendall(mbap(400, read16, protocol=1) + mbap(401, read16))
    reply = read_reply(sock)
    checks.expect(reply is not None and reply[0] == 401,
                  "protocol id 1 is not answered; the request behind it is")

    # FC16 longer than any ADU (MBAP length 301): exception 03, and the stream stays in step.
    values = struct.pack(">" + "H" * 147, *range(147))
    overlong = struct.pack(">BHHB", 0x10, 0, 147, 0) + values  # byte count cannot say 294
    sock.sendall(mbap(500, overlong) + mbap(501, read16))
    checks.expect(read_reply(sock) == (500, 1, bytes([0x90, 0x03])),
                  "FC16 of 300 bytes: exception 03")
    reply = read_reply(sock)
    checks.expect(reply is not None and reply[0] == 501, "the request behind it is answered")

    # FC16 whose byte count disagrees with its quantity: 03.
    sock.sendall(mbap(600, struct.pack(">BHHBHH", 0x10, 0, 2, 2, 1, 2)))
    checks.expect(read_reply(sock) == (600, 1, bytes([0x90, 0x03])),
                  "FC16 byte count 2 for 2 registers: exception 03")
    # FC04 with a short PDU: 03.
    sock.sendall(mbap(601, bytes([0x04, 0, 0])))
    checks.expect(read_reply(sock) == (601, 1, bytes([0x84, 0x03])),
                  "FC04 with 2 data bytes: exception 03")
    # Any unit id is served, and echoed.
    sock.sendall(mbap(602, read16, unit=0xFF))
    reply = read_reply(sock)
    checks.expect(reply is not None and reply[:2] == (602, 0xFF), "unit id 255 echoed")
    sock.close()

    # A normal listen backlog (it was 1): ss shows a listening socket's backlog as Send-Q.
    if shutil.which("ss"):
        listing = subprocess.run(["ss", "-Hltn", f"sport = :{port}"], capture_output=True,
                                 text=True).stdout.split()
        backlog = int(listing[2]) if len(listing) > 2 else 0
        checks.expect(backlog >= 16, f"listen backlog {backlog} (>= 16)")
    else:
        print("note: ss (iproute2) not found; the listen backlog is not checked")

if __name__ == "__main__":
    main(sys.argv[1])
