# Rigid-satellite stability: derivation pipeline -> generated kernels.
#   make derive   regenerate generated/ from derive/ + templates/ (no-op when up to date)
#   make test     verify generated code against the derivation and the printed papers
#   make figures  stability maps (build/figures/)
#   make bench    side-by-side timings
# Both derive and test create .venv with the pinned requirements on first use.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.requirements-installed

.PHONY: derive derive-force test figures bench accuracy clean venv

venv: $(STAMP)

$(STAMP): requirements.txt
	@test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --disable-pip-version-check -q -r requirements.txt
	@touch $@

derive: $(STAMP)
	$(PY) -m derive

derive-force: $(STAMP)
	$(PY) -m derive --force

test: $(STAMP)
	$(PY) -m pytest -q tests

figures: $(STAMP)
	$(PY) -m runtime.figures --out build/figures
	$(PY) -m runtime.be_figures --out build/figures

bench: $(STAMP)
	$(PY) -m runtime.bench
	$(PY) -m runtime.be_bench

clean:
	rm -rf build .pytest_cache
	find . -name __pycache__ -type d -prune -exec rm -rf {} +

accuracy: $(STAMP)
	$(PY) tests/measure_wgx_accuracy.py
