"""`stp serve` as a process (Python's standard library only): it prints the address to open,
warns when it listens beyond this machine, serves, and stops cleanly on SIGINT and SIGTERM with
a plan running.

    python3 process_test.py STP DEM
"""

import json
import signal
import subprocess
import sys
import time
import urllib.request


def fail(message):
    print("FAILED: " + message)
    sys.exit(1)


def serve(stp, dem, *options):
    server = subprocess.Popen([stp, "serve", dem, "--port", "0", *options], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)
    line = server.stdout.readline()
    if "http://" not in line:
        server.kill()
        fail("no address printed: %r %s" % (line, server.stderr.read()))
    return server, line.split("open ")[1].split(" ")[0]


def stop(server, sig):
    started = time.monotonic()
    server.send_signal(sig)
    try:
        server.wait(timeout=10)
    except subprocess.TimeoutExpired:
        server.kill()
        fail("stp serve did not stop on %s" % sig.name)
    took = time.monotonic() - started
    if server.returncode != 0:
        fail("stp serve exited with %d on %s: %s" % (server.returncode, sig.name, server.stderr.read()))
    return took, server.stderr.read()


def main():
    stp, dem = sys.argv[1:3]
    # Loopback by default, no warning; SIGINT with a long plan running ends it promptly.
    server, url = serve(stp, dem)
    if not url.startswith("http://127.0.0.1:"):
        fail("the default address is " + url)
    body = json.dumps({"start": {"x": 2600855, "y": 1198315}, "goal": {"x": 2603335, "y": 1195145},
                       "budget_s": 25}).encode()
    request = urllib.request.Request(url + "api/plans", data=body, method="POST",
                                     headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(request) as response:
        if response.status != 202:
            fail("POST /api/plans answered %d" % response.status)
    took, err = stop(server, signal.SIGINT)
    if "WARNING" in err:
        fail("a warning on loopback: " + err)
    if took > 5:
        fail("stopping with a plan running took %.1f s" % took)
    # Every address: a warning, still reachable on loopback; SIGTERM stops it.
    server, url = serve(stp, dem, "--bind", "0.0.0.0")
    with urllib.request.urlopen(url + "api/map") as response:
        if json.load(response)["cols"] != 500:
            fail("unexpected map")
    took, err = stop(server, signal.SIGTERM)
    if "WARNING: listening on 0.0.0.0" not in err:
        fail("no warning for 0.0.0.0: " + err)
    print("stopped in %.2f s with a plan running; warned for 0.0.0.0" % took)


if __name__ == "__main__":
    main()
