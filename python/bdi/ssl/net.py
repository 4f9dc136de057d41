"""UDP endpoints of the league's protocols: multicast groups (vision, referee) and unicast
ports (robot commands), on an interface the caller names.

An address is ``HOST:PORT``; a multicast HOST (224.0.0.0/4) is joined on ``interface`` (the
default ``0.0.0.0`` lets the kernel choose; tests pass ``127.0.0.1``, so that nothing leaves
the machine), a unicast one is bound or sent to as it is. Every socket is non-blocking:
the servers poll them with ``select``.
"""

from __future__ import annotations

import ipaddress
import signal
import socket
import struct
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass

from ..errors import BdiError, error

#: the largest datagram read (SSL-Vision's packets are a few KiB)
MAX_DATAGRAM = 65536


@dataclass(frozen=True)
class Address:
    host: str
    port: int

    @property
    def multicast(self) -> bool:
        return ipaddress.ip_address(self.host).is_multicast

    def __str__(self) -> str:
        return f"{self.host}:{self.port}"


#: the published defaults (python/bdi/ssl/proto/README.md): SSL-Vision's group (grSim's own
#: vision port is 10020), the game controller's, grSim's command port, and the simulation
#: protocol's robot-control port of each team
VISION_GROUP = Address("224.5.23.2", 10006)
GRSIM_VISION_GROUP = Address("224.5.23.2", 10020)
REFEREE_GROUP = Address("224.5.23.1", 10003)
GRSIM_COMMANDS = 20011
GRSIM_LOCAL = Address("127.0.0.1", GRSIM_COMMANDS)
SIMULATION_CONTROL = {"blue": 10301, "yellow": 10302}


def address(text: str, option: str) -> Address:
    """``HOST:PORT`` (an IPv4 address and a port), or a usage error naming ``option``."""
    host, _, port = text.rpartition(":")
    try:
        ipaddress.IPv4Address(host)
        number = int(port)
        if not 0 < number < 65536:
            raise ValueError
    except ValueError:
        raise BdiError([error("usage", f"{option}: {text!r} is not HOST:PORT (an IPv4 "
                                       "address and a port from 1 to 65535)")]) from None
    return Address(host, number)


def command_url(text: str) -> tuple[str, Address]:
    """``grsim://HOST:PORT`` or ``simulation://HOST:PORT``: the protocol and where to send."""
    scheme, sep, rest = text.partition("://")
    if not sep or scheme not in ("grsim", "simulation"):
        raise BdiError([error("usage", f"--commands: {text!r} is not grsim://HOST:PORT or "
                                       "simulation://HOST:PORT")])
    return scheme, address(rest, "--commands")


def receiver(at: Address, interface: str = "0.0.0.0") -> socket.socket:
    """A socket that receives what is sent to ``at``: the multicast group joined on
    ``interface``, or the unicast port bound (several processes may share a group)."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    try:
        if at.multicast:
            if hasattr(socket, "SO_REUSEPORT"):
                sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEPORT, 1)
            sock.bind((at.host, at.port))
            group = struct.pack("4s4s", socket.inet_aton(at.host), socket.inet_aton(interface))
            sock.setsockopt(socket.IPPROTO_IP, socket.IP_ADD_MEMBERSHIP, group)
        else:
            sock.bind((at.host, at.port))
    except OSError as exc:
        sock.close()
        raise BdiError([error("network", f"cannot listen on {at} (interface {interface}): "
                                         f"{exc.strerror or exc}")]) from None
    sock.setblocking(False)
    return sock


def sender(interface: str = "0.0.0.0", ttl: int = 1) -> socket.socket:
    """A socket to send from: multicast leaves by ``interface`` (and comes back to this
    machine's own listeners), unicast by the routing table."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM, socket.IPPROTO_UDP)
    if interface != "0.0.0.0":
        sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton(interface))
    sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_TTL, ttl)
    sock.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
    sock.setblocking(False)
    return sock


def drain(sock: socket.socket) -> list[tuple[bytes, tuple[str, int]]]:
    """Every datagram waiting on a non-blocking socket."""
    out = []
    while True:
        try:
            out.append(sock.recvfrom(MAX_DATAGRAM))
        except BlockingIOError:
            return out


def send(sock: socket.socket, data: bytes, to: Address) -> bool:
    """Send a datagram; False when the kernel refused it (a full buffer: it is dropped, as
    UDP would drop it)."""
    try:
        sock.sendto(data, (to.host, to.port))
    except (BlockingIOError, OSError):
        return False
    return True


@contextmanager
def stopped_by_signals(stop: Callable[[], None]) -> Iterator[None]:
    """Inside, SIGINT and SIGTERM call ``stop`` (a server's loop then ends at its next turn,
    and cleans up) instead of interrupting it; the handlers before are restored after."""
    previous = {s: signal.signal(s, lambda signum, frame: stop())
                for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)
