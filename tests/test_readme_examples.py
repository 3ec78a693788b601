"""The README's vendoring examples ("Vendoring generated/"), one per language: each is compiled
(or run) exactly as printed, against the committed generated/ files, with the language's strict
warning flags, and must print exactly the output the README shows under it.

The printed values have 12 significant digits: stable across machines (tests/README.md,
"Printed examples"); the kernels they call are the same operations in every language.  A missing
toolchain skips its example with the reason; .ci/run installs them.

Format in README.md: a line ``<!-- example LANG -->``, the fenced code block, then the first
fenced ``text`` block after it: the expected standard output."""
import os
import pathlib
import re
import shutil
import subprocess
import sys

import pytest

from runtime.loader import REPO_ROOT
from tests.toolchains import find_cargo

README = REPO_ROOT / "README.md"
GEN = REPO_ROOT / "generated"
EXAMPLE = re.compile(r"<!-- example (\w+) -->\n```\w*\n(.*?)\n```\n.*?```text\n(.*?)\n```", re.S)


def examples():
    return {lang: (code + "\n", out + "\n") for lang, code, out in EXAMPLE.findall(README.read_text())}


def _need(tool):
    path = shutil.which(tool)
    if path is None:
        pytest.skip(f"{tool} not found: the README example is not compiled here (.ci/run installs it)")
    return path


def _run(cmd, cwd, **kw):
    r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=600, **kw)
    assert r.returncode == 0, f"{' '.join(map(str, cmd))}\n{r.stdout}\n{r.stderr}"
    return r


def _build_and_run(lang, code, tmp):
    c_src = GEN / "c" / "wang_gui_xu.c"
    if lang == "c":
        cc = _need("cc")
        (tmp / "example.c").write_text(code)
        _run([cc, "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-ffp-contract=off",
              "-I", GEN / "c", "example.c", c_src, "-lm", "-o", "example"], tmp)
        return _run([tmp / "example"], tmp).stdout
    if lang == "cpp":
        cc, cxx = _need("cc"), _need("c++")
        (tmp / "example.cpp").write_text(code)
        _run([cc, "-std=c99", "-O2", "-ffp-contract=off", "-c", c_src, "-o", "wgx.o"], tmp)
        _run([cxx, "-std=c++11", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-I", GEN / "c",
              "example.cpp", "wgx.o", "-lm", "-o", "example"], tmp)
        return _run([tmp / "example"], tmp).stdout
    if lang == "python":
        (tmp / "example.py").write_text(code)
        return _run([sys.executable, "-W", "error", tmp / "example.py"], REPO_ROOT).stdout
    if lang == "fortran":
        fc = _need(os.environ.get("FC") or "gfortran")
        (tmp / "example.f90").write_text(code)
        _run([fc, "-std=f2008", "-Wall", "-Wextra", "-Werror", "-pedantic", "-ffp-contract=off",
              GEN / "fortran" / "wang_gui_xu.f90", "example.f90", "-o", "example"], tmp)
        return _run([tmp / "example"], tmp).stdout
    if lang == "rust":
        cargo = find_cargo()
        if cargo is None:
            pytest.skip("cargo (with rustc >= 1.68) not found: the README example is not compiled here")
        (tmp / "src").mkdir()
        (tmp / "src" / "main.rs").write_text(code)
        (tmp / "Cargo.toml").write_text(
            '[package]\nname = "example"\nversion = "0.1.0"\nedition = "2021"\n\n[dependencies]\n'
            f'satstab_kernels = {{ path = "{(GEN / "rust").as_posix()}" }}\n')
        env = dict(os.environ, RUSTFLAGS="-D warnings", PATH=str(pathlib.Path(cargo).parent) + os.pathsep + os.environ.get("PATH", ""),
                   CARGO_TARGET_DIR=str(REPO_ROOT / "build" / "rust" / "readme-example"))
        return _run([cargo, "run", "--offline", "--quiet"], tmp, env=env).stdout
    raise AssertionError(f"no build rule for README example language {lang!r}")


def test_every_language_has_an_example():
    assert sorted(examples()) == sorted(["c", "cpp", "python", "fortran", "rust"])
    for lang, (code, _) in examples().items():
        assert len(code.splitlines()) <= 14, f"the {lang} example is no longer a short example"


@pytest.mark.parametrize("lang", ["c", "cpp", "python", "fortran", "rust"])
def test_readme_example_builds_and_prints_what_the_readme_shows(lang, tmp_path):
    code, expected = examples()[lang]
    assert _build_and_run(lang, code, tmp_path) == expected
