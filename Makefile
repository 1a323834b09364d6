# One entry point for people. Every target bootstraps what it needs (venv,
# wheels, build) and is quick when nothing changed.
SHELL := /bin/bash
.DEFAULT_GOAL := help
IN_ENV := source env.sh &&
PYTEST_ARGS ?=

.PHONY: help setup build test bench calibrate-sim positioning clean lock

help:
	@echo "make test          set up (venv, wheels, colcon build) and run the tests"
	@echo "make positioning   the main job: the positioning protocol on the simulator graph (offline until the graph runner lands)"
	@echo "make calibrate-sim open-loop experiments on the sim beside the paper's T1-T3, Fig. 4-8 PNGs"
	@echo "make bench         benchmarks (print figures; never asserted)"
	@echo "make build         set up and build only"
	@echo "make clean         remove build/ install/ log/ (the venv stays)"

setup build:
	@scripts/bootstrap.sh

test: build
	@$(IN_ENV) python -m pytest tests $(PYTEST_ARGS)

bench: build
	@$(IN_ENV) python -m pam_controller.bench && \
	  python -m pam_controller.bench_graph --mode lockstep --seconds 20 && \
	  python -m pam_controller.bench_graph --mode realtime --seconds 60


calibrate-sim: build
	@$(IN_ENV) python -m pam_sim.openloop_report --out results/sim_calibration

positioning: build
	@$(IN_ENV) python -m pam_controller.table2 $(ARGS)

clean:
	rm -rf build install log

# Regenerate requirements.lock from a venv built from requirements.txt.
lock: build
	@.venv/bin/python scripts/write_lock.py > requirements.lock
