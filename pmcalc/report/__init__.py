"""What the chapters show: figures, tables and explorers, drawn from what the models computed.

- :mod:`.figures`: one module per topic; each ``draw_*`` takes model results (or model objects it
  only evaluates) and returns a matplotlib figure; each ``*_summary`` prints the key numbers.
- :mod:`.tables`: data with provenance, and result tables, as Markdown or text.
- :mod:`.equations`: the paper's equations and derivations as the book displays them.
- :mod:`.explorers`: ipywidgets explorers on one shared base.

This is the only layer that imports matplotlib, ipywidgets or IPython.
"""

from . import downloads

# In a chapter's kernel every figure shown carries its data as text/csv (the book's downloads); elsewhere a no-op.
downloads.register()
