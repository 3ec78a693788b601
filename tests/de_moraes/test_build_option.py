"""`make derive DM_E_ORDER=N DM_TAYLOR_ORDER=M`: the options of the de Moraes build are read by
derive.de_moraes.build, enter the input hash, and change the kernels as documented.  The
committed tree is the paper's order (e^1) with derivative tensors to order 4."""
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
GEN = ROOT / "generated"


def test_options_enter_the_hash_and_change_the_kernels(monkeypatch):
    from derive.core import build as core_build
    from derive.core.codegen import render_kernels
    from derive.de_moraes import build as dm_build, kernels as K
    base = core_build.input_hash()
    monkeypatch.setenv("DM_E_ORDER", "2")
    assert dm_build.e_order() == 2 and core_build.input_hash() != base
    monkeypatch.setenv("DM_TAYLOR_ORDER", "5")
    assert dm_build.taylor_order() == 5
    files = render_kernels([K.gravity_gradient_F1_kernel(2)],
                           module="dm2", prefix="dm_",
                           header_info=dict(title="t", paper="de Moraes", equations="e", derive_step="d", tool_versions="v"))
    py = files["python/dm2.py"]
    assert "e*e" in py and "e^2" in py                    # the e^2 Hansen terms and the doc of the order
    # the order-5 tensor kernel (rendered by the same templates as derivatives3/4, whose output
    # is tested; rendering its 56 CSE'd outputs would cost ~20 s here): 56 = C(5 + 3, 3) fifth
    # derivatives in 4 variables
    k5 = K.derivative_tensor_kernel(5, 1)
    assert k5.name == "derivatives5" and len(k5.outputs) == 56
    for bad in ("zero", "0", "-1"):
        monkeypatch.setenv("DM_E_ORDER", bad)
        with pytest.raises(SystemExit):
            dm_build.e_order()
    monkeypatch.setenv("DM_TAYLOR_ORDER", "1")
    with pytest.raises(SystemExit):
        dm_build.taylor_order()


def test_committed_tree_is_the_papers_order():
    py = (GEN / "python" / "de_moraes.py").read_text()
    assert "order e^1" in py and "def derivatives4(" in py and "def derivatives5(" not in py
