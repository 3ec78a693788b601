"""Every public runtime function with numeric inputs, walked with bad inputs: each raises a
InputError (a ValueError) that names the argument and prints the offending value as a plain number (never
np.float64(...)), or returns the NaN its docstring documents.  The public callables left out,
and the few that do not validate their inputs (marked NOT VALIDATED), are listed in NOT_WALKED.

Expected messages are the documented ones (the functions' docstrings)."""
import math
import re

import numpy as np
import pytest

from runtime import normal_form, restricted_three_body as R3B, validation as V
from runtime.barkin_elipe import bodies as BB, stationary as BE
from runtime.de_moraes import equilibria as DEQ, satellites as DS, stability as DST
from runtime.wang_gui_xu import constants as WC, inertia as WI, maps as WM, orbit as WO

OK7 = dict(mu=3.986005e14, Omega=1.163553e-3, eps=1e13, m=1.0, Ixx=5e3, Iyy=6e3, Izz=7e3)
SAT = DS.paper_satellite(4)

CASES = [
    # (function, kwargs, the argument named in the message, the plain value printed)
    (V.check_positive, dict(name="m", value=np.float64(-1e20)), "m", "-1e+20"),
    (V.check_finite, dict(name="eps", value=np.array([1.0, np.inf])), "eps", "inf"),
    (V.real_scalar, dict(name="L2", value=np.nan), "L2", "nan"),
    (V.check_interval, dict(name="e", value=1.5, lo=0.0, hi=1.0), "e", "1.5"),
    (V.positive_int, dict(name="n", value=0), "n", "0"),
    (WI.inertia_from_sigmas, dict(Ixx_over_m=-5e3, sigma_x=0.1, sigma_y=0.2), "Ixx_over_m", "-5000.0"),
    (WI.inertia_from_sigmas, dict(Ixx_over_m=5e3, sigma_x=np.float64(1.5), sigma_y=0.2), "sigma_x", "1.5"),
    (WI.inertia_from_sigmas, dict(Ixx_over_m=5e3, sigma_x=0.1, sigma_y=0.2, m=0.0), "m", "0.0"),
    (WI.sigmas_from_inertia, dict(Ixx=-1.0, Iyy=1.0, Izz=1.0), "Ixx", "-1.0"),
    (WI.check_inertia, dict(Ixx=5.0, Iyy=1.0, Izz=1.0), "Ixx <= Iyy + Izz", "5.0"),
    (WO.kepler_radius, dict(mu=-1.0, Omega=1e-3), "mu", "-1.0"),
    (WO.potential_K, dict(eps=1e13, m=-2.0, Ixx=1.0, Iyy=1.0, Izz=1.0), "m", "-2.0"),
    (WO.solve_Re, {**OK7, "Omega": 0.0}, "Omega", "0.0"),
    (WO.solve_Re, {**OK7, "Ixx": np.nan}, "Ixx", "nan"),
    (WO.solve_Re, {**OK7, "eps": -2e15}, "K = (Iyy + Izz - 2 Ixx)/m + eps", "-1999999999997000.0"),
    (WM.cell_centres, dict(n=0), "n", "0"),
    (WM.cell_centres, dict(n=5, lo=1.0, hi=-1.0), "lo < hi", "1.0"),
    (WM.stability_map, dict(J2=0.2, Ixx_over_m=np.float64(-1e20), n=5), "Ixx_over_m", "-1e+20"),
    (WM.stability_map, dict(J2=np.nan, Ixx_over_m=5e3, n=5), "J2", "nan"),
    (WM.stability_map, dict(J2=0.2, Ixx_over_m=5e3, n=5, Omega=-1.0), "Omega", "-1.0"),
    (WM.stability_map, dict(J2=0.2, Ixx_over_m=5e3, n=2.5), "n", "2.5"),
    (WC.eps_of_J2, dict(J2=math.inf), "J2", "inf"),
    (WC.figure_number, dict(J2=0.3, Ixx_over_m=5e3), "J2, Ixx/m", "0.3"),
    (BE.stationary_solutions, dict(eps=-0.01, beta=0.3, C={(3, 1): 0.3}, S={}), "eps", "-0.01"),
    (BE.stationary_solutions, dict(eps=0.01, beta=0.0, C={(3, 1): 0.3}, S={}), "beta", "0.0"),
    (BE.stationary_solutions, dict(eps=0.01, beta=0.3, C={(3, 1): np.nan}, S={}), "C[(3, 1)]", "nan"),
    (BE.beta_from_masses, dict(I=-1.0, m=1.0, m0=10.0, R=1.0), "I", "-1.0"),
    (BE.zero_order_roots, dict(C={(3, 1): math.inf}, S={}), "C[(3, 1)]", "inf"),
    (BB.coefficients_from_point_masses, dict(masses=[1.0, np.float64(-2.0)], positions=[[1, 0, 0], [-1, 0, 0]], R=1.0),
     "masses[1]", "-2.0"),
    (BB.coefficients_from_point_masses, dict(masses=[1.0], positions=[[np.nan, 0, 0]], R=1.0), "positions[0][0]", "nan"),
    (BB.coefficients_from_point_masses, dict(masses=[1.0], positions=[[0, 0, 0]], R=-3.0), "R", "-3.0"),
    (DS.Satellite, dict(name="x", A=1.0, B=1.0, C=1.0, a=7e6, e=1.2, i=0.1), "e", "1.2"),
    (DS.Satellite, dict(name="x", A=-1.0, B=1.0, C=1.0, a=7e6, e=0.1, i=0.1), "A", "-1.0"),
    (DS.paper_satellite, dict(table=2), "table", "2"),
    (DEQ.find_equilibria, dict(sat=SAT, L1=np.nan), "L1", "nan"),
    (DEQ.find_equilibria, dict(sat=SAT, L1=1.0, n_starts=0), "n_starts", "0"),
    (DST.check_point, dict(L1=2.0, L2=1.0, L3=0.1, l2=0.0, l3=0.0), "|L1|", "2.0"),
    (DST.check_point, dict(L1=0.2, L2=-1.0, L3=0.1, l2=0.0, l3=0.0), "L2", "-1.0"),
    (DST.taylor_coefficients, dict(sat=SAT, L1=0.1, L2=1.0, L3=0.1, l2=0.0, l3=0.0, order=9), "order", "9"),
    (normal_form.kovalev_savchenko, dict(taylor={(2, 0, 0, 0): np.nan}), "taylor[(2, 0, 0, 0)]", "nan"),
    (normal_form.kovalev_savchenko, dict(taylor={(1, 0, 0, 0): 0.5, (2, 0, 0, 0): 1.0}), "taylor[(1, 0, 0, 0)]", "0.5"),
    (normal_form.normal_form, dict(taylor={(2, 0, 0, 0): 0.5, (0, 2, 0, 0): 0.5, (0, 0, 2, 0): 0.2,
                                           (0, 0, 0, 2): 0.2}, order=1), "order", "1"),
    (R3B.l4_taylor, dict(mu=0.7), "mu", "0.7"),
    (R3B.frequencies, dict(mu=0.1), "mu", "0.1"),
    (R3B.resonance_mu, dict(k1=0, k2=1), "k1", "0"),
    (WM.stable_fraction_table, dict(n=0), "n", "0"),
    (BE.validate_coefficients, dict(C={(3, 1): np.nan}, S={}), "C[(3, 1)]", "nan"),
    (DST.analyse_point, dict(sat=SAT, L1=np.nan, L2=1.0, L3=0.1, l2=0.0, l3=0.0), "L1", "nan"),
    (DST.verdicts, dict(sat=SAT, L1=np.inf), "L1", "inf"),
    (normal_form.check_taylor, dict(taylor={(0, 2, 0, 0): np.nan}), "taylor[(0, 2, 0, 0)]", "nan"),
    (normal_form.birkhoff, dict(taylor={(2, 0, 0, 0): 0.5, (0, 2, 0, 0): 0.5, (0, 0, 2, 0): 0.2,
                                        (0, 0, 0, 2): 0.2}, order=1), "order", "1"),
    (DEQ.equations, dict(sat=SAT, L1=np.nan, L2=1.0, L3=0.1, l2=0.0, l3=0.0), "L1", "nan"),
    (DEQ.check_point, dict(L1=0.2, L2=1.0, L3=1.0, l2=0.0, l3=0.0), "|L3|", "1.0"),
    (DST.scaled_residual, dict(sat=SAT, L1=0.1, L2=1.0, L3=0.1, l2=np.inf, l3=0.0), "l2", "inf"),
    (normal_form.hessian, dict(taylor={(2, 0, 0, 0): np.nan}), "taylor[(2, 0, 0, 0)]", "nan"),
    (normal_form.linear_normal_form, dict(P=np.full((4, 4), np.nan)), "P[0, 0]", "nan"),
    (normal_form.resonances, dict(alpha=(np.nan, 1.0), max_order=4), "alpha", "nan"),
    (normal_form.resonances, dict(alpha=(1.0, 0.3), max_order=0), "max_order", "0"),
    (normal_form.resonance_vectors, dict(max_order=0), "max_order", "0"),
]

MODULES = (V, WI, WO, WM, WC, BE, BB, DS, DEQ, DST, normal_form, R3B)

#: Public callables of MODULES that the walk leaves out, and why.  Anything public that is neither
#: walked nor listed here fails test_every_public_function_is_walked (a new function must be
#: walked or explained).  "NOT VALIDATED" marks functions with numeric inputs that accept bad ones
#: (measured: NaN in, NaN or a LinAlgError out, no ValueError): gaps in runtime/, not in the walk.
NOT_WALKED = {
    V.first_bad: "message helper (index and value of the first offender), not a validator",
    V.InputError: "the exception the validators raise (walked: every case expects it), not a validator",
    V.plain: "message helper (formats a number), not a validator",
    WI.physical_mask: "documented to return False on bad moments (test_documented_nans)",
    WM.StabilityMap: "result container", WM.table_row: "takes a StabilityMap",
    WM.resolve_backend: "no numeric input", WM.load_backend: "no numeric input",
    BE.StationarySolution: "result container", BE.series_order: "no input",
    BE.coefficient_names: "an int n_max (n_max < 3 gives no names, a float a TypeError)",
    DEQ.Equilibrium: "result container", DST.PointVerdict: "result container",
    DST.available_order: "no input",
    normal_form.KovalevSavchenko: "result container", normal_form.LinearNormalForm: "result container",
    normal_form.BirkhoffNormalForm: "result container",
    # the rules the scalar pipeline and the vectorised maps share: array functions whose NaN
    # inputs give the documented NaN decision (unstable, undecided, not definite), tested at
    # their edges in tests/test_normal_form_boundaries.py
    normal_form.linear_kind: "rule on arrays (NaN: unstable)",
    normal_form.is_zero_frequency: "rule on arrays (NaN: False)",
    normal_form.resonant_mask: "rule on arrays (NaN: False)",
    normal_form.definite_sign: "rule on arrays (NaN: 0, not definite)",
    normal_form.d0_terms: "rule on arrays (NaN propagates)",
    normal_form.d0_is_zero: "rule on arrays (NaN: zero, undecided)",
    normal_form.invariants: "b, c of a Hessian that linear_normal_form has validated (NaN propagates)",
}


def _public_callables(mod):
    """Functions and classes a module defines publicly (its __all__, else its public names)."""
    names = getattr(mod, "__all__", None) or [n for n in dir(mod) if not n.startswith("_")]
    objs = (getattr(mod, n) for n in names)
    return {o for o in objs if callable(o) and getattr(o, "__module__", None) == mod.__name__}


@pytest.mark.parametrize("fn, kwargs, argname, value", CASES,
                         ids=[f"{c[0].__module__.split('.')[-1]}.{c[0].__name__}:{c[2]}" for c in CASES])
def test_bad_input_is_rejected_with_a_plain_message(fn, kwargs, argname, value):
    with np.errstate(all="ignore"), pytest.raises(V.InputError) as ei:
        fn(**kwargs)
    msg = str(ei.value)
    # as whole words: a one-letter name ("n", "e") or a value ("0") would otherwise match anywhere
    assert re.search(rf"(?<![\w.]){re.escape(argname)}(?!\w)", msg), msg
    assert re.search(rf"(?<![\w.]){re.escape(value)}(?![\w.])", msg), msg
    assert "np.float64" not in msg and "array(" not in msg, msg


def test_documented_nans():
    """The NaNs the docstrings promise: physical_mask is False on NaN; inertia_from_sigmas gives NaN
    on the singular line sigma_y = 1; solve_Re(nan_if_no_root=True) gives NaN without a root."""
    # exact: a verdict on NaN (the literals are inputs)
    assert not WI.physical_mask(np.nan, 1.0, 1.0)
    Ixx, Iyy, Izz = WI.inertia_from_sigmas(1.0, 0.3, 1.0)
    # exact: Ixx = (Ixx/m) m = 1.0 * 1.0
    assert math.isnan(Iyy) and math.isnan(Izz) and Ixx == 1.0
    # exact: a NaN (K ~ eps = -2e15 m^2, an input, is 208 x below the no-root threshold -9.6e12 m^2)
    assert math.isnan(WO.solve_Re(**{**OK7, "eps": -2e15}, nan_if_no_root=True))


def test_every_public_function_is_walked():
    """The walk covers every public function with numeric inputs of these runtime modules: each
    public callable of MODULES is walked or listed in NOT_WALKED with its reason."""
    walked = {c[0] for c in CASES}
    public = set().union(*(_public_callables(m) for m in MODULES))
    unexplained = public - walked - set(NOT_WALKED)
    assert not unexplained, sorted(f"{f.__module__}.{f.__name__}" for f in unexplained)
    assert not walked & set(NOT_WALKED)
    assert set(NOT_WALKED) <= public          # no stale entries
    expected = {V.check_positive, V.check_finite, V.real_scalar, V.check_interval, V.positive_int,
                WI.inertia_from_sigmas, WI.sigmas_from_inertia, WI.check_inertia, WO.kepler_radius, WO.potential_K,
                WO.solve_Re, WM.cell_centres, WM.stability_map, WC.eps_of_J2, WC.figure_number,
                BE.stationary_solutions, BE.beta_from_masses, BE.zero_order_roots,
                BB.coefficients_from_point_masses, DS.Satellite, DS.paper_satellite,
                DEQ.find_equilibria, DST.check_point, DST.taylor_coefficients, normal_form.kovalev_savchenko,
                normal_form.normal_form, R3B.l4_taylor, R3B.frequencies, R3B.resonance_mu}
    assert expected <= walked
