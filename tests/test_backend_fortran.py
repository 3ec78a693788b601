"""The Fortran backend (derive/core/backends/fortran/, generated/fortran/<paper>.f90): every
module compiles warning-free under the strict flags, and every kernel of every paper (the
kernel manifest generated/kernels.json) gives the C kernels' results bit for bit -- its scalar
form point by point and its batch form on all points -- and the 50-digit references of
tests/test_all_kernels.py within its BOUND.

A Fortran driver program, written here from the manifest (not in generated/), reads in-domain
points (tools.kernel_domains) from a binary file, calls the scalar form per point and the batch
form on all points and writes both; the C batch form runs on the same points through ctypes.
Each paper's module and driver are compiled once, cached under build/fortran/ by the sha256 of
the sources, the flags and the compiler.  The generated tree is generated/ or
$SATSTAB_GENERATED_DIR (runtime/loader.py), for the C sources as well.

Why bit for bit: the Fortran and the C are printed from the same kernel model by printers that
share the operation order (derive/core/backends/printing.py), both are compiled without
contraction (-ffp-contract=off) or reassociation (no -ffast-math), and both call glibc's libm
(the driver inherits this process's environment, so glibc picks the same sin/cos variant).
Optimisation level: $SATSTAB_FORTRAN_OPT, -O0 in `make test` (gfortran compiles the de Moraes
module in 1 s at -O0, 16 s at -O2), -O2 -- the flags the module's header documents -- in
`make test-fortran-O2`, which .ci/run also runs: every assertion here holds at both levels.
IEEE operations and scalar libm calls are the same at every level (without -ffast-math GCC
applies only value-preserving transformations), but a vectorised loop would call glibc's vector
sin/cos (libmvec: gfortran pre-includes math-vector-fortran.h) -- measured at -O3: rp
conical_beta differs from C -- so the objects are also checked to call no libmvec function.
NaN results are compared as NaN (their sign bit may differ: Fortran's -(a*b) is C's (-a)*b)."""
from __future__ import annotations

import functools
import hashlib
import os
import pathlib
import shutil
import subprocess
import tempfile

import numpy as np
import pytest
import sympy as sp

from runtime.loader import REPO_ROOT, build_lock, generated_dir_path, find_c_compiler, load_c_library
from tools.kernel_domains import points

GFORTRAN = shutil.which(os.environ.get("FC") or "gfortran")
if GFORTRAN is None:
    pytest.skip("gfortran not installed (set FC or install gfortran): the Fortran backend is not "
                "compiled or checked", allow_module_level=True)

from tests.test_all_kernels import BOUND, c_batch, manifest_cases, manifest_papers, reference_error  # noqa: E402  (after the skip: mpmath, sympy)

BUILD_DIR = REPO_ROOT / "build" / "fortran"
#: the flags the generated modules' headers state they compile warning-free with
#: the module's optimisation level (module docstring): -O0 in make test, -O2 in make test-fortran-O2
OPT = os.environ.get("SATSTAB_FORTRAN_OPT", "-O0")
if OPT not in ("-O0", "-O1", "-O2"):
    raise ValueError(f"SATSTAB_FORTRAN_OPT must be -O0, -O1 or -O2 (-O3 vectorises: libmvec), got {OPT!r}")
MODULE_FLAGS = ("-std=f2008", "-Wall", "-Wextra", "-Werror", "-pedantic", "-ffp-contract=off", OPT)
#: the test's driver program: no optimisation needed (it only moves data)
DRIVER_FLAGS = ("-std=f2008", "-ffp-contract=off", "-O0")
N_POINTS = 300          # per kernel, for the bitwise comparisons
N_REFERENCE = 3         # per kernel, for the 50-digit references (mpmath: slow)


PAPERS = manifest_papers()
CASES = manifest_cases(PAPERS)
#: the bitwise comparisons need no build: their own groups (manifest_cases)
BITWISE_CASES = manifest_cases(PAPERS, group="fortran")


# -- the driver program ---------------------------------------------------------------------------

def _continued(items, indent):
    """``a, b, c`` as one free-form statement tail with a continuation after every item."""
    return (", &\n" + " " * indent).join(items)


def _driver_source(module, kernels):
    """A Fortran program: for kernel j of ``kernels`` it reads <dir>/kj.in (int64 n, then every
    argument: n doubles, or K x n column-major for a packed one), and writes <dir>/kj.out: the
    scalar form at each point, then the batch form, each M x n doubles (1/0 for a predicate)."""
    subs, calls = [], []
    for j, k in enumerate(kernels):
        sym = k.symbols["fortran"]
        m = k.n_out if k.returns == "array" else 1
        xs = [f"x{i}" for i in range(len(k.args))]
        decl = [f"real(real64), allocatable :: {x}(:{', :' if a.width > 1 else ''})" for x, a in zip(xs, k.args)]
        alloc = [f"allocate({x}({a.width}, n))" if a.width > 1 else f"allocate({x}(n))" for x, a in zip(xs, k.args)]
        point = [f"{x}(:, i)" if a.width > 1 else f"{x}(i)" for x, a in zip(xs, k.args)]
        if k.returns == "array":
            scalar = f"call {sym['scalar']}({_continued(point + ['s(:, i)'], 10)})"
            batch = f"call {sym['batch']}({_continued(['n'] + xs + ['b'], 8)})"
        elif k.returns == "value":
            scalar = f"s(1, i) = {sym['scalar']}({_continued(point, 10)})"
            batch = f"call {sym['batch']}({_continued(['n'] + xs + ['b(1, :)'], 8)})"
        else:
            scalar = f"s(1, i) = merge(1.0_real64, 0.0_real64, {sym['scalar']}({_continued(point, 10)}))"
            batch = (f"call {sym['batch']}({_continued(['n'] + xs + ['bl'], 8)})\n"
                     "    b(1, :) = merge(1.0_real64, 0.0_real64, bl)")
        subs.append(f"""
  subroutine run{j}(dir)
    character(*), intent(in) :: dir
    integer :: u, n, i
    integer(int64) :: n8
    {chr(10).join('    ' + d for d in decl).strip()}
    real(real64), allocatable :: s(:, :), b(:, :)
    logical, allocatable :: bl(:)
    open(newunit=u, file=dir//'/k{j}.in', access='stream', form='unformatted', status='old', action='read')
    read(u) n8
    n = int(n8)
    {chr(10).join('    ' + a for a in alloc).strip()}
    {chr(10).join(f'    read(u) {x}' for x in xs).strip()}
    close(u)
    allocate(s({m}, n), b({m}, n), bl(n))
    do i = 1, n
      {scalar}
    end do
    {batch}
    open(newunit=u, file=dir//'/k{j}.out', access='stream', form='unformatted', status='replace', action='write')
    write(u) s
    write(u) b
    close(u)
  end subroutine run{j}""")
        calls.append(f"  call run{j}(dir(1:length))")
    return f"""program driver
  use, intrinsic :: iso_fortran_env, only: int64, real64
  use {module}
  implicit none
  character(len=4096) :: dir
  integer :: length
  call get_command_argument(1, dir, length)
{chr(10).join(calls)}
contains
{''.join(subs)}
end program driver
"""


def _compile(source: str, stem: str, kernels, module):
    """The driver executable for the module ``source`` (cached in build/fortran/): the module
    compiled with MODULE_FLAGS (its compiler output must be empty), the driver with DRIVER_FLAGS."""
    driver = _driver_source(module, kernels)
    version = subprocess.run([GFORTRAN, "--version"], capture_output=True, text=True).stdout
    key = hashlib.sha256("\0".join((source, driver, GFORTRAN, version, *MODULE_FLAGS, *DRIVER_FLAGS)).encode())
    target = BUILD_DIR / f"{stem}-{key.hexdigest()[:16]}"
    exe = target / "driver"
    with build_lock(target):
        if not exe.is_file():
            tmp = pathlib.Path(tempfile.mkdtemp(prefix=f".{stem}.", dir=BUILD_DIR))
            try:
                (tmp / f"{stem}.f90").write_text(source)
                (tmp / "driver.f90").write_text(driver)
                r = subprocess.run([GFORTRAN, *MODULE_FLAGS, "-c", f"{stem}.f90", "-o", f"{stem}.o"],
                                   cwd=tmp, capture_output=True, text=True)
                assert r.returncode == 0 and r.stdout == r.stderr == "", f"{stem}.f90:\n{r.stdout}{r.stderr}"
                r = subprocess.run([GFORTRAN, *DRIVER_FLAGS, "driver.f90", f"{stem}.o", "-o", "driver"],
                                   cwd=tmp, capture_output=True, text=True)
                assert r.returncode == 0, r.stderr
                shutil.rmtree(target, ignore_errors=True)
                os.replace(tmp, target)
            finally:
                shutil.rmtree(tmp, ignore_errors=True)
    return exe


def _run(exe, kernels, inputs):
    """Run the driver on ``inputs`` ([[column arrays per argument]] per kernel): [(scalar,
    batch)] per kernel, each an (n, M) array, point-major like the C batch forms."""
    with tempfile.TemporaryDirectory() as d:
        for j, cols in enumerate(inputs):
            with open(f"{d}/k{j}.in", "wb") as f:
                f.write(np.int64(len(cols[0])).tobytes())
                for c in cols:
                    f.write(np.ascontiguousarray(c, dtype=np.float64).tobytes())
        r = subprocess.run([str(exe), d], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        out = []
        for j, (k, cols) in enumerate(zip(kernels, inputs)):
            n, m = len(cols[0]), k.n_out if k.returns == "array" else 1
            both = np.fromfile(f"{d}/k{j}.out", dtype=np.float64).reshape(2, n, m)
            out.append((both[0], both[1]))
    return out


def _columns(x, widths):
    cols, j = [], 0
    for _, w in widths:
        cols.append(np.ascontiguousarray(x[:, j:j + w] if w > 1 else x[:, j]))
        j += w
    return cols


def _same_bits(a, b):
    """Equal bit patterns, or both NaN."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return (a.view(np.uint64) == b.view(np.uint64)) | (np.isnan(a) & np.isnan(b))


_built = {}     # paper key -> its driver executable (the module's object is beside it)


@functools.lru_cache(maxsize=None)
def paper_run(key):
    """Compile paper ``key``'s module and driver, run every kernel on N_POINTS in-domain points:
    {kernel name: (KernelInfo, input columns, Fortran scalar, Fortran batch, C batch)}."""
    gen = generated_dir_path()
    src = gen / "fortran" / f"{key}.f90"
    if not src.is_file():
        raise FileNotFoundError(f"generated Fortran module {src} not found; run `make derive` to generate it")
    kernels = PAPERS[key]
    exe = _built[key] = _compile(src.read_text(), key, kernels, f"{key}_kernels")
    rng = np.random.default_rng(43)
    inputs = [_columns(points(key, k.widths, rng, N_POINTS, kernel=k.name), k.widths) for k in kernels]
    lib = load_c_library(key)
    results = _run(exe, kernels, inputs)
    return {k.name: (k, cols, s, b, c_batch(lib, k, cols)) for k, cols, (s, b) in zip(kernels, inputs, results)}


# -- the tests ------------------------------------------------------------------------------------

def test_every_paper_has_a_fortran_module():
    assert PAPERS, f"kernel manifest {generated_dir_path() / 'kernels.json'} not found; run `make derive`"
    for key, kernels in PAPERS.items():
        assert (generated_dir_path() / "fortran" / f"{key}.f90").is_file(), key
        assert all("fortran" in k.symbols for k in kernels), key


@pytest.mark.parametrize("key, name", BITWISE_CASES)
def test_fortran_equals_c_bitwise(key, name):
    """Scalar form per point == batch form == the C batch form, bit for bit."""
    k, cols, scalar, batch, c = paper_run(key)[name]
    # exact: one scalar procedure body, called per point and from the batch loop
    assert np.all(_same_bits(scalar, batch)), name
    # exact: the same operations in the same order as C (shared printing rules,
    # -ffp-contract=off, no reassociation), the same libm (module docstring)
    same = _same_bits(batch, c)
    assert np.all(same), f"{name}: {np.count_nonzero(~same)} of {same.size} outputs differ from C"


@pytest.mark.parametrize("key", [pytest.param(k, marks=pytest.mark.xdist_group(f"paper:{k}")) for k in PAPERS])
def test_no_vector_libm_calls(key):
    """The compiled module calls libm's scalar functions only: no libmvec symbol (_ZGV...),
    which a vectorised loop over sin/cos would bring (module docstring)."""
    nm = shutil.which("nm")
    if nm is None:
        pytest.skip("nm (binutils) not installed")
    paper_run(key)
    obj = _built[key].parent / f"{key}.o"
    symbols = subprocess.run([nm, "-u", str(obj)], capture_output=True, text=True, check=True).stdout
    assert "_ZGV" not in symbols, [s for s in symbols.split() if s.startswith("_ZGV")]


@pytest.mark.parametrize("key, name", CASES)
def test_fortran_against_50_digit_evaluation(key, name):
    """The Fortran scalar form at the first points vs the 50-digit evaluation of the kernel's
    derived expressions (tests/test_all_kernels.py:_reference; needs the paper's build)."""
    k, cols, scalar, _, _ = paper_run(key)[name]
    worst = reference_error(key, name, k, cols, scalar, N_REFERENCE)
    print(f"{key}.{name}: max error / scale = {worst:.2e}")
    # bound: model, the stated bound of another test: tests/test_all_kernels.py's BOUND for the
    # numpy and C kernels, whose operations these are bit for bit (test_fortran_equals_c_bitwise)
    assert worst <= BOUND


def test_long_statements_split_exactly(tmp_path):
    """Statements beyond the free-form limits (MAX_CONTINUATIONS continuation lines) are split
    into partial sums and hoisted operands without changing an operation: a synthetic kernel
    (a sum, a product with a long factor, a merge, and a predicate on long sides, each far past
    the limit) rendered by the C and Fortran backends gives the same bits."""
    from derive.core.backends.c import BACKEND as C
    from derive.core.backends.fortran import BACKEND as F
    from derive.core.backends.fortran.printer import MAX_CONTINUATIONS, MAX_LINE, FortranPrinter
    from derive.core.codegen import Arg, Kernel, PaperContext, kernel_model

    # three arguments with names of 60 characters, and sums of 125 monomials of degree <= 12
    names = [c * 60 for c in "uvw"]
    u, v, w = sp.symbols(names)
    args = [Arg(n, f"{n[0]} [-]") for n in names]
    s1 = sp.Add(*[sp.Rational(2 * a + 3 * b + c + 1, 7 + (a + b + c) % 5) * u**a * v**b * w**c
                  for a in range(5) for b in range(5) for c in range(5)])
    s2 = s1.subs({u: v, v: w, w: u}) - u
    outputs = [("sum", s1, "a long sum"), ("product", u * sp.cos(v) * s2 * (s1 + 1), "a long factor"),
               ("select", sp.Piecewise((s1, u > v), (s2, True)), "merge of long operands")]
    kernels = [Kernel(name="long_array", doc="long statements", args=args, outputs=outputs, cse=False),
               Kernel(name="long_predicate", doc="long predicate", args=args,
                      outputs=[("ok", sp.And(s1 > s2 * u, u > 0), "long sides")], kind="bool", cse=False)]
    paper = PaperContext(module="long_statements", prefix="ls_",
                         header=dict(title="t", paper="p", equations="e", derive_step="s", tool_versions="v"))
    models = [kernel_model(k) for k in kernels]
    files = {**C.paper_files(models, paper), **F.paper_files(models, paper)}
    src = files["fortran/long_statements.f90"]
    # the splitting was needed: one line of s1 would not fit in a statement
    assert len(FortranPrinter().doprint(s1)) > MAX_LINE * (MAX_CONTINUATIONS + 1)
    assert "split1_" in src
    run = 0
    for line in src.splitlines():
        assert len(line) <= MAX_LINE, line
        run = run + 1 if line.endswith("&") else 0
        assert run <= MAX_CONTINUATIONS
    for rel, text in files.items():
        (tmp_path / pathlib.Path(rel).name).write_text(text)
    cc = find_c_compiler()
    r = subprocess.run([cc, "-O0", "-std=c99", "-fPIC", "-shared", "-ffp-contract=off", "-o", "ls.so",
                        "long_statements.c", "-lm"], cwd=tmp_path, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    import ctypes
    lib = ctypes.CDLL(str(tmp_path / "ls.so"))

    class Info:        # what the driver and c_batch read of a manifest entry
        def __init__(self, m):
            self.returns, self.n_out = m.returns, m.n_out
            self.args = [type("A", (), {"width": 1})()] * 3
            self.symbols = {b.name: b.symbols(m, paper) for b in (C, F)}

    infos = [Info(m) for m in models]
    exe = _compile(src, "long_statements", infos, "long_statements_kernels")
    rng = np.random.default_rng(5)
    cols = [rng.uniform(-2, 2, 50) for _ in names]
    for info, (scalar, batch) in zip(infos, _run(exe, infos, [cols, cols])):
        c = c_batch(lib, info, cols)
        # exact: the same operations in the same order as C (the split changes none)
        assert np.all(_same_bits(scalar, c)) and np.all(_same_bits(batch, c))
