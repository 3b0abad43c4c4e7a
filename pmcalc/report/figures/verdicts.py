"""The report's answer at a glance: the verdict table of the paper's six claims and the headline figure, torque
against differential pressure for the PDM and both piston motors with the requirement and each motor's rating.

The numbers come from :mod:`pmcalc.verdicts` (the verdicts, the curves, the ratings); these functions only draw and
print them.
"""

from __future__ import annotations

import pandas as pd

from ...core.units import sigfig
from ..tables import markdown
from .common import figure, legend_beside, styled

#: The headline figure's line style per motor, so that each stays visible where curves run close.
STYLES = {"PDM 288-56-3": dict(color="0.45", lw=2.2, ls="-"), "paper's design": dict(color="C0", ls="-", marker="o"),
          "report's design": dict(color="C3", ls="-", marker="s"), "rotary motor": dict(color="C2", ls="--",
                                                                                          marker="^")}
LABELS = {"PDM 288-56-3": "PDM 288-56-3", "paper's design": "axial, paper's design (3 modules)",
          "report's design": "axial, report's design", "rotary motor": "rotary, 2 modules (control volume)"}


def verdict_table(rows: list[dict]):
    """The verdict table (``rows`` of :func:`pmcalc.verdicts.table`) as Markdown, a row per claim and design."""
    frame = pd.DataFrame(rows)
    frame["verdict"] = [f"**{v}**" for v in frame["verdict"]]
    return markdown(frame.rename(columns=str.capitalize), index=False)


def verdict_table_html(rows: list[dict]):
    """The verdict table as HTML (an ``IPython.display.HTML``), for pasting into another page: myst-nb pastes
    HTML and images across documents, not Markdown."""
    from IPython.display import HTML
    frame = pd.DataFrame(rows).rename(columns=str.capitalize)
    frame["Verdict"] = [f"<strong>{v}</strong>" for v in frame["Verdict"]]
    return HTML(frame.to_html(index=False, escape=False, classes=["table", "verdicts"], border=0))


@styled
def draw_headline(curves: dict, required, fig=None):
    """Mean torque against differential pressure at the design speed and 20 C (``curves`` of
    :func:`pmcalc.verdicts.headline_curves`), the requirement's torque (``required``: (without, with its margin),
    ft*lbf quantities) as a band, and each motor's rating at 20 C (filled marker on its curve) and 300 C (open)."""
    fig = fig or figure(5.0)
    ax = fig.subplots()
    lo, hi = (float(q.to("ft*lbf").m) for q in required)
    ax.axhspan(lo, hi, color="crimson", alpha=0.12, label=f"requirement: {lo:.0f}-{hi:.0f} ft·lbf")
    for name, c in curves.items():
        style = STYLES.get(name, {})
        ax.plot(c["dp"], c["torque"], markersize=3, label=LABELS.get(name, name), **style)
        for t, r in c["ratings"].items():
            if not r.rated:
                continue
            p = r.pressure.to("psi").m
            tq = r.torque.to("ft*lbf").m
            ax.plot([p], [tq], marker="D", markersize=8, color=style.get("color", "k"),
                    markerfacecolor=style.get("color", "k") if t == 20 else "white", ls="none")
    ax.plot([], [], marker="D", color="k", ls="none", label="rating at 20 C")
    ax.plot([], [], marker="D", color="k", markerfacecolor="white", ls="none", label="rating at 300 C")
    ax.set(xlabel="differential pressure [psi]", ylabel="mean torque [ft·lbf]", xlim=(0, None), ylim=(0, None),
           title="Torque against differential pressure, 200 rpm, water at 20 C")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    legend_beside(ax, side="below", ncol=2)
    return fig


def headline_summary(curves: dict, required) -> str:
    """The headline figure's key numbers: each motor's rating at 20 C and 300 C (pressure, binding check, torque)."""
    lines = [f"requirement: {sigfig(required[0].to('ft*lbf').m, 4)} ft·lbf "
             f"({sigfig(required[1].to('ft*lbf').m, 4)} with its margin)"]
    for name, c in curves.items():
        parts = []
        for t, r in c["ratings"].items():
            parts.append(f"{t} C: " + (f"{sigfig(r.pressure.to('psi').m, 4)} psi ({r.binding}), "
                                       f"{sigfig(r.torque.to('ft*lbf').m, 4)} ft·lbf" if r.rated else r.binding))
        lines.append(f"{LABELS.get(name, name)}: " + "; ".join(parts))
    return "\n".join(lines)


def designs_table(rows: list[dict], title: str = ""):
    """The paper's and the report's design side by side (``rows`` of :func:`pmcalc.verdicts.design_rows`), a column
    each."""
    frame = pd.DataFrame(rows).set_index("design").T
    frame.index.name = ""
    return markdown(frame, title)
