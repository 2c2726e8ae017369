# The two commands of the README: `make study` and `make test`. Each creates the virtual
# environment on first use and installs modexp with everything it needs.
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
# every core by default (each job takes `threads` of them); `make study CORES=4` to limit it
CORES ?= all

.PHONY: install study quick smoke test clean

$(BIN)/.installed: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e .
	touch $@

install: $(BIN)/.installed

study: install          ## the paper's full study (config/config.yaml)
	$(BIN)/snakemake --cores $(CORES)

quick: install          ## the quick study, about 35 minutes on 2 cores
	$(BIN)/snakemake --cores $(CORES) --configfile config/quick.yaml

smoke: install          ## every stage on a tiny budget, a few minutes
	$(BIN)/snakemake --cores $(CORES) --configfile config/smoke.yaml

test: install           ## the test suite
	$(BIN)/python -m pytest -q

clean:
	rm -rf results .snakemake
