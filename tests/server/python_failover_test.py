"""The Python FailoverClient against two uavrouted on one real PostgreSQL
(the test run's, tests/server/pg_fixture.sh): it follows a mission to its
server, survives kill -9 of that server, and keeps every acknowledged change.
Usage: python3 python_failover_test.py UAVROUTED CLIENT_DIR   (with
UAVROUTE_TEST_PG_STATE naming the fixture's state file)"""
import glob
import os
import random
import socket
import subprocess
import sys

sys.path.insert(0, sys.argv[2])
from uavroute_client import Client, FailoverClient, RpcError  # noqa: E402


def fresh_database():
    with open(os.environ["UAVROUTE_TEST_PG_STATE"]) as f:
        url = f.read().split("\n")[1]
    name = f"py_{os.getpid()}_{random.randrange(100000)}"
    base, port = url.rsplit("/", 1)[0], url.rsplit(":", 1)[1].split("/")[0]
    createdb = sorted(glob.glob("/usr/lib/postgresql/*/bin/createdb"))[-1]
    subprocess.run([createdb, "-h", "127.0.0.1", "-p", port, "-U", "uavroute", name], check=True)
    return f"{base}/{name}"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start(url, address):
    server = subprocess.Popen([sys.argv[1], "--listen", address, "--store", url, "--lease", "1s",
                               "--log-level", "error"], stdout=subprocess.PIPE, text=True)
    line = server.stdout.readline().strip()
    assert line == "listening on " + address, line
    return server


def main():
    url = fresh_database()
    a, b = f"127.0.0.1:{free_port()}", f"127.0.0.1:{free_port()}"
    servers = [start(url, a), start(url, b)]
    try:
        host, port = a.rsplit(":", 1)
        with Client(host, int(port)) as c:
            c.call("mission.create", mission="m", uavs=[{"id": "u", "x": 0, "y": 0}])
        # The list starts at B: the client follows "moved" to A.
        client = FailoverClient([b, a], failover=20.0, request_timeout=2.0)
        acked, in_doubt = [], []
        for k in range(40):
            if k == 15:
                servers[0].kill()  # SIGKILL: A, the holder, dies mid-stream
                servers[0].wait()
            try:
                r = client.call("destinations.add", mission="m",
                                destinations=[{"id": f"d{k}", "x": k * 11, "y": k % 7}])
                acked.append((f"d{k}", r["version"]))
            except RpcError as e:
                assert e.code == -32003 and client.failovers > 0, e
                in_doubt.append(f"d{k}")
        assert client.failovers >= 1, "no failover happened"
        assert client.server == b, client.server
        versions = [v for _, v in acked]
        assert versions == sorted(versions) and len(set(versions)) == len(versions), versions
        served = {d for route in client.call("routes.get", mission="m")["routes"]
                  for d in route["sequence"]}
        missing = [d for d, _ in acked if d not in served]
        assert not missing, f"acknowledged and lost: {missing}"
        assert len(served) == 40, len(served)
        assert client.call("mission.verify", mission="m")["ok"]
        client.close()
    finally:
        for s in servers:
            if s.poll() is None:
                s.terminate()
                s.wait()
    print("python failover: ok")


main()
