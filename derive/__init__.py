"""Derivation pipeline: papers -> SymPy derivations -> comparison with print -> generated kernels.

Run ``python -m derive`` (or ``make derive``) to regenerate ``generated/``.
"""
