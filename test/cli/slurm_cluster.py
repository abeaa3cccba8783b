"""A single-node Slurm cluster in a temporary folder, for tests (Debian 12, Slurm 22.05,
no systemd): munged, slurmctld and slurmd started in the background on free ports, stopped
by PID. The configuration follows the Slurm documentation of slurm.conf (docs/references.md)."""
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


class SlurmCluster:
    def __init__(self):
        self.dir = tempfile.mkdtemp(prefix="slurm_")
        os.chmod(self.dir, 0o755)  # munged wants every parent world-executable
        for sub in ("etc", "munge", "state", "spool", "log", "run"):
            os.makedirs(os.path.join(self.dir, sub))
        self.procs = []
        self.files = []
        self.env = dict(os.environ, SLURM_CONF=os.path.join(self.dir, "etc", "slurm.conf"))

    def path(self, *p):
        return os.path.join(self.dir, *p)

    def start(self):
        key = self.path("munge", "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        sock = self.path("munge", "munge.sock")
        self.spawn(["munged", "-F", f"--key-file={key}", f"--socket={sock}",
                    f"--pid-file={self.path('run', 'munged.pid')}", f"--log-file={self.path('log', 'munged.log')}",
                    f"--seed-file={self.path('munge', 'seed')}"], "munged.out")
        end = time.time() + 10
        while not os.path.exists(sock) and time.time() < end:
            time.sleep(0.05)
        host = socket.gethostname().split(".")[0]
        node = subprocess.run(["slurmd", "-C"], capture_output=True, text=True).stdout.split("\n")[0]
        mem = [w.split("=")[1] for w in node.split() if w.startswith("RealMemory=")][0]
        cpus = [w.split("=")[1] for w in node.split() if w.startswith("CPUs=")][0]
        d = self.dir
        conf = f"""ClusterName=test
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={sock}
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/run/slurmctld.pid
SlurmdPidFile={d}/run/slurmd.pid
SlurmctldLogFile={d}/log/slurmctld.log
SlurmdLogFile={d}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc={d}/log/jobcomp.txt
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
KillWait=5
MinJobAge=300
SchedulerParameters=batch_sched_delay=0
NodeName={host} CPUs={cpus} Boards=1 SocketsPerBoard=1 CoresPerSocket={cpus} ThreadsPerCore=1 RealMemory={mem} NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
"""
        with open(self.env["SLURM_CONF"], "w") as f:
            f.write(conf)
        self.spawn(["slurmctld", "-D", "-i"], "slurmctld.out")
        self.spawn(["slurmd", "-D"], "slurmd.out")
        end = time.time() + 30
        while time.time() < end:
            st = subprocess.run(["sinfo", "-h", "-n", host, "-o", "%T"], capture_output=True, text=True,
                                env=self.env).stdout.strip()
            if st.startswith("idle"):
                return
            time.sleep(0.2)
        raise RuntimeError(f"slurm did not come up: {self.logs()}")

    def spawn(self, argv, log):
        self.files.append(open(self.path("log", log), "w"))
        p = subprocess.Popen(argv, stdin=subprocess.DEVNULL, stdout=self.files[-1],
                             stderr=subprocess.STDOUT, env=self.env, start_new_session=True)
        self.procs.append(p)
        return p

    def jobs(self):
        return subprocess.run(["squeue", "-h", "-o", "%i %T"], capture_output=True, text=True,
                              env=self.env).stdout.split("\n")

    def running(self):
        return [j for j in self.jobs() if j.strip() and ("RUNNING" in j or "PENDING" in j)]

    def logs(self):
        out = ""
        for name in sorted(os.listdir(self.path("log"))):
            with open(self.path("log", name), errors="replace") as f:
                out += f"--- {name}\n{f.read()[-2000:]}\n"
        return out

    def stop(self):
        subprocess.run(["scancel", "--user=root"], capture_output=True, env=self.env)
        end = time.time() + 15
        while self.running() and time.time() < end:
            time.sleep(0.2)
        for p in reversed(self.procs):  # slurmd, slurmctld, munged
            try:
                os.killpg(p.pid, signal.SIGTERM)
            except ProcessLookupError:
                continue
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
        for f in self.files:
            f.close()
        shutil.rmtree(self.dir, ignore_errors=True)
