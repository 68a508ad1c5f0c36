#!/usr/bin/env python3
"""Test (e): inputs/slurm.sbatch on a real one-node Slurm cluster started on this machine.

The test starts munged, slurmctld and slurmd (Debian's; scripts/deps.sh installs them) in the
foreground of their own processes with configuration, key, state, spool and logs in a temporary
directory (localhost only, free ports, no systemd), and stops them and every process they
started at the end, whatever happens (also on SIGTERM, e.g. a ctest timeout). Then: a 3-scene
grid (bar6, bar8, none at W = 10; 400 soft grains to t = 46) submitted with
`sbatch --array=1-3 inputs/slurm.sbatch`; task 2 cancelled with scancel once it has written a
restart file and resubmitted with `sbatch --array=2`; task 3 sent the time limit's warning
(SIGUSR1 to the batch shell, as --signal=B:USR1@120 does), on which it requeues itself;
`inputs/sweep --analysis-only` as a job with --dependency=afterany on both builds the tables
with csd. Checks: the cluster comes up (node idle); the cancelled task stays CANCELLED (not
requeued) and the runner books it unfinished (not failed), lock released; the warned task is
requeued (Restarts=1); both resume from their restart step and finish with one continuous series
(one row per output step, counts never decreasing); every task completes with exit 0, with its
Slurm output file; the tables job completes with runs.csv (3 scenes), csd.md and csd.json.
Exit 77 (skipped) only when the Slurm or munge binaries are missing or cannot run at all (slurmd
also needs a cgroup filesystem on /sys/fs/cgroup, which a bare chroot lacks).
Runtime: about 45 s on two cores.
"""

import os
import shutil
import signal
import socket
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import COL, REPO, Checks, find_lmp, read_kv, read_series, workdir  # noqa: E402

SKIP = 77
SBATCH = os.path.join(REPO, "inputs", "slurm.sbatch")
SWEEP = os.path.join(REPO, "inputs", "sweep")
PROGRAMS = ["munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue", "scancel",
            "scontrol", "sinfo"]
# index, shape, W, L, seed, vars: small scenes whose window holds csd fit's 200 grains, so the
# C_SD fit and the plots have a run to use (measured: bar6 W10 L3.2 seed 21, 600 grains: window
# t = 0-46, Q = 7.3 per time unit, 335 grains; with 400 grains the window ended at t = 26, 176)
ROWS = [(1, "bar6", "10", "3.2", 21, "tmax=45"), (2, "bar8", "10", "4.7", 22, "tmax=45"),
        (3, "none", "10", "0", 23, "tmax=45")]
VARS = "ngrains=600 hpour=14 tchunk=2"
CANCELLED = 2  # scancel, then resubmitted
REQUEUED = 3   # the time limit's warning (SIGUSR1 to the batch shell): requeues itself


def scene_name(shape, W, L, seed):
    return f"none_W{W}_s{seed}" if shape == "none" else f"{shape}_W{W}_L{L}_s{seed}"


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_until(cond, timeout, step=0.5):
    t0 = time.time()
    while time.time() - t0 < timeout:
        v = cond()
        if v:
            return v
        time.sleep(step)
    return None


class Cluster:
    """munged + slurmctld + slurmd in root/, stopped by stop() (idempotent)."""

    def __init__(self, root):
        self.root, self.procs = root, []
        self.conf = os.path.join(root, "etc", "slurm.conf")
        self.socket = os.path.join(root, "munge", "munge.socket")
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        for k in [k for k in self.env if k.startswith("SLURM_") and k != "SLURM_CONF"]:
            del self.env[k]  # a test run inside a Slurm job must not talk to the outer cluster

    def path(self, *p):
        return os.path.join(self.root, *p)

    def daemon(self, name, cmd):
        with open(self.path("log", name + ".out"), "w") as log:
            self.procs.append((name, subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT,
                                                      env=self.env, start_new_session=True)))

    def start(self):
        for d in ("etc", "munge", "state", "spool", "log"):
            os.makedirs(self.path(d), mode=0o755, exist_ok=True)
        os.chmod(self.root, 0o755)  # munged wants its socket's directories searchable by all
        key = self.path("munge", "munge.key")
        subprocess.run(["mungekey", "--create", "--keyfile", key], check=True)
        self.daemon("munged", ["munged", "--foreground", "--force", "--key-file", key,
                               "--socket", self.socket, "--pid-file",
                               self.path("munge", "munged.pid"), "--seed-file",
                               self.path("munge", "munged.seed"), "--log-file",
                               self.path("log", "munged.log")])
        if not wait_until(lambda: os.path.exists(self.socket), 20, 0.1):
            raise RuntimeError("munged did not create its socket")
        node = subprocess.run(["slurmd", "-C"], capture_output=True, text=True,
                              env=self.env).stdout.splitlines()[0]
        host = node.split()[0].split("=", 1)[1]
        user = subprocess.run(["id", "-un"], capture_output=True, text=True).stdout.strip()
        with open(self.conf, "w") as f:
            f.write(f"""# one-node test cluster (inputs/tests/test_slurm.py)
ClusterName=silotest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser={user}
SlurmdUser={user}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={self.socket}
StateSaveLocation={self.path("state")}
SlurmdSpoolDir={self.path("spool")}
SlurmctldPidFile={self.path("state", "slurmctld.pid")}
SlurmdPidFile={self.path("spool", "slurmd.pid")}
SlurmctldLogFile={self.path("log", "slurmctld.log")}
SlurmdLogFile={self.path("log", "slurmd.log")}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
KillWait=5
MinJobAge=600
MailProg=/bin/true
{node} NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
""")
        self.daemon("slurmctld", ["slurmctld", "-D", "-f", self.conf])
        self.daemon("slurmd", ["slurmd", "-D", "-f", self.conf])
        return wait_until(lambda: self.query(["sinfo", "-h", "-o", "%T"]) == "idle", 60)

    def query(self, cmd):
        r = subprocess.run(cmd, capture_output=True, text=True, env=self.env)
        return r.stdout.strip() if r.returncode == 0 else None

    def job(self, jobid):
        """scontrol show job: a dict of the first record (JobState, ExitCode, ...)."""
        out = self.query(["scontrol", "show", "job", "-o", str(jobid)]) or ""
        return dict(kv.split("=", 1) for kv in out.splitlines()[0].split() if "=" in kv) \
            if out else {}

    def queue_empty(self):
        return self.query(["squeue", "-h", "-o", "%i"]) == ""

    def strays(self):
        """Processes the cluster started outside its daemons (slurmstepd, jobs): they carry
        SLURM_CONF=<this conf> in their environment; no other process does."""
        mark = f"SLURM_CONF={self.conf}".encode()
        out = []
        for e in os.listdir("/proc"):
            if e.isdigit() and int(e) != os.getpid():
                try:
                    if mark in open(f"/proc/{e}/environ", "rb").read().split(b"\0"):
                        out.append(int(e))
                except OSError:
                    pass
        return out

    def stop(self):
        """Cancel the jobs, stop the daemons; returns (daemon exit codes, strays killed)."""
        if not self.procs:
            return {}, []
        if any(n == "slurmctld" and p.poll() is None for n, p in self.procs):
            subprocess.run(["scancel", "--user", str(os.getuid())], env=self.env,
                           capture_output=True)
            wait_until(self.queue_empty, 30)
        codes = {}
        for name, p in reversed(self.procs):  # slurmd, slurmctld, munged
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(20)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
            codes[name] = p.returncode
        self.procs = []
        killed = self.strays()
        for pid in killed:
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:
                pass
        return codes, killed


def sbatch(cl, args, cwd, env):
    r = subprocess.run(["sbatch", "--parsable"] + args, capture_output=True, text=True, cwd=cwd,
                       env=env)
    if r.returncode != 0:
        raise RuntimeError(f"sbatch {' '.join(args)}: {r.stderr.strip()}")
    return r.stdout.strip().split(";")[0]


def ledger(runs, name):
    try:
        rows = open(os.path.join(runs, "sweep", "walltime.tsv")).read().splitlines()[1:]
    except OSError:
        return []
    return [r.split("\t") for r in rows if r.split("\t")[0] == name]


def main():
    missing = [p for p in PROGRAMS if not shutil.which(p)]
    if missing:
        print(f"test_slurm: SKIPPED: {' '.join(missing)} not installed (scripts/deps.sh installs "
              "Debian's slurmctld, slurmd, slurm-client and munge)")
        sys.exit(SKIP)
    for cmd in (["munged", "--version"], ["slurmd", "-C"], ["slurmctld", "-V"]):
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            print(f"test_slurm: SKIPPED: `{' '.join(cmd)}` cannot run here (rc {r.returncode}): "
                  f"{(r.stderr or r.stdout).strip()[:300]}")
            sys.exit(SKIP)
    # slurmd 22.05 initialises its cgroup plugin whatever the proctrack and task plugins are, and
    # stops without a cgroup filesystem (a bare chroot has none)
    if not os.path.ismount("/sys/fs/cgroup"):
        print("test_slurm: SKIPPED: no cgroup filesystem on /sys/fs/cgroup, without which slurmd "
              "(Slurm 22.05) cannot start; mount one (or run on a machine with systemd) to test")
        sys.exit(SKIP)
    lmp = find_lmp()
    csd = os.environ.get("SILO_CSD") or shutil.which("csd")
    c = Checks("test_slurm")
    root = workdir("silo-slurm-")
    c.cleanup.append(root)
    cl = Cluster(os.path.join(root, "cluster"))

    def on_term(signum, frame):
        raise SystemExit(f"test_slurm: signal {signum}: stopping the cluster")

    signal.signal(signal.SIGTERM, on_term)
    try:
        up = cl.start()
        c.check(bool(up), f"one-node cluster up in {cl.root}: node "
                f"{cl.query(['sinfo', '-h', '-o', '%n %T %c CPUs'])}")
        if not up:
            for f in ("munged.out", "slurmctld.out", "slurmd.out"):
                print(f"--- {f}\n" + open(cl.path("log", f)).read()[-2000:])
            c.done()
        run_grid(c, cl, root, lmp, csd)
    finally:
        codes, killed = cl.stop()
    # a daemon that was still running when asked to stop exits on SIGTERM (-15 or 0)
    c.check(len(codes) == 3 and all(v in (0, -signal.SIGTERM) for v in codes.values())
            and not killed and wait_until(lambda: not cl.strays(), 10, 0.2) is not None,
            f"munged, slurmctld and slurmd stopped ({codes}); no job process left behind "
            f"({len(killed)} had to be killed)")
    c.done()


def mid_run(d):
    """The scene in d has written a restart file and is not done: inside its discharge."""
    return (os.path.isdir(d) and not os.path.exists(os.path.join(d, "scene.done")) and
            any(f.startswith("scene.restart.") and f.endswith(".vars") for f in os.listdir(d)))


def continued(c, runs, name, label):
    """Two invocations: the first stopped mid-run, the second resumed from its restart."""
    inv = ledger(runs, name)
    reached = int(inv[0][6]) if inv and inv[0][6].isdigit() else -1
    c.check(len(inv) == 2 and inv[1][5].isdigit() and 0 < int(inv[1][5]) <= reached
            and inv[1][8].startswith("done"),
            f"{label}: resumed from the restart at step {inv[1][5] if len(inv) > 1 else '?'} (the "
            f"stopped run had reached step {reached}) and finished: {[l[8] for l in inv]}")
    header, _, rows = read_series(os.path.join(runs, name, "scene.series.txt"))
    steps = [int(r[0]) for r in rows]
    c.check(bool(rows) and steps[0] == 0 and len({b - a for a, b in zip(steps, steps[1:])}) == 1
            and all(b[COL["count"]] >= a[COL["count"]] for a, b in zip(rows, rows[1:]))
            and sum(h.startswith("# Time-averaged") for h in header) == 1,
            f"{label}: one continuous series, {len(rows)} rows every {steps[1] - steps[0]} steps "
            f"to t = {rows[-1][COL['time']] if rows else '?'}, counts never decreasing")


def run_grid(c, cl, root, lmp, csd):
    grid = os.path.join(root, "grid.tsv")
    with open(grid, "w") as f:
        f.write("index\tshape\tW\tL\tseed\tvars\n")
        for i, sh, W, L, seed, v in ROWS:
            f.write(f"{i}\t{sh}\t{W}\t{L}\t{seed}\t{VARS} {v}\n")
    runs = os.path.join(root, "runs")
    os.makedirs(os.path.join(runs, "slurm"))  # the script's --output=runs/slurm/...
    env = dict(cl.env, SILO_REPO=REPO, RUNS=runs, SELECT=f"--grid {grid}", SILO_LMP=lmp)
    names = [scene_name(sh, W, L, seed) for _, sh, W, L, seed, _ in ROWS]
    dirs = [os.path.join(runs, n) for n in names]

    array = sbatch(cl, [f"--array=1-{len(ROWS)}", SBATCH], root, env)
    print(f"array job {array}: {len(ROWS)} tasks on {cl.query(['sinfo', '-h', '-o', '%c'])} CPUs")

    # scancel: the task ends CANCELLED (its SIGTERM must not requeue it) and the runner books it
    k, task = CANCELLED, f"{array}_{CANCELLED}"
    caught = wait_until(lambda: mid_run(dirs[k - 1]), 600)
    subprocess.run(["scancel", task], env=cl.env, check=False)
    gone = wait_until(lambda: not cl.query(["squeue", "-h", "-j", task]), 120)
    state = cl.job(task).get("JobState")
    inv = ledger(runs, names[k - 1])
    c.check(bool(caught) and bool(gone) and state == "CANCELLED"
            and not os.path.exists(os.path.join(dirs[k - 1], "scene.done")),
            f"task {k} ({names[k - 1]}) cancelled by scancel mid-discharge, after a restart "
            f"file: state {state}, not requeued")
    c.check(len(inv) == 1 and inv[0][8] == "unfinished"
            and not os.path.exists(os.path.join(dirs[k - 1], "scene.lock")),
            f"task {k}: the runner stopped LAMMPS and booked the invocation "
            f"({[l[8] for l in inv]} at step {[l[6] for l in inv]}); lock released")
    again = sbatch(cl, [f"--array={k}", SBATCH], root, env)
    print(f"resubmitted task {k} as job {again}_{k}")

    # the time limit's warning, as Slurm sends it (--signal=B:USR1@120): the task requeues itself
    r, rtask = REQUEUED, f"{array}_{REQUEUED}"
    caught = wait_until(lambda: mid_run(dirs[r - 1]), 600)
    subprocess.run(["scancel", "--batch", "--signal=USR1", rtask], env=cl.env, check=False)
    requeued = wait_until(lambda: len(ledger(runs, names[r - 1])) == 1
                          and cl.job(rtask).get("JobState") == "PENDING", 120)
    j = cl.job(rtask)
    c.check(bool(caught) and bool(requeued) and j.get("Restarts") == "1",
            f"task {r} ({names[r - 1]}): SIGUSR1 (time limit) mid-discharge: stopped, requeued "
            f"itself (state {j.get('JobState')}, restarts {j.get('Restarts')}, "
            f"{[l[8] for l in ledger(runs, names[r - 1])]})")
    # a requeued job waits before it is eligible again; the test does not
    subprocess.run(["scontrol", "update", f"JobId={rtask}", "StartTime=now"], env=cl.env,
                   check=False)

    tables = sbatch(cl, [f"--dependency=afterany:{array}:{again}", "--job-name=silocsd-tables",
                         f"--output={runs}/slurm/tables-%j.out", "--wrap",
                         f"python3 {SWEEP} --analysis-only --grid {grid} --runs {runs} --csd "
                         f"{csd}"], root, env)
    print(f"tables job {tables} after jobs {array} and {again}")
    done = wait_until(cl.queue_empty, 900, 2)
    c.check(bool(done), f"queue empty: every job ended ({cl.query(['squeue', '-h'])})")

    for i, name in enumerate(names, 1):
        jid = f"{again}_{i}" if i == CANCELLED else f"{array}_{i}"
        j = cl.job(jid)
        kv = read_kv(os.path.join(dirs[i - 1], "scene.done")) \
            if os.path.exists(os.path.join(dirs[i - 1], "scene.done")) else {}
        outs = sorted(f for f in os.listdir(os.path.join(runs, "slurm"))
                      if f.startswith("silocsd-") and f.endswith(f"_{i}.out"))
        ok = c.check(j.get("JobState") == "COMPLETED" and j.get("ExitCode") == "0:0" and kv
                     and len(outs) == (2 if i == CANCELLED else 1),
                     f"task {i} (job {jid}, {name}): {j.get('JobState')} exit "
                     f"{j.get('ExitCode')}, scene.done status {kv.get('status')} at t = "
                     f"{kv.get('time')}, {kv.get('counted')} counted; output {outs}")
        if not ok:  # what the task and its scene said, for the diagnosis
            for f in outs:
                print(f"--- {f}:\n" + open(os.path.join(runs, "slurm", f)).read()[-1500:])
            for f in ("scene.stderr", "scene.failed", "scene.progress.txt"):
                p = os.path.join(dirs[i - 1], f)
                if os.path.exists(p):
                    print(f"--- {name}/{f}:\n" + open(p).read()[-1500:])
    continued(c, runs, names[CANCELLED - 1], f"task {CANCELLED} (cancelled, resubmitted)")
    continued(c, runs, names[REQUEUED - 1], f"task {REQUEUED} (requeued itself)")

    j = cl.job(tables)
    adir = os.path.join(runs, "analysis")
    table = os.path.join(adir, "runs.csv")
    lines = open(table).read().splitlines() if os.path.exists(table) else []
    plots = os.listdir(os.path.join(adir, "plots")) if os.path.isdir(os.path.join(adir, "plots")) \
        else []
    c.check(j.get("JobState") == "COMPLETED" and j.get("ExitCode") == "0:0"
            and len(lines) == 1 + len(ROWS)
            and all(os.path.exists(os.path.join(adir, f)) for f in ("csd.md", "csd.json"))
            and any(f.startswith("q_dfdt_vs_L_") for f in plots),
            f"tables job {tables} after the array: {j.get('JobState')} exit {j.get('ExitCode')}, "
            f"runs.csv with {max(len(lines) - 1, 0)} scenes, csd.md, csd.json, "
            f"{len(plots)} plot files")
    if j.get("ExitCode") != "0:0":
        for f in os.listdir(os.path.join(runs, "slurm")):
            if f.startswith("tables-"):
                print(open(os.path.join(runs, "slurm", f)).read()[-2000:])


if __name__ == "__main__":
    main()
