"""The committed generated/ tree is exactly what `make derive` produces, deterministically."""
import filecmp
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
GEN = ROOT / "generated"


def _derive(out, seed):
    env = dict(os.environ, PYTHONHASHSEED=str(seed))
    subprocess.run([sys.executable, "-m", "derive", "--force", "--quiet", "--out", str(out)],
                   cwd=ROOT, env=env, check=True)


def _tree(d):
    return sorted(str(p.relative_to(d)) for p in pathlib.Path(d).rglob("*") if p.is_file())


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    outs = []
    for seed in (0, 4242):
        out = tmp_path_factory.mktemp(f"gen{seed}")
        _derive(out, seed)
        outs.append(out)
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


def test_generated_headers_name_source_and_forbid_edits():
    for p in (GEN / "c" / "wang_gui_xu.h", GEN / "c" / "wang_gui_xu.c", GEN / "python" / "wang_gui_xu.py"):
        head = p.read_text()[:1500]
        assert "DO NOT EDIT" in head and "Wang" in head and "make derive" in head


def test_c_compiles_warning_free(tmp_path):
    cc = os.environ.get("CC", "cc")
    r = subprocess.run([cc, "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O2", "-c",
                        str(GEN / "c" / "wang_gui_xu.c"), "-o", str(tmp_path / "w.o")],
                       capture_output=True, text=True)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    src = (GEN / "c" / "wang_gui_xu.c").read_text()
    assert "M_PI" not in src and "pow(" not in src


def test_python_kernel_needs_numpy_only():
    code = ("import sys, importlib.util; spec = importlib.util.spec_from_file_location('w', %r);"
            "m = importlib.util.module_from_spec(spec); spec.loader.exec_module(m);"
            "bad = [k for k in sys.modules if k.split('.')[0] in ('sympy', 'scipy', 'mpmath', 'derive', 'runtime')];"
            "assert not bad, bad" % str(GEN / "python" / "wang_gui_xu.py"))
    subprocess.run([sys.executable, "-c", code], check=True)
