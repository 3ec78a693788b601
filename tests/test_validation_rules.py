"""runtime/validation.py's rules at their edges, with the whole message (issue 20): every shared
validator's accepted and rejected values on both sides of its rule (the tie included), the type of
what it returns, and the exact text of each error (the argument, the rule and the value; the
command line prints it as the usage error)."""
import math
from decimal import Decimal

import numpy as np
import pytest

from runtime import validation as V


def message(fn, *args, **kw):
    with pytest.raises(V.InputError) as err:
        fn(*args, **kw)
    return str(err.value)


def test_first_bad():
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.first_bad(np.float64(2.5), True) == ("", 2.5)
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.first_bad(np.array([1.0, 2.0, 3.0]), np.array([False, True, True])) == ("[1]", 2.0)
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.first_bad(np.array([[1.0, 2.0], [3.0, 4.0]]), np.array([[False, False], [False, True]])) == ("[1, 1]", 4.0)


def test_check_finite():
    out = V.check_finite("x", [1, 2])
    # exact: inputs and their documented message or value (no arithmetic)
    assert out.dtype == np.float64 and out.tolist() == [1.0, 2.0]
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.check_finite("x", 3).dtype == np.float64
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_finite, "eps", [1.0, math.inf]) == "eps[1] must be finite, got inf"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_finite, "eps", math.nan) == "eps must be finite, got nan"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_finite, "eps", "abc") == "eps must be a real number, got 'abc'"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_finite, "eps", [[1.0, 2.0], [-math.inf, 0.0]]) == "eps[1, 0] must be finite, got -inf"


def test_check_positive():
    # exact: the rule is > 0; the smallest subnormal is accepted
    assert V.check_positive("m", 5e-324).tolist() == 5e-324
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.check_positive("m", [1, 2]).dtype == np.float64
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_positive, "m", [1.0, 0.0]) == "m[1] must be positive, got 0.0 (zero)"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_positive, "m", -0.0) == "m must be positive, got -0.0 (zero)"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_positive, "m", [2.0, -1e-300]) == "m[1] must be positive, got -1e-300 (negative)"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_positive, "m", -3.0) == "m must be positive, got -3.0 (negative)"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_positive, "m", np.nan) == "m must be finite, got nan"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_positive, "m", [0.5, math.inf]) == "m[1] must be finite, got inf"


def test_real_scalar():
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.real_scalar("L2", 3) == 3.0 and isinstance(V.real_scalar("L2", 3), float)
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.real_scalar("L2", np.float32(0.5)) == 0.5
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.real_scalar("L2", np.int64(-2)) == -2.0
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.real_scalar, "L2", True) == "L2 must be a real number, got the boolean True"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.real_scalar, "L2", np.bool_(False)) == "L2 must be a real number, got the boolean False"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.real_scalar, "L2", "1") == "L2 must be a real number, got the string '1'"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.real_scalar, "L2", b"1") == "L2 must be a real number, got the string b'1'"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.real_scalar, "L2", [1.0, 2.0]) == "L2 must be a real scalar, got an array of shape (2,)"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.real_scalar, "L2", 1 + 2j) == "L2 must be real, got the complex value (1+2j)"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.real_scalar, "L2", None) == "L2 must be a real number, got None (NoneType)"
    # exact: the same (an object numpy holds as dtype object: the type is named)
    assert message(V.real_scalar, "L2", Decimal("1.5")) == "L2 must be a real number, got Decimal('1.5') (Decimal)"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.real_scalar, "L2", math.inf) == "L2 must be finite, got inf"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.real_scalar, "L2", -math.nan) == "L2 must be finite, got nan"


def test_plain():
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.plain(np.float64(-1e20)) == "-1e+20"
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.plain(np.int32(3)) == "3"
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.plain(np.uint8(7)) == "7"
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.plain(2.5) == "2.5"
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.plain(np.array([2])) == "array([2])"                # arrays by repr, not their element
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.plain(np.complex128(1j)) == "np.complex128(1j)"     # not a real kind: repr
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.plain("abc") == "'abc'"
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.plain(None) == "None"


def test_check_interval():
    # closed: the ends are accepted
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.check_interval("e", 0.0, 0.0, 1.0).tolist() == 0.0
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.check_interval("e", 1.0, 0.0, 1.0).tolist() == 1.0
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_interval, "e", np.nextafter(1.0, 2.0), 0.0, 1.0) == \
        "e must be in [0.0, 1.0], got 1.0000000000000002"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_interval, "e", [0.5, -1e-300], 0.0, 1.0) == "e[1] must be in [0.0, 1.0], got -1e-300"
    # open: the ends are refused, the inside accepted
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.check_interval("e", 0.5, 0.0, 1.0, closed=False).tolist() == 0.5
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_interval, "e", 0.0, 0.0, 1.0, closed=False) == "e must be in (0.0, 1.0), got 0.0"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_interval, "e", [0.5, 1.0], 0.0, 1.0, closed=False) == "e[1] must be in (0.0, 1.0), got 1.0"
    # one-sided and unbounded defaults
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.check_interval("x", -1e300).tolist() == -1e300
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_interval, "x", -2.0, lo=-1.0) == "x must be in [-1.0, inf], got -2.0"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_interval, "x", 2.0, hi=1.5) == "x must be in [-inf, 1.5], got 2.0"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.check_interval, "x", math.nan) == "x must be finite, got nan"


def test_positive_int():
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.positive_int("n", 1) == 1 and V.positive_int("n", np.int64(7)) == 7
    # exact: inputs and their documented message or value (no arithmetic)
    assert V.positive_int("n", 3.0) == 3 and isinstance(V.positive_int("n", 3.0), int)
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.positive_int, "n", 0) == "n must be a positive integer, got 0"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.positive_int, "n", -4) == "n must be a positive integer, got -4"
    # exact: the message of an input (2.5, 0.0 are values given, not tolerances)
    assert message(V.positive_int, "n", 2.5) == "n must be a positive integer, got 2.5"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.positive_int, "n", True) == "n must be a positive integer, got True"
    # exact: inputs and their documented message or value (no arithmetic)
    assert message(V.positive_int, "n", "3") == "n must be a positive integer, got '3'"
    # exact: the same
    assert message(V.positive_int, "n", 0.0) == "n must be a positive integer, got 0.0"


def test_input_error_is_a_value_error():
    # exact: inputs and their documented message or value (no arithmetic)
    assert issubclass(V.InputError, ValueError)
