# annsph pipeline: force field -> MD isotherms -> ANN EOS -> checks -> Taylor shots -> report.
# Every stage is one of the project's executables; Make only chains them and re-runs what changed.
#
#   make -C pipelines PRESET=quick all        # CI-sized chain
#   make -C pipelines PRESET=default all      # the README's main job
#   make -C pipelines md | train | eos-check  # one stage (and what it needs)
#   make -C pipelines calibrate               # A_I sweep over all shots (CAL_PARAMS, CAL_HOLDOUT, CAL_SEEDS)
#   make -C pipelines calibrate-readings      # A_I x the rho_I(0) reading at h = 0.8 mm, shipped EOS (minutes)
#   make -C pipelines calibrate-production    # A_I about the best reading at h = 0.4 mm, 3 seeds, shipped EOS (hours)
#   make -C pipelines velocity-exponent       # thermal softening and the strength's shape against the exponent (30 min)
#   make -C pipelines solver-study            # error against run time of the solver (hours)
#   make -C pipelines stability-suite         # stiff and extreme cases (minutes)
#   make -C pipelines verify                  # the j2 bar against FEM, converged in h (about an hour)
#   make -C pipelines verify-face             # the j2 bar's footprint radius under variants (viscosity, anvil), in h
#   make -C pipelines reproduce               # the article's own model column of Table A1 (hours), and the profiles D(z)
#   make -C pipelines weak-scaling            # sph-weak on 1 to 8 ranks, fixed particles per rank (minutes)
#   make -C pipelines md-cost                 # md error against run time: atom counts x strain rates (hours)
#   make -C pipelines clean-report | clean-all
#
# PRESET picks md/presets/$(PRESET).json and trainer/presets/$(PRESET).json.
# MPIRUN prefixes md-isotherms, e.g. MPIRUN="mpirun --allow-run-as-root -np 2".
# SOLVER_MPIRUN prefixes each shot's sph-taylor: empty for quick and default (the shots run side by side,
# one core each), $(MPIRUN) for paper (one shot across all ranks; e.g. SOLVER_MPIRUN="mpirun -np 64" on a
# cluster, with `make -j1` or as many shots in parallel as the allocation holds).

PRESET ?= default
ROOT   := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))/..)
BIN    ?= $(ROOT)/build/bin
RUN    ?= $(ROOT)/runs/$(PRESET)
NPROC  := $(shell nproc)
PYTHON ?= /usr/bin/python3
MPIRUN ?= mpirun --allow-run-as-root -np $(NPROC)

MD_CONFIG    := $(ROOT)/md/presets/$(PRESET).json
TRAIN_CONFIG := $(ROOT)/trainer/presets/$(PRESET).json

# shots: the leapfrog step at CFL 0.3 (quick, default) or the article's integrator and step (paper)
TEMPLATE_quick   := $(ROOT)/solver/scenes/taylor_92.6_coarse.json
TEMPLATE_default := $(ROOT)/solver/scenes/taylor_92.6_coarse.json
TEMPLATE_paper   := $(ROOT)/solver/scenes/taylor_92.6_paper.json
SOLVER_TEMPLATE ?= $(TEMPLATE_$(PRESET))
TABLE := $(ROOT)/pipelines/data/taylor_copper_table_a1.csv
# particle spacing of the shots per preset; default: the resolution the solver study found within
# 1 % of h = 0.4 mm (bench/results/solver_study/study.md)
SPACING_quick   := 1.0e-3
SPACING_default := 5.7e-4
SPACING_paper   := 4.0e-4
SPACING ?= $(SPACING_$(PRESET))
SHOT_THREADS ?= 1
# the state each shot's final length is taken in: unloaded (after the rebound, as the experiments measured their
# rods) or rest (on the anvil, as the article's model column; docs/model.md §9)
SHOT_FINAL_STATE ?= unloaded
# orientation seeds of every shot (comma-separated); the shot table gives the mean over them and the half range.
# One keeps the default pipeline at about 20 minutes; SHOT_SEEDS=1,2,3 runs each shot three times (seeds added to a
# finished run are run alone: the scenes of the seeds already done are kept)
SHOT_SEEDS ?= 1
SOLVER_MPIRUN_paper := $(MPIRUN)
SOLVER_MPIRUN ?= $(SOLVER_MPIRUN_$(PRESET))
# calibration (calibrate.py): parameters swept, held-out shots, resolution
CAL_PARAMS_quick   := A_I=2,3,4
CAL_PARAMS_default := A_I=1,2,3,4,5,6
CAL_PARAMS_paper   := A_I=1,2,3,4,5,6
CAL_PARAMS  ?= $(CAL_PARAMS_$(PRESET))
CAL_HOLDOUT ?= 48.5,87.0
# orientation seeds per set and shot, and the face-diameter estimator (solver/measure/footprint.hpp)
CAL_SEEDS ?= 1
CAL_DIAMETER ?= centre
CAL_CV_K ?= 1
# calibration.csv files of earlier sweeps (same spacing and estimator) whose sets join the choice unrun
CAL_INCLUDE ?=
# the state the final length is taken in: unloaded (after the rebound) or rest (on the anvil; model.md §9)
CAL_FINAL_STATE ?= $(SHOT_FINAL_STATE)
# 54 runs, at 0.8 mm, coarser than the default's shots, to keep the default pipeline short (face diameter ~2 % above
# the converged one there: bench/results/solver_study/study.md); calibrate-production calibrates at 0.4 mm
CAL_SPACING_quick   := $(SPACING_quick)
CAL_SPACING_default := 8.0e-4
CAL_SPACING_paper   := $(SPACING_paper)
CAL_SPACING ?= $(CAL_SPACING_$(PRESET))
# solver study and stability suite run on the shipped EOS unless told otherwise
STUDY_EOS ?= $(ROOT)/pipelines/eos/Cu.EOS.ANNp
STUDY_SKIP ?= euler:0.01:5.7e-4,leapfrog:0.01:5.7e-4,leapfrog:0.01:4e-4,leapfrog:0.03:4e-4,euler:0.03:4e-4

DATA  := $(RUN)/md/isotherms.h5
EOS   := $(RUN)/eos/Cu.EOS.ANNp
CHECK := $(RUN)/eos-check/validation.csv

# Shot names become file names and shell words in recipes: only plain decimal velocities pass.
SHOT_NAMES := $(shell $(PYTHON) -c "import csv,re;v=[r['velocity_m_s'].strip() for r in csv.DictReader(l for l in open('$(TABLE)') if not l.startswith('#'))];print(' '.join('v'+x if re.fullmatch(r'[0-9]+([.][0-9]+)?',x) else '__invalid_velocity__' for x in v))")
ifneq ($(filter __invalid_velocity__,$(SHOT_NAMES)),)
$(error $(TABLE): column velocity_m_s: expected plain decimal numbers (e.g. 92.6) in every row)
endif
comma := ,
SHOT_SEED_LIST := $(subst $(comma), ,$(SHOT_SEEDS))
ifneq ($(shell $(PYTHON) -c "import re;s='$(SHOT_SEEDS)';print(int(bool(re.fullmatch(r'[1-9][0-9]*(,[1-9][0-9]*)*',s)) and len(set(s.split(',')))==len(s.split(','))))"),1)
$(error SHOT_SEEDS=$(SHOT_SEEDS): expected distinct comma-separated positive integers, e.g. 1,2,3)
endif
# a shot's run per seed: vV for seed 1, vV_seedK for seed K (make_scenes.py shot_name)
SHOT_RUNS := $(foreach s,$(SHOT_NAMES),$(foreach k,$(SHOT_SEED_LIST),$(s)$(if $(filter 1,$(k)),,_seed$(k))))
SHOT_SUMMARIES := $(foreach s,$(SHOT_RUNS),$(RUN)/shots/$(s)/summary.json)
SHOTS := $(RUN)/shots/results.csv
CAL   := $(RUN)/calibration/best.json
# the EOS the calibration runs on: the pipeline's own (calibrate-readings and calibrate-production: the shipped one)
CAL_EOS ?= $(EOS)

.PHONY: FORCE all md train eos-check shots calibrate calibrate-readings calibrate-production velocity-exponent solver-study stability-suite reproduce profiles verify verify-face weak-scaling md-cost report clean-report clean-all
.DELETE_ON_ERROR:

all: eos-check shots calibrate report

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

# Validation isotherms through eos-query's batch mode: parity data for the report; eos-check's
# thermodynamic figures over the data's domain.
$(CHECK): $(EOS) $(DATA) $(BIN)/eos-query $(BIN)/eos-check $(ROOT)/pipelines/scripts/eos_check.py
	@mkdir -p $(@D)
	@echo "== eos-check: $(EOS) against the validation isotherms -> $(@D)"
	@$(PYTHON) $(ROOT)/pipelines/scripts/eos_check.py --data $(DATA) --eos $(EOS) --query $(BIN)/eos-query --check $(BIN)/eos-check --out $(@D) \
	  2>&1 | tee $(@D)/eos-check.log; test $${PIPESTATUS[0]} -eq 0 || { echo "== eos-check FAILED: see $(@D)/eos-check.log"; exit 1; }

# The scenes are written at every make (make_scenes.py is cheap), and each is rewritten only when its content
# changes: a shot depends on its own scene, so a changed spacing, template, final state or table row runs the
# shots it changes and no others, and added seeds run alone. A retrained EOS changes no scene (the scenes name
# its path): the shots depend on it too. The index (the runs' names and the final state) changes when the set of
# runs does, and the table of the shots depends on it. (`make -n` therefore lists every shot: it cannot know
# which scenes make_scenes.py would leave as they are.)
SHOT_INDEX := $(RUN)/shots/scenes/index.txt
$(SHOT_INDEX): FORCE
	@mkdir -p $(@D)
	@$(PYTHON) $(ROOT)/pipelines/scripts/make_scenes.py --table $(TABLE) --template $(SOLVER_TEMPLATE) --eos $(EOS) \
	  --out $(@D) --spacing $(SPACING) --final-state $(SHOT_FINAL_STATE) --seeds $(SHOT_SEEDS) --index $@ > /dev/null
FORCE:
$(RUN)/shots/scenes/%.json: $(SHOT_INDEX) ;
# the scenes are the shots' inputs, kept beside them (not intermediate files for Make to delete)
.SECONDARY: $(foreach s,$(SHOT_RUNS),$(RUN)/shots/scenes/$(s).json)

# One shot per Table A1 row and seed; independent, so `make -j` runs them side by side.
$(RUN)/shots/%/summary.json: $(RUN)/shots/scenes/%.json $(EOS) $(BIN)/sph-taylor
	@mkdir -p $(@D)
	@echo "== shot $*: log $(@D)/run.log"
	@OMP_NUM_THREADS=$(SHOT_THREADS) $(SOLVER_MPIRUN) $(BIN)/sph-taylor --scene $(RUN)/shots/scenes/$*.json --out $(@D) > $(@D)/run.log 2>&1 \
	  || { echo "== shot $* FAILED: sph-taylor --scene $(RUN)/shots/scenes/$*.json --out $(@D); see $(@D)/run.log"; tail -5 $(@D)/run.log; exit 1; }
	@tail -1 $(@D)/run.log

$(SHOTS): $(SHOT_SUMMARIES) $(SHOT_INDEX) $(TABLE) $(ROOT)/pipelines/scripts/collect_shots.py $(ROOT)/pipelines/scripts/calibrate.py
	@$(PYTHON) $(ROOT)/pipelines/scripts/collect_shots.py --table $(TABLE) --shots $(RUN)/shots --out $@ \
	  --final-state $(SHOT_FINAL_STATE) --seeds $(SHOT_SEEDS)

# A_I (and whatever else CAL_PARAMS names) against all nine shots; two held out of the choice.
calibrate: $(CAL)
# the stamp names the final-length state, so that asking for the other state calibrates again (in its own run folders)
CAL_STAMP = $(dir $(CAL)).state_$(CAL_FINAL_STATE)
$(CAL_STAMP):
	@mkdir -p $(@D)
	@rm -f $(@D)/.state_*
	@touch $@
$(CAL): $(CAL_STAMP) $(CAL_EOS) $(TABLE) $(SOLVER_TEMPLATE) $(BIN)/sph-taylor $(ROOT)/pipelines/scripts/calibrate.py $(ROOT)/pipelines/scripts/sweep.py
	@mkdir -p $(@D)
	@echo "== calibrate: $(CAL_PARAMS), held out $(CAL_HOLDOUT), spacing $(CAL_SPACING) m (log: $(@D)/calibrate.log)"
	@$(PYTHON) $(ROOT)/pipelines/scripts/calibrate.py --table $(TABLE) --template $(SOLVER_TEMPLATE) --eos $(CAL_EOS) \
	  --sph-taylor $(BIN)/sph-taylor --out $(@D) --spacing $(CAL_SPACING) $(foreach p,$(CAL_PARAMS),--param $(p)) \
	  --hold-out $(CAL_HOLDOUT) --seeds $(CAL_SEEDS) --diameter $(CAL_DIAMETER) --cv-k $(CAL_CV_K) \
	  --final-state $(CAL_FINAL_STATE) $(foreach f,$(CAL_INCLUDE),--include $(f)) --jobs $(NPROC) 2>&1 | tee $(@D)/calibrate.log; \
	  test $${PIPESTATUS[0]} -eq 0 || { echo "== calibrate FAILED: see $(@D)/calibrate.log"; exit 1; }

# The reading choices beside A_I on the shipped EOS at h = 0.8 mm (a few seconds a shot, minutes in all on 2 cores),
# then A_I about the best reading at the production resolution h = 0.4 mm (about a minute a shot, 1-2 min with two
# at a time on 2 cores, so 5-10 min per A_I value and seed), both unloaded (CAL_FINAL_STATE, the default; at rest
# each shot takes 0.4-0.6x as long). Neither is part of `all`. CAL_PROD_SEEDS
# can grow from 1 to 1,2,3: finished runs are kept. The production grid holds the three sets shipped in
# bench/results/calibration/production/unloaded.md (A_I 2.5 / V_I 6, A_I 2.75 and A_I 3 / V_I 2) and their
# neighbours: 6 sets x 9 shots x 3 seeds, about 2 h unloaded on 2 cores; CAL_INCLUDE=$(ROOT)/bench/results/calibration/
# production/unloaded_seeds123_calibration.csv takes the shipped sets' runs as they are and runs the other three.
CAL_READINGS_PARAMS ?= A_I=1,2,3,4,6,8 rhoI0_per_system=true,false
CAL_PROD_PARAMS ?= A_I=2.5,2.75,3 rhoI0_per_system=true V_I_m_s=2,6
CAL_PROD_SEEDS ?= 1,2,3
calibrate-readings:
	@$(MAKE) --no-print-directory calibrate CAL=$(RUN)/calibration-readings/best.json CAL_SPACING=8.0e-4 CAL_SEEDS=1 \
	  CAL_EOS=$(STUDY_EOS) CAL_PARAMS="$(CAL_READINGS_PARAMS)" CAL_DIAMETER=caliper
calibrate-production:
	@$(MAKE) --no-print-directory calibrate CAL=$(RUN)/calibration-production/best.json CAL_SPACING=4.0e-4 \
	  CAL_SEEDS=$(CAL_PROD_SEEDS) CAL_EOS=$(STUDY_EOS) CAL_PARAMS="$(CAL_PROD_PARAMS)" CAL_DIAMETER=caliper
# What sets the shortening's velocity exponent (bench/results/calibration/velocity_exponent/): the thermal
# softening (18b) and the strength's floor against its hardening at h = 0.8 mm, the softening at 0.4 mm, and the A_I
# each shot asks for; one seed, unloaded (about 30 min on 2 cores). Each sweep keeps its finished runs.
VEXP_SWEEPS := softening_h08:8.0e-4:A_I=3,3.5+softening_melt_K=0,1356+softening_exponent=1.09,0.5 \
  strength_h08:8.0e-4:A_I=0.5,1,1.5,2,3+Ys0_Pa=30e6,100e6,200e6,300e6 \
  softening_h04:4.0e-4:A_I=3+softening_melt_K=0,1356 strength_h04:4.0e-4:A_I=2+Ys0_Pa=300e6 \
  per_shot_A_I_h08:8.0e-4:A_I=1.5,2,2.5,3,3.5,4,4.5
velocity-exponent:
	@set -e; for s in $(VEXP_SWEEPS); do \
	  name=$${s%%:*}; rest=$${s#*:}; spacing=$${rest%%:*}; params=$${rest#*:}; \
	  $(MAKE) --no-print-directory calibrate CAL=$(RUN)/velocity-exponent/$$name/best.json CAL_SPACING=$$spacing \
	    CAL_SEEDS=1 CAL_EOS=$(STUDY_EOS) CAL_PARAMS="$$(echo $$params | tr + ' ')" CAL_DIAMETER=caliper; \
	done

# Not part of `all` (hours on 2 cores); the report shows its result when it exists, else the
# shipped one (bench/results/solver_study/).
solver-study: $(RUN)/solver-study/study.csv
$(RUN)/solver-study/study.csv: $(STUDY_EOS) $(BIN)/sph-taylor $(ROOT)/pipelines/scripts/solver_study.py
	@mkdir -p $(@D)
	@echo "== solver-study: log $(@D)/study.log"
	@$(PYTHON) $(ROOT)/pipelines/scripts/solver_study.py --template $(ROOT)/solver/scenes/taylor_92.6_coarse.json \
	  --eos $(STUDY_EOS) --sph-taylor $(BIN)/sph-taylor --out $(@D) --skip "$(STUDY_SKIP)" --jobs $(NPROC) 2>&1 | tee $(@D)/study.log; \
	  test $${PIPESTATUS[0]} -eq 0 || { echo "== solver-study FAILED: see $(@D)/study.log"; exit 1; }

stability-suite: $(RUN)/stability/suite.md
$(RUN)/stability/suite.md: $(STUDY_EOS) $(BIN)/sph-taylor $(ROOT)/pipelines/scripts/stability_suite.py
	@mkdir -p $(@D)
	@echo "== stability-suite: log $(@D)/suite.log"
	@$(PYTHON) $(ROOT)/pipelines/scripts/stability_suite.py --template $(ROOT)/solver/scenes/taylor_92.6_coarse.json \
	  --eos $(STUDY_EOS) --sph-taylor $(BIN)/sph-taylor --out $(@D) --jobs $(NPROC) 2>&1 | tee $(@D)/suite.log; \
	  test $${PIPESTATUS[0]} -eq 0 || { echo "== stability-suite FAILED: see $(@D)/suite.log"; exit 1; }

# Verification of the solver on the j2 Taylor bar against converged FEM results (not part of `all`).
VERIFY_SPACINGS ?= 8e-4,5.7e-4,4e-4,2.8e-4
# an earlier verify.csv (absolute path, e.g. $(ROOT)/bench/results/verify/verify.csv) whose spacings are not run again; the threads of
# each run (VERIFY_THREADS=2 with VERIFY_JOBS=1: the finest spacing alone on both cores)
VERIFY_IMPORT ?=
VERIFY_JOBS ?= $(NPROC)
VERIFY_THREADS ?= 1
# further convergence series (NAME:KEY=JSON;...) and their spacings: the total-Lagrangian sums (docs/model.md §6.10),
# without the pair viscosity, with a little hourglass control; about 10x the steps of the default (the step follows
# the face's compression), so the finest spacing is 0.4 mm (~40 min alone)
VERIFY_SERIES ?= total_lagrangian:formulation="total_lagrangian";hourglass_control=0.01;artificial_viscosity.alpha=0;artificial_viscosity.beta=0
VERIFY_SERIES_SPACINGS ?= 8e-4,5.7e-4,4e-4
verify: $(RUN)/verify/verify.md
$(RUN)/verify/verify.md: $(BIN)/sph-taylor $(ROOT)/solver/scenes/j2_copper_227.json $(ROOT)/pipelines/scripts/verify.py
	@mkdir -p $(@D)
	@echo "== verify: j2 bar at h = $(VERIFY_SPACINGS) m (log: $(@D)/verify.log)"
	@$(PYTHON) $(ROOT)/pipelines/scripts/verify.py --template $(ROOT)/solver/scenes/j2_copper_227.json \
	  --sph-taylor $(BIN)/sph-taylor --out $(@D) --spacings $(VERIFY_SPACINGS) --jobs $(VERIFY_JOBS) --threads $(VERIFY_THREADS) \
	  $(foreach f,$(VERIFY_IMPORT),--import-csv $(f)) $(foreach v,$(VERIFY_SERIES),--series '$(v)') \
	  --series-spacings $(VERIFY_SERIES_SPACINGS) 2>&1 | tee $(@D)/verify.log; \
	  test $${PIPESTATUS[0]} -eq 0 || { echo "== verify FAILED: see $(@D)/verify.log"; exit 1; }

# Why the j2 bar's footprint radius does not converge: the bar under variants of the artificial viscosity (pair
# form halved or doubled, the bulk form (34b) instead, none, on reconstructed velocities (34c)), the anvil
# (sticking, held, mirrored) and the velocity gradient, at each spacing, with where the face's outermost particles
# come from (not part of `all`). A variant that stops on its own diagnostic is reported. The unchanged bar is
# verify's own run (shared when RUN is the same).
VERIFY_FACE_SPACINGS ?= 8e-4,5.7e-4,4e-4
VERIFY_FACE_VARIANTS ?= av_half:artificial_viscosity.alpha=0.5;artificial_viscosity.beta=1 \
  av_double:artificial_viscosity.alpha=2;artificial_viscosity.beta=4 stick:anvil.friction="stick" \
  held:anvil.separation="none" mirror:anvil.separation="none";anvil.boundary="mirror" \
  consistent:velocity_gradient="consistent" \
  bulk:artificial_viscosity.alpha=0;artificial_viscosity.beta=0;artificial_viscosity.bulk_linear=0.06;artificial_viscosity.bulk_quadratic=1.5 \
  inviscid:artificial_viscosity.alpha=0;artificial_viscosity.beta=0 \
  reconstructed:artificial_viscosity.velocities="reconstructed"
verify-face: $(RUN)/verify/face.md
$(RUN)/verify/face.md: $(BIN)/sph-taylor $(ROOT)/solver/scenes/j2_copper_227.json $(ROOT)/pipelines/scripts/verify_face.py
	@mkdir -p $(@D)
	@echo "== verify-face: j2 bar at h = $(VERIFY_FACE_SPACINGS) m (log: $(@D)/face.log)"
	@$(PYTHON) $(ROOT)/pipelines/scripts/verify_face.py --template $(ROOT)/solver/scenes/j2_copper_227.json \
	  --sph-taylor $(BIN)/sph-taylor --out $(@D) --spacings $(VERIFY_FACE_SPACINGS) --jobs $(NPROC) \
	  $(foreach v,$(VERIFY_FACE_VARIANTS),--variant '$(v)') 2>&1 | tee $(@D)/face.log; \
	  test $${PIPESTATUS[0]} -eq 0 || { echo "== verify-face FAILED: see $(@D)/face.log"; exit 1; }

# The article's reading at its resolution against its own model column, over orientation seeds (not part
# of `all`: 27 runs at h = 0.4 mm, an hour or more on 2 cores). REPRO_VARIANTS adds readings to compare,
# e.g. REPRO_VARIANTS="per_system:material.dislocation.rhoI0_per_system=true".
REPRO_SEEDS ?= 1,2,3
REPRO_VARIANTS ?=
# earlier reproduce.csv files whose rows stand in for runs not on disk (reproduce.py --import-csv)
REPRO_IMPORT ?=
REPRO_TEMPLATE ?= $(ROOT)/solver/scenes/article/taylor_article.json
reproduce: $(RUN)/reproduce/reproduce.md $(RUN)/reproduce/profiles.md
profiles: $(RUN)/reproduce/profiles.md
$(RUN)/reproduce/reproduce.md: $(STUDY_EOS) $(TABLE) $(REPRO_TEMPLATE) $(BIN)/sph-taylor $(ROOT)/pipelines/scripts/reproduce.py
	@mkdir -p $(@D)
	@echo "== reproduce: seeds $(REPRO_SEEDS) (log: $(@D)/reproduce.log)"
	@$(PYTHON) $(ROOT)/pipelines/scripts/reproduce.py --table $(TABLE) --template $(REPRO_TEMPLATE) --eos $(STUDY_EOS) \
	  --sph-taylor $(BIN)/sph-taylor --out $(@D) --seeds $(REPRO_SEEDS) --jobs $(NPROC) $(foreach f,$(REPRO_IMPORT),--import-csv $(f)) \
	  $(if $(REPRO_VARIANTS),--variant article $(foreach v,$(REPRO_VARIANTS),--variant '$(v)')) 2>&1 | tee $(@D)/reproduce.log; \
	  test $${PIPESTATUS[0]} -eq 0 || { echo "== reproduce FAILED: see $(@D)/reproduce.log"; exit 1; }

# Weak scaling (not part of `all`): the same particles per rank on each rank count, the rod growing with
# it (bench/results/weak_scaling.md). More ranks than cores is fine for the memory and traffic columns;
# the time columns measure scaling only with a core per rank.
WEAK_RANKS ?= 1 2 3 4 5 6 7 8
WEAK_PER_RANK ?= 20000
WEAK_STEPS ?= 24
WEAK_SCENE ?= $(ROOT)/solver/scenes/taylor_92.6_fast.json
WEAK_MPIRUN ?= mpirun --allow-run-as-root --oversubscribe -np
weak-scaling: $(BIN)/sph-weak $(WEAK_SCENE)
	@mkdir -p $(RUN)/weak-scaling && rm -f $(RUN)/weak-scaling/weak.md
	@echo "== weak-scaling: $(WEAK_PER_RANK) particles per rank on $(WEAK_RANKS) ranks -> $(RUN)/weak-scaling/weak.md"
	@for r in $(WEAK_RANKS); do \
	  OMP_NUM_THREADS=1 $(WEAK_MPIRUN) $$r $(BIN)/sph-weak --scene $(WEAK_SCENE) --per-rank $(WEAK_PER_RANK) \
	    --steps $(WEAK_STEPS) --record $(RUN)/weak-scaling/weak.md || { echo "== weak-scaling FAILED on $$r ranks"; exit 1; }; \
	done

# md error against run time (not part of `all`: hours on 2 cores): the md stage's 300/700 K isotherms at the
# atom counts and strain rates of MD_COST_CONFIG against fixed-volume NVT reference runs (LAMMPS's lmp),
# resumable, at most MD_COST_JOBS processes at nice 19 (pipelines/scripts/md_cost.py;
# bench/results/md_cost/).
MD_COST_CONFIG ?= $(ROOT)/pipelines/data/md_cost.json
MD_COST_JOBS ?= 2
md-cost: $(RUN)/md_cost/md_cost.md
$(RUN)/md_cost/md_cost.md: $(MD_COST_CONFIG) $(BIN)/md-isotherms $(ROOT)/pipelines/scripts/md_cost.py
	@mkdir -p $(@D)
	@echo "== md-cost: $(MD_COST_CONFIG) -> $(@D) (log: $(@D)/sweep.log)"
	@$(PYTHON) $(ROOT)/pipelines/scripts/md_cost.py run --config $(MD_COST_CONFIG) --bin $(BIN) --out $(@D) \
	  --jobs $(MD_COST_JOBS) 2>&1 | tee -a $(@D)/sweep.log; \
	  test $${PIPESTATUS[0]} -eq 0 || { echo "== md-cost FAILED: see $(@D)/sweep.log"; exit 1; }
	@$(PYTHON) $(ROOT)/pipelines/scripts/md_cost.py analyze --config $(MD_COST_CONFIG) --out $(@D)

# The model's final profiles D(z) against the experiment's Df and Lf, and the other predictions (time to rest,
# peak strain rate at the face, plastic zone), from the reproduce runs.
$(RUN)/reproduce/profiles.md: $(RUN)/reproduce/reproduce.md $(TABLE) $(ROOT)/pipelines/scripts/profiles.py
	@$(PYTHON) $(ROOT)/pipelines/scripts/profiles.py --table $(TABLE) --runs $(@D) --out $(@D) > /dev/null
	@echo "== profiles: $(@D)/profiles.{md,png}"

report: $(CHECK) $(SHOTS) $(CAL)
	@mkdir -p $(RUN)/report
	@$(PYTHON) $(ROOT)/pipelines/scripts/report.py --run $(RUN) --preset $(PRESET) --out $(RUN)/report
	@echo "== report: $(RUN)/report/index.md"

SHELL := /bin/bash

clean-report:
	rm -rf $(RUN)/report

clean-all:
	rm -rf $(RUN)
