"""The run time without the derivation (issue 16): with ``derive``, ``sympy`` and ``tools``
(and their submodules) made unimportable by a ``sys.meta_path`` finder, in a fresh interpreter,

  * every module under runtime/ imports, except the ones named in EXEMPT (measurement tools
    that compare the kernels with the derivation); every EXEMPT entry must exist and must fail
    on a blocked import, so the list cannot outlive its reasons;
  * ``python -m runtime --help`` and real commands of README "Your own case" exit with status 0.

A user who vendors runtime/, common/ and generated/ (no derive/, no SymPy, no test tools) gets
the whole command line.  Everything runs in subprocesses: this pytest process has imported
derive and SymPy already (conftest), and a finder only stops imports that have not happened.
"""
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

#: top-level packages the run time must not need
BLOCKED = ("derive", "sympy", "tools")

#: runtime modules that may import derive/, SymPy or tools/ at import time, each with its reason
#: (the benches and figures import the derivation inside functions or in subprocesses only)
EXEMPT = (
    ("runtime.wang_gui_xu.accuracy", "the kernels' error table against tools.wgx_reference (50-digit derivation)"),
)


def blocker(blocked=BLOCKED):
    """Python source that installs a finder refusing ``blocked``; prefix of every script below."""
    return f"""
import sys
_BLOCKED = {tuple(blocked)!r}
assert not [m for m in sys.modules if m.split(".")[0] in _BLOCKED], "imported before the blocker"


class _Blocker:
    \"\"\"A meta-path finder that refuses the blocked packages and their submodules.\"\"\"

    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in _BLOCKED:
            raise ImportError(f"blocked for this test: {{name}}", name=name)
        return None


sys.meta_path.insert(0, _Blocker())
"""


def import_all(package, blocked=BLOCKED):
    """Python source that imports every module of ``package`` under the blocker and prints
    {module: None or its error} as JSON."""
    return blocker(blocked) + f"""
import importlib
import json
import pathlib

result = {{}}
for f in sorted(pathlib.Path({package!r}).rglob("*.py")):
    parts = f.with_suffix("").parts
    if parts[-1] == "__main__":                 # runs the command line: run by the tests below
        continue
    if parts[-1] == "__init__":
        parts = parts[:-1]
    name = ".".join(parts)
    try:
        importlib.import_module(name)
        result[name] = None
    except BaseException as exc:               # SystemExit included: importing must not exit
        result[name] = f"{{type(exc).__name__}}: {{exc}}"
print(json.dumps(result))
"""


def _python(code, timeout=300):
    return subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                          timeout=timeout)


@pytest.fixture(scope="module")
def imports():
    """{runtime module: None, or the error its import raised} with the blocker installed."""
    proc = _python(import_all("runtime"))
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def test_every_runtime_module_imports_without_derive_sympy_tools(imports):
    exempt = {name for name, _ in EXEMPT}
    assert "runtime.cli" in imports and "runtime.normal_form" in imports   # the walk found them
    failed = {name: err for name, err in imports.items() if err is not None and name not in exempt}
    assert not failed, "runtime modules that need derive/, sympy or tools/ (fix the import, or " \
                       "add to EXEMPT with a reason if the module is a measurement tool):\n" + \
                       "\n".join(f"  {name}: {err}" for name, err in sorted(failed.items()))


@pytest.mark.parametrize("name,reason", EXEMPT, ids=[name for name, _ in EXEMPT])
def test_exempt_entry_exists_and_needs_derive(imports, name, reason):
    rel = Path(*name.split("."))
    assert (ROOT / rel.with_suffix(".py")).is_file() or (ROOT / rel / "__init__.py").is_file(), \
        f"EXEMPT names {name}, which does not exist: remove it"
    assert reason.strip()
    err = imports.get(name)
    assert err is not None and err.startswith("ImportError: blocked for this test:"), \
        f"EXEMPT names {name}, which imports without derive/sympy/tools ({err}): remove it"


def _run_cli(argv):
    code = blocker() + (f"import runpy\nsys.argv = {['python -m runtime', *argv]!r}\n"
                      "runpy.run_module('runtime', run_name='__main__', alter_sys=True)\n")
    return _python(code)


COMMANDS = [
    ["--help"],
    ["wang-gui-xu", "point", "--J2", "0.2", "--Ixx", "5e3", "--Iyy", "6e3", "--Izz", "9e3"],
    ["regular-precessions", "verdict", "--family", "cylindrical", "--alpha", "0.9", "--beta", "1.0"],
]


@pytest.mark.parametrize("argv", COMMANDS, ids=[" ".join(a[:2]) for a in COMMANDS])
def test_command_line_runs_without_derive_sympy_tools(argv):
    proc = _run_cli(argv)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr, proc.stderr
    expected = "usage: python -m runtime" if argv == ["--help"] else "verdict"
    assert expected in proc.stdout, proc.stdout


def test_common_imports_neither_sympy_nor_derive_nor_runtime():
    """common/ is the neutral ground of derive/ and runtime/ (common/__init__.py)."""
    proc = _python(import_all("common", blocked=("derive", "sympy", "runtime", "tools")))
    assert proc.returncode == 0, proc.stderr
    result = json.loads(proc.stdout)
    assert "common.papers" in result and "common.lie_series" in result
    assert all(err is None for err in result.values()), result
