"""The plumbing every explorer shares: controls, a readout, a figure shown once displayed.

An explorer is driven from Python as from the page: set a control's ``value`` and
:meth:`Explorer.update` recomputes (the tests drive them that way). Building one
prints nothing; the figure goes into the Output widget only once the explorer is
displayed, and is re-rendered on each update after that.
"""

from __future__ import annotations

import ipywidgets as w
import matplotlib.pyplot as plt
from IPython.display import display

STYLE = {"description_width": "12em"}
LAYOUT = w.Layout(width="30em")


def slider(value, lo, hi, step, text, integer=False):
    """A labelled slider that updates when released (a recompute per release, not per pixel)."""
    cls = w.IntSlider if integer else w.FloatSlider
    return cls(value=value, min=lo, max=hi, step=step, description=text, style=STYLE, layout=LAYOUT,
               continuous_update=False)


class Explorer:
    """Base of the report's explorers: subclasses fill ``controls`` and implement ``update`` and ``summary``.

    ``draw=False`` skips the figure (fast tests, benchmarks of the computation alone).
    """

    figsize = (11, 6.5)

    def __init__(self, controls: dict, draw: bool = True):
        self.controls = controls
        self.readout = w.HTML()
        self.output = w.Output()
        self._draw = draw
        self._shown = False
        self.fig = None
        if draw:
            with plt.ioff():
                self.fig = self.make_figure()
        self.widget = w.VBox([w.HBox([w.VBox(list(controls.values())), self.readout]), self.output])

    def make_figure(self):
        """The explorer's figure (drawn once; ``update`` changes what it shows)."""
        return plt.figure(figsize=self.figsize)

    def observe(self, callback=None):
        """Call ``callback(change)`` (default: :meth:`update`) whenever a control changes."""
        for control in self.controls.values():
            control.observe(callback or (lambda change: self.update()), names="value")

    def update(self):
        raise NotImplementedError

    def summary(self) -> str:
        raise NotImplementedError

    def refresh(self):
        """Re-render the figure into the page if the explorer is shown."""
        if self._draw and self._shown:
            self._render()

    def _render(self):
        with self.output:
            self.output.clear_output(wait=True)
            display(self.fig)

    def _ipython_display_(self):
        self._shown = True
        if self._draw:
            self._render()
        display(self.widget)


def html_table(rows) -> str:
    """The readout: (label, value) rows as a small HTML table."""
    cells = "".join(f"<tr><td>{k}</td><td>{v}</td></tr>" for k, v in rows)
    return f"<table style='margin-left:2em'>{cells}</table>"


def html_error(text: str) -> str:
    """The readout when the controls give no solution: the model's message, in red."""
    return f"<p style='margin-left:2em;color:crimson'>{text}</p>"
