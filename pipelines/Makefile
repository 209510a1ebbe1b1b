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

DATA  := $(RUN)/md/isotherms.h5
EOS   := $(RUN)/eos/Cu.EOS.ANNp
CHECK := $(RUN)/eos-check/validation.csv

.PHONY: all md train eos-check report clean-report clean-all
.DELETE_ON_ERROR:

all: eos-check report

md: $(DATA)
train: $(EOS)
eos-check: $(CHECK)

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

report: $(CHECK)
	@mkdir -p $(RUN)/report
	@$(PYTHON) $(ROOT)/pipelines/scripts/report.py --run $(RUN) --preset $(PRESET) --out $(RUN)/report
	@echo "== report: $(RUN)/report/index.md"

SHELL := /bin/bash

clean-report:
	rm -rf $(RUN)/report

clean-all:
	rm -rf $(RUN)
