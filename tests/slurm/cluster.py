"""A real single-node Slurm cluster on loopback for tests: installs Debian's slurm-wlm and munge
when missing, writes slurm.conf under a temporary directory, starts munged (own socket), slurmctld
and slurmd as root, and tears them down by pid. Standard library only; needs root.

    with SlurmCluster(tmp_dir) as cluster:
        subprocess.run(["sinfo"], env=cluster.env)
"""
import os
import shutil
import signal
import socket
import subprocess
import time
from pathlib import Path

PACKAGES = ["slurm-wlm", "munge"]


def install_when_missing():
    if shutil.which("slurmctld") and shutil.which("munged"):
        return
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(["apt-get", "install", "-y", "-q", *PACKAGES], check=False, env=env,
                   stdout=subprocess.DEVNULL)
    if not shutil.which("slurmctld"):
        subprocess.run(["apt-get", "update", "-q"], check=True, env=env, stdout=subprocess.DEVNULL)
        subprocess.run(["apt-get", "install", "-y", "-q", *PACKAGES], check=True, env=env,
                       stdout=subprocess.DEVNULL)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class SlurmCluster:
    """One slurmctld + one slurmd (CPUs = nproc) + munged, all under `root`."""

    def __init__(self, root):
        self.root = Path(root)
        self.host = socket.gethostname().split(".")[0]
        self.cpus = os.cpu_count() or 1
        self.conf = self.root / "slurm.conf"
        self.munge_socket = self.root / "munge" / "munge.socket"
        self.pids = {}
        self.env = dict(os.environ, SLURM_CONF=str(self.conf))

    def write_conf(self):
        self.root.mkdir(parents=True, exist_ok=True)
        self.root.chmod(0o755)  # munged (its own user) must reach its directory under it
        state = self.root / "state"
        spool = self.root / "spool"
        for d in (state, spool, self.root / "log"):
            d.mkdir(parents=True, exist_ok=True)
        ctld_port, d_port = free_port(), free_port()
        self.conf.write_text(f"""# Written by tests/slurm/cluster.py: one node on loopback.
ClusterName=repose-test
SlurmctldHost={self.host}(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={self.munge_socket}
CredType=cred/munge
StateSaveLocation={state}
SlurmdSpoolDir={spool}
SlurmctldPidFile={self.root}/slurmctld.pid
SlurmdPidFile={self.root}/slurmd.pid
SlurmctldLogFile={self.root}/log/slurmctld.log
SlurmdLogFile={self.root}/log/slurmd.log
SlurmctldPort={ctld_port}
SlurmdPort={d_port}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
MinJobAge=300
NodeName={self.host} NodeAddr=127.0.0.1 CPUs={self.cpus} State=UNKNOWN
PartitionName=debug Nodes={self.host} Default=YES MaxTime=INFINITE State=UP
""")

    def start_munge(self):
        d = self.munge_socket.parent
        d.mkdir(parents=True, exist_ok=True)
        shutil.chown(d, "munge", "munge")
        pid_file = d / "munged.pid"
        subprocess.run(["runuser", "-u", "munge", "--", "munged",
                        f"--socket={self.munge_socket}", f"--pid-file={pid_file}",
                        f"--log-file={d}/munged.log", f"--seed-file={d}/munged.seed"],
                       check=True)
        self.pids["munged"] = self.wait_pid(pid_file)

    def wait_pid(self, pid_file, timeout=20):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if pid_file.exists() and pid_file.read_text().strip():
                return int(pid_file.read_text().strip())
            time.sleep(0.1)
        raise RuntimeError(f"{pid_file} did not appear; see {self.root}/log")

    def start(self):
        install_when_missing()
        self.write_conf()
        self.start_munge()
        subprocess.run(["slurmctld", "-f", str(self.conf)], check=True, env=self.env)
        self.pids["slurmctld"] = self.wait_pid(self.root / "slurmctld.pid")
        subprocess.run(["slurmd", "-f", str(self.conf)], check=True, env=self.env)
        self.pids["slurmd"] = self.wait_pid(self.root / "slurmd.pid")
        deadline = time.time() + 60
        while time.time() < deadline:
            r = subprocess.run(["sinfo", "-h", "-o", "%T"], env=self.env, capture_output=True,
                               text=True)
            if r.returncode == 0 and r.stdout.strip() in ("idle", "mixed", "allocated"):
                return self
            time.sleep(0.5)
        raise RuntimeError("the node did not become idle: " + self.log_tail())

    def log_tail(self):
        out = []
        for name in ("slurmctld.log", "slurmd.log"):
            p = self.root / "log" / name
            if p.exists():
                out.append(f"--- {name}\n" + "\n".join(p.read_text().splitlines()[-15:]))
        return "\n".join(out)

    def stop(self):
        subprocess.run(["scancel", "--me"], env=self.env, capture_output=True)
        for name in ("slurmd", "slurmctld", "munged"):
            pid = self.pids.pop(name, None)
            if pid is None:
                continue
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                continue
            deadline = time.time() + 15
            while time.time() < deadline:
                try:
                    os.kill(pid, 0)
                except ProcessLookupError:
                    break
                time.sleep(0.1)
            else:
                os.kill(pid, signal.SIGKILL)

    def __enter__(self):
        try:
            return self.start()
        except BaseException:
            self.stop()
            raise

    def __exit__(self, *exc):
        self.stop()
