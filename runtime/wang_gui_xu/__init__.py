"""Runtime of Wang, Gui & Xu over ``generated/{python,c}/wang_gui_xu.*``.

  ckernels   typed front ends: the numpy module and the C library (ctypes)
  constants  the paper's case-study constants and figure numbering
  inertia    sigmas <-> principal moments (42), physicality (triangle inequalities)
  orbit      R_e from Omega_e by (17) (which root and why)
  maps       stability maps over the (sigma_x, sigma_y) square
  figures    Figures 3-17 (``python -m runtime.wang_gui_xu.figures``, part of ``make figures``)
  bench      side-by-side timings (``make bench``)
  accuracy   the kernels against the 50-digit reference (``make accuracy``), which is
             tools/wgx_reference.py (the derived expressions in mpmath; imports derive/)
"""
