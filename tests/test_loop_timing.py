"""tests/loop_timing.py records the test loop only for what `make test` runs (the Makefile's
arguments), never for a subset, and `make bench` reads the record back."""
import json
import types

from runtime import timing
from tests import loop_timing
from tests.loop_timing import ROOT, is_full_run


def _config(args, **options):
    o = dict(keyword="", markexpr="", deselect=None, ignore=None, ignore_glob=None, lf=False, stepwise=False,
             exitfirst=False, maxfail=0)
    o.update(options)
    return types.SimpleNamespace(option=types.SimpleNamespace(**o), args=list(args),
                                 invocation_params=types.SimpleNamespace(dir=ROOT))


def test_only_the_make_test_loop_counts():
    assert is_full_run(_config(["tests"]))
    assert is_full_run(_config(["tests"], ignore=["tests/mutation"]))        # the Makefile's target test
    assert timing.TEST_LOOP_COMMAND[-2:] == ("tests", "--ignore=tests/mutation")
    assert not is_full_run(_config(["tests"], ignore=["tests/de_moraes"]))
    assert not is_full_run(_config(["tests/test_cli.py"]))
    assert not is_full_run(_config(["tests/test_cli.py::test_help"]))
    assert not is_full_run(_config(["tests"], keyword="numpy"))
    assert not is_full_run(_config(["tests"], markexpr="slow"))
    assert not is_full_run(_config(["tests"], exitfirst=True))
    assert not is_full_run(_config(["tests"], maxfail=3))
    assert not is_full_run(_config(["tests"], lf=True))
    worker = _config(["tests"])
    worker.workerinput = {}
    assert not is_full_run(worker)
    stopped = types.SimpleNamespace(shouldstop="interrupted", shouldfail=False)
    assert not is_full_run(_config(["tests"]), stopped)


def test_the_record_is_read_back(tmp_path):
    p = tmp_path / "test-loop.json"
    assert timing.read_test_loop(p) is None                                   # none recorded
    p.write_text(json.dumps({"wall_s": 171, "tests": 1460}))
    assert timing.read_test_loop(p)["wall_s"] == 171
    p.write_text("{not json")
    assert timing.read_test_loop(p) is None
    assert loop_timing.TESTS / "mutation" in loop_timing.MAKE_TEST_IGNORES
