# The two commands of the README: `make study` and `make test`. Each creates the virtual
# environment on first use and installs modexp with everything it needs, at the exact versions
# of constraints.txt (pyproject.toml keeps the ranges; the install reruns when either changes).
#   make study CONFIG="config/quick.yaml my.yaml"   overlays, checked first (file and line named)
#   make study CORES=4                              limit the cores (default: every core)
#   make test EXTRAS=warp                           with optional dependencies (pyproject.toml), e.g. MuJoCo Warp
#   make docs                                       regenerate docs/configuration.md from the schema and the
#                                                   findings tables docs/*.md holds (python -m modexp.blocks)
#   make clean                                      delete results/ and .snakemake: names them (files, size)
#                                                   and asks; without a terminal (CI, scripts) it deletes
#                                                   only with FORCE=1, and otherwise refuses
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
CORES ?= all
EXTRAS ?=
FORCE ?=
LOCK := constraints.txt
comma := ,
# one stamp per set of extras, so `make test EXTRAS=warp` installs the extra into an existing .venv
STAMP := $(BIN)/.installed$(if $(strip $(EXTRAS)),-$(subst $(comma),-,$(strip $(EXTRAS))))
CONFIG ?=
CONFIGFILES = $(if $(strip $(CONFIG)),--configfile $(CONFIG))
# A run killed by SIGKILL, the OOM killer or a power loss leaves Snakemake's lock behind. RUN records
# each run's host, boot, pid and lock in .snakemake/modexp-run.json; RECOVER removes a lock only when
# that record shows its run dead on this host, and otherwise stops with one line naming the holder
# and the `snakemake --unlock` to run by hand (scripts/unlock_if_idle.py).
RECOVER = $(BIN)/modexp config $(CONFIG) && $(BIN)/python scripts/unlock_if_idle.py $(CONFIG)
RUN = $(BIN)/python scripts/unlock_if_idle.py --run

.PHONY: install study quick smoke test docs clean

$(STAMP): pyproject.toml $(LOCK)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade -c $(LOCK) pip
	$(BIN)/python -m pip install --quiet -c $(LOCK) -e .$(if $(strip $(EXTRAS)),'[$(strip $(EXTRAS))]')
	touch $@

install: $(STAMP)

# A run of hours polls its scheduler once a minute, not Snakemake's once a second (58 % of a core with 1,200
# ready jobs, benchmarks/scheduler_poll.py), and waits up to a minute to exit; the smoke study keeps the default.
POLL = --max-jobs-per-timespan 6000/1m

study: install          ## the paper's full study (config/config.yaml and the CONFIG overlays)
	$(RECOVER)
	$(RUN) $(BIN)/snakemake --cores $(CORES) $(POLL) $(CONFIGFILES)

quick: override CONFIG := config/quick.yaml $(CONFIG)
quick: study            ## the quick study, about 35 minutes on 2 cores

smoke: override CONFIG := config/smoke.yaml $(CONFIG)
smoke: override POLL :=
smoke: study            ## every stage on a tiny budget, a few minutes

test: install           ## the test suite
	$(BIN)/python -m pytest -q

docs: install           ## docs/configuration.md from the config schema; the findings tables docs/*.md holds
	$(BIN)/python -m modexp.reference
	$(BIN)/python -m modexp.blocks

clean:                  ## results/ and .snakemake (a finished study: asks first, FORCE=1 without a terminal)
	@found=""; for d in results .snakemake; do [ -e "$$d" ] && found="$$found $$d"; done; \
	if [ -z "$$found" ]; then echo "make clean: nothing to delete (no results/, no .snakemake)"; exit 0; fi; \
	what=""; for d in $$found; do \
	  what="$$what$${what:+, }$$d/ ($$(find $$d -type f | wc -l | tr -d ' ') files, $$(du -sh $$d | cut -f1))"; done; \
	echo "make clean: deletes $$what"; \
	if [ -n "$$(ls -A .snakemake/locks 2>/dev/null)" ]; then \
	  echo "make clean: .snakemake/locks is not empty: a Snakemake run may be live here"; fi; \
	if [ -n "$(filter 1 yes true,$(FORCE))" ]; then :; \
	elif [ -t 0 ]; then printf 'Delete them? [y/N] '; read answer; \
	  case "$$answer" in [yY]|[yY][eE][sS]) ;; *) echo "make clean: nothing deleted"; exit 1;; esac; \
	else echo "make clean: no terminal to confirm on, nothing deleted: make clean FORCE=1 deletes them" >&2; exit 1; fi; \
	rm -rf $$found; echo "make clean: deleted$$found"
