#!/usr/bin/env python3
"""Counts the UDP datagrams and bytes that a socket bound to each of the ports
FIRST..FIRST+COUNT-1 receives from the multicast group GROUP, as an LCM udpm
socket there would (Linux hands a socket every datagram of its port). Runs until
SIGTERM or SIGINT, then prints one line a port that had traffic: PORT DATAGRAMS BYTES.
  python3 bench/udp_tap.py GROUP FIRST COUNT
"""
import selectors
import signal
import socket
import struct
import sys


def main():
    group, first, count = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    selector = selectors.DefaultSelector()
    counts = {}
    for port in range(first, first + count):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
        s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4 << 20)
        s.bind(("", port))
        s.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP,
                     struct.pack("4s4s", socket.inet_aton(group), socket.inet_aton("0.0.0.0")))
        s.setblocking(False)
        selector.register(s, selectors.EVENT_READ, port)
        counts[port] = [0, 0]
    running = [True]

    def stop(*_):
        running[0] = False

    signal.signal(signal.SIGTERM, stop)
    signal.signal(signal.SIGINT, stop)
    print("ready", flush=True)
    while running[0]:
        try:
            ready = selector.select(0.2)
        except InterruptedError:
            continue
        for key, _ in ready:
            while True:
                try:
                    data = key.fileobj.recv(65536)
                except BlockingIOError:
                    break
                c = counts[key.data]
                c[0] += 1
                c[1] += len(data)
    for port, (datagrams, size) in counts.items():
        if datagrams:
            print(port, datagrams, size)


if __name__ == "__main__":
    main()
