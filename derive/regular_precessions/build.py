"""Regular precessions entry point for `make derive`: kernels and registry entries.

Option (environment variable, declared in common/papers.py, part of the input hash):
  RP_TAYLOR_ORDER  highest degree of the Taylor-coefficient kernels (committed: 4, what the
                   Kovalev-Savchenko theorem needs; 6 for a sixth-order analysis)
"""
from common.papers import PaperOutput, positive_int_option

PAPER = ("V. V. Beletsky, Motion of an Artificial Satellite about its Center of Mass (1965; NASA TT F-429, "
         "1966): the regular precessions of a dynamically symmetric satellite on a circular orbit -- derived "
         "here from first principles, no printed formula")
DEFAULT_TAYLOR_ORDER = 4


def taylor_order():
    n = positive_int_option("RP_TAYLOR_ORDER", DEFAULT_TAYLOR_ORDER)
    if n < 4:
        raise SystemExit(f"RP_TAYLOR_ORDER must be >= 4 (the normal form needs degree 4), got {n}")
    return n


def build(progress):
    from . import comparisons, kernels
    N = taylor_order()
    progress(f"regular_precessions: model, families, Taylor coefficients to degree {N}, normal-form programs")
    ks = kernels.kernels(N)
    progress("regular_precessions: registry entries")
    entries, notes = comparisons.entries(progress)
    return PaperOutput(
        key="regular_precessions", title="Regular precessions of a symmetric satellite (beyond the papers)",
        module="regular_precessions", prefix="rp_",
        header_info=dict(title="regular precessions of a dynamically symmetric satellite in the orbital frame: "
                               "equilibria, linear stability, fourth-order normal form",
                         paper=PAPER,
                         equations=f"cylindrical, conical, hyperboloidal families; Taylor coefficients to degree {N}",
                         derive_step="python -m derive: derive/regular_precessions/kernels.py",
                         taylor_order=N),
        kernels=ks, entries=entries, notes=notes)
