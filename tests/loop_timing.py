"""The wall time of the test loop (``make test``), recorded for ``make bench``'s budget line.

At the end of a *full* run of tests/ (what `make test` runs: every test of the directory but
tests/mutation, which `make mutation-check` runs; no node ids, no -k/-m, no --deselect, no other
--ignore, no --lf/--sw, not stopped early by -x/--maxfail) the controlling process
(not an xdist worker) writes build/timings/test-loop.json (``runtime.timing.TEST_LOOP_RECORD``):
the wall time from pytest's start to the end of the session, the date, the numbers of tests and
failures, the exit status, the numerical environment, the git commit, the load average and the
machine summary.  A run of a subset records nothing, so the bench never reports the time of a
partial loop as the loop's."""
from __future__ import annotations

import datetime
import json
import os
import subprocess
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TESTS = ROOT / "tests"
#: the directories `make test` leaves out (Makefile, target test: --ignore=tests/mutation)
MAKE_TEST_IGNORES = frozenset({TESTS / "mutation"})

#: set at pytest_configure of the controlling process
_START = {}


def start(config):
    if not hasattr(config, "workerinput"):
        _START["t"] = time.perf_counter()
        _START["load"] = _load()


def _load():
    try:
        return round(os.getloadavg()[0], 2)
    except (OSError, AttributeError):
        return None


def is_full_run(config, session=None):
    """True for a run of every test of tests/ in the controlling process (module docstring)."""
    if hasattr(config, "workerinput"):
        return False
    o = config.option
    for name in ("keyword", "markexpr"):
        if getattr(o, name, None):
            return False
    for name in ("deselect", "ignore_glob", "lf", "stepwise"):
        if getattr(o, name, None):
            return False
    base = Path(str(config.invocation_params.dir))
    try:
        ignored = {(base / p).resolve() for p in (getattr(o, "ignore", None) or [])}
    except OSError:
        return False
    if not ignored <= MAKE_TEST_IGNORES:
        return False
    if getattr(o, "exitfirst", False) or (getattr(o, "maxfail", 0) or 0) > 0:
        return False
    args = list(config.args)
    if not args or any("::" in a for a in args):
        return False
    try:
        paths = {(base / a).resolve() for a in args}
    except OSError:
        return False
    if paths != {TESTS}:
        return False
    return session is None or not (session.shouldstop or session.shouldfail)


def _git_commit():
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True,
                              text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=ROOT,
                               capture_output=True, text=True, timeout=10).stdout.strip()
        return (head + ("+dirty" if dirty else "")) or None
    except (OSError, subprocess.SubprocessError):
        return None


def record(session, exitstatus):
    """Write the record at the end of a full run (see the module docstring)."""
    config = session.config
    if "t" not in _START or not is_full_run(config, session) or int(exitstatus) not in (0, 1):
        return None
    wall = time.perf_counter() - _START["t"]
    stats = getattr(config.pluginmanager.get_plugin("terminalreporter"), "stats", {}) or {}
    counts = {k: len([r for r in stats.get(k, []) if getattr(r, "when", "call") in ("call", "setup")])
              for k in ("passed", "failed", "skipped", "error", "xfailed", "xpassed")}
    from runtime.timing import TEST_LOOP_RECORD, machine_summary
    from tests.numerical_environments import describe
    rec = {
        "wall_s": round(wall, 2),
        "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds"),
        "tests": sum(counts[k] for k in ("passed", "failed", "skipped", "xfailed", "xpassed")),
        "counts": counts,
        "exitstatus": int(exitstatus),
        "workers": getattr(config.option, "numprocesses", None),
        "command": "pytest " + " ".join(config.invocation_params.args),
        "environment": describe(),
        "commit": _git_commit(),
        "load_start": _START.get("load"),
        "load_end": _load(),
        "machine": machine_summary(),
    }
    path = Path(TEST_LOOP_RECORD)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(rec, indent=2, sort_keys=True) + "\n")
    os.replace(tmp, path)
    return rec
