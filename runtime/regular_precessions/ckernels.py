"""The compiled batch kernels rp_<family>_normal_form_n through the manifest-typed C front end
(runtime.ckernels; runtime.loader builds and caches the library)."""
from __future__ import annotations

from ..ckernels import load

KEY = "regular_precessions"


def normal_form(family, alpha, x):
    """(..., 14) outputs of rp_<family>_normal_form at the broadcast (alpha, x)."""
    return getattr(load(KEY), f"{family}_normal_form_n")(alpha, x)
