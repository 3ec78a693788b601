"""de Moraes et al. (2009) entry point for `make derive`: registry entries + kernels.

Options (environment variables, declared in common/papers.py, part of the input hash):
  DM_E_ORDER       order N of the eccentricity expansion of F1 (committed: 1, the paper's)
  DM_TAYLOR_ORDER  highest order of the derivative-tensor kernels (committed: 4, the order of the
                   normal form the Kovalev-Savchenko theorem needs; 6 gives the order-6 normal form)
"""
from common.papers import PaperOutput, positive_int_option

PAPER = ("R. Vilhena de Moraes, R. E. S. Cabette, M. C. Zanardi, T. J. Stuchi, J. K. Formiga, \"Attitude "
         "stability of artificial satellites subject to gravity gradient torque\", Celest. Mech. Dyn. Astron. (2009)")
DEFAULT_E_ORDER = 1
DEFAULT_TAYLOR_ORDER = 4


def e_order():
    return positive_int_option("DM_E_ORDER", DEFAULT_E_ORDER)


def taylor_order():
    n = positive_int_option("DM_TAYLOR_ORDER", DEFAULT_TAYLOR_ORDER)
    if n < 2:
        raise SystemExit(f"DM_TAYLOR_ORDER must be >= 2, got {n}")
    return n


def build(progress):
    from . import comparisons, kernels
    N, T = e_order(), taylor_order()
    progress(f"de_moraes: kernels (e-order N = {N}, derivative tensors to order {T})")
    ks = kernels.kernels(N, T)
    progress("de_moraes: comparing with the printed formulas")
    entries, notes = comparisons.entries(progress)
    return PaperOutput(
        key="de_moraes", title="de Moraes et al. (2009)", module="de_moraes", prefix="dm_",
        header_info=dict(title="attitude of a satellite under the gravity-gradient torque: Hamiltonian in "
                               "Andoyer-Delaunay variables, derivatives, fourth-order normal form",
                         paper=PAPER,
                         equations=f"(A.1), (A.7), (A.11) derived (F1 to order e^{N}), (4), (9), derivatives to "
                                   f"order {T}, (38)-(41) generic",
                         derive_step="python -m derive: derive/de_moraes/kernels.py",
                         e_order=N, taylor_order=T),
        kernels=ks, entries=entries, notes=notes)
