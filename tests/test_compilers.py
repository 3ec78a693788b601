"""The generated C of every paper compiles warning-free (-Wall -Wextra -Wpedantic -Werror) as C99
and C11 with gcc and clang, as C++11 and C++17 with g++ and clang++ (sources and headers), and
with tcc; a C++ program links against the C objects through the headers' extern "C"; and the
libraries built by every compiler give the numpy kernels' results bit for bit on sample points.

Which toolchains were found and exercised (also gfortran and cargo, whose builds are in
tests/test_backend_fortran.py and tests/test_backend_rust.py) is printed (pytest -s, or the
summary of skips): a compiler that is not installed is skipped, not failed (.ci/run installs
the missing ones when it can)."""
import ctypes
import os
import shutil
import subprocess

import numpy as np
import pytest

from common.papers import PAPERS
from runtime.loader import REPO_ROOT, load_python

GEN = REPO_ROOT / "generated" / "c"
MODULES = [p.key for p in PAPERS]
STRICT = ["-Wall", "-Wextra", "-Wpedantic", "-Werror"]
CONFIGS = [("gcc", "c", "-std=c99"), ("gcc", "c", "-std=c11"), ("clang", "c", "-std=c99"), ("clang", "c", "-std=c11"),
           ("g++", "c++", "-std=c++11"), ("g++", "c++", "-std=c++17"), ("clang++", "c++", "-std=c++11"),
           ("clang++", "c++", "-std=c++17"), ("tcc", "c", None)]
FOUND = {cc: shutil.which(cc) for cc in sorted({c[0] for c in CONFIGS})}


def test_report_compilers():
    """Prints every toolchain found, C and C++ here and the other backends' (their strict builds:
    gfortran -std=f2008 -Wall -Wextra -Werror -pedantic in tests/test_backend_fortran.py; cargo
    build and clippy -D warnings in tests/test_backend_rust.py; each skips, saying so, when its
    toolchain is missing)."""
    from tests.toolchains import find_cargo
    other = {"gfortran": shutil.which(os.environ.get("FC") or "gfortran"), "cargo": find_cargo()}
    found = {**FOUND, **other}
    print("toolchains found:", {k: v for k, v in found.items() if v}, "missing:", [k for k, v in found.items() if not v])
    assert FOUND["gcc"] and FOUND["g++"]          # the machine's own toolchain (Debian gcc, g++)


def _compile(cc, lang, std, src, out, extra=()):
    """Compile ``src`` with the strict flags; ``out=None``: diagnostics only (-fsyntax-only: the
    front end's warnings, all that -Wall -Wextra -Wpedantic give at -O0, in a third of the time;
    the optimised gcc build, -O3 with the native flags, is checked warning-free by
    tests/test_generated_fresh.py::test_c_compiles_warning_free, and the libraries below use -O2)."""
    if cc == "tcc":                      # tcc has no -fsyntax-only
        cmd = [cc, "-Wall", "-Werror", *extra, "-c", str(src), "-o", str(out)]
    elif out is None:
        cmd = [cc, "-x", lang, std, *STRICT, *extra, "-fsyntax-only", str(src)]
    else:
        cmd = [cc, "-x", lang, std, *STRICT, "-O0", *extra, "-c", str(src), "-o", str(out)]
    return subprocess.run(cmd, capture_output=True, text=True)


@pytest.mark.parametrize("mod", MODULES)
@pytest.mark.parametrize("cc, lang, std", CONFIGS, ids=[f"{c}{'' if s is None else s}" for c, _, s in CONFIGS])
def test_compiles_warning_free(tmp_path, mod, cc, lang, std):
    if not FOUND[cc]:
        pytest.skip(f"{cc} not installed")
    r = _compile(cc, lang, std, GEN / f"{mod}.c", tmp_path / "k.o" if cc == "tcc" else None)
    assert r.returncode == 0 and r.stderr == "" and r.stdout == "", r.stderr


@pytest.mark.parametrize("cxx", ["g++", "clang++"])
def test_cplusplus_program_links_the_c_objects(tmp_path, cxx):
    """A C++17 program includes every header and calls a kernel of each paper, linked with
    objects compiled as C by gcc: the extern "C" linkage is right."""
    if not FOUND[cxx]:
        pytest.skip(f"{cxx} not installed")
    objs = []
    for mod in MODULES:
        o = tmp_path / f"{mod}.o"
        assert _compile("gcc", "c", "-std=c99", GEN / f"{mod}.c", o, ["-ffp-contract=off"]).returncode == 0
        objs.append(str(o))
    main = tmp_path / "main.cpp"
    main.write_text("\n".join(f'#include "{m}.h"' for m in MODULES) + r"""
#include <cstdio>
int main() {
    double w = wgx_omega_e_squared(3.986005e14, 7.0e6, 2.0e13, 1.0, 5e3, 6e3, 7e3);
    double out[9]; double c[22] = {0};
    c[0] = 0.3; c[3] = 0.01;
    be_series_coefficients_packed(0.7, 0.25, c, out);
    double f = dm_gravity_gradient_F1(0.3, 1.0, 0.2, 0.1, 0.4, 0.5, 0.0, 0.1, 0.2, 1.0, 0.01, 0.5, 1.0, 1.2, 1.5, 1.0);
    std::printf("%.17g %.17g %.17g\n", w, out[3], f);
    return 0;
}
""")
    exe = tmp_path / "main"
    r = subprocess.run([cxx, "-std=c++17", *STRICT, "-I", str(GEN), str(main), *objs, "-o", str(exe), "-lm"],
                       capture_output=True, text=True)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    w, p2, f = (float(x) for x in subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split())
    wgx, be, dm = (load_python(m) for m in ("wang_gui_xu", "barkin_elipe", "de_moraes"))
    # exact: (three asserts) the numpy modules' scalar path runs the same operations in the same
    # order through the same libm (math) as the C objects compiled with contraction off
    assert w == float(wgx.omega_e_squared(3.986005e14, 7.0e6, 2.0e13, 1.0, 5e3, 6e3, 7e3))
    c = np.zeros(22)
    c[0], c[3] = 0.3, 0.01
    assert p2 == float(be.series_coefficients_packed(0.7, 0.25, c)[3])       # exact: as above
    # exact: as above
    assert f == float(dm.gravity_gradient_F1(0.3, 1.0, 0.2, 0.1, 0.4, 0.5, 0.0, 0.1, 0.2, 1.0, 0.01, 0.5, 1.0, 1.2, 1.5, 1.0))


@pytest.mark.parametrize("cc", ["gcc", "clang", "tcc"])
def test_every_compiler_gives_the_numpy_results(tmp_path, cc):
    """Shared libraries built by each compiler (contraction off where the compiler has the
    switch; tcc never fuses) evaluate one kernel per paper exactly as numpy does.  gcc: the
    runtime loader's library when its compiler ($CC or cc) is gcc (-O3 and the native flags,
    runtime/loader.py: the build users get and the other tests use, compiled once per run);
    otherwise, and for clang and tcc, -O2 here."""
    if not FOUND[cc]:
        pytest.skip(f"{cc} not installed")
    flags = ["-shared", "-fPIC", "-O2"] + (["-ffp-contract=off"] if cc != "tcc" else [])
    libs = {}
    for mod in ("wang_gui_xu", "de_moraes"):
        from runtime.loader import build_c, find_c_compiler
        if cc == "gcc" and "gcc" in os.path.basename(os.path.realpath(find_c_compiler())):
            libs[mod] = ctypes.CDLL(str(build_c(mod)))
            continue
        so = tmp_path / f"{mod}-{cc}.so"
        r = subprocess.run([cc, *flags, "-o", str(so), str(GEN / f"{mod}.c"), "-lm"], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        libs[mod] = ctypes.CDLL(str(so))
    rng = np.random.default_rng(5)
    wgx, dm = load_python("wang_gui_xu"), load_python("de_moraes")
    from runtime.ckernels import CFrontEnd
    from runtime.kernel_manifest import kernels
    f = CFrontEnd("wang_gui_xu", libs["wang_gui_xu"], kernels("wang_gui_xu")).omega_e_squared.raw   # typed from kernels.json
    g = CFrontEnd("de_moraes", libs["de_moraes"], kernels("de_moraes")).gravity_gradient_F1.raw
    for _ in range(50):
        a = (3.986005e14, rng.uniform(6.5e6, 9e6), rng.uniform(-1e13, 2e13), 1.0, *rng.uniform(1e3, 1e4, 3))
        assert f(*a) == float(wgx.omega_e_squared(*a))
        L2 = rng.uniform(0.5, 2.0)
        b = (L2 * rng.uniform(-0.9, 0.9), L2, L2 * rng.uniform(-0.9, 0.9), *rng.uniform(-3, 3, 6),
             1.0, 0.05, 0.6, 1.0, 1.3, 1.7, 1.0)
        assert g(*b) == float(dm.gravity_gradient_F1(*b))
