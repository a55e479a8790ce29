# `make run` and `make test` each set up .venv on their own; nothing else needs installing.
PYTHON ?= python3.11
VENV := .venv
STAMP := $(VENV)/.installed

# The 3-D view's test drives Debian's Chromium headless (a system package, so apt installs it).
CHROMIUM := /usr/bin/chromium
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: run test test-fast lint bench clean

$(STAMP): pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --upgrade pip
	$(VENV)/bin/pip install --quiet -c constraints.txt -e '.[dev]'
	touch $(STAMP)

run: $(STAMP)
	$(VENV)/bin/tamp run square --gif square.gif

$(CHROMIUM):
	$(SUDO) apt-get install -y -q chromium >/dev/null || \
		($(SUDO) apt-get update -q >/dev/null && $(SUDO) apt-get install -y -q chromium >/dev/null)

test: $(STAMP) $(CHROMIUM)
	$(VENV)/bin/python -m pytest -q

# Without what is marked integration (training, notebooks, Chromium, whole episodes, fuzzing).
test-fast: $(STAMP)
	$(VENV)/bin/python -m pytest -q -m "not slow and not integration"

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/ruff format --check .
	$(VENV)/bin/mypy

bench: $(STAMP)
	$(VENV)/bin/python benchmarks/symbolic_planners.py

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache
