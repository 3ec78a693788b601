"""Runtime of the regular precessions (derive/regular_precessions): verdicts (verdict.py), maps
(maps.py), the compiled batch kernels (ckernels.py), the unreduced equations of motion for checks
(dynamics.py), figures, benchmark and command line."""
