# basinviz — two commands: `make run` (set up + serve Game3D at http://127.0.0.1:8000)
# and `make test` (set up + run every test). Both are idempotent; a second call is quick.
SHELL := /bin/bash
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
PY_STAMP := $(VENV)/.installed-$(shell cksum pyproject.toml | cut -d' ' -f1)
NODE_STAMP := node_modules/.installed-$(shell cksum package.json | cut -d' ' -f1)
WEB_SRC := $(wildcard src/basinviz/web/src/*.js)
BUNDLE := src/basinviz/web/static/bundle.js
WORKER := src/basinviz/web/static/decode_worker.js
FIGURE := src/basinviz/web/static/figure_bundle.js
WIDGET := src/basinviz/web/static/widget_bundle.js
CHROMIUM ?= /usr/bin/chromium
PY_SRC := $(shell find src/basinviz -name '*.py')
WARM_STAMP := $(VENV)/.warm

.PHONY: setup run test test-py test-js bench bench-check chromium clean

$(PY_STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -e '.[test]'
	rm -f $(VENV)/.installed-* && touch $@

$(NODE_STAMP): package.json
	npm install --no-audit --no-fund --loglevel=error
	rm -f node_modules/.installed-* && touch $@

$(BUNDLE): $(NODE_STAMP) $(WEB_SRC)
	mkdir -p $(dir $(BUNDLE))
	npx esbuild src/basinviz/web/src/main.js --bundle --format=esm --minify --sourcemap --outfile=$(BUNDLE)

$(WORKER): $(NODE_STAMP) $(WEB_SRC)
	npx esbuild src/basinviz/web/src/decode_worker.js --bundle --format=esm --minify --sourcemap --outfile=$(WORKER)

# the one-file figure's client (basinviz/figure.py embeds it): one classic script, no worker file, no source map
$(FIGURE): $(NODE_STAMP) $(WEB_SRC)
	npx esbuild src/basinviz/web/src/figure_page.js --bundle --format=iife --minify --legal-comments=none --outfile=$(FIGURE)

# the notebook widget's client (basinviz/widget.py, anywidget ESM)
$(WIDGET): $(NODE_STAMP) $(WEB_SRC)
	npx esbuild src/basinviz/web/src/widget_page.js --bundle --format=esm --minify --legal-comments=none --outfile=$(WIDGET)

setup: $(PY_STAMP) $(BUNDLE) $(WORKER) $(FIGURE) $(WIDGET)

chromium:
	@test -x $(CHROMIUM) || (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null)

# numba compiles each kernel on first use and caches it in __pycache__: compile them all once here
# (progress shown), not while the first browser session waits; again after any Python change
$(WARM_STAMP): $(PY_STAMP) $(PY_SRC)
	$(VENV)/bin/basinviz warmup
	touch $@

run: setup $(WARM_STAMP)
	$(VENV)/bin/basinviz serve --host 127.0.0.1 --port 8000

test: setup chromium
	$(PY) -m pytest -q
	node --test tests/js/

bench: setup
	$(PY) -m pip install -q -e '.[test,bench]'
	for b in benchmarks/bench_*.py; do [ $$b = benchmarks/bench_check.py ] || $(PY) $$b || exit 1; done

# every figure of docs/PERFORMANCE.md with the committed command that reproduces it (RUN=1: run them)
bench-check: setup
	$(PY) benchmarks/bench_check.py $(if $(RUN),--run)

clean:
	rm -rf $(VENV) node_modules $(BUNDLE) $(WORKER) $(FIGURE) $(WIDGET) .basinviz-cache
