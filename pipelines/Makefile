# annsph pipeline: force field -> MD isotherms -> ANN EOS -> checks -> Taylor shots -> report.
# Every stage is one of the project's executables; Make only chains them and re-runs what changed.
#
#   make -C pipelines PRESET=quick all        # CI-sized chain
#   make -C pipelines PRESET=default all      # the README's main job
#   make -C pipelines md | train | eos-check  # one stage (and what it needs)
#   make -C pipelines clean-report | clean-all
#
# PRESET picks md/presets/$(PRESET).json and trainer/presets/$(PRESET).json.
# MPIRUN prefixes md-isotherms, e.g. MPIRUN="mpirun --allow-run-as-root -np 2".

PRESET ?= default
ROOT   := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/..)
BIN    ?= $(ROOT)/build/bin
RUN    ?= $(ROOT)/runs/$(PRESET)
NPROC  := $(shell nproc)
PYTHON ?= /usr/bin/python3
MPIRUN ?= mpirun --allow-run-as-root -np $(NPROC)

MD_CONFIG    := $(ROOT)/md/presets/$(PRESET).json
TRAIN_CONFIG := $(ROOT)/trainer/presets/$(PRESET).json

SOLVER_TEMPLATE ?= $(ROOT)/solver/scenes/taylor_92.6_coarse.json
TABLE := $(ROOT)/pipelines/data/taylor_copper_table_a1.csv
# particle spacing of the shots per preset (quick: CI-sized; default: the shipped coarse scene)
SPACING_quick   := 1.0e-3
SPACING_default := 8.0e-4
SPACING_paper   := 4.0e-4
SPACING ?= $(SPACING_$(PRESET))
SHOT_THREADS ?= 1

DATA  := $(RUN)/md/isotherms.h5
EOS   := $(RUN)/eos/Cu.EOS.ANNp
CHECK := $(RUN)/eos-check/validation.csv

SHOT_NAMES := $(shell $(PYTHON) -c "import csv;print(' '.join('v'+r['velocity_m_s'] for r in csv.DictReader(l for l in open('$(TABLE)') if not l.startswith('#'))))")
SHOT_SUMMARIES := $(foreach s,$(SHOT_NAMES),$(RUN)/shots/$(s)/summary.json)
SHOTS := $(RUN)/shots/results.csv

.PHONY: all md train eos-check shots report clean-report clean-all
.DELETE_ON_ERROR:

all: eos-check shots report

md: $(DATA)
train: $(EOS)
eos-check: $(CHECK)
shots: $(SHOTS)

$(DATA): $(MD_CONFIG) $(BIN)/md-isotherms
	@mkdir -p $(@D)
	@echo "== md: $(MD_CONFIG) -> $@ (log: $(@D)/md.log)"
	@$(MPIRUN) $(BIN)/md-isotherms --config $(MD_CONFIG) --out $@ 2>&1 | tee $(@D)/md.log; \
	  test $${PIPESTATUS[0]} -eq 0 || { echo "== md FAILED: see $(@D)/md.log"; exit 1; }

$(EOS): $(DATA) $(TRAIN_CONFIG) $(BIN)/eos-train
	@mkdir -p $(@D)
	@echo "== train: $(DATA) -> $@ (log: $(@D)/train.log)"
	@$(BIN)/eos-train --data $(DATA) --out $@ --config $(TRAIN_CONFIG) 2>&1 | tee $(@D)/train.log; \
	  test $${PIPESTATUS[0]} -eq 0 || { echo "== train FAILED: see $(@D)/train.log"; exit 1; }

# Validation isotherms through eos-query's batch mode: parity data for the report.
$(CHECK): $(EOS) $(DATA) $(BIN)/eos-query $(ROOT)/pipelines/scripts/eos_check.py
	@mkdir -p $(@D)
	@echo "== eos-check: $(EOS) against the validation isotherms -> $(@D)"
	@$(PYTHON) $(ROOT)/pipelines/scripts/eos_check.py --data $(DATA) --eos $(EOS) --query $(BIN)/eos-query --out $(@D) \
	  2>&1 | tee $(@D)/eos-check.log; test $${PIPESTATUS[0]} -eq 0 || { echo "== eos-check FAILED: see $(@D)/eos-check.log"; exit 1; }

$(RUN)/shots/scenes/.stamp: $(EOS) $(TABLE) $(SOLVER_TEMPLATE) $(ROOT)/pipelines/scripts/make_scenes.py
	@mkdir -p $(@D)
	@$(PYTHON) $(ROOT)/pipelines/scripts/make_scenes.py --table $(TABLE) --template $(SOLVER_TEMPLATE) --eos $(EOS) \
	  --out $(@D) --spacing $(SPACING) > /dev/null
	@touch $@

# One shot per Table A1 row; independent, so `make -j` runs them side by side.
$(RUN)/shots/%/summary.json: $(RUN)/shots/scenes/.stamp $(BIN)/sph-taylor
	@mkdir -p $(@D)
	@echo "== shot $*: log $(@D)/run.log"
	@OMP_NUM_THREADS=$(SHOT_THREADS) $(BIN)/sph-taylor --scene $(RUN)/shots/scenes/$*.json --out $(@D) > $(@D)/run.log 2>&1 \
	  || { echo "== shot $* FAILED: sph-taylor --scene $(RUN)/shots/scenes/$*.json --out $(@D); see $(@D)/run.log"; tail -5 $(@D)/run.log; exit 1; }
	@tail -1 $(@D)/run.log

$(SHOTS): $(SHOT_SUMMARIES) $(ROOT)/pipelines/scripts/collect_shots.py
	@$(PYTHON) $(ROOT)/pipelines/scripts/collect_shots.py --table $(TABLE) --shots $(RUN)/shots --out $@

report: $(CHECK) $(SHOTS)
	@mkdir -p $(RUN)/report
	@$(PYTHON) $(ROOT)/pipelines/scripts/report.py --run $(RUN) --preset $(PRESET) --out $(RUN)/report
	@echo "== report: $(RUN)/report/index.md"

SHELL := /bin/bash

clean-report:
	rm -rf $(RUN)/report

clean-all:
	rm -rf $(RUN)
