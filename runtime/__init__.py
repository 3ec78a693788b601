"""Thin numerical run-time layer on top of the generated kernels of every paper.

Shared by all papers (top-level modules):
  loader        locate the generated numpy module / compile and cache the generated C
                (``generated/{python,c}/<key>.*``, ctypes)
  validation    input checks whose errors name the argument, the rule and the value
  timing        best-of-k wall time, machine summary, derive timings (benchmarks)
  figure_style  the common matplotlib style and deterministic PNG output
  kernel_manifest  generated/kernels.json: every kernel, its symbols, arguments, outputs
  ckernels      typed ctypes front ends of any paper's C kernels, from the manifest

One package per paper, named by the paper key (common/papers.py):
  wang_gui_xu   R_e from (17), inertia from the sigmas, stability maps, Figures 3-17
  barkin_elipe  stationary solutions psi0 -> (psi, r, p) and their stability, Figures 1-4
  de_moraes     satellites, equilibria search, Kovalev-Savchenko verdicts, figures
  regular_precessions  the three families, verdicts, maps, long runs, figures

Nothing symbolic happens at run time: no SymPy import, no expression building.  All
formulas come from ``generated/``; the derivations live in ``derive/``.  The measurement
tools (``<key>.bench``, ``wang_gui_xu.accuracy`` with ``tools/wgx_reference.py``) are the
exception: they compare the kernels with the derivation, so they import ``derive/`` (named in
tests/test_runtime_without_derive.py).
"""
