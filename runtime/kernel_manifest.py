"""The kernel manifest generated/kernels.json, read without SymPy: every generated kernel of
every paper, its symbol in each language, arguments (unit, documented domain, packed width),
outputs, equation ids and op count (written by `make derive`, derive/core/build.py).

It is the single list of kernels for the front ends (runtime.ckernels), the argument samplers
(tools/kernel_domains.py) and the tests (sanitizer driver, every-kernel checks, other
languages' drivers).
"""
from __future__ import annotations

import dataclasses
import functools
import json

from .loader import generated_dir_path

MANIFEST = "kernels.json"


@dataclasses.dataclass(frozen=True)
class KernelArg:
    name: str
    doc: str
    unit: str
    domain: tuple              # conditions (Python syntax) that must all hold; () for any real
    width: int                 # doubles per point (1, or the packed components)
    components: tuple


@dataclasses.dataclass(frozen=True)
class KernelInfo:
    """One kernel of the manifest (see derive.core.codegen.manifest_entry)."""
    paper: str
    name: str
    description: str
    equations: tuple
    returns: str               # "predicate", "value" or "array"
    args: tuple                # KernelArg
    outputs: tuple             # (name, doc)
    shape: tuple               # () for a value or predicate; (M,) or (rows, cols)
    symbols: dict              # {language: {"scalar": ..., "batch": ...}}
    ops: int

    @property
    def n_out(self):
        """Doubles written per point by the batch form."""
        return len(self.outputs)

    @property
    def widths(self):
        """[(argument name, width)] in interface order."""
        return [(a.name, a.width) for a in self.args]


def _info(d):
    return KernelInfo(
        paper=d["paper"], name=d["name"], description=d["description"],
        equations=tuple(d["equations"]), returns=d["returns"],
        args=tuple(KernelArg(a["name"], a["doc"], a["unit"], tuple(a["domain"]), a["width"],
                                 tuple(a["components"]))
                   for a in d["args"]),
        outputs=tuple((o["name"], o["doc"]) for o in d["outputs"]), shape=tuple(d["shape"]),
        symbols=d["symbols"], ops=d["ops"])


@functools.lru_cache(maxsize=None)
def _load(path, mtime_ns):
    with open(path) as f:
        return json.load(f)


def manifest(*, generated_dir=None) -> dict:
    """generated/kernels.json as a dict (FileNotFoundError with a `make derive` hint)."""
    path = generated_dir_path(generated_dir) / MANIFEST
    if not path.is_file():
        raise FileNotFoundError(f"kernel manifest {path} not found; run `make derive` to generate it")
    return _load(str(path), path.stat().st_mtime_ns)


def papers(*, generated_dir=None) -> list:
    """The paper keys of the manifest, in PAPERS order."""
    return [p["key"] for p in manifest(generated_dir=generated_dir)["papers"]]


def kernels(key: str, *, generated_dir=None) -> list:
    """[KernelInfo] of paper ``key``, in header order."""
    for p in manifest(generated_dir=generated_dir)["papers"]:
        if p["key"] == key:
            return [_info(d) for d in p["kernels"]]
    raise KeyError(f"no paper {key!r} in the kernel manifest (papers: {papers(generated_dir=generated_dir)})")


def kernel(key: str, name: str, *, generated_dir=None) -> KernelInfo:
    for k in kernels(key, generated_dir=generated_dir):
        if k.name == name:
            return k
    raise KeyError(f"no kernel {name!r} in paper {key!r}")
