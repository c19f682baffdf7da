"""A bounded handshake with a Dask scheduler, before a Client is made.

``distributed.Client`` bounds the TCP connect, but a port that accepts and then says nothing (a
web server, anything not Dask) can keep it waiting for minutes; and a Client that failed to
start complains from its ``__del__`` at exit. Here every step (connect, Dask's comm handshake,
an ``identity`` request) has one deadline, and nothing is left to clean up.
"""

from __future__ import annotations

import asyncio


class ProbeFailed(RuntimeError):
    """The address does not answer as a Dask scheduler (the message says how)."""


async def _identity(address: str, timeout_s: float) -> dict:
    from distributed.comm import connect

    comm = await connect(address, timeout=timeout_s)
    try:
        await comm.write({"op": "identity", "reply": True})
        return await comm.read()
    finally:
        comm.abort()


def _tcp_reachable(address: str, timeout_s: float) -> None:
    """For tcp:// addresses, one plain connect: a refusal is known at once (Dask's own connect
    retries it until its timeout)."""
    import socket
    from urllib.parse import urlsplit

    if not address.startswith("tcp://"):
        return
    try:
        parts = urlsplit(address)
        host, port = parts.hostname, parts.port
    except ValueError as err:
        raise ProbeFailed(f"not an address: {err}") from None
    if not host or port is None:
        return  # let Dask say what it makes of it
    try:
        socket.create_connection((host, port), timeout=timeout_s).close()
    except OSError as err:
        raise ProbeFailed(f"cannot connect to {host}:{port} ({err.strerror or err})") from None


def probe_scheduler(address: str, timeout_s: float) -> None:
    """Return if ``address`` answers as a Dask scheduler within ``timeout_s``, else ProbeFailed."""
    if not address or not address.strip():
        raise ProbeFailed("no address given")
    _tcp_reachable(address, timeout_s)
    try:
        reply = asyncio.run(asyncio.wait_for(_identity(address, timeout_s), timeout_s))
    except TimeoutError:
        raise ProbeFailed(
            f"no Dask handshake within {timeout_s:g} s: not a Dask scheduler?"
        ) from None
    except Exception as err:  # refused, unreachable, bad address, garbage on the wire
        text = " ".join(str(err).split())
        raise ProbeFailed(f"{type(err).__name__}: {text}" if text else type(err).__name__) from None
    if not isinstance(reply, dict) or reply.get("type") != "Scheduler":
        kind = reply.get("type") if isinstance(reply, dict) else type(reply).__name__
        raise ProbeFailed(f"it answers, but as {kind!r}, not as a Dask scheduler")
