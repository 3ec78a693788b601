"""Regular precessions of a dynamically symmetric satellite on a circular orbit: attitude in the
orbital frame, gravity-gradient torque, the three families of Beletsky (cylindrical, conical,
hyperboloidal), their existence, linear and Kovalev-Savchenko stability.  No paper is
transcribed: derive/printed/regular_precessions.py holds the published closed forms found in
the literature, compared like a print.

Modules: symbols (conventions), model (T - omega0 K.e_n + V, charts, the reduced Hamiltonian),
families (equilibria and existence), linear (characteristic polynomial, regions, resonance
curves), taylor (Taylor coefficients at each family's equilibrium), kernels, comparisons,
build.  Only comparisons.py imports derive.printed.
"""
