# `make demo` and `make test` each set up .venv (plain python3 -m venv) on first use.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test test-fast lint docs clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

$(STAMP): $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/uavplan solve dataset1 --method certify --plot demo-front.png

test: $(STAMP)
	$(BIN)/python -m pytest -n auto

test-fast: $(STAMP)
	$(BIN)/python -m pytest -n auto -m "not slow"

# mypy reads the package as it installs: src/uavplan with model/, solvers/, heuristics/ and data/
# linked in as its subpackages (the package-dir mapping of pyproject.toml), in build/typecheck.
TYPECHECK := build/typecheck/uavplan

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	rm -rf build/typecheck && mkdir -p $(TYPECHECK)
	cp -rs $(CURDIR)/src/uavplan/. $(TYPECHECK)/
	for d in model solvers heuristics data; do ln -s $(CURDIR)/$$d $(TYPECHECK)/$$d; done
	cd build/typecheck && $(CURDIR)/$(BIN)/mypy --config-file $(CURDIR)/pyproject.toml -p uavplan

# The site (docs/conf.py): every warning an error, every reference checked (-n), nothing fetched.
# The notebooks run through jupyter-cache in build/jupyter_cache, which make test fills; those
# not in it run first, a line each (docs/_ext/notebook_cache.py).
docs: $(STAMP)
	rm -rf docs/generated  # autosummary's stubs, written anew
	$(BIN)/sphinx-build -b html -W --keep-going -n -q docs build/docs/html
	@# Every page in headless Chromium, 1400 px wide: no JavaScript or console error, nothing
	@# loaded off the machine, every figure drawn, every equation typeset and no raw TeX
	@# delimiter left; a line per page (exit 2 of the check: no browser, skipped).
	@$(BIN)/python tests/support/browser.py --site build/docs/html --width 1400 \
	  --screenshots build/screenshots/docs; rc=$$?; \
	if [ $$rc -eq 2 ]; then echo "browser check of the site skipped: no Chromium"; \
	elif [ $$rc -ne 0 ]; then exit $$rc; fi

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache
