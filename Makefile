# Every target uses the virtual environment at .venv and creates it when missing.
# `make help` lists the targets.
PY ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
HOST ?= 127.0.0.1
PORT ?= 8000
# The recipe of the shipped weights (export.recipe) and the real clusters it is judged on.
RECIPE ?= weights/recipe.json
REAL ?= annotations/tomato_plant.json annotations/field_farm1.json annotations/camera.json

.PHONY: help serve test install-serve install-all redis-server weights cv real gates proxy \
	evaluate bench lint typecheck

help:  ## list the targets
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | sed 's/:.*## /\t/' | expand -t 16

$(BIN)/python:
	$(PY) -m venv $(VENV) || python3 -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip

$(VENV)/.serve: $(BIN)/python pyproject.toml
	$(BIN)/pip install -q -e .
	touch $@

$(VENV)/.all: $(BIN)/python pyproject.toml
	$(BIN)/pip install -q -e '.[train,dev,openvino,int8]'
	touch $@ $(VENV)/.serve

install-serve: $(VENV)/.serve  ## install what serving needs (no torch)
install-all: $(VENV)/.all  ## install training, export, OpenVINO and the dev tools too

serve: $(VENV)/.serve  ## install and start the service on the shipped weights (HOST, PORT)
	$(BIN)/python -m service --host $(HOST) --port $(PORT)

# The habits run after the tests; a lint or type error fails `make test` (and .ci/run) too.
test: $(VENV)/.all redis-server  ## install and run every test, then lint and type-check
	$(BIN)/python -m pytest
	$(MAKE) --no-print-directory lint typecheck

# The Redis store's tests start a real redis-server (7.0 or later); Debian's package has it.
# As root, or through sudo where there is one.
SUDO := $(shell [ "$$(id -u)" = 0 ] || command -v sudo)
redis-server:  ## install redis-server for the Redis store's tests, where it is missing
	command -v redis-server >/dev/null || \
		($(SUDO) apt-get update -qq && $(SUDO) apt-get install -y -qq redis-server)

# Resumable: run it again after an interruption and it goes on where it stopped.
weights: $(VENV)/.all  ## reproduce weights/ from the recipe (data, fine-tunings averaged, export, gates)
	$(BIN)/python -m export.recipe $(RECIPE)

cv: $(VENV)/.all  ## the recipe once per fold of real photos, scored on the held-out photos
	$(BIN)/python -m export.recipe $(RECIPE) --cv

# The shipped weights were fine-tuned on these clusters: their figures here are in-sample
# (every backend against fp32, a check of the install); `make cv` gives the honest ones.
real: $(VENV)/.all  ## every backend of the shipped weights on the real clusters, beside baselines
	$(BIN)/python -m export.real --model weights/glseqnet.onnx --clusters $(REAL) \
		--json runs/real.json --sheet runs/real_misses.jpg

gates: $(VENV)/.all  ## measure the precision gates again on this CPU, real clusters included
	[ -f data/gh-val/dataset.json ] || \
		$(BIN)/python -m export.synth --out data/gh-val --clusters 150 --seed 22
	$(BIN)/python -m export.gates --weights weights --data data/gh-val --real-clusters $(REAL)

proxy: $(VENV)/.all  ## the shipped model on the synthetic held-out sets and hard cases
	$(BIN)/python -m export.proxy --model shipped=weights/glseqnet.onnx \
		--json docs/results/proxy.json --markdown docs/results/proxy.md

evaluate: $(VENV)/.all  ## Top-1 and PMR on a classic held-out synthetic set
	$(BIN)/python -m export.synth --style classic --out data/heldout --clusters 150 --seed 4242
	$(BIN)/python -m export.evaluate --model weights/glseqnet.onnx --data data/heldout

bench: $(VENV)/.all  ## the latency benchmark (docs/bench.json, docs/bench_cdf.png)
	$(BIN)/python -m service.bench --json docs/bench.json --plot docs/bench_cdf.png

lint: $(VENV)/.all  ## ruff check and ruff format --check
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

# Configured in pyproject.toml ([tool.mypy]).
typecheck: $(VENV)/.all  ## mypy over service and export
	$(BIN)/mypy service export
