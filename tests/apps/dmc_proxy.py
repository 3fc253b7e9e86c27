#!/usr/bin/env python3
"""A TCP relay between tactusd and tactus-galil-sim that corrupts one board reply on demand,
for the fault-matrix test of corrupted replies (tests/apps/daemon_galil_test.sh).

Usage: dmc_proxy.py LISTEN_PORT TARGET_PORT COUNT CONTROL_FILE

Relays COUNT ports: LISTEN_PORT+i -> TARGET_PORT+i on 127.0.0.1. When CONTROL_FILE exists, it
names a corruption and a board (e.g. "garbage 2"). The file is removed and the next reply
from that board's simulator is corrupted once:
  garbage    the reply replaced by bytes that are not DMC
  truncated  half the reply, then the connection closed
  extra      the reply followed by an extra ':' (a reply to nothing: the streams misalign)
  number     the first digit run replaced by 99999999999 (more digits than DMC allows)
  binary     a NUL byte inside the reply
Standard library only.
"""
import os
import re
import select
import socket
import sys
import threading


def corrupt(kind, data):
    if kind == "garbage":
        return b"\x01\x02 not DMC at all \x7f\r\n:", False
    if kind == "truncated":
        return data[: max(1, len(data) // 2)], True
    if kind == "extra":
        return data + b":", False
    if kind == "number":
        return re.sub(rb"\d+", b"99999999999", data, count=1), False
    if kind == "binary":
        return data[:1] + b"\x00" + data[1:], False
    return data, False


def pending(control, board):
    try:
        with open(control) as f:
            kind, which = f.read().split()
    except (OSError, ValueError):
        return None
    if int(which) != board:
        return None
    try:
        os.remove(control)
    except OSError:
        return None
    return kind


def relay(client, target_port, board, control):
    try:
        upstream = socket.create_connection(("127.0.0.1", target_port), timeout=2)
    except OSError:
        client.close()
        return
    upstream.settimeout(None)
    socks = [client, upstream]
    try:
        while True:
            ready, _, _ = select.select(socks, [], [], 1.0)
            for s in ready:
                data = s.recv(65536)
                if not data:
                    return
                if s is client:
                    upstream.sendall(data)
                    continue
                kind = pending(control, board)
                close = False
                if kind:
                    data, close = corrupt(kind, data)
                client.sendall(data)
                if close:
                    return
    except OSError:
        return
    finally:
        client.close()
        upstream.close()


def serve(listen_port, target_port, board, control):
    listener = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    listener.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    listener.bind(("127.0.0.1", listen_port))
    listener.listen(8)
    while True:
        client, _ = listener.accept()
        client.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        threading.Thread(target=relay, args=(client, target_port, board, control),
                         daemon=True).start()


def main():
    listen, target, count, control = (int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]),
                                      sys.argv[4])
    threads = [threading.Thread(target=serve, args=(listen + i, target + i, i + 1, control),
                                daemon=True) for i in range(count)]
    for t in threads:
        t.start()
    print(f"dmc_proxy: {listen}..{listen + count - 1} -> {target}..{target + count - 1}",
          flush=True)
    for t in threads:
        t.join()


if __name__ == "__main__":
    main()
