#!/usr/bin/env python3
"""Crafted LCM udpm packets for the hostile-input tests: fragments claiming huge messages,
orphan fragments scattered over 256 MB, and garbage, on one channel, from several sockets.
Standard library only. Usage: lcm_flood.py GROUP PORT CHANNEL [COUNT]"""
import random
import socket
import struct
import sys


def fragment(seqno, size, offset, no, count, channel, data):
    head = struct.pack(">IIIIHH", 0x4C433033, seqno, size, offset, no, count)
    return head + (channel.encode() + b"\0" if no == 0 else b"") + data


def main():
    group, port, channel = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    count = int(sys.argv[4]) if len(sys.argv) > 4 else 30000
    rng = random.Random(21)
    socks = []
    for _ in range(8):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, 0)
        socks.append(s)
    big = 1 << 28  # LCM 1.3.1's largest message: what it allocated for one 1 KB packet
    payload = bytes(1000)
    sent = 0
    for i in range(count):
        kind = i % 4
        if kind == 0:    # a first fragment claiming 256 MB
            pkt = fragment(rng.getrandbits(32), big, 0, 0, 65535, channel, payload)
        elif kind == 1:  # a first fragment claiming just under 1 MB, never completed
            pkt = fragment(rng.getrandbits(32), (1 << 20) - 1, 0, 0, 1000, channel, payload)
        elif kind == 2:  # a later fragment somewhere in 256 MB
            pkt = fragment(rng.getrandbits(32), big, rng.randrange(big - 1000),
                           rng.randrange(1, 65535), 65535, "", payload)
        else:            # garbage with the short magic
            pkt = struct.pack(">II", 0x4C433032, i) + bytes(rng.getrandbits(8) for _ in range(64))
        try:
            socks[i % len(socks)].sendto(pkt, (group, port))
            sent += 1
        except OSError:
            pass
    print(f"sent {sent} crafted packets")


if __name__ == "__main__":
    main()
