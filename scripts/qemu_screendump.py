#!/usr/bin/env python3
"""Grabs the qemu guest's screen, types keys on its keyboard, then tells the
guest it may go on.

  qemu_screendump.py MONITOR_SOCKET OUT.ppm TTY_SOCKET [KEY...]

MONITOR_SOCKET is qemu's human monitor (-monitor unix:...,server=on), OUT.ppm
where screendump writes the first graphic console, TTY_SOCKET the guest's
second serial port (-serial unix:...,server=on): a line there lets the
guest's init continue (scripts/kernel-tests.sh). Each KEY is sent with the
monitor's sendkey (qemu key names: q, esc, ...). Exit 1 when no image came.
"""
import os
import socket
import sys
import time


def read_until_prompt(sock, timeout_s=30.0):
    sock.settimeout(timeout_s)
    data = b""
    while not data.endswith(b"(qemu) "):
        chunk = sock.recv(4096)
        if not chunk:
            raise RuntimeError("monitor closed the connection")
        data += chunk
    return data.decode(errors="replace")


def main():
    monitor_path, out_path, tty_path = sys.argv[1:4]
    keys = sys.argv[4:]
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as mon:
        mon.connect(monitor_path)
        read_until_prompt(mon)
        mon.sendall(f"screendump {out_path}\n".encode())
        reply = read_until_prompt(mon)
        # The PPM is written when the command returns; wait briefly all the same.
        deadline = time.monotonic() + 10.0
        while not (os.path.exists(out_path) and os.path.getsize(out_path) > 0) and time.monotonic() < deadline:
            time.sleep(0.1)
        # Keys only after the grab: a quit key must not end the frame before it is on file.
        for key in keys:
            mon.sendall(f"sendkey {key}\n".encode())
            read_until_prompt(mon)
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as tty:
        tty.connect(tty_path)
        tty.sendall(b"go\n")
        time.sleep(0.5)  # let the line reach the guest before the socket closes
    if not os.path.exists(out_path):
        lines = [l for l in reply.splitlines() if l.strip() and not l.startswith("(qemu)")]
        print("qemu_screendump: no image; monitor said: " + " | ".join(lines), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
