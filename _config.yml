# Jupyter Book 1.x configuration of the Piston Motor Report.
title: The Piston Motor Report
author: The pmcalc team
copyright: "2026"
only_build_toc_files: true
exclude_patterns: [.venv, _build, _vendor, README.md, tests, benchmarks, data, pmcalc, tools, .ci,
                   "**/.ipynb_checkpoints", .pytest_cache, .hypothesis]

execute:
  # tools/execute_book.py (make book's first step) executes every notebook afresh, in parallel, into the cache
  # (_build/.jupyter_cache) this build reads: pmcalc changes, which the cache cannot see, are never served stale.
  execute_notebooks: cache
  timeout: 300
  allow_errors: false

bibtex_bibfiles:
  - references.bib

parse:
  myst_enable_extensions: [dollarmath, amsmath, colon_fence, deflist]

# Where the report is published, for the launch buttons (Binder, Colab), which read the chapters from it. The
# project has no public repository yet: url stays empty, and the book then shows no launch button and links no
# repository (tools/launch_links.py). Set the address here when there is one, or at build time:
# PMCALC_REPOSITORY_URL=https://<host>/<owner>/<name> make book.
repository:
  url: ""
  path_to_book: ""
  branch: main

html:
  favicon: _static/favicon.svg
  use_repository_button: false
  use_issues_button: false
  use_edit_page_button: false
  use_multitoc_numbering: true

# Launch buttons on each chapter: Binder builds requirements.txt and postBuild (installs pmcalc);
# Colab opens the notebook alone (its first cell must then `pip install` the repository).
launch_buttons:
  notebook_interface: jupyterlab
  binderhub_url: https://mybinder.org
  colab_url: https://colab.research.google.com
  thebe: false

sphinx:
  # Merge the theme options below into Jupyter Book's (launch buttons, repository) instead of replacing them.
  recursive_update: true
  # Launch buttons only with a configured repository address (repository.url or PMCALC_REPOSITORY_URL).
  local_extensions:
    launch_links: tools
  config:
    # Jupyter Book's default extensions without sphinx_thebe: the report launches no live kernels
    # in the page (thebe would load from unpkg.com), and sphinx-thebe 0.3.1 writes its inline
    # config script twice, a JavaScript error in every page ("THEBE_JS_URL already declared").
    extensions: [sphinx_togglebutton, sphinx_copybutton, myst_nb, jupyter_book, sphinx_comments,
                 sphinx_external_toc, sphinx.ext.intersphinx, sphinx_design, sphinx_book_theme,
                 sphinxcontrib.bibtex, launch_links]
    nb_execution_raise_on_error: true
    # Each figure's output also carries its data (text/csv) and font audit for tools/downloads.py
    # (pmcalc.report.downloads); the page renders neither, and myst-nb would warn of them as unknown types.
    suppress_warnings: [mystnb.unknown_mime_type]
    nb_output_stderr: warn
    nb_render_markdown_format: myst
    # Widgets cannot compute without a kernel; do not load their JavaScript from a CDN.
    nb_ipywidgets_js: {}
    # So the static page shows what an explorer offers without a kernel (its readout and a snapshot of
    # its figure, the text/html of its output) instead of an empty widget placeholder.
    nb_mime_priority_overrides:
      - [html, application/vnd.jupyter.widget-view+json, null]
      # a figure's data (pmcalc.report.downloads) goes to the downloads, not into the page
      - [html, text/csv, null]
      - [html, application/vnd.pmcalc.fonts+json, null]
    # MathJax 3 from the book's own files (tools/vendor_mathjax.py copies it to _vendor/,
    # html_extra_path puts it at the site root), not from a CDN. The path is relative to _static.
    mathjax_path: ../mathjax/tex-chtml.js
    html_extra_path: [_vendor]
    bibtex_reference_style: author_year
    bibtex_default_style: plain
    html_theme_options:
      navigation_with_keys: false
    # The theme's mode script needs a valid default ("" logs a console error on every page).
    html_context:
      default_mode: light
