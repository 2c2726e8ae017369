# The two commands of the README: `make study` and `make test`. Each creates the virtual
# environment on first use and installs modexp with everything it needs.
#   make study CONFIG="config/quick.yaml my.yaml"   overlays, checked first (file and line named)
#   make study CORES=4                              limit the cores (default: every core)
#   make test EXTRAS=warp                           with optional dependencies (pyproject.toml), e.g. MuJoCo Warp
#   make docs                                       regenerate docs/configuration.md from the schema
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
CORES ?= all
EXTRAS ?=
comma := ,
# one stamp per set of extras, so `make test EXTRAS=warp` installs the extra into an existing .venv
STAMP := $(BIN)/.installed$(if $(strip $(EXTRAS)),-$(subst $(comma),-,$(strip $(EXTRAS))))
CONFIG ?=
CONFIGFILES = $(if $(strip $(CONFIG)),--configfile $(CONFIG))
# A run killed by a signal or a power loss leaves Snakemake's lock behind: removed when no
# Snakemake runs in this directory (scripts/unlock_if_idle.py).
RECOVER = $(BIN)/modexp config $(CONFIG) && $(BIN)/python scripts/unlock_if_idle.py $(CONFIG)

.PHONY: install study quick smoke test docs clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e .$(if $(strip $(EXTRAS)),'[$(strip $(EXTRAS))]')
	touch $@

install: $(STAMP)

study: install          ## the paper's full study (config/config.yaml and the CONFIG overlays)
	$(RECOVER)
	$(BIN)/snakemake --cores $(CORES) $(CONFIGFILES)

quick: override CONFIG := config/quick.yaml $(CONFIG)
quick: study            ## the quick study, about 35 minutes on 2 cores

smoke: override CONFIG := config/smoke.yaml $(CONFIG)
smoke: study            ## every stage on a tiny budget, a few minutes

test: install           ## the test suite
	$(BIN)/python -m pytest -q

docs: install           ## docs/configuration.md, generated from the config schema's descriptions
	$(BIN)/python -m modexp.reference

clean:
	rm -rf results .snakemake
