# sonine_gen: `make` regenerates generated/ from derivations/; see README.md.
SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed-stamp

.PHONY: all generated run test tex-deps check-generated bench accuracy maps convergence transport-orders limits tex resonance figures dsmc dsmc-relaxation reliability order-maps nongaussian nongaussian-transport dsmc-normal-solution dsmc-step-check dsmc-balance-check docs clean-venv

all: generated

$(STAMP): pyproject.toml
	python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[derive,test,plot,sweep,units,docs]"
	touch $(STAMP)

generated: $(STAMP)
	$(PY) -m sonine_gen.build

# Main job: regenerate, then print the default scene's table.
run: generated
	$(PY) -m sonine_gen eval

# Regenerated output must equal the committed one (only inside a git checkout).  Built with hash
# seed 1, while `make` writes with seed 0: one build shows both that the committed files are up to
# date and that the output does not depend on SymPy's set order.  Its record (the seed and the
# digests of the sources and outputs, written once the diff has passed) spares the suite's
# determinism test a second build of the same sources (tests/engine/test_codegen.py).
check-generated: $(STAMP)
	@rm -f $(VENV)/generated-check.json
	PYTHONHASHSEED=1 $(PY) -m sonine_gen.build --record $(VENV)/generated-check.json.tmp
	@if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then \
	  git diff --exit-code --stat -- generated && echo "generated/ is up to date"; \
	  untracked=$$(git ls-files --others --exclude-standard -- generated); \
	  if [ -n "$$untracked" ]; then echo "untracked generated files: $$untracked"; exit 1; fi; \
	  mv $(VENV)/generated-check.json.tmp $(VENV)/generated-check.json; \
	fi

# what the tests need beyond Python, from Debian's packages, installed once if missing: pdflatex
# (the formula-sheet test, the site's PDF) and npm (the documentation site fetches MathJax with it)
tex-deps:
	@pkgs=""; \
	command -v pdflatex >/dev/null || pkgs="$$pkgs texlive-latex-base texlive-latex-recommended texlive-fonts-recommended"; \
	command -v npm >/dev/null || pkgs="$$pkgs npm"; \
	if [ -n "$$pkgs" ]; then \
	  s=""; [ "$$(id -u)" = 0 ] || s="sudo"; \
	  $$s apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$s apt-get install -y -qq --no-install-recommends $$pkgs >/dev/null; \
	fi

test: check-generated tex-deps
	$(PY) -m pytest -q -n 2 --dist loadgroup --durations=20

bench: generated
	$(PY) -m benchmarks.bench_evaluate --csv docs/figures/speed_accuracy.csv
	OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 $(PY) -m benchmarks.bench_orders --csv docs/figures/orders_bench.csv
	OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 $(PY) -m benchmarks.bracket_sums --csv docs/figures/bracket_sums.csv

accuracy: generated
	$(PY) -m benchmarks.accuracy

# float64 stability maps against 50 digits (docs/figures/float64_map.*) and the root methods
# of theta and tau0 side by side (docs/accuracy.md), about 30 s
maps: generated
	$(PY) -m benchmarks.float64_maps
	$(PY) -m benchmarks.root_methods

# the paper's limiting closed forms, parsed from its LaTeX, against the model (exit 1 on FAIL)
limits: generated
	$(PY) -m reports.limits_table

# N-th Sonine convergence: D0* table and chart, the Figs. 13-17 marginal curves at order 4 and their
# shifts (docs/convergence.md, docs/figures/fig13-17_orders.csv), then transport-orders; about 15 minutes
convergence: generated order-maps
	$(PY) -m reports.convergence
	$(PY) -m reports.transport_orders

# D^T*, D*, Lambda at Sonine orders 1..8, tracer and host orders separately -> docs/transport_orders.md (~6 min)
transport-orders: generated
	$(PY) -m reports.transport_orders

# formula sheet: generated/formulas.tex (committed) -> generated/formulas.pdf (not committed)
tex: generated
	$(PY) -m reports.compile_sheet

# the documentation site into build/site (mkdocs.yml; warnings are errors; the tutorial is executed,
# MathJax comes from npm once, the formula sheet's PDF needs pdflatex: tex-deps)
docs: generated tex-deps
	NO_MKDOCS_2_WARNING=1 $(PY) -m mkdocs build --strict

# where the Delta_theta0 resonance lies in the (sigma0/sigma, m0/m) plane of Figs. 13-17
resonance: generated
	$(PY) -m reports.resonance_table

# DSMC validation campaign -> docs/dsmc/ (about 20 minutes on 2 cores; resumes if interrupted)
dsmc: generated
	$(PY) -m reports.dsmc_campaign

# DSMC relaxation rates A, C and relax_ratio at three points around the resonance (~15 min)
dsmc-relaxation: generated
	$(PY) -m reports.dsmc_relaxation

# the paper's Figs. 1-4, 9-12, 13-17 and the stability map -> docs/figures/, docs/stability.md
figures: generated
	$(PY) -m reports.paper_figures

# where the methods fail: first/second/N-th Sonine D0* against the converged series and DSMC,
# cost per point of each method -> docs/sonine_reliability.{md,csv} (about 2-3 minutes)
reliability: generated order-maps
	$(PY) -m reports.sonine_reliability

# every Sonine order of D0*, D^T*, D*, Lambda against order 8 at 10^5 box points (generated
# N-th order scenes) -> docs/order_maps.md, docs/figures/order_maps.{csv,png}; about 10 s
order-maps: generated
	$(PY) -m reports.order_maps

# the non-Gaussian steady state (issue 17, step 1) against the DSMC campaign: docs/nongaussian.md
nongaussian: $(STAMP)
	$(PY) -m reports.nongaussian

# D^T*[1], D*[1], Lambda on the Sonine state against the Gaussian one and the truncation: docs/nongaussian_transport.md (~40 s)
nongaussian-transport: $(STAMP)
	$(PY) -m reports.nongaussian_transport

# the normal solution's slope dT0/dT by DSMC against both states: docs/dsmc/normal_solution.{json,md} (~45 min;
# --point inelastic: alpha = alpha0 = 0.5, normal_solution_inelastic.{json,md}, ~55 min)
dsmc-normal-solution: $(STAMP)
	$(PY) -m reports.dsmc_normal_solution

# the grains-first collision step's O(dt) bias of T0 against the symmetric step: docs/dsmc/step_check.json (~8 min)
dsmc-step-check: $(STAMP)
	$(PY) -m reports.dsmc_step_check

# the energy-balance estimators' errors over 20 seeds and their time-step dependence: docs/dsmc/balance_check.md (~17 min)
dsmc-balance-check: $(STAMP)
	$(PY) -m reports.dsmc_balance_check

clean-venv:
	rm -rf $(VENV)
