"""The Rust backend (derive/core/backends/rust/, the crate generated/rust/): the crate builds,
its own generated `cargo test` passes, `cargo clippy --all-targets -- -D warnings` is clean, and
every kernel of every paper (the kernel manifest generated/kernels.json) gives the C kernels'
results bit for bit -- its scalar form point by point and its batch form on all points -- and
the 50-digit references of tests/test_all_kernels.py within its BOUND.

The crate is copied to build/rust/crate/ (only the files that changed, so cargo's fingerprints
hold; cargo writes Cargo.lock next to Cargo.toml, and nothing may be written into generated/)
and built there with CARGO_TARGET_DIR=build/rust/target, cached between runs.  A driver binary
crate, written here from the manifest into build/rust/driver/ and depending on the copy by path,
reads in-domain points (tools.kernel_domains) from binary files, calls the scalar form per point
and the batch form on all points and writes both; the C batch form runs on the same points
through ctypes.  The generated tree is generated/ or $SATSTAB_GENERATED_DIR (runtime/loader.py),
for the C sources as well.

Why bit for bit: Rust and C are printed from the same kernel model by printers that share the
operation order (derive/core/backends/printing.py); rustc has no fast-math, so it never
reassociates nor contracts a*b + c into an FMA (the printer never emits mul_add), and the C is
compiled with -ffp-contract=off; f64::sin/cos are calls of glibc's libm on linux-gnu, as in C
(the driver inherits this process's environment, so glibc picks the same sin/cos variant), sqrt
and abs are the IEEE operations.  The crate is built in the debug profile: the optimisation level
changes no result (LLVM applies only value-preserving rewrites to floating-point code without
fast-math flags; measured: debug and release drivers agree on all 423600 outputs of 300 points
per kernel), and a cold debug build of the crate takes less than half the time of a release
build (measured: 2.8-3.3 s vs 5.8-8.1 s; the de_moraes module alone 2.0 s vs 5.3-6.8 s), which
keeps this module short.  NaN results are compared as NaN: Rust leaves NaN bit patterns unspecified."""
from __future__ import annotations

import ast
import functools
import os
import pathlib
import re
import shutil
import subprocess
import tempfile
import time

import numpy as np
import pytest

from runtime.loader import REPO_ROOT, build_lock, generated_dir_path, load_c_library
from tests.toolchains import find_cargo
from tools.kernel_domains import points


CARGO = find_cargo()
if CARGO is None:
    print("test_backend_rust: cargo (with rustc >= 1.68) not found (set CARGO or install Rust): the Rust backend is not built or checked")
    pytest.skip("cargo (with rustc >= 1.68) not found (set CARGO or install Rust): the Rust backend is not built or checked",
                allow_module_level=True)

from tests.test_all_kernels import BOUND, c_batch, manifest_cases, manifest_papers, reference_error  # noqa: E402  (after the skip: mpmath, sympy)

BUILD_DIR = REPO_ROOT / "build" / "rust"
CRATE = BUILD_DIR / "crate"
DRIVER = BUILD_DIR / "driver"
TARGET = BUILD_DIR / "target"
N_POINTS = 300          # per kernel, for the bitwise comparisons
N_REFERENCE = 4         # per kernel, for the 50-digit references (mpmath: slow)


PAPERS = manifest_papers()
KERNELS = [k for ks in PAPERS.values() for k in ks]          # the driver's kernel j
CASES = manifest_cases(PAPERS)
#: the bitwise comparisons need no build: their own groups (manifest_cases)
BITWISE_CASES = manifest_cases(PAPERS, group="rust")


def _cargo(*args, cwd):
    """Run cargo offline with the shared target directory; (returncode, stdout + stderr)."""
    env = dict(os.environ, CARGO_TARGET_DIR=str(TARGET))
    env["PATH"] = str(pathlib.Path(CARGO).parent) + os.pathsep + env.get("PATH", "")   # rustc beside cargo
    r = subprocess.run([CARGO, *args, "--offline"] if "--" not in args else
                       [CARGO, *args[:args.index("--")], "--offline", *args[args.index("--"):]],
                       cwd=cwd, env=env, capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def _sync(src: pathlib.Path, dst: pathlib.Path, keep=("Cargo.lock",)):
    """Make ``dst`` a copy of the tree ``src``, writing only the files whose bytes differ (their
    mtimes are cargo's fingerprints) and deleting the others, except ``keep``."""
    want = {p.relative_to(src): p.read_bytes() for p in src.rglob("*") if p.is_file()}
    for p in sorted(dst.rglob("*")) if dst.exists() else []:
        rel = p.relative_to(dst)
        if p.is_file() and rel not in want and str(rel) not in keep:
            p.unlink()
    for rel, data in want.items():
        target = dst / rel
        if not target.is_file() or target.read_bytes() != data:
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(data)


def _write_if_changed(path: pathlib.Path, text: str):
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.is_file() or path.read_text() != text:
        path.write_text(text)


# -- the driver crate -----------------------------------------------------------------------------

def _driver_source(kernels):
    """main.rs of the driver: for kernel j of ``kernels`` it reads <dir>/kj.in (u64 n, then every
    argument: n doubles, or n x K point-major for a packed one), if present, and writes
    <dir>/kj.out: the scalar form at each point, then the batch form, each n x M doubles
    point-major (1.0/0.0 for a predicate)."""
    runs = []
    for j, k in enumerate(kernels):
        sym = k.symbols["rust"]
        m = k.n_out if k.returns == "array" else 1
        xs = [f"x{i}" for i in range(len(k.args))]
        split = "\n".join(f"    let ({x}, v) = v.split_at(n{f' * {a.width}' if a.width > 1 else ''});"
                          for x, a in zip(xs, k.args))
        point = ", ".join(f"packed({x}, i)" if a.width > 1 else f"{x}[i]" for x, a in zip(xs, k.args))
        rtype, push = {"array": (f"[f64; {m}]", "s.extend_from_slice(&r)"), "value": ("f64", "s.push(r)"),
                       "predicate": ("bool", "s.push(f64::from(r))")}[k.returns]
        runs.append(f"""
/// {k.paper}.{k.name}
fn run{j}(dir: &str) {{
    let (n, v) = read_input(&format!("{{dir}}/k{j}.in"));
    let v = &v[..];
{split}
    assert!(v.is_empty(), "k{j}.in: {{}} values too many", v.len());
    let mut s = Vec::with_capacity(n * {m});
    for i in 0..n {{
        let r: {rtype} = {sym['scalar']}({point});
        {push};
    }}
    let mut b = vec![0.0; n * {m}];
    {sym['batch']}({''.join(x + ', ' for x in xs)}&mut b);
    write_output(&format!("{{dir}}/k{j}.out"), &s, &b);
}}""")
    return f"""//! Driver of tests/test_backend_rust.py (written there from the kernel manifest).
#![forbid(unsafe_code)]
#![allow(clippy::needless_range_loop)]

fn read_input(path: &str) -> (usize, Vec<f64>) {{
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{{path}}: {{e}}"));
    let n = u64::from_le_bytes(bytes[..8].try_into().unwrap()) as usize;
    let v = bytes[8..].chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().unwrap())).collect();
    (n, v)
}}

fn write_output(path: &str, scalar: &[f64], batch: &[f64]) {{
    let bytes: Vec<u8> = scalar.iter().chain(batch).flat_map(|x| x.to_le_bytes()).collect();
    std::fs::write(path, bytes).unwrap_or_else(|e| panic!("{{path}}: {{e}}"));
}}

fn packed<const K: usize>(v: &[f64], i: usize) -> &[f64; K] {{
    v[i * K..(i + 1) * K].try_into().unwrap()
}}
{''.join(runs)}

fn main() {{
    let dir = std::env::args().nth(1).expect("usage: driver DIR");
    let runs: [fn(&str); {len(kernels)}] = [{', '.join(f'run{j}' for j in range(len(kernels)))}];
    for (j, run) in runs.iter().enumerate() {{
        if std::path::Path::new(&format!("{{dir}}/k{{j}}.in")).exists() {{
            run(&dir);
        }}
    }}
}}
"""


DRIVER_TOML = """# Driver of tests/test_backend_rust.py (written there).
[package]
name = "satstab_kernels_driver"
version = "0.0.0"
edition = "2021"
publish = false

[dependencies]
satstab_kernels = { path = "../crate" }

[workspace]
"""


@functools.lru_cache(maxsize=None)
def build():
    """Copy the generated crate to build/rust/crate, write the driver, build both (debug);
    the driver executable.  Prints the build time (near zero when cached)."""
    src = generated_dir_path() / "rust"
    if not (src / "Cargo.toml").is_file():
        raise FileNotFoundError(f"generated Rust crate {src} not found; run `make derive` to generate it")
    with build_lock(BUILD_DIR / "sync"):
        _sync(src, CRATE)
        _write_if_changed(DRIVER / "Cargo.toml", DRIVER_TOML)
        _write_if_changed(DRIVER / "src" / "main.rs", _driver_source(KERNELS))
        t0 = time.perf_counter()
        rc, log = _cargo("build", cwd=DRIVER)
        assert rc == 0, log
        print(f"cargo build (crate + driver, debug): {time.perf_counter() - t0:.1f} s")
    return TARGET / "debug" / "satstab_kernels_driver"


def _columns(x, widths):
    cols, j = [], 0
    for _, w in widths:
        cols.append(np.ascontiguousarray(x[:, j:j + w] if w > 1 else x[:, j]))
        j += w
    return cols


def _run(exe, indices, inputs):
    """Run the driver on ``inputs`` ([column arrays per argument] of kernel j, for j in
    ``indices``): [(scalar, batch)] per kernel, each an (n, M) array, point-major."""
    with tempfile.TemporaryDirectory(dir=BUILD_DIR) as d:
        for j, cols in zip(indices, inputs):
            with open(f"{d}/k{j}.in", "wb") as f:
                f.write(np.uint64(len(cols[0])).astype("<u8").tobytes())
                for c in cols:
                    f.write(np.ascontiguousarray(c, dtype="<f8").tobytes())
        r = subprocess.run([str(exe), d], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        out = []
        for j, cols in zip(indices, inputs):
            k, n = KERNELS[j], len(cols[0])
            both = np.fromfile(f"{d}/k{j}.out", dtype="<f8")
            assert both.size == 2 * n * (k.n_out if k.returns == "array" else 1), (k.name, both.size)
            both = both.reshape(2, n, -1)
            out.append((both[0], both[1]))
    return out


def _same_bits(a, b):
    """Equal bit patterns, or both NaN."""
    a, b = np.asarray(a, dtype=np.float64), np.asarray(b, dtype=np.float64)
    return (a.view(np.uint64) == b.view(np.uint64)) | (np.isnan(a) & np.isnan(b))


@functools.lru_cache(maxsize=None)
def paper_run(key):
    """Run every kernel of paper ``key`` on N_POINTS in-domain points: {kernel name:
    (KernelInfo, input columns, Rust scalar, Rust batch, C batch)}."""
    exe = build()
    indices = [j for j, k in enumerate(KERNELS) if k.paper == key]
    rng = np.random.default_rng(47)
    inputs = [_columns(points(key, KERNELS[j].widths, rng, N_POINTS, kernel=KERNELS[j].name), KERNELS[j].widths)
              for j in indices]
    lib = load_c_library(key)
    results = _run(exe, indices, inputs)
    return {KERNELS[j].name: (KERNELS[j], cols, s, b, c_batch(lib, KERNELS[j], cols))
            for j, cols, (s, b) in zip(indices, inputs, results)}


# -- the printed statements, read as Python -------------------------------------------------------

class _MethodsAsCalls(ast.NodeTransformer):
    """x.f(y) -> f(x, y): Rust's method calls as C's function calls."""

    def visit_Call(self, node):
        self.generic_visit(node)
        if isinstance(node.func, ast.Attribute):
            return ast.Call(func=ast.Name(id=node.func.attr, ctx=ast.Load()),
                            args=[node.func.value, *node.args], keywords=[])
        return node


def _rust_if_as_tuple(text):
    """Rust's (if c { a } else if d { b } else { e }) as the tuple ((c), T, (a), E, ((d), T,
    (b), E, (e))): the shape _c_ternary_as_tuple gives C's ((c) ? (a) : ((d) ? (b) : (e)))."""
    out, depth = [], []
    text = f"({text})" if text.startswith("if ") else text         # a let's initialiser
    for tok in re.split(r"(\(if | \} else if | \{ | \} else \{ | \}\))", text):
        if tok == "(if ":
            out.append("((")
            depth.append(0)
        elif tok == " } else if ":
            out.append("), E, ((")
            depth[-1] += 1
        elif tok == " { ":
            out.append("), T, (")
        elif tok == " } else { ":
            out.append("), E, (")
        elif tok == " })":
            out.append("))" + ")" * depth.pop())
        else:
            out.append(tok)
    return "".join(out)


def _c_ternary_as_tuple(text):
    return text.replace(") ? (", "), T, (").replace("\n: (", ", E, (")


def _tree(text, rust):
    """Python's reading of a printed expression (for the operators both languages print --
    unary minus, * / + -, comparisons, parenthesised & |, calls, indexing, fields -- Python
    groups as Rust does, and as C does where & and | have parenthesised operands)."""
    if rust:
        text = _rust_if_as_tuple(text.replace("std::f64::consts::PI", "3.14159265358979323846"))
        text = re.sub(r"(\d)_f64\b", r"\1", text)
        tree = _MethodsAsCalls().visit(ast.parse(text.strip(), mode="eval"))
    else:
        text = re.sub(r"\b\w+_dd_(\w+)\(", r"dd_\1(", _c_ternary_as_tuple(text)).replace("fabs(", "abs(")
        tree = ast.parse(text.strip(), mode="eval")
    return ast.dump(tree)


def _c_statements(source, symbol):
    """[(kind, name, tree)] of the body of C's <symbol>_impl."""
    body = re.search(r"\nstatic inline \w+ " + symbol + r"_impl\([^)]*\)\n\{\n(.*?)\n\}\n", source, re.S).group(1)
    body = re.sub(r"/\*.*?\*/", "", body, flags=re.S)
    out = []
    for stmt in (s.strip().rstrip(";").strip() for s in re.split(r";[ \t]*\n", body) if s.strip()):
        if m := re.fullmatch(r"\(void\)(\w+)", stmt):
            out.append(("unused", m.group(1), ""))
        elif m := re.fullmatch(r"const \w+ (\w+) = (.*)", stmt, re.S):
            out.append(("let", m.group(1), _tree(m.group(2), False)))
        elif m := re.fullmatch(r"out\[(\d+)\] = (.*)", stmt, re.S):
            out.append(("out", m.group(1), _tree(m.group(2), False)))
        elif m := re.fullmatch(r"return (.*)", stmt, re.S):
            out.append(("out", "0", _tree(m.group(1), False)))
        else:
            raise AssertionError(f"{symbol}: unread C statement {stmt[:80]!r}")
    return out


def _rust_statements(source, name):
    """[(kind, name, tree)] of the body of Rust's pub fn <name>."""
    body = re.search(r"\npub fn " + name + r"\([^)]*\) -> [^{]*\{\n(.*?)\n\}\n", source, re.S).group(1)
    body = re.sub(r"//[^\n]*", "", body)
    *stmts, tail = [s.strip() for s in re.split(r";[ \t]*\n", body)]
    out = []
    for stmt in stmts:
        if m := re.fullmatch(r"let _ = (\w+)", stmt):
            out.append(("unused", m.group(1), ""))
        elif m := re.fullmatch(r"let (\w+) = (.*)", stmt, re.S):
            out.append(("let", m.group(1), _tree(m.group(2), True)))
        else:
            raise AssertionError(f"{name}: unread Rust statement {stmt[:80]!r}")
    if tail.startswith("["):
        elements = [e.strip().rstrip(",") for e in tail[1:-1].strip().splitlines()]
        out += [("out", str(i), _tree(e, True)) for i, e in enumerate(elements)]
    else:
        out.append(("out", "0", _tree(tail, True)))
    return out


# -- the tests ------------------------------------------------------------------------------------

def test_every_paper_has_a_rust_module():
    assert PAPERS, f"kernel manifest {generated_dir_path() / 'kernels.json'} not found; run `make derive`"
    crate = generated_dir_path() / "rust"
    assert (crate / "src" / "lib.rs").is_file(), f"{crate} not found; run `make derive`"
    lib = (crate / "src" / "lib.rs").read_text()
    for key, kernels in PAPERS.items():
        assert (crate / "src" / f"{key}.rs").is_file(), key
        assert f"\npub mod {key};\n" in lib, key
        for k in kernels:
            assert k.symbols["rust"] == {"scalar": f"satstab_kernels::{key}::{k.name}",
                                         "batch": f"satstab_kernels::{key}::{k.name}_n"}, k.name
    assert "#![forbid(unsafe_code)]" in lib


@pytest.mark.parametrize("key", list(PAPERS))
def test_rust_statements_read_as_c(key):
    """Every statement of every kernel (steps, double-double operations, outputs) is the C
    kernel's, operator for operator: both printed texts read as the same expression tree
    (Python's grouping, which is Rust's for the Rust text and C's for the C text: _tree), with
    x.f() read as f(x).  This checks the grouping Rust gives the printed text (unary minus
    against method calls, typed literals, dropped parentheses, if/else against ?:) at every
    operation, not only at the sample points of test_rust_equals_c_bitwise."""
    gen = generated_dir_path()
    c_src, rust_src = (gen / "c" / f"{key}.c").read_text(), (gen / "rust" / "src" / f"{key}.rs").read_text()
    for k in PAPERS[key]:
        c, rust = _c_statements(c_src, k.symbols["c"]["scalar"]), _rust_statements(rust_src, k.name)
        assert len(c) == len(rust) and any(s[0] == "out" for s in c), k.name
        for a, b in zip(c, rust):
            assert a == b, f"{k.name}: C {a[:2]} reads differently from Rust {b[:2]}"


def test_cargo_test_passes():
    """The crate's own test (generated from the manifest): scalar == batch at sample points,
    output counts, the batch forms' length checks."""
    build()
    t0 = time.perf_counter()
    rc, log = _cargo("test", cwd=CRATE)
    print(f"cargo test: {time.perf_counter() - t0:.1f} s")
    assert rc == 0, log
    n_tests = len(KERNELS) + len(PAPERS)        # one per kernel, one length check per paper
    assert f"test result: ok. {n_tests} passed; 0 failed" in log, log[-3000:]


def test_clippy_is_clean():
    rc, _ = _cargo("clippy", "--version", cwd=CRATE)
    if rc != 0:
        print("test_backend_rust: cargo clippy not installed: lint check skipped")
        pytest.skip("cargo clippy not installed (rustup component add clippy)")
    build()
    rc, log = _cargo("clippy", "--all-targets", "--", "-D", "warnings", cwd=CRATE)
    assert rc == 0, log
    assert "warning" not in log, log


@pytest.mark.parametrize("key, name", BITWISE_CASES)
def test_rust_equals_c_bitwise(key, name):
    """Scalar form per point == batch form == the C batch form, bit for bit."""
    k, cols, scalar, batch, c = paper_run(key)[name]
    # exact: the batch form calls the scalar function at each point
    assert np.all(_same_bits(scalar, batch)), name
    # exact: the same operations in the same order as C (shared printing rules, no contraction
    # or reassociation in rustc nor in C with -ffp-contract=off), the same libm (module docstring)
    same = _same_bits(batch, c)
    assert np.all(same), f"{name}: {np.count_nonzero(~same)} of {same.size} outputs differ from C"


@pytest.mark.parametrize("key, name", CASES)
def test_rust_against_50_digit_evaluation(key, name):
    """The Rust scalar form at the first points vs the 50-digit evaluation of the kernel's
    derived expressions (tests/test_all_kernels.py:_reference; needs the paper's build)."""
    k, cols, scalar, _, _ = paper_run(key)[name]
    worst = reference_error(key, name, k, cols, scalar, N_REFERENCE)
    print(f"{key}.{name}: max error / scale = {worst:.2e}")
    # bound: model, the bound of test_all_kernels.py (BOUND: measured there for numpy and C,
    # whose operations these are)
    assert worst <= BOUND
