"""testbed.sweep: a sweep file's runs with Python methods beside its own, in one process
or several (spawned: the engine has threads, so workers are never forked), writing what
`testbed sweep run` writes."""
import concurrent.futures
import multiprocessing
import os
import pickle
import sys
import shutil
from pathlib import Path

from . import _testbed


def _methods_list(methods):
    out = []
    for name, law in (methods or {}).items():
        if not isinstance(name, str):
            raise TypeError("sweep(methods=...): method names are strings, not %r" % (name,))
        out.append((name, law))
    return out


def _shard_worker(args):
    path, methods, out, shard, resume = args
    return _testbed._sweep_run(path, methods, out, 1, shard, resume, False)


def sweep(path, methods=None, out=None, jobs=1, shard=None, resume=False, plots=True):
    """Runs the sweep file `path` with `methods` ({name: callable or class}) added to its
    own, into `out` (default out/sweep-<name>): results.csv, timings.csv, sweep.json,
    summary.json and plots/ as `testbed sweep run` writes them (the same bytes without
    Python methods). `jobs` processes (each method's callable must then be importable by
    its module path: defined at a module's top level, and under `if __name__ ==
    "__main__":` in a script); `shard` "K/N" runs only the runs with index mod N = K (with
    jobs=1); `resume` finishes a stopped sweep in its own directory. Returns a dict: name,
    runs, resumed, ran, wall_s."""
    path = os.fspath(path)
    listed = _methods_list(methods)
    if out is None:
        out = str(Path("out") / ("sweep-" + _sweep_name(path)))
    out = os.fspath(out)
    if jobs < 1:
        raise ValueError("sweep(jobs=%r): at least 1" % (jobs,))
    if jobs == 1:
        return _testbed._sweep_run(path, listed, out, 1, shard or "0/1", resume, plots)
    if shard is not None:
        raise ValueError("sweep(jobs=%d, shard=%r): run a shard in one process, or the whole sweep in several" %
                         (jobs, shard))
    return _run_in_processes(path, listed, out, jobs, resume, plots)


def _sweep_name(path):
    return _testbed._sweep_name(path)


def _check_importable(listed, jobs):
    """Refuses what spawned workers could not import, before any starts."""
    if multiprocessing.parent_process() is not None:
        raise _testbed.InputError("sweep(jobs=%d) in a worker process: a script that calls it must do so under "
                                  "`if __name__ == \"__main__\":` (the workers import the script)" % jobs)
    main = sys.modules.get("__main__")
    for name, law in listed:
        module = getattr(law, "__module__", None) or type(law).__module__
        if module == "__main__" and not getattr(main, "__file__", None):
            raise _testbed.InputError("sweep(jobs=%d): method %r is defined in a script without a file (python -c, "
                                      "stdin, a notebook): workers cannot import it; put it in a module, or use "
                                      "jobs=1" % (jobs, name))
    try:
        pickle.dumps(listed)
    except Exception as e:
        raise _testbed.InputError("sweep(jobs=%d): the methods cannot be sent to worker processes (%s): define them "
                                  "at the top level of a module, or use jobs=1" % (jobs, e)) from None


def _run_in_processes(path, listed, out, jobs, resume, plots):
    # The shards go into a hidden sibling of `out` that this call makes (or, resuming,
    # finds) and removes once merged; the merge writes `out` as the unsharded sweep does.
    target = Path(out)
    if resume and (target / "sweep.json").exists():  # merged already, or run in one process
        return _testbed._sweep_run(path, listed, out, 1, "0/1", True, plots)
    # Everything that can be refused is refused before a worker starts: the methods (loaded
    # with the sweep, and sent to the workers), and a results directory in the way.
    _testbed._sweep_check(path, listed)
    _check_importable(listed, jobs)
    if target.exists() and (not target.is_dir() or any(target.iterdir())):
        raise _testbed.InputError("%s is not a new or empty directory: a sweep writes only into one" % out)
    parts = target.parent / (".%s.testbed-jobs" % target.name)
    if parts.exists():
        if not resume:
            raise _testbed.InputError("%s holds the shards of an unfinished sweep into %s: resume=True finishes "
                                      "it, or remove it" % (parts, out))
        other = sorted(p.name for p in parts.iterdir() if not p.name.endswith("-of-%d" % jobs))
        if other:
            raise _testbed.InputError("%s holds shards of another jobs count (%s): resume with the jobs it was "
                                      "run with" % (parts, ", ".join(other)))
    parts.mkdir(parents=True, exist_ok=resume)
    shard_dirs = [str(parts / ("%d-of-%d" % (k, jobs))) for k in range(jobs)]
    tasks = [(path, listed, shard_dirs[k], "%d/%d" % (k, jobs), resume and Path(shard_dirs[k]).exists())
             for k in range(jobs)]
    # concurrent.futures, not multiprocessing.Pool: a worker that dies (cannot import a
    # method, runs out of memory) is an error here, never a wait without end.
    context = multiprocessing.get_context("spawn")
    try:
        with concurrent.futures.ProcessPoolExecutor(max_workers=jobs, mp_context=context) as pool:
            reports = list(pool.map(_shard_worker, tasks))
    except concurrent.futures.process.BrokenProcessPool as e:
        raise _testbed.RunError("sweep(jobs=%d): a worker process died (%s); the shards done are kept in %s: "
                                "resume=True finishes them" % (jobs, e, parts)) from None
    _testbed._sweep_merge(shard_dirs, out, plots)
    for d in shard_dirs:
        shutil.rmtree(d)
    parts.rmdir()
    return {"name": reports[0]["name"], "runs": sum(r["runs"] for r in reports),
            "resumed": sum(r["resumed"] for r in reports), "ran": sum(r["ran"] for r in reports),
            "wall_s": max(r["wall_s"] for r in reports)}
