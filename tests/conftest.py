"""Fixtures shared by the tests of every paper (tests/<key>/): the repository root on sys.path,
the generated modules and C libraries, the registry entries built and checked once per session."""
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


@pytest.fixture(scope="session")
def wgx_py():
    from runtime.loader import load_python
    return load_python("wang_gui_xu")


@pytest.fixture(scope="session")
def wgx_c():
    from runtime.wang_gui_xu.ckernels import load_c
    return load_c("wang_gui_xu")


@pytest.fixture(scope="session")
def wgx_entries():
    """The WGX registry entries, built and checked once per session (the check is in `entries`)."""
    from derive.core.build import Progress
    from derive.wang_gui_xu import comparisons
    entries, _ = comparisons.entries(Progress(quiet=True))
    return {e.id: e for e in entries}


@pytest.fixture(scope="session")
def be_entries():
    """The Barkin & Elipe registry entries, built and checked once per session."""
    from derive.barkin_elipe import comparisons
    from derive.core.build import Progress
    entries, _ = comparisons.entries(Progress(quiet=True))
    return {e.id: e for e in entries}


@pytest.fixture(scope="session")
def be_py():
    from runtime.loader import load_python
    return load_python("barkin_elipe")


@pytest.fixture(scope="session")
def dm_entries():
    """The de Moraes registry entries, built and checked once per session."""
    from derive.core.build import Progress
    from derive.de_moraes import comparisons
    entries, _ = comparisons.entries(Progress(quiet=True))
    return {e.id: e for e in entries}


@pytest.fixture(scope="session")
def dm_py():
    from runtime.loader import load_python
    return load_python("de_moraes")
