# The report's entry points: `make book`, `make pdf` and `make test` (each sets up .venv first).
PYTHON ?= python3.11
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
export PYDEVD_DISABLE_FILE_VALIDATION := 1

.PHONY: book pdf test lint unit fuzz lab outputs notice clean

$(STAMP): requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip==26.3
	$(PY) -m pip install --quiet -r requirements.txt
	$(PY) -m pip install --quiet --no-deps --no-build-isolation -e .
	touch $@

# JupyterLab's settings for the report: no news or update checks (nothing fetched from the internet).
LAB_SETTINGS := $(VENV)/share/jupyter/lab/settings/overrides.json
$(LAB_SETTINGS): tools/jupyterlab_overrides.json $(STAMP)
	mkdir -p $(dir $@)
	cp $< $@

_vendor/mathjax/tex-chtml.js: $(STAMP)
	$(PY) tools/vendor_mathjax.py _vendor/mathjax

## book: build the HTML report in _build/html (warnings and cell errors are fatal)
book: $(STAMP) _vendor/mathjax/tex-chtml.js
	$(PY) tools/execute_book.py
	$(VENV)/bin/jupyter-book build . -W -n --keep-going
	$(PY) tools/downloads.py _build/html

## pdf: build the book, then print it with headless Chromium to _build/pdf/piston-motor-report.pdf
## (page screenshots by pdftoppm in _build/pdf/pages/). Needs Debian's chromium and poppler-utils:
## apt-get install chromium poppler-utils (without Chromium it stops and says so)
pdf: book
	$(PY) tools/print_pdf.py _build/html _build/pdf/piston-motor-report.pdf
	$(PY) tools/downloads.py _build/html --pdf _build/pdf/piston-motor-report.pdf

lint: $(STAMP)
	$(VENV)/bin/ruff check .

## lab: set up .venv, then open the chapters in JupyterLab (the report's kernel) to move the explorers
lab: $(STAMP) $(LAB_SETTINGS)
	$(VENV)/bin/jupyter lab --config=tools/jupyter_lab_config.py $(if $(filter 0,$(shell id -u)),--allow-root)

## unit: pytest on pmcalc (unit, property, doctests) and nbval on the chapters
unit: $(STAMP) $(LAB_SETTINGS)
	$(PY) -m pytest -p tools.nbval_outputs tests pmcalc chapters --doctest-modules --nbval --nbval-current-env \
		--nbval-sanitize-with tests/nbval_sanitize.cfg --book-html _build/html \
		--book-pdf _build/pdf/piston-motor-report.pdf

## fuzz: the public API fuzzed at length (hypothesis's "long" profile: many examples, no deadline; CI runs "ci")
fuzz: $(STAMP)
	HYPOTHESIS_PROFILE=long $(PY) -m pytest tests/test_fuzz.py --hypothesis-show-statistics

## test: everything CI runs: lint, the book build and its PDF, then all tests (the PDF's and the wheel's too)
test: lint book pdf unit

## outputs: re-execute the chapters in place to refresh their stored outputs for nbval
outputs: $(STAMP)
	$(PY) tools/execute_notebooks.py chapters/*.ipynb

## notice: regenerate THIRD_PARTY_LICENSES.md from the installed packages' metadata (a test checks it)
notice: $(STAMP)
	$(PY) tools/third_party_notice.py

clean:
	rm -rf _build _vendor
