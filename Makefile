# Two commands for a fresh machine (only Python 3.11, pip and gcc needed):
#   make evaluate   set up .venv and run the main job: the fusionassurance agent drives the 42 benchmark routes
#                   into results/runs/evaluate (not in git; resumes if stopped), then compares with the committed row
#   make results    print the committed tables (results/network, results/expert, results/oracle, results/rules-oracle) without driving
#   make expert     the privileged expert on the same routes (the reference row)
#   make test       set up .venv and run the test suite
#   make paper      the paper's tables: every row, 3 seeds, resumable (results/paper; many hours on 2 cores)
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: setup evaluate results expert paper test nets clean

setup: $(STAMP)

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e '.[test]'
	touch $(STAMP)

EVAL_OUT ?= results/runs/evaluate

evaluate: $(STAMP)
	$(PY) runner.py evaluate --agent fusionassurance --routes all --out $(EVAL_OUT) --workers 2 --resume
	@echo; echo "your run ($(EVAL_OUT)) beside the committed one (results/network):"; echo
	@$(PY) runner.py report $(EVAL_OUT) results/network --keep-summaries --out $(EVAL_OUT)/compare | sed -n '3,9p'

results:
	@for d in results/network results/expert results/oracle results/rules-oracle; do if [ -f $$d/summary.md ]; then sed -n "1,12p" $$d/summary.md; else echo "$$d: no summary.md yet"; fi; echo; done

expert: $(STAMP)
	$(PY) runner.py evaluate --agent expert --routes all --out results/expert --resume --reuse results/paper

paper: $(STAMP)
	$(PY) runner.py paper --seeds 3 --reuse results/network,results/expert,results/oracle --workers 2

test: $(STAMP)
	$(PY) -m pytest -q

nets: $(STAMP)
	$(PY) runner.py build-nets

clean:
	rm -rf $(VENV) .pytest_cache
