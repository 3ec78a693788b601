"""A cache, under build/test-cache/, of data that tests compute and then only read: boundary
points found by root finding, for instance.  A value is computed at test time the first time and
whenever its key changes (the key names everything it depends on: the hash of the generated
module it was computed from, the test's own search parameters), then read back.

Never written while a mutant is active (mutation testing: ``MUTANT_UNDER_TEST`` names a mutant),
so that points are always those of the unmutated code; a mutant reads the points the unmutated
code found and is judged on them.  JSON only (floats round-trip exactly as repr)."""
from __future__ import annotations

import hashlib
import json
import os
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[1]
FOLDER = ROOT / "build" / "test-cache"


def file_hash(*paths) -> str:
    h = hashlib.sha256()
    for p in paths:
        h.update(pathlib.Path(ROOT, p).read_bytes())
    return h.hexdigest()


def _under_mutant() -> bool:
    return "__mutmut_" in os.environ.get("MUTANT_UNDER_TEST", "")


def cached(name: str, key, compute):
    """compute() (JSON-serialisable), stored as build/test-cache/<name>.json with ``key`` (any
    JSON value); read back while the stored key equals ``key``."""
    path = FOLDER / f"{name}.json"
    key = json.loads(json.dumps(key))
    try:
        stored = json.loads(path.read_text())
        if stored.get("key") == key:
            return stored["value"]
    except (OSError, ValueError, KeyError):
        pass
    value = json.loads(json.dumps(compute()))
    if not _under_mutant():
        FOLDER.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(json.dumps({"key": key, "value": value}))
        os.replace(tmp, path)
    return value
