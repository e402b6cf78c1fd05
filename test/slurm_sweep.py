#!/usr/bin/python3
"""Unit test (no master): launch_free_scripts/slurm_sweep.sh on a private single-node Slurm
cluster gives the rows that `experiment sweep` prints on its own. The test brings the cluster up
in a temporary folder (a munge key and munged on a private socket, a slurm.conf with this host's
name and CPUs on free ports, slurmctld and slurmd in the foreground), runs a small zero-latency
sweep as a job array of three shards and a merge job, and takes the cluster down again. It needs
root (slurmd starts the jobs as their user) and Debian's munge, slurmctld, slurmd and
slurm-client; without them it fails saying so. Every wait has a timeout: a cluster that does not
come up fails within a minute, with the daemons' last log lines."""
import argparse
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

import rosunit

REPO = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
SCRIPT = os.path.join(REPO, "launch_free_scripts", "slurm_sweep.sh")
WORLD = os.path.join(REPO, "worlds", "short_crossing.yaml")
SWEEP = ["sweep", "--worlds", WORLD, "--algorithms", "drrt,modified_rrt_star", "--seeds", "3",
         "--set", "iterations=200,400", "--latency", "zero", "--max-sim-time", "30"]
PROGRAMS = ("munged", "slurmctld", "slurmd", "sbatch", "sinfo")
UP_TIMEOUT = 60  # s for the node to be idle
SWEEP_TIMEOUT = 180  # s for the array and the merge
EXPERIMENT = None  # set from the command line


def without_timings(rows):
    """rows with the wall-clock timings (every field named with "ms") as "T": they differ from
    run to run by nature, everything else is the same bit for bit at zero latency."""
    return re.sub(r'("[a-z_0-9.]*ms[a-z_0-9]*": )(-?[0-9.e+-]+|null)', r"\1T", rows)


def free_port():
    with socket.socket() as s:
        s.bind(("", 0))
        return s.getsockname()[1]


def slurm_conf(folder, host):
    ports = (free_port(), free_port())
    return "\n".join([
        "ClusterName=rrtsweep", "SlurmctldHost=%s" % host,
        "SlurmctldPort=%d" % ports[0], "SlurmdPort=%d" % ports[1],
        "SlurmUser=root", "SlurmdUser=root",
        "AuthType=auth/munge", "CredType=cred/munge",
        "AuthInfo=socket=%s/munge.socket" % folder,
        "StateSaveLocation=%s/state" % folder, "SlurmdSpoolDir=%s/spool" % folder,
        "SlurmctldPidFile=%s/slurmctld.pid" % folder, "SlurmdPidFile=%s/slurmd.pid" % folder,
        "SlurmctldLogFile=%s/slurmctld.log" % folder, "SlurmdLogFile=%s/slurmd.log" % folder,
        # No cgroups: the cluster lives in a temporary folder of a machine set up for other work.
        "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none",
        "SelectType=select/cons_tres", "SelectTypeParameters=CR_CPU",
        "SchedulerType=sched/builtin", "JobAcctGatherType=jobacct_gather/none",
        "AccountingStorageType=accounting_storage/none", "MpiDefault=none",
        "ReturnToService=2",
        "NodeName=%s CPUs=%d State=UNKNOWN" % (host, os.cpu_count() or 1),
        "PartitionName=sweep Nodes=%s Default=YES MaxTime=INFINITE State=UP" % host, ""])


class LocalCluster:
    """munged, slurmctld and slurmd of a temporary folder, stopped and reaped on exit."""

    def __enter__(self):
        self.folder = tempfile.mkdtemp(prefix="rrt_slurm_")
        os.chmod(self.folder, 0o755)  # munged's socket must be reachable
        for sub in ("state", "spool"):
            os.mkdir(os.path.join(self.folder, sub))
        key = os.path.join(self.folder, "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        conf = os.path.join(self.folder, "slurm.conf")
        with open(conf, "w") as f:
            f.write(slurm_conf(self.folder, socket.gethostname().split(".")[0]))
        self.env = dict(os.environ, SLURM_CONF=conf)
        self.daemons = []
        self.start(["munged", "--foreground", "--force", "--key-file=" + key,
                    "--socket=%s/munge.socket" % self.folder,
                    "--pid-file=%s/munged.pid" % self.folder,
                    "--log-file=%s/munged.log" % self.folder,
                    "--seed-file=%s/munged.seed" % self.folder])
        time.sleep(0.5)
        self.start(["slurmctld", "-D", "-c", "-f", conf])
        self.start(["slurmd", "-D", "-f", conf])
        return self

    def start(self, command):
        log = open(os.path.join(self.folder, command[0] + ".out"), "w")
        self.daemons.append(subprocess.Popen(command, env=self.env, stdout=log,
                                             stderr=subprocess.STDOUT))

    def wait_until_idle(self):
        """None once the node takes jobs, else why not."""
        until = time.time() + UP_TIMEOUT
        state = ""
        while time.time() < until:
            died = [d.args[0] for d in self.daemons if d.poll() is not None]
            if died:
                return "%s exited at start-up\n%s" % (", ".join(died), self.logs())
            run = subprocess.run(["sinfo", "-h", "-o", "%T"], env=self.env, timeout=10,
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                 universal_newlines=True)
            state = run.stdout.strip()
            if run.returncode == 0 and state == "idle":
                return None
            time.sleep(0.5)
        return "the node is not idle after %d s (sinfo: %r)\n%s" % (UP_TIMEOUT, state, self.logs())

    def logs(self):
        text = []
        for name in ("munged.log", "slurmctld.log", "slurmd.log", "slurmd.out"):
            path = os.path.join(self.folder, name)
            if os.path.exists(path):
                with open(path) as f:
                    text.append("--- %s\n%s" % (name, "".join(f.readlines()[-8:])))
        return "\n".join(text)

    def __exit__(self, *exc):
        for daemon in reversed(self.daemons):
            daemon.terminate()
        for daemon in self.daemons:
            try:
                daemon.wait(timeout=10)
            except subprocess.TimeoutExpired:
                daemon.kill()
                daemon.wait()
        shutil.rmtree(self.folder, ignore_errors=True)


class SlurmSweep(unittest.TestCase):
    def test_job_array_gives_the_rows_of_one_process(self):
        missing = [p for p in PROGRAMS if shutil.which(p) is None]
        self.assertEqual(missing, [], "install Debian's munge, slurmctld, slurmd, slurm-client")
        self.assertEqual(os.geteuid(), 0, "slurmd must run as root to start the jobs")
        alone = subprocess.run([EXPERIMENT] + SWEEP, check=True, stdout=subprocess.PIPE,
                               stderr=subprocess.DEVNULL, universal_newlines=True,
                               timeout=SWEEP_TIMEOUT).stdout
        with LocalCluster() as cluster:
            problem = cluster.wait_until_idle()
            self.assertIsNone(problem, problem)
            out = os.path.join(cluster.folder, "results")
            start = time.time()
            run = subprocess.run(["bash", SCRIPT, "--tasks", "3", "--out", out, "--wait",
                                  "--time", "5", "--experiment", EXPERIMENT, "--"] + SWEEP,
                                 env=cluster.env, stdout=subprocess.PIPE,
                                 stderr=subprocess.PIPE, universal_newlines=True,
                                 timeout=SWEEP_TIMEOUT)
            sys.stderr.write("%s%s%d rows in %.1f s through Slurm\n" % (
                run.stderr, run.stdout, len(run.stdout.splitlines()), time.time() - start))
            self.assertEqual(run.returncode, 0, run.stderr + cluster.logs())
            shards = sorted(f for f in os.listdir(out) if f.startswith("shard_"))
            self.assertEqual(shards, ["shard_0.jsonl", "shard_1.jsonl", "shard_2.jsonl"])
        self.assertEqual(len(alone.splitlines()), 4)
        self.assertEqual(without_timings(run.stdout), without_timings(alone))


def main():
    global EXPERIMENT
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--experiment", required=True, help="the experiment executable")
    args, rest = parser.parse_known_args()
    EXPERIMENT = os.path.realpath(args.experiment)
    sys.argv = [sys.argv[0]] + rest
    rosunit.unitrun("rrt_replanner", "slurm_sweep", SlurmSweep)


if __name__ == "__main__":
    main()
