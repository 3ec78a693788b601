"""The committed generated/ tree is exactly what `make derive` produces, deterministically."""
import filecmp
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
GEN = ROOT / "generated"


MODULES = ("wang_gui_xu", "barkin_elipe")
PAPER_WORD = {"wang_gui_xu": "Wang", "barkin_elipe": "Barkin"}


def _derive_start(out, seed):
    env = dict(os.environ, PYTHONHASHSEED=str(seed))
    env.pop("BE_ORDER", None)                  # the committed tree is the default order
    return subprocess.Popen([sys.executable, "-m", "derive", "--force", "--quiet", "--out", str(out)],
                            cwd=ROOT, env=env)


def _tree(d):
    return sorted(str(p.relative_to(d)) for p in pathlib.Path(d).rglob("*") if p.is_file())


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    outs, procs = [], []
    for seed in (0, 4242):                     # both derivations run side by side (2 cores)
        out = tmp_path_factory.mktemp(f"gen{seed}")
        procs.append(_derive_start(out, seed))
        outs.append(out)
    for p in procs:
        assert p.wait() == 0, "python -m derive failed"
    return outs


def test_committed_generated_is_fresh(regenerated):
    fresh = regenerated[0]
    msg = "generated/ is stale: run `make derive` and commit generated/"
    assert _tree(fresh) == _tree(GEN), msg
    for rel in _tree(fresh):
        assert filecmp.cmp(fresh / rel, GEN / rel, shallow=False), f"{rel} differs. {msg}"


def test_deterministic_across_hash_seeds(regenerated):
    a, b = regenerated
    assert _tree(a) == _tree(b)
    for rel in _tree(a):
        assert (a / rel).read_bytes() == (b / rel).read_bytes(), f"{rel} depends on PYTHONHASHSEED"


@pytest.mark.parametrize("mod", MODULES)
def test_generated_headers_name_source_and_forbid_edits(mod):
    for p in (GEN / "c" / f"{mod}.h", GEN / "c" / f"{mod}.c", GEN / "python" / f"{mod}.py"):
        head = p.read_text()[:1500]
        assert "DO NOT EDIT" in head and PAPER_WORD[mod] in head and "make derive" in head


@pytest.mark.parametrize("mod", MODULES)
def test_c_compiles_warning_free(tmp_path, mod):
    cc = os.environ.get("CC", "cc")
    r = subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O2", "-c",
                        str(GEN / "c" / f"{mod}.c"), "-o", str(tmp_path / "w.o")],
                       capture_output=True, text=True)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    src = (GEN / "c" / f"{mod}.c").read_text()
    assert "M_PI" not in src and "pow(" not in src


@pytest.mark.parametrize("mod", MODULES)
def test_python_kernel_needs_numpy_only(mod):
    code = ("import sys, importlib.util; spec = importlib.util.spec_from_file_location('w', %r);"
            "m = importlib.util.module_from_spec(spec); spec.loader.exec_module(m);"
            "bad = [k for k in sys.modules if k.split('.')[0] in ('sympy', 'scipy', 'mpmath', 'derive', 'runtime')];"
            "assert not bad, bad" % str(GEN / "python" / f"{mod}.py"))
    subprocess.run([sys.executable, "-c", code], check=True)


def test_series_order_option(monkeypatch):
    """`make derive BE_ORDER=4` regenerates the series kernel at order 4: the option is read by
    derive.barkin_elipe.build.series_order, is part of the input hash (so the no-op check does
    not skip it), and the order-4 kernel renders (psi4 ...).  The committed tree is order 3."""
    from derive.barkin_elipe import build as be_build, kernels as be_kernels
    from derive.core import build as core_build
    from derive.core.codegen import render_kernels, template_environment
    base = core_build.input_hash()
    monkeypatch.setenv("BE_ORDER", "4")
    assert be_build.series_order() == 4
    assert core_build.input_hash() != base
    k = be_kernels.series_kernel(4)
    files = render_kernels([k], template_env=template_environment(ROOT / "templates"), module="be4",
                           prefix="be_", header_info=dict(title="t", paper="Barkin", equations="e",
                                                          derive_step="d", tool_versions="v"))
    assert "psi4" in files["python/be4.py"] and "out[11]" in files["c/be4.c"]
    monkeypatch.setenv("BE_ORDER", "zero")
    with pytest.raises(SystemExit):
        be_build.series_order()
    assert "SERIES_ORDER = 3" in (GEN / "python" / "barkin_elipe.py").read_text()
