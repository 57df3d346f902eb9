# Every target uses the virtual environment at .venv and creates it when missing.
PY ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
HOST ?= 127.0.0.1
PORT ?= 8000

# The shipped model's recipe (issue 13): greenhouse-style clusters, classic ones so the old
# look keeps its accuracy, and inpainted harvests as the service makes them without a new
# image; it starts from the previous (paper-architecture) weights in runs/shipped/.
GH_CLUSTERS ?= 1800
CLASSIC_CLUSTERS ?= 800
INPAINT_CLUSTERS ?= 400
VAL_CLUSTERS ?= 150
EPOCHS ?= 7
RUN ?= runs/sim2real
INIT ?= runs/shipped/glseqnet.pt
THREADS ?=  # torch threads of a training run (empty: torch's default); 1 runs two side by side
TRAIN_THREADS = $(if $(THREADS),--threads $(THREADS))

.PHONY: serve test data train train2 train3 train4 average train6 average7 train8 train9 train10 train11 train12 train13 train14 train15 train16 train17 data24 export prior evaluate proxy variants bench lint typecheck install-serve install-all redis-server

$(BIN)/python:
	$(PY) -m venv $(VENV) || python3 -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip

$(VENV)/.serve: $(BIN)/python pyproject.toml
	$(BIN)/pip install -q -e .
	touch $@

$(VENV)/.all: $(BIN)/python pyproject.toml
	$(BIN)/pip install -q -e '.[train,dev,openvino,int8]'
	touch $@ $(VENV)/.serve

install-serve: $(VENV)/.serve
install-all: $(VENV)/.all

serve: $(VENV)/.serve
	$(BIN)/python -m service --host $(HOST) --port $(PORT)

# The habits run after the tests; a lint or type error fails `make test` (and .ci/run) too.
# The Redis store's tests need a real redis-server: installed here when missing.
test: $(VENV)/.all redis-server
	$(BIN)/python -m pytest
	$(MAKE) --no-print-directory lint typecheck

# The Redis store's tests start a real redis-server (7.0 or later); Debian's package has it.
# As root, or through sudo where there is one.
SUDO := $(shell [ "$$(id -u)" = 0 ] || command -v sudo)
redis-server:
	command -v redis-server >/dev/null || \
		($(SUDO) apt-get update -qq && $(SUDO) apt-get install -y -qq redis-server)

data: $(VENV)/.all
	$(BIN)/python -m export.synth --out data/gh-train --clusters $(GH_CLUSTERS) --seed 21
	$(BIN)/python -m export.synth --out data/gh-val --clusters $(VAL_CLUSTERS) --seed 22
	$(BIN)/python -m export.synth --style classic --out data/classic-train \
		--clusters $(CLASSIC_CLUSTERS) --seed 1
	$(BIN)/python -m export.synth --out data/gh-inpaint-src --clusters $(INPAINT_CLUSTERS) --seed 23
	$(BIN)/python -m export.synth --out data/gh-train2 --clusters $(GH_CLUSTERS) --seed 24
	$(BIN)/python -m export.dataset inpaint --from data/gh-inpaint-src --out data/gh-inpainted
	$(BIN)/python -m export.dataset inpaint --from data/gh-train2 --out data/gh-train2-inpainted
	$(BIN)/python -m export.synth --out data/gh-train3 --clusters $(GH_CLUSTERS) --seed 25
	$(BIN)/python -m export.dataset inpaint --from data/gh-train3 --out data/gh-train3-inpainted
	$(MAKE) --no-print-directory data24

# The same harvests painted as the service paints a harvest without a new image (holes over
# 24 px filled at reduced scale, service.inpaint.MAX_HOLE_PX), for phase 15.
data24: $(VENV)/.all
	$(BIN)/python -m export.dataset inpaint --from data/gh-inpaint-src --out data/gh-inpainted24 \
		--hole-px 24
	$(BIN)/python -m export.dataset inpaint --from data/gh-train2 \
		--out data/gh-train2-inpainted24 --hole-px 24
	$(BIN)/python -m export.dataset inpaint --from data/gh-train3 \
		--out data/gh-train3-inpainted24 --hole-px 24

# Weights shipped earlier, from git history: $(call weights_at,COMMIT) writes $@ (the
# checkpoint) and the ONNX model and card beside it; onnx_at writes $@ (the ONNX model)
# and the card.
define weights_at
mkdir -p $(dir $@)
git show $(1):weights/glseqnet.pt > $@
git show $(1):weights/glseqnet.onnx > $(dir $@)glseqnet.onnx
git show $(1):weights/model.json > $(dir $@)model.json
endef
define onnx_at
mkdir -p $(dir $@)
git show $(1):weights/glseqnet.onnx > $@
git show $(1):weights/model.json > $(dir $@)model.json
endef

# The weights shipped before this recipe (the paper's architecture), from git history.
runs/shipped/glseqnet.pt:
	$(call weights_at,0dffc58)

# Resumable: run it again after an interruption and it continues from $(RUN)/last.pt.
train: $(VENV)/.all $(INIT)
	$(BIN)/python -m export.train --data data/gh-train data/classic-train data/gh-inpainted \
		--data-weight 3 1 1 --val data/gh-val --out $(RUN) --epochs $(EPOCHS) --lr 2e-3 \
		--color-jitter 0.3 --local-mask --geometry --attention 1 --init $(INIT) \
		$(if $(wildcard $(RUN)/last.pt),--resume)

# The architecture comparison of docs/results/variants.json: the paper's model and the three
# additions, at one small greenhouse budget, each from the previous weights, on the proxy.
VARIANTS := paper:none mask-geometry-attention:--local-mask_--geometry_--attention_1
variants: $(VENV)/.all runs/shipped/glseqnet.pt
	[ -f data/gh-small/dataset.json ] || $(BIN)/python -m export.synth --out data/gh-small \
		--clusters 600 --seed 31
	for v in $(VARIANTS); do \
		name=$${v%%:*}; flags=$$(echo $${v#*:} | tr _ ' ' | sed 's/^none$$//'); \
		$(BIN)/python -m export.train --data data/gh-small --val data/gh-val \
			--out runs/variants/$$name --epochs 6 --lr 2e-3 --color-jitter 0.3 \
			--init runs/shipped/glseqnet.pt $$flags \
			$$( [ -f runs/variants/$$name/last.pt ] && echo --resume ) && \
		$(BIN)/python -m export.export --checkpoint runs/variants/$$name/best.pt \
			--out runs/variants/$$name/weights && \
		$(BIN)/python -m export.proxy --model $$name-small=runs/variants/$$name/weights/glseqnet.onnx \
			--json runs/variants/$$name/proxy.json || exit 1; \
	done

# Phase 2, from phase 1's best epoch with more greenhouse clusters: the shipped weights.
train2: $(VENV)/.all
	$(BIN)/python -m export.train --data data/gh-train data/gh-train2 data/classic-train \
		data/gh-inpainted --data-weight 3 3 1 1 --val data/gh-val --out $(RUN)-2 --epochs 4 \
		--lr 1e-3 $(ARCH) \
		--init $(RUN)/best.pt $(if $(wildcard $(RUN)-2/last.pt),--resume)

# Phase 3, from phase 2's best: five times the inpainted harvests, a lower learning rate;
# its best epoch (2 of 3) is the shipped model.
train3: $(VENV)/.all
	$(BIN)/python -m export.train --data data/gh-train data/gh-train2 data/classic-train \
		data/gh-inpainted data/gh-train2-inpainted --data-weight 3 3 1 1 2 --val data/gh-val \
		--out $(RUN)-3 --epochs 3 --lr 5e-4 --color-jitter 0.3 --local-mask --geometry \
		--attention 1 --init $(RUN)-2/best.pt $(if $(wildcard $(RUN)-3/last.pt),--resume)

# make data's rule-2 datasets and their mix (phases 4, 6, 8 and 9), and the architecture.
RULE2_MIX := --data data/gh-train data/gh-train2 data/gh-train3 data/classic-train \
	data/gh-inpainted data/gh-train2-inpainted data/gh-train3-inpainted \
	--data-weight 3 3 3 1 1 2 2 --val data/gh-val
ARCH_BASE := --color-jitter 0.3 --local-mask --geometry
ARCH := $(ARCH_BASE) --attention 1

# Phase 4, from phase 3's best (the weights shipped on 2026-12-14, weights/glseqnet.pt at
# commit d216986): a third greenhouse seed and its harvests, and RankNet's (blocked, free)
# pairs, the picks a gripper cannot make, weighted 3 against 1 for the other pairs.
INIT4 ?= runs/shipped-3/glseqnet.pt
runs/shipped-3/glseqnet.pt:
	$(call weights_at,d216986)

train4: $(VENV)/.all $(INIT4)
	$(BIN)/python -m export.train $(RULE2_MIX) --out $(RUN)-4 --epochs 2 --lr 5e-4 \
		--blocked-weight 3 $(ARCH) \
		--init $(INIT4) $(if $(wildcard $(RUN)-4/last.pt),--resume)

# The phase-2 weights shipped before phase 3, from git history.
runs/shipped-2/glseqnet.onnx:
	$(call onnx_at,5af9bb8)

# Phase 6, from phase 5 on data labelled by picking rule 2 (make data since 2026-12-17):
# one epoch, (blocked, free) pairs weighted 2. Tried and not shipped (docs/training.md); its
# checkpoint is weights/candidates/sim2real-6.pt.
train6: $(VENV)/.all
	$(BIN)/python -m export.train $(RULE2_MIX) --out $(RUN)-6 --epochs 1 --lr 3e-4 \
		--blocked-weight 2 $(ARCH) \
		--init $(RUN)-5/average.pt $(if $(wildcard $(RUN)-6/last.pt),--resume)

# Phase 5: the mean of phase 3's weights (x 0.65) and phase 4's best
# epoch (x 0.35, committed as weights/candidates/sim2real-4.pt), scored on data/gh-val.
PHASE4 ?= weights/candidates/sim2real-4.pt
average: $(VENV)/.all $(INIT4)
	$(BIN)/python -m export.average --checkpoint $(INIT4) $(PHASE4) --weight 0.65 0.35 \
		--val data/gh-val --out $(RUN)-5/average.pt

# Phase 7, shipped from 2026-12-17 to 2026-12-18: the mean of phase 5 and phase 6 (x 0.5 each).
PHASE6 ?= weights/candidates/sim2real-6.pt
average7: $(VENV)/.all
	[ -f $(RUN)-5/average.pt ] || $(MAKE) average
	$(BIN)/python -m export.average --checkpoint $(RUN)-5/average.pt $(PHASE6) --weight 0.5 0.5 \
		--val data/gh-val --out $(RUN)-7/average.pt

# Phase 7's weights, shipped from 2026-12-17 to 2026-12-18, from git history.
runs/shipped-7/glseqnet.pt:
	$(call weights_at,08cd384)

# Phase 8, from phase 7 on make data's rule-2 datasets: two epochs at a lower learning rate,
# (blocked, free) pairs weighted 2, bf16 autocast where the CPU has it natively. Tried on
# 2026-12-18 and not shipped: no better than phase 7 on the proxy (docs/training.md).
train8: $(VENV)/.all runs/shipped-7/glseqnet.pt
	$(BIN)/python -m export.train $(RULE2_MIX) --out $(RUN)-8 --epochs 2 --lr 2e-4 \
		--blocked-weight 2 $(ARCH) \
		--init runs/shipped-7/glseqnet.pt $(if $(wildcard $(RUN)-8/last.pt),--resume)

# Phase 9, the shipped weights: from phase 7 like phase 8, one epoch, every pair of the
# RankNet loss weighted alike (phase 4 to 8 weighted the (blocked, free) pairs 2 or 3).
train9: $(VENV)/.all runs/shipped-7/glseqnet.pt
	$(BIN)/python -m export.train $(RULE2_MIX) --out $(RUN)-9 --epochs 1 --lr 2e-4 \
		--blocked-weight 1 $(ARCH) \
		--init runs/shipped-7/glseqnet.pt $(if $(wildcard $(RUN)-9/last.pt),--resume)

# Phase 17, from phase 9: one epoch with the fruit crops at 80 px instead of the paper's 56
# (the backbones pool globally, so every tensor carries over): whether the crop's resolution
# is what limits the order of mostly hidden fruit (docs/training.md). A step took 4.2 s here
# on 2026-12-23 (phase 9's, at 56 px: 0.73 s on 2026-12-18); MAX_STEPS=N stops it early.
train17: $(VENV)/.all runs/shipped-9/glseqnet.pt
	$(BIN)/python -m export.train $(RULE2_MIX) --out $(RUN)-17 --epochs 1 --lr 2e-4 \
		--blocked-weight 1 $(ARCH) --local-size 80 --init runs/shipped-9/glseqnet.pt \
		$(TRAIN_THREADS) $(if $(MAX_STEPS),--max-steps $(MAX_STEPS)) \
		$(if $(wildcard $(RUN)-17/last.pt),--resume)

# Phase 9's weights, shipped from 2026-12-18, from git history.
runs/shipped-9/glseqnet.pt:
	$(call weights_at,54baab7)

# Phase 10, from phase 9: one epoch more, each pair of two blocked fruit weighted 2 (those
# orders are 52 of the 59 pairs phase 9 gets wrong on the greenhouse proxy seed).
train10: $(VENV)/.all runs/shipped-9/glseqnet.pt
	$(BIN)/python -m export.train $(RULE2_MIX) --out $(RUN)-10 --epochs 1 --lr 2e-4 \
		--both-blocked-weight 2 $(ARCH) \
		--init runs/shipped-9/glseqnet.pt $(if $(wildcard $(RUN)-10/last.pt),--resume)

# Phase 11, from phase 9 with a second candidate-attention layer (starting as the
# identity): one epoch, every pair alike. Phase 9 orders its training seeds no better than
# held-out ones (PMR 0.955 on seed 25): more room, not more of the same data.
ARCH11 := $(ARCH_BASE) --attention 2
train11: $(VENV)/.all runs/shipped-9/glseqnet.pt
	$(BIN)/python -m export.train $(RULE2_MIX) --out $(RUN)-11 --epochs 1 --lr 2e-4 \
		$(ARCH11) --init runs/shipped-9/glseqnet.pt $(if $(wildcard $(RUN)-11/last.pt),--resume)

# Phases 12 and 13, for throughput: phase 9's weights in backbones that stride 2 earlier,
# two epochs, every pair alike. Phase 12 (1, 2, 2, 2) costs 0.384 GMAC a cluster of five,
# phase 13 (2, 2, 2, 1) 0.134, against phase 9's 1.098 (export.flops.gmacs of each
# architecture at 112/56 with five fruit).
train12: $(VENV)/.all runs/shipped-9/glseqnet.pt
	$(BIN)/python -m export.train $(RULE2_MIX) --out $(RUN)-12 --epochs 2 --lr 5e-4 \
		$(ARCH) --strides 1 2 2 2 --init runs/shipped-9/glseqnet.pt $(TRAIN_THREADS) \
		$(if $(wildcard $(RUN)-12/last.pt),--resume)
train13: $(VENV)/.all runs/shipped-9/glseqnet.pt
	$(BIN)/python -m export.train $(RULE2_MIX) --out $(RUN)-13 --epochs 2 --lr 5e-4 \
		$(ARCH) --strides 2 2 2 1 --init runs/shipped-9/glseqnet.pt $(TRAIN_THREADS) \
		$(if $(wildcard $(RUN)-13/last.pt),--resume)

# Phase 14: phase 12's last epoch, two epochs more with phase 9 as its teacher (half the
# loss on phase 9's pair margins), lr 2e-4.
train14: $(VENV)/.all runs/shipped-9/glseqnet.pt $(RUN)-12/last.pt
	$(BIN)/python -m export.train $(RULE2_MIX) --out $(RUN)-14 --epochs 2 --lr 2e-4 \
		$(ARCH) --strides 1 2 2 2 --init $(RUN)-12/last.pt $(TRAIN_THREADS) \
		--teacher runs/shipped-9/glseqnet.pt --distill-weight 0.5 \
		$(if $(wildcard $(RUN)-14/last.pt),--resume)

# Phase 15: phase 9 fine-tuned one epoch as phase 9 was, with the inpainted harvests painted
# as the service paints them (make data24) in place of the full-resolution ones.
RULE2_MIX24 := --data data/gh-train data/gh-train2 data/gh-train3 data/classic-train \
	data/gh-inpainted24 data/gh-train2-inpainted24 data/gh-train3-inpainted24 \
	--data-weight 3 3 3 1 1 2 2 --val data/gh-val
train15: $(VENV)/.all runs/shipped-9/glseqnet.pt
	$(BIN)/python -m export.train $(RULE2_MIX24) --out $(RUN)-15 --epochs 1 --lr 2e-4 \
		--blocked-weight 1 $(ARCH) --init runs/shipped-9/glseqnet.pt $(TRAIN_THREADS) \
		$(if $(wildcard $(RUN)-15/last.pt),--resume)

# Phase 16: phase 15 with the shipped harvest prior (weights/model.json, 7.25) added to the
# scores of the inpainted states after a pick, so the network learns what the prior leaves.
train16: $(VENV)/.all runs/shipped-9/glseqnet.pt
	$(BIN)/python -m export.train $(RULE2_MIX24) --out $(RUN)-16 --epochs 1 --lr 2e-4 \
		--blocked-weight 1 $(ARCH) --init runs/shipped-9/glseqnet.pt $(TRAIN_THREADS) \
		--harvest-prior 7.25 $(if $(wildcard $(RUN)-16/last.pt),--resume)

# Phase 5's weights, shipped from 2026-12-17 until phase 7, from git history.
runs/shipped-5/glseqnet.onnx:
	$(call onnx_at,86f2bb7)

proxy: $(VENV)/.all runs/shipped/glseqnet.pt runs/shipped-2/glseqnet.onnx $(INIT4) \
		runs/shipped-5/glseqnet.onnx runs/shipped-7/glseqnet.pt
	$(BIN)/python -m export.proxy --model new=weights/glseqnet.onnx \
		--model phase7-2026-12-17=runs/shipped-7/glseqnet.onnx \
		--model phase5-2026-12-17=runs/shipped-5/glseqnet.onnx \
		--model phase3-2026-12-14=$(dir $(INIT4))glseqnet.onnx \
		--model phase2-2026-12-14=runs/shipped-2/glseqnet.onnx \
		--model shipped-2026-12-12=runs/shipped/glseqnet.onnx \
		--json docs/results/proxy.json --markdown docs/results/proxy.md

# The export, then the OpenVINO int8 model (NNCF), gated and recorded in weights/model.json,
# then the harvest prior (prior).
export: $(VENV)/.all
	$(BIN)/python -m export.export --checkpoint $(RUN)-9/best.pt --out weights/
	$(BIN)/python -m export.quantize --model weights/glseqnet.onnx --runtime openvino --card \
		--data data/gh-val --calibration-data data/gh-train --calibration 200
	$(MAKE) prior

# What a harvest without a new image adds to the score of a fruit the pick may have
# uncovered, fitted on training harvests and recorded in weights/model.json (export.prior).
prior: $(VENV)/.all
	$(BIN)/python -m export.prior --model weights/glseqnet.onnx \
		--data data/gh-train2 data/classic-train --clusters 600 --card

evaluate: $(VENV)/.all
	$(BIN)/python -m export.synth --style classic --out data/heldout --clusters 150 --seed 4242
	$(BIN)/python -m export.evaluate --model weights/glseqnet.onnx --data data/heldout

bench: $(VENV)/.all
	$(BIN)/python -m service.bench --json docs/bench.json --plot docs/bench_cdf.png

lint: $(VENV)/.all
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

# Configured in pyproject.toml ([tool.mypy]).
typecheck: $(VENV)/.all
	$(BIN)/mypy service export
