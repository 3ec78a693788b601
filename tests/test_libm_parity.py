"""tests/libm_parity.py can tell: a numpy sin one ulp off libm's is detected."""
import numpy as np

from tests import libm_parity


def test_detects_a_one_ulp_difference(monkeypatch):
    libm_parity.numpy_uses_libm.cache_clear()
    real = np.sin
    monkeypatch.setattr(np, "sin", lambda x: np.nextafter(real(x), np.inf))
    try:
        assert libm_parity.numpy_uses_libm() is False
    finally:
        monkeypatch.undo()
        libm_parity.numpy_uses_libm.cache_clear()
    assert isinstance(libm_parity.numpy_uses_libm(), bool)
