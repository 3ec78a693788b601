# Rigid-satellite stability: derivation pipeline -> generated kernels.
#   make derive   regenerate generated/ from derive/ + common/ + templates/ (no-op when up to date)
#   make test     verify generated code against the derivation and the printed papers
#   make figures  stability maps (build/figures/)
#   make bench    side-by-side timings
#   make accuracy Wang-Gui-Xu kernels vs the 50-digit reference
#   make mutation mutation testing of the decision code (tools/mutation.py; not part of make test)
#   make mutation-check  the equivalent-mutant list names only mutants that exist (CI runs it)
#   make run ARGS="..."  python -m runtime ... (your own case; README "Your own case")
# Both derive and test create .venv with the pinned requirements on first use.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.requirements-installed
DEV_STAMP := $(VENV)/.dev-requirements-installed

.PHONY: test-fortran-O2 derive derive-force test figures bench accuracy clean venv run mutation mutation-check

# The pinned requirements and the development tools (requirements-dev.txt: mutmut).
venv: $(STAMP) $(DEV_STAMP)

$(STAMP): requirements.txt
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --disable-pip-version-check -q -r requirements.txt
	@touch $@

$(DEV_STAMP): requirements-dev.txt $(STAMP)
	$(VENV)/bin/pip install --disable-pip-version-check -q -r requirements-dev.txt
	@touch $@

derive: $(STAMP)
	$(PY) -m derive

derive-force: $(STAMP)
	$(PY) -m derive --force

# Both cores (pytest-xdist, --dist loadgroup: a module's tests stay in one worker, and each paper's
# build is made once and shared by its freshness and registry tests: tests/conftest.py);
# the ten slowest tests are listed at the end, and every skip with its reason (-rs: a missing
# toolchain -- clang, tcc, gfortran, cargo -- skips its tests, saying which).  tests/mutation/ (the
# mutation driver's own tests) runs in `make mutation-check`, which .ci/run calls after this.
test: $(STAMP)
	$(PY) -m pytest -q -rs -n 2 --dist loadgroup --durations=10 tests --ignore=tests/mutation

# The Fortran backend's tests with the modules compiled at -O2, the flags their headers document
# (make test compiles them at -O0: the same bits, 15x faster to compile; .ci/run runs this too).
test-fortran-O2: $(STAMP)
	SATSTAB_FORTRAN_OPT=-O2 $(PY) -m pytest -q -rs -n 2 --dist loadgroup -p no:cacheprovider tests/test_backend_fortran.py

# The papers, in the order of common/papers.py (the one list of papers); expanded in the
# recipes, after the venv exists.
PAPER_KEYS = $$($(PY) -c "from common.papers import PAPERS; print(' '.join(p.key for p in PAPERS))")

# `make figures` / `make bench` run runtime/<key>/figures.py / bench.py of every paper that has one.
figures: $(STAMP)
	@set -e; keys="$(PAPER_KEYS)"; for k in $$keys; do \
	  if [ -f runtime/$$k/figures.py ]; then echo "$(PY) -m runtime.$$k.figures --out build/figures"; \
	    $(PY) -m runtime.$$k.figures --out build/figures; fi; done

bench: $(STAMP)
	@set -e; keys="$(PAPER_KEYS)"; for k in $$keys; do \
	  if [ -f runtime/$$k/bench.py ]; then echo "$(PY) -m runtime.$$k.bench"; $(PY) -m runtime.$$k.bench; fi; done

# The command line for your own case (README "Your own case"), e.g.
#   make run ARGS="wang-gui-xu map --J2 0.1 --ixx-over-m 1e9 --out build/my-map"
run: $(STAMP)
	$(PY) -m runtime $(ARGS)

clean:
	rm -rf build .pytest_cache
	find . -name __pycache__ -type d -prune -exec rm -rf {} +

accuracy: $(STAMP)
	$(PY) -m runtime.wang_gui_xu.accuracy

# Mutation testing of the decision modules, group by group (tools/mutation.py GROUPS; scratch
# copies under build/mutation/).  Fails on a survivor that tests/mutation/equivalent/ does not list.
#   make mutation GROUPS="normal_form validation"   only these groups
mutation: $(DEV_STAMP)
	$(PY) -m tools.mutation run $(GROUPS)

mutation-check: $(DEV_STAMP)
	$(PY) -m tools.mutation check
	$(PY) -m pytest -q -p no:cacheprovider tests/mutation
