#!/usr/bin/python3
"""sacnav experiment --slurm against a real Slurm (Debian's slurm-wlm and munge).

Starts a single-node cluster of its own in a temporary folder: its own munge key and socket, a
slurm.conf with its own state and spool folders, ports, PID files, proctrack/linuxproc, task/none,
this host as the one node with its CPU count and memory. Runs munged, slurmctld and slurmd as its
own processes (SLURM_CONF points at its file), then:
  1. submits a tiny grid with --slurm, waits for the array and the report job, and checks that
     every run finished exactly once and the report exists;
  2. submits a longer one-run grid, cancels its task mid-run (scancel), resubmits, and checks that
     the run resumed from its checkpoint (rows before the cancel unchanged, budget complete).
Stops the daemons by their PIDs and removes its folders, also on failure or SIGTERM.

Usage: slurm_cluster_test.py SACNAV_PROGRAM
"""
import ctypes
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

SACNAV = os.path.abspath(sys.argv[1])
started = time.time()
tmp = tempfile.mkdtemp(prefix="sacnav_slurm_")
daemons = []  # (name, Popen)


def log(message):
    print(f"[{time.time() - started:6.1f} s] {message}", flush=True)


def fail(message):
    raise AssertionError(message)


def on_term(signum, frame):
    raise SystemExit(f"signal {signum}")


signal.signal(signal.SIGTERM, on_term)
signal.signal(signal.SIGINT, on_term)


def free_ports(count):
    sockets, ports = [], []
    for _ in range(count):
        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        sockets.append(s)
        ports.append(s.getsockname()[1])
    for s in sockets:
        s.close()
    return ports


def env():
    e = dict(os.environ)
    e["SLURM_CONF"] = os.path.join(tmp, "slurm.conf")
    for key in list(e):
        if key.startswith("SLURM_") and key != "SLURM_CONF":
            del e[key]  # a test run inside a Slurm job must not inherit its job's variables
    return e


def run(args, check=True, **kwargs):
    result = subprocess.run(args, env=env(), capture_output=True, text=True, **kwargs)
    if check and result.returncode != 0:
        fail(f"{' '.join(args)} exited {result.returncode}:\n{result.stdout}\n{result.stderr}")
    return result


def die_with_parent():
    """In the daemon before exec: SIGTERM when this test dies, even by SIGKILL (a CTest timeout)."""
    libc = ctypes.CDLL(None, use_errno=True)
    libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG


def start(name, args):
    out = open(os.path.join(tmp, name + ".out"), "w")
    p = subprocess.Popen(args, env=env(), stdout=out, stderr=subprocess.STDOUT,
                         preexec_fn=die_with_parent)
    daemons.append((name, p))
    return p


def stop_daemons():
    for name, p in reversed(daemons):
        if p.poll() is None:
            p.terminate()
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def dump_logs():
    job_logs = []
    for folder, _, files in os.walk(os.path.join(tmp, "runs")):
        job_logs += [os.path.join(folder, f) for f in files
                     if folder.endswith(os.path.join("slurm", "logs"))]
    for name in ["munged.log", "slurmctld.log", "slurmd.log"] + sorted(job_logs):
        path = os.path.join(tmp, name)
        if os.path.exists(path):
            with open(path, errors="replace") as f:
                lines = f.readlines()[-25:]
            print(f"--- last lines of {name}:\n" + "".join(lines), flush=True)


def wait_for(what, condition, timeout):
    deadline = time.time() + timeout
    while time.time() < deadline:
        value = condition()
        if value:
            return value
        for name, p in daemons:
            if p.poll() is not None:
                fail(f"{name} exited with {p.returncode} while waiting for {what}")
        time.sleep(0.5)
    fail(f"timed out after {timeout} s waiting for {what}")


def job_states(job):
    """JobState of every record of a job (array tasks included), from scontrol."""
    result = run(["scontrol", "-o", "show", "job", job], check=False)
    states = []
    for line in result.stdout.splitlines():
        for field in line.split():
            if field.startswith("JobState="):
                states.append(field.split("=", 1)[1])
    return states


def job_finished(job):
    states = job_states(job)
    done = {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY"}
    return bool(states) and all(s in done for s in states) and states


def start_cluster():
    host = socket.gethostname().split(".")[0]
    cpus = os.cpu_count()
    with open("/proc/meminfo") as f:
        mem_kb = int(next(l for l in f if l.startswith("MemTotal")).split()[1])
    memory_mb = mem_kb // 1024 - 512
    for folder in ("munge", "state", "spool"):
        os.makedirs(os.path.join(tmp, folder), mode=0o700)
    key = os.path.join(tmp, "munge", "munge.key")
    subprocess.run(["mungekey", "--create", "--keyfile", key], check=True)
    os.chmod(key, 0o400)
    munge_socket = os.path.join(tmp, "munge", "munge.socket")
    start("munged", ["munged", "--foreground", "--force", f"--socket={munge_socket}",
                     f"--key-file={key}", f"--log-file={tmp}/munged.log",
                     f"--pid-file={tmp}/munge/munged.pid", f"--seed-file={tmp}/munge/seed"])
    wait_for("the munge socket", lambda: os.path.exists(munge_socket), 20)
    controller_port, node_port = free_ports(2)
    with open(os.path.join(tmp, "plugstack.conf"), "w"):
        pass
    conf = f"""ClusterName=sacnavtest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={controller_port}
SlurmdPort={node_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={munge_socket}
CredType=cred/munge
StateSaveLocation={tmp}/state
SlurmdSpoolDir={tmp}/spool
SlurmctldPidFile={tmp}/slurmctld.pid
SlurmdPidFile={tmp}/slurmd.pid
SlurmctldLogFile={tmp}/slurmctld.log
SlurmdLogFile={tmp}/slurmd.log
PlugStackConfig={tmp}/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
KillWait=15
MinJobAge=600
InactiveLimit=0
SlurmctldTimeout=60
SlurmdTimeout=60
NodeName={host} NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={memory_mb} State=UNKNOWN
PartitionName=test Nodes={host} Default=YES MaxTime=INFINITE State=UP
"""
    with open(os.path.join(tmp, "slurm.conf"), "w") as f:
        f.write(conf)
    start("slurmctld", ["slurmctld", "-D", "-f", os.path.join(tmp, "slurm.conf")])
    start("slurmd", ["slurmd", "-D", "-N", host, "-f", os.path.join(tmp, "slurm.conf")])

    def node_idle():
        r = run(["sinfo", "-h", "-N", "-o", "%T"], check=False)
        return r.returncode == 0 and r.stdout.strip() in ("idle", "mixed")

    wait_for("the node to be idle", node_idle, 60)
    log(f"cluster up: node {host}, {cpus} CPUs, {memory_mb} MB")


def submit(config, out):
    r = run([SACNAV, "experiment", config, "--out", out, "--slurm", "--cpus-per-task", "1",
             "--time", "0-00:10:00", "--stale-after", "5"])
    ids = dict(line.split("=", 1) for line in r.stdout.splitlines()
               if line.startswith(("array_job=", "report_job=")))
    if "array_job" not in ids or "report_job" not in ids:
        fail(f"no job ids in:\n{r.stdout}")
    log(f"submitted {config}: array {ids['array_job']}, report {ids['report_job']}")
    return ids["array_job"], ids["report_job"]


def history(root, tag):
    path = os.path.join(root, "claims", tag + ".history")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [line.split()[3] for line in f if line.strip()]


def read_lines(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return f.read().splitlines()


TRAIN = ("train: {warmup_steps: 50, eval_every: 0, checkpoint_every: 1, "
         "sac: {hidden: [16, 16], batch_size: 16}, nav: {max_steps: 80}}\n")


def test_grid_runs_once_with_report(out):
    config = os.path.join(tmp, "slurm_grid.yaml")
    with open(config, "w") as f:
        f.write("name: slurm_grid\nalgorithms: [sac]\nscenes: [obstacle_free]\nseeds: [1, 2]\n"
                "baselines: [dwa]\nepisodes: 3\neval_sampled: 1\n" + TRAIN)
    array, report = submit(config, out)
    states = wait_for("the array", lambda: job_finished(array), 180)
    report_states = wait_for("the report job", lambda: job_finished(report), 180)
    root = os.path.join(out, "slurm_grid")
    if set(states) != {"COMPLETED"} or len(states) != 3:
        fail(f"array states {states}; status:\n" +
             run([SACNAV, "experiment", "status", root], check=False).stdout)
    if report_states != ["COMPLETED"]:
        fail(f"report job {report_states}")
    for seed in (1, 2):
        tag = f"sac__obstacle_free__seed-{seed}"
        steps = history(root, tag)
        if steps != ["train", "eval"]:
            fail(f"{tag}: worker starts {steps}, expected one training and one evaluation")
        run_dir = os.path.join(root, "sac", "obstacle_free", f"seed-{seed}")
        if len(read_lines(os.path.join(run_dir, "episodes.csv"))) != 4:
            fail(f"{tag}: episodes.csv does not hold 3 episodes")
    if history(root, "baselines__dwa__obstacle_free") != ["baseline"]:
        fail("the baseline did not run exactly once")
    for name in ("summary.md", "tables.md"):
        if not os.path.exists(os.path.join(root, "report", name)):
            fail(f"report/{name} missing")
    status = run([SACNAV, "experiment", "status", root], check=False)
    if status.returncode != 0 or "3 done" not in status.stdout:
        fail(f"status:\n{status.stdout}")
    log("grid: 3 array tasks, each run once; report written; status all done")


def test_cancelled_task_resumes(out):
    config = os.path.join(tmp, "slurm_resume.yaml")
    with open(config, "w") as f:
        f.write("name: slurm_resume\nalgorithms: [sac]\nscenes: [obstacle_free]\nseeds: [3]\n"
                "episodes: 60\neval_sampled: 0\n" + TRAIN)
    root = os.path.join(out, "slurm_resume")
    run_dir = os.path.join(root, "sac", "obstacle_free", "seed-3")
    episodes = os.path.join(run_dir, "episodes.csv")
    array, report = submit(config, out)
    wait_for("a few training episodes", lambda: len(read_lines(episodes)) >= 6, 120)
    run(["scancel", array])
    wait_for("the cancelled array", lambda: job_finished(array), 60)
    wait_for("the report job after the cancel", lambda: job_finished(report), 120)
    before = read_lines(episodes)
    if len(before) >= 61 or os.path.exists(os.path.join(run_dir, "eval.json")):
        fail("the run finished before it was cancelled; nothing to resume")
    if not os.path.exists(os.path.join(run_dir, "checkpoint", "state.bin")):
        fail("no checkpoint after the cancel")
    log(f"cancelled after {len(before) - 1} episodes; resubmitting")
    array, report = submit(config, out)
    states = wait_for("the resubmitted array", lambda: job_finished(array), 180)
    wait_for("the second report job", lambda: job_finished(report), 180)
    if states != ["COMPLETED"]:
        fail(f"resubmitted array {states}:\n" +
             run([SACNAV, "experiment", "status", root], check=False).stdout)
    after = read_lines(episodes)
    if len(after) != 61:
        fail(f"episodes.csv has {len(after) - 1} episodes after the resume, expected 60")
    kept = len(before) - 2  # the last row may be past the last checkpoint and be redone
    if after[:kept] != before[:kept]:
        fail("rows written before the cancel changed after the resume")
    steps = history(root, "sac__obstacle_free__seed-3")
    if steps != ["train", "resume", "eval"]:
        fail(f"worker starts {steps}, expected train, resume, eval")
    with open(os.path.join(run_dir, "meta.json")) as f:
        if '"resumed_at": []' in f.read():
            fail("meta.json records no resume")
    log(f"resumed from the checkpoint: {kept} rows kept, 60 episodes in all")


def main():
    if os.geteuid() != 0:
        fail("this test runs its own Slurm with SlurmUser=root: run it as root (CI does)")
    for program in ("munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue", "scancel",
                    "scontrol", "sinfo", "srun"):
        if shutil.which(program) is None:
            fail(f"{program} not found: install slurm-wlm and munge (tools/install-deps.sh)")
    start_cluster()
    out = os.path.join(tmp, "runs")
    test_grid_runs_once_with_report(out)
    test_cancelled_task_resumes(out)
    log("passed")


if __name__ == "__main__":
    code = 0
    try:
        main()
    except BaseException as error:  # AssertionError, SystemExit from a signal, anything else
        print(f"FAILED: {error}", flush=True)
        dump_logs()
        code = 1
    finally:
        # Jobs first (their processes are children of slurmd), then the daemons, then the files.
        if any(name == "slurmctld" and p.poll() is None for name, p in daemons):
            subprocess.run(["scancel", "--full", "-u", "root"], env=env(), capture_output=True)
            time.sleep(1)
        stop_daemons()
        shutil.rmtree(tmp, ignore_errors=True)
    sys.exit(code)
