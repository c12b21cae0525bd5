# Two commands for a fresh machine (only Python 3.11, pip and gcc needed):
#   make evaluate   set up .venv and run the main job (expert on the benchmark routes)
#   make test       set up .venv and run the test suite
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: setup evaluate test nets clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

evaluate: $(STAMP)
	$(PY) runner.py evaluate --agent expert --routes all --out results/expert --resume

test: $(STAMP)
	$(PY) -m pytest -q

nets: $(STAMP)
	$(PY) runner.py build-nets

clean:
	rm -rf $(VENV) .pytest_cache
