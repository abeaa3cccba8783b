"""wait_master.py PORT ROSCORE_PID: exit 0 once the ROS master at PORT answers, is a child of
ROSCORE_PID and has /rosout registered; 1 when that roscore ends first (its port was taken),
another process answers at the port, or 30 s pass."""
import os
import sys
import time
import xmlrpc.client

port, roscore = int(sys.argv[1]), int(sys.argv[2])


def parent_of(pid):
    with open(f"/proc/{pid}/stat") as f:
        return int(f.read().rsplit(")", 1)[1].split()[1])


deadline = time.monotonic() + 30
master = xmlrpc.client.ServerProxy(f"http://localhost:{port}")
while time.monotonic() < deadline:
    if not os.path.exists(f"/proc/{roscore}") or open(f"/proc/{roscore}/stat").read().split()[2] == "Z":
        sys.exit(1)  # that roscore has ended: it could not bind the port
    try:
        code, _, pid = master.getPid("/wait_master")
        if code != 1:
            raise OSError("no pid")
        if parent_of(pid) != roscore:
            print(f"wait_master: port {port} is another test's master (pid {pid})", file=sys.stderr)
            sys.exit(1)
        code, _, _ = master.lookupNode("/wait_master", "/rosout")
        if code == 1:
            sys.exit(0)
    except (OSError, xmlrpc.client.Error):
        pass
    time.sleep(0.05)  # polls the condition; the deadline bounds it
sys.exit(1)
