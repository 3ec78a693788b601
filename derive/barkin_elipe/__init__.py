"""Barkin & Elipe (1994), "Stationary motions of a satellite with sphere of inertia and their
stabilities. Planar motions", Astron. Astrophys. Trans. 5, 211-232: derivations.

Modules (paper -> derivation):
  symbols      the symbols and the coefficient names C(n,k), S(n,k)
  harmonics    Legendre functions, the force function (1) for any degree, the Poinsot
               integrals, symmetry restrictions (Section 2)
  restricted   Hamiltonians (5), (9), equations (6), (10), conditions (7), the Lagrange
               tables 3.1 and 4.1, Sections 3.2, 3.3, 4.2, 4.3 (Eqs. 8, 11, 12)
  unrestricted Hamiltonian (4), equilibrium equations (13)-(15), the eps-series to any
               order N (16)-(19) and below, stability (20)-(23), Section 5.2
Never imports derive.printed (the transcription); comparisons.py is the only place that
sees both.
"""
