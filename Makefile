# Every target uses the virtual environment at .venv and creates it when missing.
PY ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
HOST ?= 127.0.0.1
PORT ?= 8000

TRAIN_CLUSTERS ?= 2400
TRAIN_SEED ?= 1
VAL_CLUSTERS ?= 150
VAL_SEED ?= 2
EPOCHS ?= 14
RUN ?= runs/main

.PHONY: serve test data train export evaluate bench lint install-serve install-all

$(BIN)/python:
	$(PY) -m venv $(VENV) || python3 -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip

$(VENV)/.serve: $(BIN)/python pyproject.toml
	$(BIN)/pip install -q -e .
	touch $@

$(VENV)/.all: $(BIN)/python pyproject.toml
	$(BIN)/pip install -q -e '.[train,dev,openvino]'
	touch $@ $(VENV)/.serve

install-serve: $(VENV)/.serve
install-all: $(VENV)/.all

serve: $(VENV)/.serve
	$(BIN)/python -m service --host $(HOST) --port $(PORT)

test: $(VENV)/.all
	$(BIN)/python -m pytest

data: $(VENV)/.all
	$(BIN)/python -m export.synth --out data/train --clusters $(TRAIN_CLUSTERS) --seed $(TRAIN_SEED)
	$(BIN)/python -m export.synth --out data/val --clusters $(VAL_CLUSTERS) --seed $(VAL_SEED)

train: $(VENV)/.all
	$(BIN)/python -m export.train --data data/train --val data/val --out $(RUN) \
		--loss ranknet --global-size 112 --local-size 56 --epochs $(EPOCHS)

export: $(VENV)/.all
	$(BIN)/python -m export.export --checkpoint $(RUN)/best.pt --out weights/

evaluate: $(VENV)/.all
	$(BIN)/python -m export.synth --out data/heldout --clusters 150 --seed 4242
	$(BIN)/python -m export.evaluate --model weights/glseqnet.onnx --data data/heldout

bench: $(VENV)/.all
	$(BIN)/python -m service.bench --json docs/bench.json --plot docs/bench_cdf.png

lint: $(VENV)/.all
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
