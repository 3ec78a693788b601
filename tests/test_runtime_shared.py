"""Tests of the runtime modules every paper shares: loader and validation (no generated/ needed).

Expected values are the inputs themselves or the documented messages.
"""
import math

import pytest

from runtime import loader
from runtime.validation import check_finite, check_positive


def test_check_positive_and_finite_messages():
    with pytest.raises(ValueError, match=r"^m must be positive, got -1\.5 \(negative\)$"):
        check_positive("m", -1.5)
    with pytest.raises(ValueError, match=r"^eps\[2\] must be finite, got nan$"):
        check_finite("eps", [0.0, 1.0, math.nan])
    with pytest.raises(ValueError, match=r"mu must be a real number"):
        check_finite("mu", "abc")
    # exact: the valid input is returned unchanged
    assert check_positive("m", 2.0) == 2.0


def test_loader_missing_files_clear_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="make derive"):
        loader.load_python("wang_gui_xu", generated_dir=tmp_path)
    with pytest.raises(FileNotFoundError, match="make derive"):
        loader.load_c_library("wang_gui_xu", generated_dir=tmp_path, build_dir=tmp_path / "b")


def test_no_compiler_clear_error(tmp_path, monkeypatch):
    monkeypatch.setenv("CC", "no-such-compiler-xyz")
    with pytest.raises(RuntimeError, match="no C compiler found"):
        loader.find_c_compiler()


def test_load_c_compile_error_reported(tmp_path):
    try:
        loader.find_c_compiler()
    except RuntimeError:
        pytest.skip("no C compiler")
    gen = tmp_path / "generated"
    (gen / "c").mkdir(parents=True)
    (gen / "c" / "bad.h").write_text("")
    (gen / "c" / "bad.c").write_text("this is not C;\n")
    with pytest.raises(RuntimeError, match="compiling .*bad.c failed"):
        loader.load_c_library("bad", generated_dir=gen, build_dir=tmp_path / "b")


def test_load_python_by_path(tmp_path):
    # A toy module file: imported by path, numpy available to it, reloaded when it changes.
    d = tmp_path / "generated" / "python"
    d.mkdir(parents=True)
    (d / "toy.py").write_text("import numpy as np\ndef f(x):\n    return np.asarray(x) * 2\n")
    mod = loader.load_python("toy", generated_dir=tmp_path / "generated")
    assert mod.f(3) == 6
    assert loader.load_python("toy", generated_dir=tmp_path / "generated") is mod
    (d / "toy.py").write_text("def f(x):\n    return x * 3\n")
    assert loader.load_python("toy", generated_dir=tmp_path / "generated").f(3) == 9


def test_environment_variables_paper_neutral_and_deprecated_names(tmp_path, monkeypatch):
    # SATSTAB_GENERATED_DIR / SATSTAB_BUILD_DIR relocate the trees; the former WGX_* names
    # still work, with a DeprecationWarning; the new name wins when both are set.
    d = tmp_path / "g" / "python"
    d.mkdir(parents=True)
    (d / "envtoy.py").write_text("X = 1\n")
    for var in ("SATSTAB_GENERATED_DIR", "SATSTAB_BUILD_DIR", "WGX_GENERATED_DIR", "WGX_BUILD_DIR"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv(loader.GENERATED_DIR_VARIABLE, str(tmp_path / "g"))
    assert loader.load_python("envtoy").X == 1
    monkeypatch.setenv(loader.BUILD_DIR_VARIABLE, str(tmp_path / "b"))
    assert loader._build_dir() == tmp_path / "b"
    monkeypatch.delenv(loader.GENERATED_DIR_VARIABLE)
    monkeypatch.setenv("WGX_GENERATED_DIR", str(tmp_path / "g"))
    with pytest.warns(DeprecationWarning, match="WGX_GENERATED_DIR is deprecated; use SATSTAB_GENERATED_DIR"):
        assert loader.generated_dir_path() == tmp_path / "g"
    monkeypatch.setenv(loader.GENERATED_DIR_VARIABLE, str(tmp_path / "new"))
    assert loader.generated_dir_path() == tmp_path / "new"
