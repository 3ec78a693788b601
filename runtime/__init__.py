"""Thin numerical run-time layer on top of the generated Wang, Gui & Xu kernels.

What lives here (and only here): loading the generated kernels (``loader``: the
numpy module ``generated/python/wang_gui_xu.py`` or the C library
``generated/c/wang_gui_xu.c`` compiled on demand and called through ctypes),
input validation (``inertia``), root finding for the equilibrium radius R_e of
Eq. (17) (``orbit``), stability maps over the (sigma_x, sigma_y) square of
Eqs. (42)-(44) (``maps``), the paper's case-study constants (``constants``) and
the figures 3-17 (``figures``).

Nothing symbolic happens at run time: no SymPy import, no expression building.
All formulas come from ``generated/``; the derivations live in ``derive/``.
"""
