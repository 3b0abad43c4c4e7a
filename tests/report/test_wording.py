"""The report's prose states the motor, never the project's history: a reader has none of it. "The old model", "until
this version", "left for a later issue", "as the review estimated", "the laminar law this report used before" speak
of the project's past (its versions, its issues, its review) and mean nothing on the page. A simpler model may be set
beside the model, named for what it is ("a constant modulus, the simplest model"), not for when it existed.

Read: the markdown cells and the code cells' comments of every chapters/*.ipynb, intro.md and chapters/*.md. The
cells' printed output is not read: it is the model's, and nbval holds it to the code.

Decided, and held by the self-test below: "used to" is history only before a verb of the list and not after "is",
"are", "was", "be" (so "the value used to compute the torque" and "the law is used to set the stroke" pass);
"a review of the literature" passes (a review of a subject, not the project's review); "no longer" passes before a
physical state or motion ("the gland is no longer laminar at 200 C", "the screw locks and can no longer drive the
ring"); "until" passes before a physical event ("until the motor stalls"); "the previous section", "so far" and
"the first model" pass (the book's own order, which the reader has)."""

import io
import json
import re
import tokenize
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

_VERB = r"(?:be|set|give|take|run|say|put|have|make|compare|come|show|rely|treat|assume|leak)"
_ADJ = r"(?:earlier|former|previous|original|old|older)"
_THING = r"(?:model|version|law|implementation|formulation|code|release|draft|package)s?"
# The physical states "no longer" may precede: a state the motor leaves, not a feature the code dropped.
_STATE = (
    r"(?:laminar|turbulent|sealed|open|shut|closed|liquid|stiff|in contact|cavitat\w*|self-locking|holds?|"
    r"starts?|reach(?:es|ed)?|meets?|touch(?:es)?|carr(?:y|ies)|turns?|drives?|moves?|rotates?)"
)

# Each is matched case-insensitively on the text with its line breaks and runs of spaces made single spaces.
HISTORY = [
    r"\bthe review\b(?!\s+of\b)",  # the project's review; "the review of the literature" is a subject
    r"\breview(?:er)?s?'s?\s+(?:estimate|comment|finding|mend|note|point)s?\b",
    r"\bthe old\b",
    r"\bold model\b",
    rf"\b{_ADJ} (?:`[^`]+` )?{_THING}\b",  # a named implementation between: "the former `x` package"
    r"\b(?:the|this|our) report(?:'s)? (?:earlier|former|previous|old|first)\b",
    r"\b(?:the|this) report used\b",
    r"\bused (?:before|earlier|previously|formerly|until)\b",
    rf"(?<!\bis )(?<!\bare )(?<!\bwas )(?<!\bwere )(?<!\bbe )(?<!\bbeen )(?<!\bbeing )\bused to {_VERB}\b",
    r"\b(?:this|that|the (?:current|last|previous|next|new|old)|an? (?:new|old|earlier|later)) "
    r"(?:version|release|revision|commit)\b",
    r"\buntil (?:now|recently)\b",
    r"\buntil (?:this|that|the|a) (?:\w+ )?(?:version|release|revision|commit|issue)\b",
    r"\b(?:a|an|the|this|that|another) (?:later|earlier|previous|next|future|separate|open|new) "
    r"(?:issue|ticket|pull request|PR|commit)s?\b",
    r"\bissues?\s*#?\d+\b",
    r"\b(?:pull request|PR)\s*#?\d+\b",
    rf"\bno longer\b(?! {_STATE}\b)",
    r"\bnow (?:uses?|takes?|gives?|reads?|computes?|solves?|includes?|carries|checks?|models?|also|"
    r"comes?|follows?|keeps?|counts?)\b",
    r"\bpreviously\b",
    r"\bformerly\b",
    r"\b(?:was|were|has been|have been|is now|are now) (?:changed|replaced|removed|fixed|corrected|renamed|"
    r"rewritten|updated|dropped|added|switched|moved)\b",
    r"\bwe (?:fixed|changed|replaced|removed|corrected|updated|added|dropped|moved|switched|rewrote)\b",
    r"\b(?:before|after|since|until) the (?:fix|migration|rewrite|refactor(?:ing)?)\b",  # not "the change" of a stroke
    r"\bthe fix\b",
    r"\bthe migration\b",
    r"\bthe move (?:did|to `|from `)",  # the move to a package; not a ring's move to its dwell
    r"\bleft for (?:a |the )?(?:later|future|next)\b",
    r"\b(?:anymore|these days|nowadays)\b",  # not "any more modules"
]
PATTERNS = [re.compile(p, re.IGNORECASE) for p in HISTORY]

# The history the report once told, in its own words; every one must be caught.
HISTORY_SAMPLES = [
    "Until this version the same formulations came from another implementation",
    "Against it, the model's Murnaghan volume ratio and the old model's constant modulus",
    "The laminar annulus is what the old model used; hot water is thinner",
    "The old model, with a constant modulus, let the pressure go below zero absolute",
    "above the vapour pressure (the old model: -762 and -1518 psi)",
    "the old constant modulus's by 3 %",
    "CoolProp and the former `iapws` implementation agree",
    "the rotary chambers' volumes in place of the piston's; that comparison is left for a later issue.",
    "Chapter 10 (the conclusions) used to set the axial motor beside a pair of rotary modules",
    "times the ring's mass, as the review estimated; the thrust bearings take",
    "The review's estimates (91 ksi, 637-864 ksi) were for chapter 6's module",
    "what the laminar gap law (the report's earlier model) would have said",
    "the laminar law this report used before put the leakage at 42 %",
    "The control-volume model of chapter 4 now takes the chamber's stiffness at its own pressure",
    "each has a reason in `data/*.toml`, and now also a plausible range",
    "The model no longer uses the laminar law.",
    "Issue 17 added the ranges; see issue #12.",
    "The model previously took the modulus at the mean pressure.",
    "The modulus was changed to the chamber's own pressure.",
    "We fixed the energy balance; before the fix it closed to 1 %.",
    "The gap law used to be laminar.",
    "This version now uses CoolProp.",
    "the move did not move the numbers",
    "in an earlier issue",
    "its values came from the former `iapws` package",
]
# Engineering prose the patterns must let through.
LEGITIMATE_SAMPLES = [
    "the value used to compute the torque",
    "The isentropic modulus is used to set the chamber's stiffness.",
    "the law is used to take the entrance loss into account",
    "the orifice law used to model the ports",
    "a review of the literature on drilling motors",
    "at 200 C the gland is no longer laminar",
    "the differential pressure rises until the motor stalls",
    "until it has, `make lab` is the way to move the explorers",
    "The balances of the previous section are the test of such a point",
    "every result so far was for clean water",
    "Each stroke then does the work of the pressure on the swept volume",
    "The paper measures every new motor against conventional positive displacement motors.",
    "the laminar law, the simplest gap law, would put the leakage at 42 %",
    "a constant modulus without cavitation, the simplest model, would let the pressure go below zero",
    "the equation is solved by fixed-point iteration",
    "the valves switch at the dwells; the switch from supply to exhaust",
    "What the block diagram left out, and what the stroke keeps",
    "The recommended design takes, for each parameter, the highest overall efficiency",
    "the release's published check values guard the use of the formulations",
    "it locks, and can no longer drive the ring at all",
    "the initial value problem of the first model of chapter 3",
    "the iteration starts from the previous value of the pressure",
    "the flow holds until the change of stroke; after the change the chamber exhausts",
    "any more modules add length",
    "the ring's move to its dwell",
]


def _comments(source: str) -> list[str]:
    """The comments of a code cell: its tokenizer's, or, where a magic defeats the tokenizer, its lines opening
    with #."""
    try:
        return [t.string for t in tokenize.generate_tokens(io.StringIO(source).readline) if t.type == tokenize.COMMENT]
    except (tokenize.TokenError, IndentationError, SyntaxError):
        return [line.strip() for line in source.splitlines() if line.strip().startswith("#")]


def prose() -> list[tuple[str, str, str]]:
    """(file, where, text) for every piece of prose the reader sees: a notebook's cells by index (markdown, or a
    code cell's comments), a markdown file's lines by number."""
    found = []
    for path in sorted((ROOT / "chapters").glob("*.ipynb")):
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
        for i, cell in enumerate(cells):
            source = "".join(cell["source"])
            if cell["cell_type"] == "markdown":
                found.append((path.relative_to(ROOT).as_posix(), f"cell {i}", source))
            elif cell["cell_type"] == "code" and (comments := _comments(source)):
                found.append((path.relative_to(ROOT).as_posix(), f"cell {i} (comments)", "\n".join(comments)))
    for path in [ROOT / "intro.md", *sorted((ROOT / "chapters").glob("*.md"))]:
        # Whole file at once (a phrase may be broken across lines), reported by the line its match starts on.
        found.append((path.relative_to(ROOT).as_posix(), "file", path.read_text(encoding="utf-8")))
    return found


def history(text: str) -> list[tuple[int, str]]:
    """(offset in the text, phrase) of each history wording in the text."""
    flat = re.sub(r"\s", " ", text)  # one character for one: offsets stay those of the text
    flat = re.sub(r" (?= )", "\0", flat)  # runs of spaces as one (the rest marked, then dropped, below)
    index = [i for i, ch in enumerate(flat) if ch != "\0"]
    squeezed = flat.replace("\0", "")
    return [(index[m.start()], m.group(0)) for p in PATTERNS for m in p.finditer(squeezed)]


@pytest.mark.parametrize("sentence", HISTORY_SAMPLES)
def test_the_patterns_catch_history(sentence):
    assert history(sentence), sentence


@pytest.mark.parametrize("sentence", LEGITIMATE_SAMPLES)
def test_the_patterns_pass_engineering_prose(sentence):
    assert not history(sentence), history(sentence)


def test_a_phrase_broken_across_lines_is_caught():
    assert [p for _, p in history("that comparison is left\n   for a later\nissue.")] == [
        "a later issue",
        "left for a later",
    ]


def test_the_report_tells_no_history():
    pieces = prose()
    assert any(f.startswith("chapters/") and f.endswith(".ipynb") for f, _, _ in pieces)
    assert {"intro.md", "chapters/bibliography.md"} <= {f for f, _, _ in pieces}
    bad = []
    for name, where, text in pieces:
        for offset, phrase in history(text):
            at = f"line {text.count(chr(10), 0, offset) + 1}" if where == "file" else where
            bad.append(f"{name}, {at}: {phrase!r}")
    assert not bad, "development history in the report's prose:\n" + "\n".join(sorted(set(bad)))


# A chapter's opening paragraph of findings: the numbers a model computes are glued, never typed. Typed, it may name
# only the report's stated conditions (20 C, 300 C, 200 rpm), the book's chapters and the reference PDM's name.
FINDINGS = re.compile(r"^\*\*What this (?:chapter|appendix) finds\.\*\*(.*)$", re.M | re.S)
_MARKUP = re.compile(r"\{[\w:-]+\}`[^`]*`|`[^`]*`|\$[^$]*\$")
_STATED = re.compile(r"\b(?:20|300) C\b|\b200 rpm\b|\bchapters? \d+(?:,? (?:and|to) \d+)?\b|\b288-56-3\b")


def findings() -> list[tuple[str, str]]:
    """(chapter, paragraph) of each chapter's opening paragraph of findings, in its first markdown cell."""
    found = []
    for path in sorted((ROOT / "chapters").glob("*.ipynb")):
        cells = [c for c in json.loads(path.read_text(encoding="utf-8"))["cells"] if c["cell_type"] == "markdown"]
        for paragraph in "".join(cells[0]["source"]).split("\n\n") if cells else []:
            if FINDINGS.match(paragraph):
                found.append((path.name, paragraph))
    return found


def typed_numbers(paragraph: str) -> list[str]:
    """The numbers of a paragraph that are typed: outside its roles (glue, references), code and math."""
    words = _STATED.sub("", _MARKUP.sub("", " ".join(paragraph.split())))
    return re.findall(r"\d[\d.,/-]*", words)


def test_a_typed_number_is_caught_and_a_glued_one_passes():
    assert typed_numbers("**What this chapter finds.** It is rated 487.7 psi at 20 C.") == ["487.7"]
    assert not typed_numbers("**What this chapter finds.** It is rated {glue:text}`r` at 20 C ({ref}`eq. (2) <eq-2>`).")


def test_the_findings_glue_their_numbers_in_two_to_four_sentences():
    found = findings()
    assert len(found) >= 10, [name for name, _ in found]
    for name, paragraph in found:
        assert not typed_numbers(paragraph), (name, typed_numbers(paragraph))
        body = FINDINGS.match(paragraph).group(1)
        sentences = len(re.findall(r"[.;:]?[.](?=\s|$)", _MARKUP.sub("x", body)))
        assert 2 <= sentences <= 4, (name, sentences)


def test_every_term_linked_is_in_the_glossary():
    glossary = (ROOT / "chapters" / "glossary.md").read_text(encoding="utf-8")
    block = glossary.split("```{glossary}", 1)[1].split("\n```", 1)[0]
    terms = {line.strip().lower() for line in block.splitlines() if line.strip() and not line.startswith(" ")}
    linked = []
    for name, _, text in prose():
        for m in re.finditer(r"\{term\}`([^`]*)`", text):
            target = re.search(r"<([^>]+)>$", m.group(1))
            linked.append((name, (target.group(1) if target else m.group(1)).strip().lower()))
    assert linked
    missing = [(name, t) for name, t in linked if t not in terms]
    assert not missing, missing
