"""What the assumptions decide, and a motor to order (beyond the paper): the figures of chapter 8.

- :func:`shown_parameters`: the parameters whose total Sobol' index passes a threshold in any output of the studies;
- :func:`draw_indices`: the total and first-order Sobol' indices with their confidence intervals, one small panel
  per output and study (parameters on the vertical axis);
- :func:`draw_fronts`: the Pareto fronts of the motor to order, length against overall efficiency, with the data's
  own design placed on them.

The numbers come from the precomputed studies (``data/sensitivity.json``, ``data/synthesis.json``, computed by
:mod:`pmcalc.sensitivity` and :mod:`pmcalc.design`); these functions only draw them.
"""

from __future__ import annotations

import math

import numpy as np

from .common import SMALL, figure, legend_below, legend_beside, legend_in, quiet_ylabel, styled

TEMPERATURE_COLOURS = {"20 C": "#1f77b4", "300 C": "#d62728"}
SHORT = {"flow ratio": "flow ratio\n(volumetric eff.)", "torque ratio": "torque ratio\n(mechanical eff.)",
         "power ratio": "power ratio\n(overall eff.)", "volumetric efficiency": "volumetric eff.",
         "mechanical efficiency": "mechanical eff.", "efficiency": "overall eff."}


def shown_parameters(records, threshold: float = 0.02) -> list[str]:
    """The parameters (in the studies' order) whose total index exceeds ``threshold`` in any output of any of
    ``records`` (the studies' dicts of ``data/sensitivity.json``, over the same names)."""
    names = records[0]["names"]
    keep = np.zeros(len(names), bool)
    for r in records:
        for values in r["total"].values():
            keep |= np.asarray(values) > threshold
    return [n for n, k in zip(names, keep, strict=True) if k]


@styled
def draw_indices(records: dict, outputs, threshold: float = 0.02, fig=None):
    """The total (light bars) and first-order (dark, narrower) Sobol' indices of each output for each study of
    ``records`` (label -> record), with their confidence half-widths as error bars: a panel per output and study,
    at most four across the column, each study's outputs running on over as many rows as they need (its label on
    the rows' first panels), the legend in the last empty cell. Only the parameters of :func:`shown_parameters` are
    drawn."""
    labels = list(records)
    shown = shown_parameters(list(records.values()), threshold)
    # at most four panels across the column: each study's outputs run on over as many rows as that needs
    cols = min(4, len(outputs))
    per = math.ceil(len(outputs) / cols)
    rows = per * len(labels)
    fig = fig or figure(0.9 + rows * (0.35 + 0.145 * len(shown)))
    axes = fig.subplots(rows, cols, sharey=True, sharex=True, squeeze=False)
    used = np.zeros(axes.shape, bool)
    y = np.arange(len(shown))
    for study, label in enumerate(labels):
        r = records[label]
        index = [r["names"].index(n) for n in shown]
        colour = next((c for t, c in TEMPERATURE_COLOURS.items() if t in label), "0.3")
        for k, out in enumerate(outputs):
            row, col = study * per + k // cols, k % cols
            used[row, col] = True
            ax = axes[row, col]
            total = np.asarray(r["total"][out])[index]
            first = np.asarray(r["first"][out])[index]
            ax.barh(y, total, height=0.75, color=colour, alpha=0.3, label="total",
                    xerr=np.asarray(r["total_conf"][out])[index], error_kw={"lw": 0.7, "ecolor": "0.4"})
            ax.barh(y, first, height=0.35, color=colour, label="first order",
                    xerr=np.asarray(r["first_conf"][out])[index], error_kw={"lw": 0.7, "ecolor": "k"})
            ax.axvline(0, color="0.3", lw=0.6)
            ax.grid(True, axis="x", alpha=0.3)
            ax.set_title(SHORT.get(out, out), fontsize=SMALL)
            # the study names the row's first panel; every panel's y label names it in the figure's data
            if col == 0:
                ax.set_ylabel(label)
            else:
                quiet_ylabel(ax, label)
    for row, col in zip(*np.nonzero(~used), strict=True):
        axes[row, col].set_visible(False)
    for row, col in zip(*np.nonzero(used), strict=True):
        if row == rows - 1 or not used[row + 1, col]:  # the lowest panel of its column: the index's scale
            axes[row, col].set_xlabel("Sobol' index")
            axes[row, col].xaxis.set_tick_params(labelbottom=True)
    axes[0, 0].set_yticks(y, [n.replace("_", " ") for n in shown])
    axes[0, 0].invert_yaxis()
    axes[0, 0].set_xlim(-0.05, 1.05)
    handles = axes[0, 0].get_legend_handles_labels()
    if used.all():
        legend_below(fig, *handles, ncol=2)
    else:  # in the last empty cell
        legend_in(fig, axes[rows - 1, cols - 1].get_subplotspec(), *handles)
    return fig


@styled
def draw_fronts(cases: dict, fig=None):
    """For each requirement of ``cases`` (the ``cases`` of ``data/synthesis.json``, labelled "<requirement>, <T>"),
    one panel: the Pareto front of length against overall efficiency at each temperature, and the data's own design
    evaluated against the same requirement (a star: filled if feasible, open if not, labelled with its binding
    check). The panels one above the other, each the column's width, its legend beside it (the labels wrapped to
    the legend's width; the lines keep their own, which the figure's data carry)."""
    import textwrap

    groups: dict[str, list[str]] = {}
    for label in cases:
        requirement, _, temperature = label.rpartition(", ")
        groups.setdefault(requirement, []).append(temperature)
    fig = fig or figure(0.3 + 2.45 * len(groups))
    axes = np.atleast_1d(fig.subplots(len(groups), 1, sharey=True))
    for ax, (requirement, temperatures) in zip(axes, groups.items(), strict=True):
        for t in temperatures:
            case = cases[f"{requirement}, {t}"]
            c = TEMPERATURE_COLOURS.get(t, "k")
            front = sorted(case["front"], key=lambda d: d["length_ft"])
            if front:
                ax.plot([d["length_ft"] for d in front], [d["efficiency"] for d in front], "o-", color=c, ms=6,
                        label=f"{t}: synthesised front ({len(front)})")
                for d in front:
                    ax.annotate(f"{d['modules']}x{d['harmonics']}", (d["length_ft"], d["efficiency"]),
                                textcoords="offset points", xytext=(4, -10), fontsize=SMALL, color=c)
            dd = case["data_design"]
            ax.plot([dd["length_ft"]], [dd["efficiency"]], "*", ms=14, color=c,
                    mfc=c if dd["feasible"] else "white",
                    label=f"{t}: the data's design ({dd['modules']} modules), "
                          f"{'feasible' if dd['feasible'] else 'infeasible'} ({dd['binding']} "
                          f"{dd['checks'][dd['binding']]:.2f})")
        ax.set(title=requirement, xlabel="motor length [ft]", ylabel="overall efficiency")
        ax.grid(True, alpha=0.3)
        ax.margins(x=0.08, y=0.12)
    fig.tight_layout()
    # beside each panel, so that no point or star is hidden behind it
    for ax in axes:
        handles, labels = ax.get_legend_handles_labels()
        legend_beside(ax, handles=handles, labels=["\n".join(textwrap.wrap(t, 30)) for t in labels])
    return fig
