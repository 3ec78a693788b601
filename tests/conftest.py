"""Fixtures shared by the tests of every paper (tests/<key>/): the repository root on sys.path,
the generated modules and C libraries, and each paper's build (derivation, kernels, registry
entries, every entry checked), made once per run.

Scheduling (``make test`` runs ``pytest -n 2 --dist loadgroup``): every test that needs a paper's
build (``<prefix>_build`` / ``<prefix>_entries``, or an explicit ``xdist_group("paper:<key>")``)
is put in that paper's group, so the build is made once, in one worker, and shared by the
freshness test and the registry tests; every other test is grouped by its module (what
``--dist loadfile`` did).  The paper groups are scheduled first: they are the longest.

A full run of tests/ (``make test``) records its wall time in build/timings/test-loop.json for
``make bench`` (tests/loop_timing.py); a run of a subset records nothing."""
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))


def pytest_report_header(config):
    """Every run says which numerical environment it ran in (tests/numerical_environments.py)."""
    from tests.numerical_environments import describe
    return describe()


def pytest_terminal_summary(terminalreporter):
    """The same line at the end, where `pytest -q` (make test) shows it."""
    from tests.numerical_environments import describe
    terminalreporter.write_line(describe())


def pytest_configure(config):
    from tests import loop_timing
    loop_timing.start(config)


def pytest_sessionfinish(session, exitstatus):
    """A full run of tests/ records its wall time (tests/loop_timing.py)."""
    from tests import loop_timing
    rec = loop_timing.record(session, exitstatus)
    if rec is not None:
        tr = session.config.pluginmanager.get_plugin("terminalreporter")
        if tr is not None:
            tr.write_line(f"test loop: {rec['wall_s']:.1f} s wall, {rec['tests']} tests "
                          f"(recorded in build/timings/test-loop.json for `make bench`)")


#: fixtures that need a paper's build -> the paper's key
BUILD_FIXTURES = {"wgx_build": "wang_gui_xu", "wgx_entries": "wang_gui_xu", "be_build": "barkin_elipe",
                  "be_entries": "barkin_elipe", "dm_build": "de_moraes", "dm_entries": "de_moraes",
                  "rp_build": "regular_precessions", "rp_entries": "regular_precessions"}


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    """Groups for --dist loadgroup (module docstring); paper groups first, longest first."""
    from common.papers import PAPERS
    keys = list(PAPER_BUILD_ORDER) + [p.key for p in PAPERS if p.key not in PAPER_BUILD_ORDER]
    order = {f"paper:{k}": i for i, k in enumerate(keys)}
    for item in items:
        groups = [m.args[0] if m.args else m.kwargs.get("name") for m in item.iter_markers("xdist_group")]
        if not groups:
            keys = {BUILD_FIXTURES[f] for f in getattr(item, "fixturenames", ()) if f in BUILD_FIXTURES}
            assert len(keys) <= 1, (item.nodeid, keys)
            group = f"paper:{keys.pop()}" if keys else item.nodeid.split("::")[0]
            item.add_marker(pytest.mark.xdist_group(group))

    def rank(item):
        g = next(item.iter_markers("xdist_group")).args[0]
        return order.get(g, len(order))
    items.sort(key=rank)                           # stable: the rest keeps collection order


_BUILDS = {}

#: the order in which the paper groups are scheduled (longest build first; measured cold:
#: de Moraes ~38 s, Wang-Gui-Xu ~35 s, Barkin & Elipe ~31 s on the AVX2 machine)
PAPER_BUILD_ORDER = ("de_moraes", "wang_gui_xu", "barkin_elipe", "regular_precessions")


def paper_build(key):
    """``derive.core.build.build_output(key)``: derived and checked once per worker process."""
    if key not in _BUILDS:
        from derive.core.build import Progress, build_output
        _BUILDS[key] = build_output(key, Progress(quiet=True))
    return _BUILDS[key]


@pytest.fixture(scope="session")
def wgx_build():
    return paper_build("wang_gui_xu")


@pytest.fixture(scope="session")
def be_build():
    return paper_build("barkin_elipe")


@pytest.fixture(scope="session")
def dm_build():
    return paper_build("de_moraes")


@pytest.fixture(scope="session")
def rp_build():
    return paper_build("regular_precessions")


@pytest.fixture(scope="session")
def wgx_py():
    from runtime.loader import load_python
    return load_python("wang_gui_xu")


@pytest.fixture(scope="session")
def wgx_c():
    from runtime.wang_gui_xu.ckernels import load_c
    return load_c("wang_gui_xu")


@pytest.fixture(scope="session")
def wgx_entries(wgx_build):
    """The WGX registry entries of the build (checked by it: derive/core/registry.py:check)."""
    return {e.id: e for e in wgx_build.entries}


@pytest.fixture(scope="session")
def be_entries(be_build):
    """The Barkin & Elipe registry entries of the build (checked by it)."""
    return {e.id: e for e in be_build.entries}


@pytest.fixture(scope="session")
def be_py():
    from runtime.loader import load_python
    return load_python("barkin_elipe")


@pytest.fixture(scope="session")
def dm_entries(dm_build):
    """The de Moraes registry entries of the build (checked by it)."""
    return {e.id: e for e in dm_build.entries}


@pytest.fixture(scope="session")
def dm_py():
    from runtime.loader import load_python
    return load_python("de_moraes")
