# A thin pass-through to the project's commands. `make test` and `make match` work on a
# fresh clone: they create .venv, install the package with its test extras, and install
# SWI-Prolog with apt-get when `swipl` is missing.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: setup test check match compare mutants bench soak lint clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e '.[test]'
	touch $@

swipl-installed:
	@command -v swipl >/dev/null 2>&1 || { \
	  echo "swipl not found: installing SWI-Prolog (swi-prolog-nox)"; \
	  $(SUDO) apt-get update -q && $(SUDO) apt-get install -y -q swi-prolog-nox; }

.PHONY: swipl-installed

## setup: create .venv, install the package and SWI-Prolog
setup: $(STAMP) swipl-installed

## test: `make check`, then the whole test suite
test: setup check
	$(BIN)/python -m pytest

## check: `bdi check` on every agent shipped in asp/ (errors fail; warnings are explained
## in the agents' comments)
check: setup
	@for agent in $$($(BIN)/python -m bdi.paths agents); do \
	  echo "bdi check $$agent"; $(BIN)/bdi check $$agent || exit $$?; \
	done

## match: one full default match, headless: the paper's team (blue) against the baseline
## (yellow), seed 0, two halves of five minutes; the trace goes to a new folder under runs/
RUN := runs/$(shell date +%Y%m%d-%H%M%S)-paper-vs-baseline-seed0
match: setup
	$(BIN)/bdi match --blue paper --yellow baseline --seed 0 --out $(RUN)

## compare: the ASP engine against the Prolog reference: every shipped agent over 1000
## sampled cycles, and 500 generated agents over 10 cycles each
compare: setup
	@for agent in $$($(BIN)/python -m bdi.paths agents); do \
	  $(BIN)/bdi compare $$agent --cycles 1000 || exit $$?; \
	done
	$(BIN)/bdi compare --generated 500 --cycles 10

## mutants: mutation testing of the comparison: each single-point change to the semantics
## (reference, encoding, multi-shot engine) in a scratch copy, then bdi compare --generated
mutants: setup
	$(BIN)/python -m bdi.tools.mutants --tests --out bench/mutants.json

## bench: every benchmark in one run (deliberation latency against the Prolog reference,
## scaling, stability, world and match speed); one table, and bench/results.json
bench: setup
	$(BIN)/python -m bdi.bench --out bench/results.json

## soak: the reliability runs in full: the bad-input properties with 1,000 random files,
## 200 seeded matches under mixed faults, byte-identical traces per seed, a one-hour match
soak: setup
	BDI_HYPOTHESIS_PROFILE=soak $(BIN)/python -m pytest -q tests/test_bad_input.py
	$(BIN)/python -m bdi.soak --matches 200 --half-seconds 10 --long-seconds 3600 \
	  --out bench/soak.json

## lint: ruff and mypy (installs the lint extras)
lint: setup
	$(BIN)/pip install --quiet -e '.[lint]'
	$(BIN)/ruff check python sim tests
	$(BIN)/mypy

## clean: remove the virtual environment and caches
clean:
	rm -rf $(VENV) .pytest_cache .ruff_cache .mypy_cache .hypothesis
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
