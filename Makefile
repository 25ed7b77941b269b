# sidecrash: two commands. `make study` runs the default study, `make test` the test suite
# (`make check`: its fast tier, every test not marked slow, for the edit-test loop).
PYTHON ?= python3.11
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed
CORES  ?= all

.PHONY: study uncertainty test check venv bench clean-results

# The report of the default study. `snakemake --report FILE` writes FILE in place, so a report
# killed halfway would leave a truncated one: it is written under a temporary name in the same
# folder (ending in .html, the suffix that makes Snakemake write HTML) and renamed over the
# last good report only when it is complete (mv within one folder is an atomic rename).
REPORT := reports/study/report.html
REPORT_PART := reports/study/.report.part.html
# $(call report,TARGETS): the report of those targets (none: the default target).
define report
$(BIN)/snakemake --cores 1 --configfile config/config.yaml --report $(REPORT_PART) $(1)
mv -f $(REPORT_PART) $(REPORT)
endef

venv: $(STAMP)

$(STAMP): pyproject.toml constraints.txt
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -c constraints.txt -e '.[test]'
	# Compile the simulation kernel once into its on-disk cache (numba, about 30 s CPU).
	$(BIN)/python -c "import sidecrash; sidecrash.simulate()"
	touch $(STAMP)

# --rerun-incomplete: a run that was killed hard restarts its unfinished jobs (outputs are
# atomic, so finished chunks are kept and the result is identical to an uninterrupted run).
study: $(STAMP)
	$(BIN)/sidecrash check-config config/config.yaml
	$(BIN)/snakemake --cores $(CORES) --configfile config/config.yaml --rerun-incomplete
	$(call report)

# The uncertainty and sensitivity study (60 192 collisions; timings in the README) with the default
# study in one run (the study's jobs are up to date or run beside the uncertainty's), then the
# report with both (one report: the study's own is this one's part).
uncertainty: $(STAMP)
	$(BIN)/sidecrash check-config config/config.yaml
	$(BIN)/snakemake --cores $(CORES) --configfile config/config.yaml --rerun-incomplete all uncertainty
	$(call report,all uncertainty)

# Tests in two tiers over pytest-xdist workers (TEST_WORKERS, default one per core). The tests
# that share the session's CI workflow run are one xdist group (--dist loadgroup): one worker
# runs them, the run is made once.
TEST_WORKERS ?= auto
PYTEST := $(BIN)/python -m pytest -n $(TEST_WORKERS) --dist loadgroup

test: $(STAMP)
	$(PYTEST)

# The fast tier also runs a quarter of each fuzz property's examples (tests/test_fuzz.py).
check: $(STAMP)
	SIDECRASH_FUZZ_SHARE=0.25 $(PYTEST) -m "not slow"

bench: $(STAMP)
	$(BIN)/python benchmarks/bench_simulate.py

clean-results:
	rm -rf results .snakemake reports/ci
