"""Starting ROS processes for the node benchmarks and reading their CPU time from /proc."""
import os
import signal
import subprocess
import time


class Processes:
    def __init__(self):
        self.procs = []

    def start(self, *args, log=None):
        out = open(log, "w") if log else subprocess.DEVNULL
        proc = subprocess.Popen(list(args), stdout=out, stderr=subprocess.STDOUT if log else subprocess.DEVNULL,
                                start_new_session=True)
        self.procs.append(proc)
        return proc

    def stop(self):
        for proc in reversed(self.procs):
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGINT)
        for proc in self.procs:
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)


def cpu_seconds(pid):
    """User + system CPU time of a process and its children so far (rosrun execs the node)."""
    with open("/proc/%d/stat" % pid) as f:
        fields = f.read().rsplit(")", 1)[1].split()
    ticks = sum(int(v) for v in fields[11:15])  # utime stime cutime cstime
    return ticks / os.sysconf("SC_CLK_TCK")


def node_pid(name, timeout=20.0):
    """Pid of the process started with __name:=name."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        out = subprocess.run(["pgrep", "-f", "__name:=%s( |$)" % name], capture_output=True, text=True).stdout.split()
        if out:
            return int(out[0])
        time.sleep(0.2)
    raise RuntimeError("node %s did not start" % name)


def resident_mb(pid):
    """Resident memory of a process, MB."""
    with open("/proc/%d/status" % pid) as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return float("nan")
