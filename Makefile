# One entry point for people. Every target bootstraps what it needs (venv,
# wheels, build) and is quick when nothing changed.
SHELL := /bin/bash
.DEFAULT_GOAL := help
IN_ENV := source env.sh &&
PYTEST_ARGS ?=

.PHONY: help setup build lint test test-fast bench margin disturbance campaign tracking calibrate-sim calibrate resolution positioning table2 clean lock

help:
	@echo "make test          set up (venv, wheels, colcon build), lint, and run the tests"
	@echo "make test-fast     the tests that start no process (under 2 minutes): iterate on these"
	@echo "make lint          ruff (E, F, I, B; line length 99, as ament_flake8)"
	@echo "make positioning   the main job: a positioning experiment on the simulator graph, recorded, Table 2 and figures"
	@echo "                   (ARGS=--full: the paper protocol, 7 targets x 20 runs; ARGS=--help for the options)"
	@echo "make table2        the same protocol offline on the compiled sim and controller (ARGS=--runs 20 --rates 10000,1000 --set mass=2.0)"
	@echo "make calibrate-sim the sim beside the paper: open-loop T1-T3 (Fig. 4-8 PNGs) and closed-loop T4-T6, for both friction models"
	@echo "make resolution    the resolution test of Fig. 18 (0.5 um stairs near 0, +/-0.5, +/-1 mm) on the sim"
	@echo "make calibrate     the paper's design procedure on the simulator: measure S, C_PV, D, tune Kp Ki f_d Kd Ka with a margin,"
	@echo "                   write results/calibration/controller.yaml (ARGS=\"--rate 1000,10000\" designs for both rates)"
	@echo "                   (ARGS=\"--set mass=2.5\" for a perturbed plant; on a rig: ros2 run pam_controller calibrate)"
	@echo "                   from the installed design, within 15 min of rig time per rate (--start-from paper, --max-rig-minutes)"
	@echo "make margin        the design's margin check offline: one more sample of delay, the loop gain x1.5"
	@echo "make disturbance   disturbance rejection offline: a 2 N step, knocks and a 6 N load at 10, 2, 1 kHz, proposed against PID"
	@echo "make campaign      the robustness campaign on Dask: the procedure on random plants (ARGS=\"--plants 200 --seed 1\")"
	@echo "make tracking      the tracking protocol offline: moves, ramps, sines; tracking vs PID vs positioning (ARGS=\"--json F\")"
	@echo "make bench         benchmarks (print figures; never asserted)"
	@echo "make build         set up and build only"
	@echo "make clean         remove build/ install/ log/ (the venv stays)"

setup build:
	@scripts/bootstrap.sh

lint: build
	@$(IN_ENV) ruff check src tests scripts && echo "lint: ruff check clean"

# every test: the fast tier on every core, then the graph tier (processes, real
# time) serially, so that no test's real-time loop shares the cores with another
# (exit 5: PYTEST_ARGS selected no test of that tier)
test: build lint
	@$(IN_ENV) { python -m pytest tests -m "not graph" -n auto $(PYTEST_ARGS) || [ $$? -eq 5 ]; } \
	  && { python -m pytest tests -m graph $(PYTEST_ARGS) || [ $$? -eq 5 ]; }

# the tier that starts no process (the rest is marked graph; conftest keeps it so),
# on every core: nothing in it is timed, and the graph tier (real time) stays serial
test-fast: build lint
	@$(IN_ENV) python -m pytest tests -m "not graph" -n auto $(PYTEST_ARGS)

bench: build
	@$(IN_ENV) python -m pam_experiments.bench.offline && \
	  python -m pam_experiments.bench.transport --seconds 10 && \
	  python -m pam_experiments.bench.transport --seconds 10 --rate 10000 && \
	  python -m pam_experiments.bench.graph --mode lockstep --seconds 20 --record && \
	  python -m pam_experiments.bench.graph --mode lockstep --seconds 20 --record --hosted && \
	  python -m pam_experiments.bench.graph --mode realtime --seconds 30 && \
	  python -m pam_experiments.bench.graph --mode realtime --seconds 30 --hosted && \
	  python -m pam_experiments.bench.graph --mode realtime --rate 2000 --seconds 30 && \
	  python -m pam_experiments.bench.graph --mode realtime --rate 10000 --seconds 30 --hosted --record && \
	  python -m pam_experiments.bench.graph --mode realtime --rate 10000 --seconds 30 --hosted --load 1 && \
	  python -m pam_experiments.bench.graph --mode realtime --rate 10000 --seconds 30 --hosted \
	    --sim-arg hosted_loop:=interpreted && \
	  python -m pam_experiments.bench.driver --seconds 30 && \
	  python -m pam_experiments.bench.driver --seconds 30 --hosted && \
	  python -m pam_experiments.bench.driver --seconds 30 --hosted --rate 10000


# T1-T6 for both friction models of the guide: the switch (shipped) and LuGre
calibrate-sim: build
	@$(IN_ENV) python -m pam_experiments.cli.calibrate_sim --out results/sim_calibration && \
	  python -m pam_experiments.cli.closed_loop_targets && \
	  python -m pam_experiments.cli.calibrate_sim --out results/sim_calibration/lugre \
	    --set friction_model=1 && \
	  python -m pam_experiments.cli.closed_loop_targets --set friction_model=1

calibrate: build
	@$(IN_ENV) python -m pam_experiments.cli.calibrate $(ARGS)

margin: build
	@$(IN_ENV) python -m pam_experiments.cli.margin $(ARGS)

disturbance: build
	@$(IN_ENV) python -m pam_experiments.cli.disturbance $(ARGS)

campaign: build
	@$(IN_ENV) python -m pam_experiments.cli.campaign $(ARGS)

tracking: build
	@$(IN_ENV) python -m pam_experiments.cli.tracking $(ARGS)

positioning: build
	@$(IN_ENV) python -m pam_experiments.cli.positioning $(ARGS)

resolution: build
	@$(IN_ENV) python -m pam_experiments.cli.resolution --out results/resolution $(ARGS)

table2: build
	@$(IN_ENV) python -m pam_experiments.cli.table2 $(ARGS)

clean:
	rm -rf build install log

# Regenerate requirements.lock from a venv built from requirements.txt.
lock: build
	@.venv/bin/python scripts/write_lock.py > requirements.lock
