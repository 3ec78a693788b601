"""The target languages of `make derive`: one backend per folder (printer, templates, output
files), rendered in the order of NAMES.  Adding a language (README, "Adding a language"): a
folder ``derive/core/backends/<name>/`` whose ``__init__.py`` defines ``BACKEND`` (a
:class:`~derive.core.backends.base.Backend`), and its name in NAMES."""
import importlib

NAMES = ("c", "numpy", "fortran", "rust")

BACKENDS = tuple(importlib.import_module(f"{__name__}.{name}").BACKEND for name in NAMES)
