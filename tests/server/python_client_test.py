"""The Python client against a real uavrouted: a mission's life, errors,
batches and notifications. Usage: python3 python_client_test.py UAVROUTED CLIENT_DIR"""
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, sys.argv[2])
from uavroute_client import Client, RpcError  # noqa: E402

data = tempfile.mkdtemp(prefix="uavroute-py-")
server = subprocess.Popen([sys.argv[1], "--listen", "127.0.0.1:0", "--data", data,
                           "--log-level", "warn", "--no-fsync"], stdout=subprocess.PIPE, text=True)
try:
    line = server.stdout.readline().strip()
    assert line.startswith("listening on "), line
    host, port = line[len("listening on "):].rsplit(":", 1)
    with Client(host, int(port)) as c, Client(host, int(port)) as watcher:
        r = c.call("mission.create", mission="py",
                   uavs=[{"id": "u1", "x": 0, "y": 0, "turn_radius": 25},
                         {"id": "u2", "x": 1000, "y": 0, "turn_radius": 80}])
        assert r["version"] == 2, r
        watcher.subscribe("py")
        r = c.call("destinations.add", mission="py",
                   destinations=[{"id": "a", "x": 50, "y": 40}, {"id": "b", "x": 950, "y": 60}])
        assert r["version"] == 3 and sorted(r["changed"]) == ["u1", "u2"], r
        routes = c.call("routes.get", mission="py")
        assert {d for rt in routes["routes"] for d in rt["sequence"]} == {"a", "b"}
        assert routes["cost"] >= routes["lower_bound"] > 0
        try:
            c.call("destinations.remove", mission="py", ids=["zz"])
            raise AssertionError("no error")
        except RpcError as e:
            assert e.code == -32002 and e.data["field"] == "ids[0]", (e.code, e.data)
        out = c.batch([("routes.get", {"mission": "py"}), ("nope", {})])
        assert "result" in out[0] and out[1]["error"]["code"] == -32601, out
        note = watcher.notification(timeout=2.0)
        assert note and note["method"] == "routes.changed" and note["params"]["version"] == 3, note
        assert c.call("mission.verify", mission="py")["ok"] is True
    print("python client: 1 passed, 0 failed")
finally:
    server.terminate()
    server.wait()
    shutil.rmtree(data, ignore_errors=True)
