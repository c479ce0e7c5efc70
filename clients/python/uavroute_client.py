"""A client for uavrouted using only the Python standard library.

    from uavroute_client import Client
    with Client("127.0.0.1", 7878) as c:
        c.call("mission.create", mission="m", uavs=[{"id": "u", "x": 0, "y": 0}])
        c.call("destinations.add", mission="m", destinations=[{"id": "d", "x": 5, "y": 9}])
        print(c.call("routes.get", mission="m")["cost"])

JSON-RPC 2.0 over TCP, one message per line (docs/protocol.md). Errors come
back as RpcError(code, message, data).

Several servers sharing one store (docs/deployment.md): FailoverClient takes
their list ("a:7878,b:7878", else $UAVROUTE_SERVER), follows a mission to its
server and fails over when one dies:

    from uavroute_client import FailoverClient
    c = FailoverClient("10.0.0.1:7878,10.0.0.2:7878")
    c.call("routes.get", mission="m")

A server started with --token-file wants a token, and one with --tls-cert
speaks TLS (docs/operations.md):

    Client("uav.example.org", 7878, token=open("token").read().strip(),
           tls="ca.pem")   # tls: True (the system's CAs), a CA file, or an ssl.SSLContext
"""
import json
import os
import select
import socket
import ssl
import time

__all__ = ["Client", "FailoverClient", "RpcError"]

MISSION_RESTORING = -32011
MISSION_MOVED = -32014


class RpcError(Exception):
    def __init__(self, code, message, data=None):
        super().__init__(f"{code} {message}")
        self.code = code
        self.message = message
        self.data = data


def _tls_context(tls):
    if isinstance(tls, ssl.SSLContext):
        return tls
    if tls is True:
        return ssl.create_default_context()
    if isinstance(tls, str):
        return ssl.create_default_context(cafile=tls)
    raise TypeError("tls: None, True, a CA file name or an ssl.SSLContext")


class Client:
    def __init__(self, host="127.0.0.1", port=7878, token=None, tls=None, timeout=30.0):
        """Connects; with `tls`, over TLS checking the certificate against
        `host`; with `token`, authenticates (session.auth) before anything."""
        sock = socket.create_connection((host, port), timeout=timeout)
        if tls is not None and tls is not False:
            try:
                sock = _tls_context(tls).wrap_socket(sock, server_hostname=host)
            except BaseException:
                sock.close()
                raise
        self._sock = sock
        self._buffer = bytearray()
        self._next_id = 1
        self._notifications = []
        if token is not None:
            try:
                self.call("session.auth", token=token)
            except BaseException:
                self.close()
                raise

    def close(self):
        self._sock.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _send(self, message):
        self._sock.sendall(json.dumps(message).encode() + b"\n")

    def _read(self):
        while b"\n" not in self._buffer:
            chunk = self._sock.recv(65536)
            if not chunk:
                raise ConnectionError("the server closed the connection")
            self._buffer += chunk
        line, _, rest = bytes(self._buffer).partition(b"\n")
        self._buffer = bytearray(rest)
        return json.loads(line)

    def call(self, method, **params):
        """One call; returns its result or raises RpcError."""
        request_id = self._next_id
        self._next_id += 1
        self._send({"jsonrpc": "2.0", "id": request_id, "method": method, "params": params})
        while True:
            message = self._read()
            if isinstance(message, dict) and "id" not in message:
                self._notifications.append(message)
                continue
            if message.get("id") in (request_id, None):
                break
        if "error" in message:
            error = message["error"]
            raise RpcError(error.get("code"), error.get("message"), error.get("data"))
        return message["result"]

    def batch(self, calls):
        """calls: [(method, params), ...]; returns the response objects in order."""
        ids = []
        request = []
        for method, params in calls:
            ids.append(self._next_id)
            request.append({"jsonrpc": "2.0", "id": self._next_id, "method": method,
                            "params": params})
            self._next_id += 1
        self._send(request)
        while True:
            message = self._read()
            if isinstance(message, list):
                break
            self._notifications.append(message)
        by_id = {m.get("id"): m for m in message}
        return [by_id.get(i) for i in ids]

    def subscribe(self, mission):
        return self.call("mission.subscribe", mission=mission)

    def notification(self, timeout=1.0):
        """The next notification, or None after `timeout` seconds."""
        deadline = time.monotonic() + timeout
        while not self._notifications:
            left = deadline - time.monotonic()
            if left <= 0:
                return None
            pending = isinstance(self._sock, ssl.SSLSocket) and self._sock.pending() > 0
            if b"\n" not in self._buffer and not pending:  # nothing buffered: wait for the socket
                ready, _, _ = select.select([self._sock], [], [], left)
                if not ready:
                    return None
            message = self._read()
            if isinstance(message, dict) and "id" not in message:
                self._notifications.append(message)
        return self._notifications.pop(0)


def _split_address(address):
    host, sep, port = address.rpartition(":")
    if not sep or not host or not port.isdigit():
        raise ValueError(f"expected HOST:PORT, not {address!r}")
    return host.strip("[]"), int(port)


class FailoverClient:
    """Calls on several servers sharing one store. A "moved" error (-32014)
    is followed to the server its data names; a server that dies or stays
    silent longer than `request_timeout` seconds is replaced by the next one,
    for up to `failover` seconds per call (the call's outcome was unknown: a
    repeated add may answer "duplicate id"). Subscriptions are renewed on the
    new server, each announced by a local `session.resumed` notification
    {mission, version, server}."""

    def __init__(self, servers=None, token=None, tls=None, failover=10.0, request_timeout=5.0):
        if servers is None:
            servers = os.environ.get("UAVROUTE_SERVER", "127.0.0.1:7878")
        if isinstance(servers, str):
            servers = servers.split(",")
        self.servers = list(servers)
        for s in self.servers:
            _split_address(s)
        self._token, self._tls = token, tls
        self._failover, self._timeout = failover, request_timeout
        self._client = None
        self._current = 0
        self._subscribed = []
        self._resumed = []
        self.failovers = 0

    @property
    def server(self):
        return self.servers[self._current]

    def close(self):
        if self._client is not None:
            self._client.close()
            self._client = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _connect(self):
        host, port = _split_address(self.server)
        self._client = Client(host, port, token=self._token, tls=self._tls,
                              timeout=self._timeout)
        for mission in self._subscribed:
            result = self._client.call("mission.subscribe", mission=mission)
            self._resumed.append({"jsonrpc": "2.0", "method": "session.resumed",
                                  "params": {"mission": mission, "version": result.get("version"),
                                             "server": self.server}})

    def _go_to(self, address):
        self.close()
        if address not in self.servers:
            self.servers.append(address)
        self._current = self.servers.index(address)

    def call(self, method, **params):
        deadline = time.monotonic() + self._failover
        while True:
            try:
                if self._client is None:
                    self._connect()
                result = self._client.call(method, **params)
                mission = params.get("mission")
                if method == "mission.subscribe" and mission not in self._subscribed:
                    self._subscribed.append(mission)
                if method == "mission.unsubscribe" and mission in self._subscribed:
                    self._subscribed.remove(mission)
                return result
            except RpcError as e:
                owner = (e.data or {}).get("owner") if isinstance(e.data, dict) else None
                if e.code not in (MISSION_MOVED, MISSION_RESTORING) or time.monotonic() >= deadline:
                    raise
                if e.code == MISSION_MOVED and owner and owner != self.server:
                    self._go_to(owner)
                else:
                    time.sleep(0.05)
            except (OSError, ValueError):
                # Gone or silent (socket.timeout is an OSError): the next server.
                if time.monotonic() >= deadline:
                    raise
                self.close()
                self.failovers += 1
                self._current = (self._current + 1) % len(self.servers)
                if self._current == 0:
                    time.sleep(0.05)

    def notification(self, timeout=1.0):
        """The next notification, or None after `timeout` seconds."""
        if self._resumed:
            return self._resumed.pop(0)
        try:
            if self._client is None:
                self.call("server.stats")
                if self._resumed:
                    return self._resumed.pop(0)
            message = self._client.notification(timeout)
        except (OSError, ValueError):
            self.close()
            self.failovers += 1
            self._current = (self._current + 1) % len(self.servers)
            return None
        if message and message.get("method") == "mission.moved":
            owner = message.get("params", {}).get("owner")
            if owner:
                self._go_to(owner)
        return message
