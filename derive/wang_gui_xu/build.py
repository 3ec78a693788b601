"""Wang, Gui & Xu entry point for `make derive`: registry entries + kernels."""
from common.papers import PaperOutput


PAPER = ("Y. Wang, H. Gui, S. Xu, \"Stability of the relative equilibria of a rigid body in a "
         "J2 gravity field\" (AAS conference paper)")


def build(progress):
    from . import comparisons, kernels
    progress("wang_gui_xu: deriving model, equilibria, characteristic polynomial")
    ks = kernels.kernels()
    progress("wang_gui_xu: comparing with the printed formulas")
    entries, notes = comparisons.entries(progress)
    return PaperOutput(
        key="wang_gui_xu", title="Wang, Gui & Xu (J2)", module="wang_gui_xu", prefix="wgx_",
        header_info=dict(title="rigid body in a J2 field: relative equilibria and linear stability",
                         paper=PAPER,
                         equations="(17), (38)-(40), Appendix A.1-A.5, (45) corrected",
                         derive_step="python -m derive: derive/wang_gui_xu/kernels.py"),
        kernels=ks, entries=entries, notes=notes)
