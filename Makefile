# A thin pass-through to the project's commands. `make test` and `make match` work on a
# fresh clone: they create .venv, install the package with its test extras, and install
# SWI-Prolog with apt-get when `swipl` is missing.

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
SUDO   := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: help setup test check match tournament compare mutants bench soak lint clean

## help: list every target, one line each
help:
	@grep -E '^## [a-z]+:' $(MAKEFILE_LIST) | sed -E 's/^## ([a-z]+): /  make \1\t/' | expand -t 18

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

## check: bdi check on every agent shipped in asp/ (part of make test)
# errors fail; warnings are explained in the agents' comments
check: setup
	@for agent in $$($(BIN)/python -m bdi.paths agents); do \
	  echo "bdi check $$agent"; $(BIN)/bdi check $$agent || exit $$?; \
	done

## match: one full match, paper vs baseline, seed 0 (SEED=N, LEAGUE=ssl-b), into runs/
# headless, two halves of five simulated minutes; trace, recording and summary in the folder
SEED ?= 0
LEAGUE ?= paper
RUN := runs/$(shell date +%Y%m%d-%H%M%S)-paper-vs-baseline-$(LEAGUE)-seed$(SEED)
match: setup
	$(BIN)/bdi match --league $(LEAGUE) --blue paper --yellow baseline --seed $(SEED) --out $(RUN)

## tournament: BLUE=A YELLOW=B [SPRT=0,20] [PAIRS=N] [HALF=T] [LEAGUE=L]: pairs, Elo, SPRT
# on a local Ray instance, one worker per core; results and plot in runs/tournament-L-A-vs-B/
BLUE ?= paper
YELLOW ?= baseline
SPRT ?= 0,20
HALF ?= 300
tournament: setup
	$(BIN)/bdi tournament --league $(LEAGUE) --blue $(BLUE) --yellow $(YELLOW) --sprt $(SPRT) \
	  --half-seconds $(HALF) $(if $(PAIRS),--pairs $(PAIRS)) \
	  --out runs/tournament-$(LEAGUE)-$(notdir $(BLUE))-vs-$(notdir $(YELLOW))

## compare: the engine against the Prolog reference, shipped and 500 generated agents
# every shipped agent over 1000 sampled cycles, 500 generated agents over 10 cycles each;
# both selection encodings, multi-shot and compiled
compare: setup
	@for agent in $$($(BIN)/python -m bdi.paths agents); do \
	  $(BIN)/bdi compare $$agent --cycles 1000 || exit $$?; \
	done
	$(BIN)/bdi compare --generated 500 --cycles 10

## mutants: mutation testing: does bdi compare catch each wrong semantics? (12 min)
# each single-point change (reference, encoding, multi-shot engine) in a scratch copy,
# then bdi compare --generated and the semantic tests
mutants: setup
	$(BIN)/python -m bdi.tools.mutants --tests --out bench/mutants.json

## bench: every benchmark in one run; one table, and bench/results.json
# deliberation latency against the Prolog reference, scaling, stability, world and match speed
bench: setup
	$(BIN)/python -m bdi.bench --out bench/results.json

## soak: the reliability runs: 1,000 random bad files, 200 fault matches, a one-hour match
# byte-identical traces per seed, idle and under load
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
