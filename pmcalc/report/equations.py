"""Display the paper's equations in the report, from the sympy objects pmcalc computes with.

:func:`equation` is the tagged printed form (the object glued into the chapters' labelled
equations), :func:`derivation` its numbered derivation steps, :func:`check_printed` the line
stating that the derived form equals the paper's printed one.
"""

from __future__ import annotations

from IPython.display import Markdown, Math

from ..core.symbols import latex
from ..equations import get
from ..equations.printed import check


def equation(number: int) -> Math:
    """The printed form of equation ``number``, tagged with the paper's number."""
    return Math(get(number).latex(tag=True))


def derivation(number: int) -> Markdown:
    """The derivation steps of equation ``number``: a numbered list, each step's result as math."""
    rows = [f"{i}. {step.text}:\n\n   $$ {latex(step.expr)} $$\n"
            for i, step in enumerate(get(number).steps, start=1)]
    return Markdown(f"**Derivation of eq. ({number})** ({get(number).basis})\n\n" + "\n".join(rows))


def check_printed(number: int) -> str:
    """A line stating that the derived form minus the paper's printed form simplifies to 0
    (:func:`pmcalc.equations.printed.check`)."""
    c = check(number)
    return (f"eq. ({number}) {'equal' if c.equal else 'DIFFERENT'} to the paper's printed form: "
            f"derived - printed = {', '.join(str(r) for r in c.residues)}")


def glue_equation(number: int) -> None:
    """Glue the tagged printed form of equation ``number`` as ``eq-<number>`` for the book (no cell output).

    A chapter places it with a target and a ``glue:math`` directive, so that the prose can
    reference it: ``(eq-5)=`` then ```` ```{glue:math} eq-5 ``` ````, and ``{ref}`eq. (5) <eq-5>```.
    """
    from myst_nb import glue

    glue(f"eq-{number}", equation(number), display=False)


def steps(title: str, derivation) -> Markdown:
    """Derivation steps (:class:`pmcalc.equations.registry.Step`) as a numbered list, each result as math."""
    rows = [f"{i}. {step.text}:\n\n   $$ {latex(step.expr)} $$\n" for i, step in enumerate(derivation, start=1)]
    return Markdown(f"**{title}**\n\n" + "\n".join(rows))
