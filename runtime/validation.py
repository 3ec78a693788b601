"""Input validation shared by every paper's runtime: errors that name the argument, the rule
and the offending value.  Paper-specific rules (inertia triangle inequalities, coefficient
keys) live with their paper and build on these."""
from __future__ import annotations

import math

import numpy as np

__all__ = ["InputError", "first_bad", "check_finite", "check_positive", "real_scalar", "plain", "check_interval",
           "positive_int"]


class InputError(ValueError):
    """A value given by the caller breaks a documented rule (the message names the argument,
    the rule and the value).  A ValueError, so ``except ValueError`` still catches it; the
    command line turns it, and only it, into a usage error (exit status 2): any other exception
    from the runtime is a failure of the computation, reported as such."""


def first_bad(value, bad):
    """(index text, offending value) of the first True in ``bad``."""
    value = np.asarray(value)
    if value.ndim == 0:
        return "", value.item()
    idx = tuple(int(i) for i in np.argwhere(bad)[0])
    return f"[{', '.join(map(str, idx))}]", value[idx].item()


def check_finite(name, value):
    """Raise ValueError naming ``name`` and the offending value if any element of ``value``
    is NaN or +-inf (or not a real number).  Returns ``value`` as a float array."""
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name} must be a real number, got {value!r}") from exc
    bad = ~np.isfinite(arr)
    if bad.any():
        where, v = first_bad(arr, bad)
        raise InputError(f"{name}{where} must be finite, got {v!r}")
    return arr


def check_positive(name, value):
    """Raise ValueError naming ``name`` and the offending value unless every element of
    ``value`` is finite and strictly positive (e.g. mass m [kg], mu [m^3/s^2]).
    Returns ``value`` as a float array."""
    arr = check_finite(name, value)
    bad = ~(arr > 0)
    if bad.any():
        where, v = first_bad(arr, bad)
        kind = "negative" if v < 0 else "zero"
        raise InputError(f"{name}{where} must be positive, got {v!r} ({kind})")
    return arr


def real_scalar(name, value):
    """float(value) for a finite real scalar; ValueError otherwise."""
    if isinstance(value, (bool, np.bool_)):
        raise InputError(f"{name} must be a real number, got the boolean {bool(value)!r}")
    if isinstance(value, (str, bytes)):
        raise InputError(f"{name} must be a real number, got the string {value!r}")
    arr = np.asarray(value)
    if arr.ndim != 0:
        raise InputError(f"{name} must be a real scalar, got an array of shape {arr.shape}")
    if np.iscomplexobj(arr):
        raise InputError(f"{name} must be real, got the complex value {value!r}")
    if not (np.issubdtype(arr.dtype, np.integer) or np.issubdtype(arr.dtype, np.floating)):
        raise InputError(f"{name} must be a real number, got {value!r} ({type(value).__name__})")
    x = float(arr)
    if not math.isfinite(x):
        raise InputError(f"{name} must be finite, got {x!r}")
    return x


def plain(x) -> str:
    """A number as users write it (-1e+20, not np.float64(-1e+20)); other objects by repr."""
    try:
        arr = np.asarray(x)
        if arr.ndim == 0 and arr.dtype.kind in "iuf":
            return repr(arr.item())
    except Exception:                                             # noqa: BLE001
        pass
    return repr(x)


def check_interval(name, value, lo=-math.inf, hi=math.inf, closed=True):
    """check_finite, then lo <= value <= hi (lo < value < hi if not closed) elementwise."""
    arr = check_finite(name, value)
    bad = ~((arr >= lo) & (arr <= hi)) if closed else ~((arr > lo) & (arr < hi))
    if bad.any():
        where, v = first_bad(arr, bad)
        br = ("[", "]") if closed else ("(", ")")
        raise InputError(f"{name}{where} must be in {br[0]}{plain(lo)}, {plain(hi)}{br[1]}, got {plain(v)}")
    return arr


def positive_int(name, value) -> int:
    """value as an int >= 1 (bools, floats with a fraction, strings rejected)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        if not (isinstance(value, (float, np.floating)) and float(value).is_integer()):
            raise InputError(f"{name} must be a positive integer, got {plain(value)}")
    if int(value) < 1:
        raise InputError(f"{name} must be a positive integer, got {plain(value)}")
    return int(value)
