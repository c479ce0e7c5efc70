"""A client for uavrouted using only the Python standard library.

    from uavroute_client import Client
    with Client("127.0.0.1", 7878) as c:
        c.call("mission.create", mission="m", uavs=[{"id": "u", "x": 0, "y": 0}])
        c.call("destinations.add", mission="m", destinations=[{"id": "d", "x": 5, "y": 9}])
        print(c.call("routes.get", mission="m")["cost"])

JSON-RPC 2.0 over TCP, one message per line (docs/protocol.md). Errors come
back as RpcError(code, message, data).
"""
import json
import select
import socket
import time

__all__ = ["Client", "RpcError"]


class RpcError(Exception):
    def __init__(self, code, message, data=None):
        super().__init__(f"{code} {message}")
        self.code = code
        self.message = message
        self.data = data


class Client:
    def __init__(self, host="127.0.0.1", port=7878, timeout=30.0):
        self._sock = socket.create_connection((host, port), timeout=timeout)
        self._buffer = bytearray()
        self._next_id = 1
        self._notifications = []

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
            if b"\n" not in self._buffer:  # nothing whole buffered: wait for the socket
                ready, _, _ = select.select([self._sock], [], [], left)
                if not ready:
                    return None
            message = self._read()
            if isinstance(message, dict) and "id" not in message:
                self._notifications.append(message)
        return self._notifications.pop(0)
