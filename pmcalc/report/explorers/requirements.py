"""An ipywidgets explorer of the section 2 requirement, marked on the Figure 1 nomograph.

Bit diameter, rock (or a UCS value), rate of penetration, rotary speed and the
requirement factor in; depth of cut, torque and power out. The explorer can be
driven from Python (set a control's ``value``; ``result`` is recomputed), which
is how the tests check it.
"""

from __future__ import annotations

import ipywidgets as w

from ... import requirements as req
from ...core.data import requirements_design, rocks
from ...core.units import Q_
from ..figures import nomograph as nm
from .base import Explorer

CUSTOM = "custom"


class RequirementsExplorer(Explorer):
    """Widgets in, the nomograph answer out. ``draw=False`` skips the figure (fast tests)."""

    def __init__(self, draw: bool = True):
        design = requirements_design()
        self.inputs = nm.Inputs.from_data()
        self.rocks = rocks()
        example_rock = design["example_rock"].value
        style = {"description_width": "11em"}
        layout = w.Layout(width="30em")
        self.controls = {
            "bit_diameter": w.FloatSlider(
                value=design["example_bit_diameter"].value.to("in").m, min=2.0, max=17.5,
                step=0.125, description="bit diameter [in]", style=style, layout=layout),
            "rock": w.Dropdown(
                options=[(r.label, r.key) for r in self.rocks.values()] + [("custom UCS", CUSTOM)],
                value=example_rock, description="rock", style=style, layout=layout),
            "ucs": w.BoundedFloatText(
                value=self.rocks[example_rock].ucs.to("ksi").m, min=0.1, max=100.0, step=0.5,
                description="UCS [ksi]", disabled=True, style=style, layout=layout),
            "rate_of_penetration": w.FloatSlider(
                value=design["example_rate_of_penetration"].value.to("ft/hr").m, min=1.0,
                max=200.0, step=1.0, description="ROP [ft/hr]", style=style, layout=layout),
            "rotary_speed": w.FloatSlider(
                value=design["example_rotary_speed"].value.to("rpm").m, min=20.0, max=400.0,
                step=5.0, description="rotary speed [rpm]", style=style, layout=layout),
            "factor": w.FloatSlider(
                value=1.0, min=1.0, max=3.0, step=0.05, description="requirement factor k_r",
                style=style, layout=layout),
        }
        self._artists = []
        super().__init__(self.controls, draw)
        self.axes = self.fig.axes if draw else None
        if draw:
            self.keep_on_top(*(ax.get_legend() for ax in self.axes))
        self.observe(self._on_change)
        self.result: req.Requirement | None = None
        self.update()

    figsize = (11, 8.5)

    def make_figure(self, fig):
        nm.draw(self.inputs, fig=fig)

    def _on_change(self, change):
        if change["owner"] is self.controls["rock"]:
            key = change["new"]
            self.controls["ucs"].disabled = key != CUSTOM
            if key != CUSTOM:
                # Updating the UCS box fires update() through its own observer.
                self.controls["ucs"].value = self.rocks[key].ucs.to("ksi").m
                return
        self.update()

    def ucs(self):
        key = self.controls["rock"].value
        if key == CUSTOM:
            return Q_(self.controls["ucs"].value, "ksi")
        return self.rocks[key].ucs

    def update(self):
        """Recompute the requirement from the controls, refresh readout and figure."""
        c = self.controls
        self.result = req.requirement(
            Q_(c["bit_diameter"].value, "in"), self.ucs(),
            Q_(c["rate_of_penetration"].value, "ft/hr"), Q_(c["rotary_speed"].value, "rpm"),
            factor=c["factor"].value)
        r = self.result
        delta = r.depth_of_cut.to("in/rev").m
        limit = self.inputs.max_depth_of_cut.to("in/rev").m
        flag = f" (beyond the {limit:g} in/rev drag-bit limit)" if delta > limit else ""
        self.readout.value = (
            "<table style='margin-left:2em'>"
            f"<tr><td>d<sup>2</sup>&epsilon;/8</td><td>{r.rock_bit_parameter.to(nm.K_UNIT).m:,.0f}"
            " ft&middot;lbf per in/rev</td></tr>"
            f"<tr><td>depth of cut</td><td>{delta:.4f} in/rev{flag}</td></tr>"
            f"<tr><td>minimum torque</td><td>{r.torque.to('ft*lbf').m:,.1f} ft&middot;lbf</td></tr>"
            f"<tr><td>minimum power</td><td>{r.power.to('hp').m:,.2f} hp</td></tr></table>")
        if self._draw:
            # The nomograph stays; only the marks of the point move (drawn over it, see base).
            self.forget(*self._artists)
            self._artists = list(self.animate(*nm.mark(self.axes, r)))
            self.refresh()

    def summary(self) -> str:
        return nm.describe(self.result)
