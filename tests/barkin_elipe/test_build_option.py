"""`make derive BE_ORDER=N`: the series-order option of the Barkin & Elipe build."""
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
GEN = ROOT / "generated"


def test_series_order_option(monkeypatch):
    """`make derive BE_ORDER=4` regenerates the series kernel at order 4: the option is read by
    derive.barkin_elipe.build.series_order, is part of the input hash (so the no-op check does
    not skip it), and the order-4 kernel renders (psi4 ...).  The committed tree is order 3."""
    from derive.barkin_elipe import build as be_build, kernels as be_kernels
    from derive.core import build as core_build
    from derive.core.codegen import render_kernels
    base = core_build.input_hash()
    monkeypatch.setenv("BE_ORDER", "4")
    assert be_build.series_order() == 4
    assert core_build.input_hash() != base
    k = be_kernels.series_kernel(4)
    files = render_kernels([k], module="be4",
                           prefix="be_", header_info=dict(title="t", paper="Barkin", equations="e",
                                                          derive_step="d", tool_versions="v"))
    assert "psi4" in files["python/be4.py"] and "out[11]" in files["c/be4.c"]
    monkeypatch.setenv("BE_ORDER", "zero")
    with pytest.raises(SystemExit):
        be_build.series_order()
    assert "SERIES_ORDER = 3" in (GEN / "python" / "barkin_elipe.py").read_text()
