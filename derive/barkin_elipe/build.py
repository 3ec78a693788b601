"""Barkin & Elipe entry point for `make derive`: registry entries + kernels.

The order N of the committed eps-series kernel is 3 (the paper's); `make derive BE_ORDER=N`
(environment variable BE_ORDER, part of the derive input hash) regenerates it for any N >= 1.
"""
import pathlib

from common.papers import PaperOutput, positive_int_option

PAPER = ("Yu. V. Barkin, A. Elipe, \"Stationary motions of a satellite with sphere of inertia "
         "and their stabilities. Planar motions\", Astron. Astrophys. Trans. 5 (1994) 211-232")
DEFAULT_ORDER = 3


def series_order():
    """N from BE_ORDER (declared in common/papers.py, part of the input hash)."""
    return positive_int_option("BE_ORDER", DEFAULT_ORDER)


def build(progress):
    from . import comparisons, kernels
    N = series_order()
    progress(f"barkin_elipe: kernels (series order N = {N})")
    ks = kernels.kernels(N)
    progress("barkin_elipe: comparing with the printed formulas")
    entries, notes = comparisons.entries(progress)
    return PaperOutput(
        key="barkin_elipe", title="Barkin & Elipe (1994)", module="barkin_elipe", prefix="be_",
        header_info=dict(title="satellite with a sphere of inertia: force function, restricted and "
                               "unrestricted stationary motions",
                         paper=PAPER,
                         equations=f"(1)-(2), the Poinsot integrals of Section 2, (7), (8), (12), (15)-(16), series to order {N}, (20)-(22)",
                         derive_step="python -m derive: derive/barkin_elipe/kernels.py",
                         series_order=N, coefficient_names=kernels.coefficient_names(N + 3)),
        kernels=ks, entries=entries, notes=notes,
        extensions={"numpy": str(pathlib.Path(__file__).parent / "templates" / "numpy_api.py.j2")})
