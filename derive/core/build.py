"""`make derive`: run every paper's derivation, render templates, write generated/.

The papers are listed once, in common/papers.py (PAPERS); each paper package
``derive/<key>/`` exposes `build(progress) -> PaperOutput`.  The driver
  * renders the kernels of each paper through the templates,
  * writes REPORT.md from the formula registries,
  * writes MANIFEST.json: sha256 of every input (derive/, templates/, requirements.txt) and
    every output file, and the tool versions;
  * is a no-op (without importing SymPy) when the manifest's input hash matches the tree and
    the outputs are intact; `--force` rebuilds, `--out DIR` writes elsewhere (freshness test).
Output is byte-deterministic: no dates, no absolute paths, sorted keys.
"""
from __future__ import annotations

import argparse
import hashlib
import importlib
import json
import os
import pathlib
import sys
import time

from common.papers import PAPERS, option_variables

ROOT = pathlib.Path(__file__).resolve().parents[2]
INPUT_DIRS = ("common", "derive", "templates")
INPUT_FILES = ("requirements.txt",)
MANIFEST = "MANIFEST.json"


def input_files(root=ROOT):
    files = []
    for d in INPUT_DIRS:
        for p in sorted((root / d).rglob("*")):
            if p.is_file() and "__pycache__" not in p.parts and p.suffix in (".py", ".j2"):
                files.append(p)
    files += [root / f for f in INPUT_FILES]
    return files


#: environment variables that change the output (their values are part of the input hash);
#: each paper declares its own in PAPERS
OPTION_VARIABLES = option_variables()


def input_hash(root=ROOT):
    h = hashlib.sha256()
    for var in OPTION_VARIABLES:
        h.update(f"{var}={os.environ.get(var, '').strip()}".encode() + b"\0")
    for p in input_files(root):
        h.update(str(p.relative_to(root)).encode() + b"\0" + p.read_bytes() + b"\0")
    return h.hexdigest()


def file_hash(path):
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


def up_to_date(out_dir, root=ROOT):
    man = pathlib.Path(out_dir) / MANIFEST
    if not man.exists():
        return False
    data = json.loads(man.read_text())
    if data.get("input_sha256") != input_hash(root):
        return False
    return all((pathlib.Path(out_dir) / f).exists() and file_hash(pathlib.Path(out_dir) / f) == h
               for f, h in data["outputs"].items())


def tool_versions():
    import jinja2
    import mpmath
    import sympy
    return {"python": "%d.%d" % sys.version_info[:2], "sympy": sympy.__version__,
            "jinja2": jinja2.__version__, "mpmath": mpmath.__version__}


class Progress:
    """Progress lines on stderr with elapsed time."""

    def __init__(self, quiet=False, t0=None):
        self.t0 = time.perf_counter() if t0 is None else t0
        self.quiet = quiet

    def __call__(self, msg):
        if not self.quiet:
            print(f"[derive {time.perf_counter() - self.t0:6.1f}s] {msg}", file=sys.stderr, flush=True)


#: Papers are built in parallel worker processes (SymPy is single-threaded); at most this many.
MAX_WORKERS = 2


def build_output(key, progress):
    """Derive paper ``key``: its ``PaperOutput`` (kernels and registry entries, every entry
    checked by the paper's build)."""
    out = importlib.import_module(f"derive.{key}.build").build(progress)
    if out.module != key:
        raise AssertionError(f"paper {key!r} builds module {out.module!r}")
    return out


def render_output(out, versions, progress=None):
    """The generated files {relative path: text} of a built paper in every backend, its kernel
    manifest entries and its REPORT section.  Every equation id a kernel names must be an entry
    of the paper's registry (the headers print them as "Implements")."""
    from . import report
    from .codegen import PaperContext, render_paper
    from .backends.base import template_environment
    check_equation_tags(out)
    header = dict(out.header_info, tool_versions=", ".join(f"{k} {v}" for k, v in versions.items()))
    if progress is not None:
        progress(f"{out.key}: rendering {len(out.kernels)} kernels")
    paper = PaperContext(module=out.module, prefix=out.prefix, header=header, extensions=dict(out.extensions))
    files, kernels = render_paper(out.kernels, paper)
    return files, kernels, report.render_paper(template_environment(ROOT / "templates"), out)


def check_equation_tags(out):
    """Stop the build if a kernel of ``out`` names an equation id that is not a registry entry."""
    ids = {e.id for e in out.entries}
    bad = [(k.name, tag) for k in out.kernels for tag in k.equations if tag not in ids]
    if bad:
        raise SystemExit(f"{out.key}: kernel equation tags that name no registry entry: "
                         + ", ".join(f"{name}: {tag!r}" for name, tag in bad))


def _build_paper(key, quiet, versions, t0=None):
    """Build one paper in a worker: derive, render its kernels and its REPORT section.
    Returns (files, report section, key) -- strings only, so nothing SymPy crosses processes."""
    progress = Progress(quiet, t0)                # t0: the parent's clock (fork keeps perf_counter)
    files, kernels, section = render_output(build_output(key, progress), versions, progress)
    return files, kernels, section, key


def generate(progress, workers=MAX_WORKERS):
    """Run all papers (in parallel processes, longest expected first); return
    ({relative path: text} (MANIFEST excluded), tool versions)."""
    import concurrent.futures
    import multiprocessing

    from . import report
    from .backends.base import template_environment

    versions = tool_versions()
    keys = [p.key for p in PAPERS]
    results = {}
    if workers > 1 and len(keys) > 1:
        ctx = multiprocessing.get_context("fork" if "fork" in multiprocessing.get_all_start_methods() else "spawn")
        with concurrent.futures.ProcessPoolExecutor(max_workers=min(workers, len(keys)), mp_context=ctx) as pool:
            futures = [pool.submit(_build_paper, k, progress.quiet, versions, progress.t0)
                       for k in sorted(keys, key=lambda k: -EXPECTED_SECONDS.get(k, 0))]
            for fut in concurrent.futures.as_completed(futures):
                files, kernels, section, key = fut.result()
                results[key] = (files, kernels, section)
    else:
        for k in keys:
            files, kernels, section, _ = _build_paper(k, progress.quiet, versions)
            results[k] = (files, kernels, section)
    files = {}
    for k in keys:
        files.update(results[k][0])
    progress("writing kernels.json, the backends' package files and REPORT.md")
    files.update(package_outputs({k: results[k][1] for k in keys}))
    files["REPORT.md"] = report.render(template_environment(ROOT / "templates"),
                                       [results[k][2] for k in keys], versions)
    return files, versions


KERNEL_MANIFEST = "kernels.json"


def kernel_manifest(kernels_by_paper):
    """generated/kernels.json as a dict: {"papers": [{"key", "kernels": [entry, ...]}, ...]} in
    PAPERS order, kernels in header order (derive.core.codegen.manifest_entry)."""
    return {"description": "Every generated kernel of every paper: its symbol in each language "
                           "(scalar and batch form), arguments (unit, documented domain, packed "
                           "width), outputs (shape, packing), equation ids (registry entries), op "
                           "count.  Written by `make derive` (derive/core/build.py); the single "
                           "source for drivers, samplers and front ends.",
            "papers": [{"key": k, "kernels": kernels_by_paper[k]} for k in kernels_by_paper]}


def package_outputs(kernels_by_paper):
    """The files made from all papers together: kernels.json and each backend's package files
    (e.g. a crate's Cargo.toml), {relative path: text}."""
    from .backends import BACKENDS
    manifest = kernel_manifest(kernels_by_paper)
    files = {KERNEL_MANIFEST: json.dumps(manifest, indent=1, sort_keys=True) + "\n"}
    for backend in BACKENDS:
        files.update(backend.package_files(manifest))
    return files


#: rough derive time per paper [s] on the reference machine: the scheduling order of generate()
EXPECTED_SECONDS = {"de_moraes": 39, "wang_gui_xu": 28, "barkin_elipe": 22, "regular_precessions": 20}


def write_tree(files, out_dir, versions, root=ROOT):
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    keep = set(files) | {MANIFEST}
    for p in sorted(out_dir.rglob("*")):          # remove stale generated files
        if p.is_file() and str(p.relative_to(out_dir)) not in keep:
            p.unlink()
    for rel, text in sorted(files.items()):
        path = out_dir / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        if not path.exists() or path.read_text() != text:
            path.write_text(text)
    manifest = {"input_sha256": input_hash(root), "tool_versions": versions,
                "outputs": {rel: hashlib.sha256(text.encode()).hexdigest()
                            for rel, text in sorted(files.items())}}
    (out_dir / MANIFEST).write_text(json.dumps(manifest, indent=2, sort_keys=True) + "\n")


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m derive", description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "generated"), help="output directory")
    ap.add_argument("--force", action="store_true", help="rebuild even if up to date")
    ap.add_argument("--quiet", action="store_true")
    ap.add_argument("--jobs", type=int, default=MAX_WORKERS, help="papers built in parallel (default 2)")
    a = ap.parse_args(argv)
    progress = Progress(a.quiet)
    if not a.force and up_to_date(a.out):
        progress(f"{a.out} is up to date (inputs unchanged); use --force to rebuild")
        return 0
    files, versions = generate(progress, workers=max(1, a.jobs))
    write_tree(files, a.out, versions)
    progress(f"wrote {len(files) + 1} files to {os.path.relpath(a.out)}")
    return 0
