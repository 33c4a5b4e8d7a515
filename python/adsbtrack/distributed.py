"""adsbtrack's independent tasks on many cores or many machines, on Dask distributed.

Two kinds of work are made of independent tasks, each writing its own deterministic file:
  - ``adsbtrack study``: simulations, per-flight oracles, joint fits, trainings, per-flight
    scoring (the task graph is what ``adsbtrack study ... --list_tasks`` prints, each task runs
    as ``adsbtrack study ... --task=ID``, and ``--merge_only`` merges);
  - dataset-wide tuning: one ``adsbtrack tune`` per flight of a dataset or per recording, one
    parameters JSON each, then a summary table (``summary.json``, ``summary.md``).

Either runs on one of three executors, with the same task outputs and the same merge:
  - this machine's cores, without Dask (``jobs``: tasks side by side);
  - a Dask ``LocalCluster`` of worker processes (``local_cluster``);
  - a running Dask scheduler (``scheduler="tcp://host:8786"``) and its workers.

Every task is idempotent: a task whose output exists is not run again, so a rerun after
completion submits nothing, and an interrupted run resumes. A task that fails is retried
(``retries``); a task whose worker is lost is run again on another (Dask's scheduler does
that). The merge refuses an incomplete set and names what is missing.

Workers run the ``adsbtrack`` executable installed beside this package (or ``$ADSBTRACK_BINARY``)
and read and write the output folder: it must be on a file system the client and every
worker share (NFS, a cluster's scratch space), at the same path.

From the command line::

    python3 -m adsbtrack.distributed study --scheduler=tcp://host:8786 -- --out=/shared/study
    python3 -m adsbtrack.distributed study --local_cluster=2 -- --out=OUT --quick
    python3 -m adsbtrack.distributed tune --dataset=data/uav10/dataset.json --out=OUT
    python3 -m adsbtrack.distributed tune --objective=likelihood --inputs=recordings/ --out=OUT
"""

import argparse
import concurrent.futures
import ctypes
import glob
import hashlib
import json
import os
import signal
import subprocess
import sys
import time

from . import _paths

__all__ = ["binary", "run_study", "tune_flights", "study_tasks", "TaskFailed"]

# The suffixes of the recordings `tune_flights` takes from a directory.
RECORDING_SUFFIXES = (".csv", ".sbs", ".txt")


class TaskFailed(RuntimeError):
    """A task exited with an error on every try; the message holds its command and stderr."""


def binary(path=None):
    """The adsbtrack executable: `path`, else $ADSBTRACK_BINARY, else the one installed with
    this package (P/bin/adsbtrack beside P/lib/python3/dist-packages/adsbtrack)."""
    candidate = path or os.environ.get("ADSBTRACK_BINARY") or os.path.normpath(
        os.path.join(os.path.dirname(os.path.abspath(__file__)), _paths.BINARY_FROM_PACKAGE))
    if not (os.path.isfile(candidate) and os.access(candidate, os.X_OK)):
        raise FileNotFoundError("adsbtrack executable not found at " + candidate +
                                " (install the package, or set ADSBTRACK_BINARY)")
    return candidate


def _die_with_parent():
    """In the child, before exec: SIGKILL when the worker that started it dies, so a lost
    worker's task does not run on beside its retry (Linux prctl PR_SET_PDEATHSIG)."""
    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)
    except (OSError, AttributeError):
        pass


def _run(command, what):
    """Runs one task's command on the worker; TaskFailed with its stderr unless it exits 0."""
    process = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                             text=True, preexec_fn=_die_with_parent)
    if process.returncode != 0:
        tail = "\n".join(process.stderr.strip().splitlines()[-5:])
        raise TaskFailed(what + ": exit " + str(process.returncode) + ": " + " ".join(command) +
                         "\n" + tail)
    return what


def _study_task(executable, study_args, task_id):
    return _run([binary(executable), "study", *study_args, "--task=" + task_id], task_id)


def _tune_task(executable, tune_args, input_path, output_path):
    if os.path.exists(output_path):
        return output_path
    return _run([binary(executable), "tune", "--input=" + input_path, "--output=" + output_path,
                 *tune_args], output_path)


class _LocalExecutor:
    """Tasks side by side on this machine's cores, without Dask."""

    def __init__(self, jobs, retries):
        self._pool = concurrent.futures.ThreadPoolExecutor(max_workers=jobs)
        self._retries = retries

    def submit(self, key, function, *args):
        def attempt():
            for remaining in range(self._retries, -1, -1):
                try:
                    return function(*args)
                except TaskFailed:
                    if remaining == 0:
                        raise
        return self._pool.submit(attempt)

    @staticmethod
    def wait_first(futures):
        done, _ = concurrent.futures.wait(futures, return_when=concurrent.futures.FIRST_COMPLETED)
        return done

    def close(self):
        self._pool.shutdown(wait=True)


class _DaskExecutor:
    """Tasks on a Dask distributed client: a scheduler by address or a LocalCluster."""

    def __init__(self, retries, scheduler=None, local_cluster=None, client=None):
        import distributed  # Debian python3-distributed; only needed on this path
        self._distributed = distributed
        self._retries = retries
        self._own = client is None
        self._cluster = None
        if client is None:
            if scheduler:
                client = distributed.Client(scheduler)
            else:
                self._cluster = distributed.LocalCluster(
                    n_workers=local_cluster, threads_per_worker=1, processes=True,
                    dashboard_address=None)
                client = distributed.Client(self._cluster)
        self.client = client

    def submit(self, key, function, *args):
        return self.client.submit(function, *args, key=key, retries=self._retries, pure=False)

    def wait_first(self, futures):
        return self._distributed.wait(list(futures), return_when="FIRST_COMPLETED").done

    def close(self):
        if self._own:
            self.client.close()
            if self._cluster is not None:
                self._cluster.close()


def _executor(jobs=None, scheduler=None, local_cluster=None, client=None, retries=2):
    if client is not None or scheduler or local_cluster:
        return _DaskExecutor(retries, scheduler=scheduler, local_cluster=local_cluster,
                             client=client)
    return _LocalExecutor(jobs or os.cpu_count() or 1, retries)


def _run_graph(executor, tasks, submit, log):
    """Runs `tasks` ({"id", "after"}, each after those it reads) on `executor`: a task is
    submitted once every task it reads is done. Returns the ids run; raises TaskFailed (after
    the tasks in flight end) when one failed on every try."""
    pending = list(tasks)
    done = set()
    running = {}
    failure = None
    started = time.monotonic()
    while pending or running:
        if failure is None:
            ready = [t for t in pending if all(a in done for a in t["after"])]
            for task in ready:
                pending.remove(task)
                running[submit(task)] = task["id"]
        if not running:
            if failure is None and pending:
                raise TaskFailed("tasks wait for tasks that are not in the graph: " +
                                 ", ".join(t["id"] for t in pending[:5]))
            break
        for future in executor.wait_first(running.keys()):
            task_id = running.pop(future)
            try:
                future.result()
            except Exception as error:  # noqa: BLE001 (reported with the task's id below)
                failure = failure or error
                log("failed: " + task_id + ": " + str(error))
                continue
            done.add(task_id)
            log("done %d/%d: %s (%.0f s)" % (len(done), len(done) + len(pending) + len(running),
                                            task_id, time.monotonic() - started))
    if failure is not None:
        raise failure
    return sorted(done)


def _key(prefix, identity, task_id):
    """A Dask key that names the task and tells studies and datasets apart."""
    digest = hashlib.sha1("\0".join(identity).encode()).hexdigest()[:12]
    return prefix + "-" + digest + "-" + task_id


def study_tasks(study_args, executable=None):
    """The study's task graph, as ``adsbtrack study ARGS --list_tasks`` prints it (this writes
    or checks OUT/study-config.json, so a folder of another study is refused here)."""
    output = subprocess.run([binary(executable), "study", *study_args, "--list_tasks"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if output.returncode != 0:
        raise ValueError(output.stderr.strip() or "adsbtrack study --list_tasks failed")
    return json.loads(output.stdout)


def run_study(study_args, *, jobs=None, scheduler=None, local_cluster=None, client=None,
              retries=2, executable=None, log=None):
    """Runs every missing task of ``adsbtrack study`` with `study_args` (its flags, e.g.
    ``["--out=/shared/s", "--quick"]``) on the chosen executor, then the merge on this machine.
    Returns the ids of the tasks that ran; when none had to and the merge's outputs exist,
    nothing is run or written."""
    log = log or (lambda line: print("study: " + line, file=sys.stderr, flush=True))
    study_args = list(study_args)
    listing = study_tasks(study_args, executable)
    missing = [t for t in listing["tasks"] if not t["done"]]
    log("%d of %d tasks to run in %s" % (len(missing), len(listing["tasks"]), listing["out"]))
    ran = []
    if missing:
        executor = _executor(jobs, scheduler, local_cluster, client, retries)
        try:
            identity = [listing["out"], *study_args]
            ran = _run_graph(
                executor, [{"id": t["id"], "after": [a for a in t["after"]
                                                     if a in {m["id"] for m in missing}]}
                           for t in missing],
                lambda t: executor.submit(_key("adsbtrack-study", identity, t["id"]),
                                          _study_task, executable, study_args, t["id"]),
                log)
        finally:
            executor.close()
    merged = [os.path.join(listing["out"], name)
              for name in ("study.json", "study-times.json", "study.md")]
    if not ran and all(os.path.exists(path) for path in merged):
        return ran  # complete and merged: nothing to do
    merge = subprocess.run([binary(executable), "study", *study_args, "--merge_only"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if merge.returncode != 0:
        raise TaskFailed("merge: " + merge.stderr.strip())
    return ran


def _dataset_flights(dataset):
    """(name, path) of every flight of a dataset manifest, and its central meridian."""
    with open(dataset, encoding="utf-8") as f:
        manifest = json.load(f)
    base = os.path.dirname(os.path.abspath(dataset))
    flights = [(os.path.splitext(os.path.basename(flight["file"]))[0],
                os.path.join(base, flight["file"])) for flight in manifest["flights"]]
    meridian = manifest.get("projection", {}).get("central_meridian_deg")
    return flights, meridian


def _recordings(inputs):
    """(name, path) of every recording in `inputs` (files, or directories read for *.csv,
    *.sbs and *.txt), sorted by path; ValueError when none is found. Two with one file name
    are both kept: tune --list_outputs names their fits apart."""
    paths = []
    for item in inputs:
        if os.path.isdir(item):
            paths += [p for p in sorted(glob.glob(os.path.join(item, "*")))
                      if p.endswith(RECORDING_SUFFIXES) and os.path.isfile(p)]
        elif os.path.isfile(item):
            paths.append(item)
        else:
            raise ValueError(item + ": no such file or directory")
    if not paths:
        raise ValueError("no recordings in " + ", ".join(inputs))
    unique = sorted({os.path.abspath(path) for path in paths})
    return [(os.path.splitext(os.path.basename(path))[0], path) for path in unique]


def _tune_outputs(executable, paths, out_dir):
    """[(name, input, output)] of `adsbtrack tune --list_outputs` for `paths` into `out_dir`:
    the one naming rule of per-flight fits (cli/cli_tune.cc); ValueError where the command
    refuses."""
    for path in paths:
        if "," in path:
            raise ValueError(path + ": a comma in a path cannot be passed to tune --input")
    done = subprocess.run([binary(executable), "tune", "--input=" + ",".join(paths),
                           "--out=" + os.path.abspath(out_dir), "--list_outputs"],
                          capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise ValueError(done.stderr.strip().splitlines()[-1] if done.stderr.strip()
                         else "adsbtrack tune --list_outputs failed")
    listing = json.loads(done.stdout)
    return [(o["name"], o["input"], o["output"]) for o in listing["outputs"]]


def _summary_row(name, path):
    with open(path, encoding="utf-8") as f:
        document = json.load(f)
    fit = document.get("comment", {})  # what tune writes about its fit (tuning/tune_job.h)
    row = {"flight": name, "parameters": os.path.basename(path)}
    for key in ("objective", "termination", "iterations", "tracks", "truth_rows",
                "likelihood_steps", "rmse_total_m_before", "rmse_total_m", "final_objective",
                "time_s"):
        if key in fit:
            row[key] = fit[key]
    for key in ("sigma_vw", "sigma_jw", "r_sigma"):
        if key in document:
            row[key] = document[key]
    return row


def _write_atomically(path, text):
    temporary = path + ".tmp." + str(os.getpid())
    with open(temporary, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(temporary, path)


def _summary_markdown(rows, objective):
    lines = ["# adsbtrack tune: " + objective + ", one fit per flight", "",
             "| flight | termination | iterations | RMSE before (m) | RMSE after (m) | "
             "objective | time (s) |",
             "| --- | --- | ---: | ---: | ---: | ---: | ---: |"]

    def number(row, key, digits):
        value = row.get(key)
        return "n/a" if not isinstance(value, (int, float)) else "%.*f" % (digits, value)

    for row in rows:
        lines.append("| %s | %s | %s | %s | %s | %s | %s |" % (
            row["flight"], row.get("termination", "?"), row.get("iterations", "?"),
            number(row, "rmse_total_m_before", 2), number(row, "rmse_total_m", 2),
            number(row, "final_objective", 4), number(row, "time_s", 1)))
    return "\n".join(lines) + "\n"


def tune_flights(out_dir, *, dataset=None, inputs=None, objective="rmse", tune_args=(),
                 jobs=None, scheduler=None, local_cluster=None, client=None, retries=2,
                 executable=None, log=None):
    """`adsbtrack tune` on every flight of `dataset` (a dataset.json: the per-flight oracles
    with objective rmse) or every recording in `inputs` (files or directories; objective
    likelihood needs no truth), one OUT/<flight>.json each (kept when it exists), then
    OUT/summary.json and OUT/summary.md. Each tune runs on one thread (``--threads=1``), so
    the flights are what runs side by side. Returns the summary rows."""
    log = log or (lambda line: print("tune: " + line, file=sys.stderr, flush=True))
    if (dataset is None) == (inputs is None):
        raise ValueError("give dataset (a dataset.json) or inputs (recordings), not both")
    if objective not in ("rmse", "likelihood"):
        raise ValueError("objective must be rmse or likelihood, not " + repr(objective))
    meridian = None
    if dataset is not None:
        flights, meridian = _dataset_flights(dataset)
    else:
        flights = _recordings(inputs)
    os.makedirs(out_dir, exist_ok=True)
    arguments = ["--objective=" + objective, "--threads=1", *tune_args]
    if meridian is not None and not any(a.startswith("--central_meridian_deg") for a in tune_args):
        arguments.append("--central_meridian_deg=" + repr(float(meridian)))
    # The fits' names are the command line's (`tune --list_outputs`): two inputs with one file
    # name get their parent folders in their names, never one fit for both.
    named = _tune_outputs(executable, [path for _, path in flights], out_dir)
    flights = [(name, path) for name, path, _ in named]
    outputs = {name: output for name, _, output in named}
    missing = [(name, path) for name, path in flights if not os.path.exists(outputs[name])]
    log("%d of %d flights to tune into %s" % (len(missing), len(flights), out_dir))
    if missing:
        executor = _executor(jobs, scheduler, local_cluster, client, retries)
        paths = dict(missing)
        identity = [os.path.abspath(out_dir), *arguments]
        try:
            _run_graph(executor, [{"id": name, "after": []} for name, _ in missing],
                       lambda t: executor.submit(_key("adsbtrack-tune", identity, t["id"]),
                                                 _tune_task, executable, arguments,
                                                 paths[t["id"]], outputs[t["id"]]),
                       log)
        finally:
            executor.close()
    rows = [_summary_row(name, outputs[name]) for name, _ in flights]
    summary = {"objective": objective, "tune_args": arguments, "flights": rows}
    _write_atomically(os.path.join(out_dir, "summary.json"), json.dumps(summary, indent=2) + "\n")
    _write_atomically(os.path.join(out_dir, "summary.md"), _summary_markdown(rows, objective))
    return rows


def _executor_arguments(parser):
    group = parser.add_mutually_exclusive_group()
    group.add_argument("--scheduler", help="a Dask scheduler's address, e.g. tcp://host:8786")
    group.add_argument("--local_cluster", type=int, metavar="N",
                       help="a Dask LocalCluster of N worker processes on this machine")
    group.add_argument("--jobs", type=int, metavar="N",
                       help="without Dask: N tasks side by side on this machine (default: "
                            "its cores)")
    parser.add_argument("--retries", type=int, default=2,
                        help="tries again a task that failed, this many times (default 2)")
    parser.add_argument("--binary", help="the adsbtrack executable (default: the installed one)")


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    forwarded = []
    if "--" in argv:
        forwarded = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    parser = argparse.ArgumentParser(
        prog="python3 -m adsbtrack.distributed",
        description="adsbtrack's independent tasks on this machine's cores or on Dask")
    commands = parser.add_subparsers(dest="command", required=True)
    study = commands.add_parser("study", help="adsbtrack study, task by task; its flags after --")
    _executor_arguments(study)
    tune = commands.add_parser("tune", help="adsbtrack tune on every flight; tune's flags after --")
    _executor_arguments(tune)
    source = tune.add_mutually_exclusive_group(required=True)
    source.add_argument("--dataset", help="a dataset.json: every flight's oracle (rmse)")
    source.add_argument("--inputs", nargs="+", help="recordings (files or directories)")
    tune.add_argument("--objective", choices=("rmse", "likelihood"), default="rmse")
    tune.add_argument("--out", required=True, help="the folder of the per-flight JSON files")
    args = parser.parse_args(argv)
    executor = {"jobs": args.jobs, "scheduler": args.scheduler,
                "local_cluster": args.local_cluster, "retries": args.retries,
                "executable": args.binary}
    try:
        if args.command == "study":
            if not forwarded:
                parser.error("study: give adsbtrack study's flags after --, e.g. -- --out=DIR")
            run_study(forwarded, **executor)
        else:
            tune_flights(args.out, dataset=args.dataset, inputs=args.inputs,
                         objective=args.objective, tune_args=forwarded, **executor)
    except (ValueError, FileNotFoundError) as error:
        print("adsbtrack.distributed: " + str(error), file=sys.stderr)
        return 2
    except TaskFailed as error:
        print("adsbtrack.distributed: " + str(error), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
