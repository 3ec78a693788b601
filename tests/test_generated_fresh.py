"""The committed generated/ tree is exactly what `make derive` produces, deterministically.

Each paper is re-derived and re-rendered in this run (``tests/conftest.py:paper_build``, the
same ``derive.core.build.build_output`` / ``render_output`` that ``python -m derive`` runs in its
worker processes; the build is shared with the paper's registry tests) and every file it
writes must equal the committed one byte for byte.  REPORT.md is the frame of
templates/report/REPORT.md.j2 around the papers' sections in PAPERS order: each paper's section
must be the committed one, and the frame around the committed sections must be the template's.
MANIFEST.json must hash exactly the current inputs and outputs.

Determinism across hash seeds: the committed tree was written by `make derive` under random
per-process hash seeds; this run's workers have other random seeds, so equality is also the
determinism check (and, since the build runs in a worker that has run other tests before,
a check that the derivation does not depend on what ran before it in the process).
"""
import importlib
import json
import os
import pathlib
import subprocess
import sys

import pytest

from derive.core import build as B
from common.papers import PAPERS

ROOT = pathlib.Path(__file__).resolve().parents[1]
GEN = ROOT / "generated"
MODULES = tuple(p.key for p in PAPERS)
STALE = "generated/ is stale: run `make derive` and commit generated/"


def _tree(d):
    return sorted(str(p.relative_to(d)) for p in pathlib.Path(d).rglob("*") if p.is_file())


def _committed_sections():
    """The committed REPORT.md cut into its paper sections (each starts with '## <title>' followed
    by a 'Source:' line, templates/report/paper.md.j2), in order."""
    text = (GEN / "REPORT.md").read_text()
    starts = [i + 1 for i in range(len(text)) if text.startswith("\n## ", i)
              and text[text.index("\n", i + 1):].startswith("\n\nSource: ")]
    return text, [text[a:b] for a, b in zip(starts, starts[1:] + [len(text)])]


@pytest.mark.parametrize("key", [pytest.param(k, marks=pytest.mark.xdist_group(f"paper:{k}")) for k in MODULES])
def test_committed_generated_is_fresh(key):
    from tests.conftest import paper_build
    out = paper_build(key)
    files, kernels, section = B.render_output(out, B.tool_versions())
    assert sorted(files) == sorted(f for f in _tree(GEN) if f.split("/")[-1].split(".")[0] == key), STALE
    for rel, text in files.items():
        assert (GEN / rel).read_text() == text, f"{rel} differs. {STALE}"
    committed = {p["key"]: p["kernels"] for p in json.loads((GEN / B.KERNEL_MANIFEST).read_text())["papers"]}
    assert committed[key] == kernels, f"{B.KERNEL_MANIFEST}: the kernels of {key} differ. {STALE}"
    _, sections = _committed_sections()
    assert len(sections) == len(MODULES)
    assert sections[MODULES.index(key)].rstrip() == section.rstrip(), f"REPORT.md section {out.title!r} differs. {STALE}"


def test_report_frame_and_manifest_are_fresh():
    """REPORT.md = the template's frame around the committed sections; MANIFEST.json hashes the
    current inputs (derive/, templates/, requirements.txt, the option variables) and every file."""
    from derive.core import report
    from derive.core.backends.base import template_environment
    text, sections = _committed_sections()
    assert report.render(template_environment(ROOT / "templates"), sections, B.tool_versions()) == text, STALE
    # kernels.json: the papers in PAPERS order (each paper's kernels: test_committed_generated_is_fresh);
    # the files made from all papers (kernels.json, the backends' package files) are those of it
    manifest = json.loads((GEN / B.KERNEL_MANIFEST).read_text())
    assert [p["key"] for p in manifest["papers"]] == list(MODULES), STALE
    package = B.package_outputs({p["key"]: p["kernels"] for p in manifest["papers"]})
    for rel, text in package.items():
        assert (GEN / rel).read_text() == text, f"{rel} differs. {STALE}"
    env = {v: os.environ.get(v) for v in B.OPTION_VARIABLES}
    assert not any(env.values()), f"option variables set in the test environment: {env}"
    man = json.loads((GEN / B.MANIFEST).read_text())
    assert man["input_sha256"] == B.input_hash(), STALE
    assert man["tool_versions"] == B.tool_versions()
    assert sorted(man["outputs"]) == sorted(f for f in _tree(GEN) if f != B.MANIFEST), STALE
    assert B.up_to_date(GEN), STALE
    assert "SEED" not in (GEN / B.MANIFEST).read_text()


def test_write_tree_removes_stale_files_and_noop_is_fast(tmp_path):
    """The driver's writer: stale files removed, MANIFEST hashes what it wrote, and `python -m
    derive --out DIR` on an intact tree is a no-op (no SymPy import)."""
    (tmp_path / "c").mkdir()
    (tmp_path / "c" / "old.c").write_text("stale\n")
    files = {"c/a.c": "int a;\n", "python/a.py": "A = 1\n", "REPORT.md": "# r\n"}
    B.write_tree(files, tmp_path, {"python": "x"})
    assert _tree(tmp_path) == sorted([*files, B.MANIFEST])
    assert B.up_to_date(tmp_path)
    (tmp_path / "c" / "a.c").write_text("int b;\n")
    assert not B.up_to_date(tmp_path)
    B.write_tree(files, tmp_path, {"python": "x"})
    code = ("import sys; from derive.core.build import main; rc = main(['--out', %r, '--quiet']); "
            "assert 'sympy' not in sys.modules, 'no-op imported sympy'; sys.exit(rc)" % str(tmp_path))
    subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True)


@pytest.mark.parametrize("mod", MODULES)
def test_generated_headers_name_source_and_forbid_edits(mod):
    # The citation is derive/<key>/build.py's PAPER, printed as "Source: ..." in every header.
    citation = importlib.import_module(f"derive.{mod}.build").PAPER
    for p in (GEN / "c" / f"{mod}.h", GEN / "c" / f"{mod}.c", GEN / "python" / f"{mod}.py"):
        head = p.read_text()[:1500]
        assert "DO NOT EDIT" in head and f"Source: {citation}" in head and "make derive" in head
        assert f"derive/{mod}/" in head                # the derive step names the paper's folder


@pytest.mark.parametrize("mod", MODULES)
def test_c_compiles_warning_free(mod):
    """The loader's optimised build (-O3, native flags, the warnings of runtime.loader.WARNINGS)
    prints nothing: its compiler output is kept next to the cached object."""
    from runtime.loader import build_c_object
    obj = build_c_object(mod)
    log = obj.with_suffix(".log")
    assert log.exists() and log.read_text() == "", log.read_text()
    src = (GEN / "c" / f"{mod}.c").read_text()
    assert "M_PI" not in src and "pow(" not in src


@pytest.mark.parametrize("mod", MODULES)
def test_python_kernel_needs_numpy_only(mod):
    code = ("import sys, importlib.util; spec = importlib.util.spec_from_file_location('w', %r);"
            "m = importlib.util.module_from_spec(spec); spec.loader.exec_module(m);"
            "bad = [k for k in sys.modules if k.split('.')[0] in ('sympy', 'scipy', 'mpmath', 'derive', 'runtime')];"
            "assert not bad, bad" % str(GEN / "python" / f"{mod}.py"))
    subprocess.run([sys.executable, "-c", code], check=True)
