"""Where the tests find the toolchains of the other languages (a missing one skips its tests
with a printed reason; .ci/run installs them)."""
import os
import pathlib
import re
import shutil
import subprocess

#: the crate's rust-version (derive/core/backends/rust/templates/Cargo.toml.j2)
RUST_MIN = (1, 68)


def find_cargo():
    """cargo from $CARGO, PATH or rustup's ~/.cargo/bin, if its rustc is at least RUST_MIN;
    else None."""
    found = shutil.which(os.environ.get("CARGO") or "cargo")
    home = pathlib.Path.home() / ".cargo" / "bin" / "cargo"          # rustup's default place
    cargo = found or (str(home) if home.is_file() else None)
    if cargo is None:
        return None
    rustc = pathlib.Path(cargo).with_name("rustc")
    try:
        out = subprocess.run([str(rustc) if rustc.is_file() else "rustc", "--version"],
                             capture_output=True, text=True, timeout=60).stdout
    except OSError:
        return None
    m = re.search(r"(\d+)\.(\d+)", out)
    return cargo if m and (int(m.group(1)), int(m.group(2))) >= RUST_MIN else None
