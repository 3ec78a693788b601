"""Barkin & Elipe entry point for `make derive`: registry entries + kernels.

The order N of the committed eps-series kernel is 3 (the paper's); `make derive BE_ORDER=N`
(environment variable BE_ORDER, part of the derive input hash) regenerates it for any N >= 1.
"""
import os

from ..wgx.build import PaperOutput

PAPER = ("Yu. V. Barkin, A. Elipe, \"Stationary motions of a satellite with sphere of inertia "
         "and their stabilities. Planar motions\", Astron. Astrophys. Trans. 5 (1994) 211-232")
DEFAULT_ORDER = 3


def series_order():
    raw = os.environ.get("BE_ORDER", "").strip()
    if not raw:
        return DEFAULT_ORDER
    if not raw.isdigit() or int(raw) < 1:
        raise SystemExit(f"BE_ORDER must be a positive integer, got {raw!r}")
    return int(raw)


def build(progress):
    from . import comparisons, kernels
    N = series_order()
    progress(f"barkin-elipe: kernels (series order N = {N})")
    ks = kernels.kernels(N)
    progress("barkin-elipe: comparing with the printed formulas")
    entries, notes = comparisons.entries(progress)
    return PaperOutput(
        key="barkin-elipe", title="Barkin & Elipe (1994)", module="barkin_elipe", prefix="be_",
        header_info=dict(title="satellite with a sphere of inertia: force function, restricted and "
                               "unrestricted stationary motions",
                         paper=PAPER,
                         equations=f"(1)-(2), (7), (8), (12), (15)-(16), series to order {N}, (20)-(22)",
                         derive_step="python -m derive: derive/barkin_elipe/kernels.py",
                         python_api="python/barkin_elipe_api.py.j2",
                         series_order=N, coefficient_names=kernels.coefficient_names(N + 3)),
        kernels=ks, entries=entries, notes=notes)
