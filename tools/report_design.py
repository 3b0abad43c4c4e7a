"""Record the report's design (the synthesis' choice, :func:`pmcalc.design.report_design`) into
data/report_design.json, so that the drilling dynamics build the motor from data, below the synthesis (a test
holds the file to what pmcalc.design chooses).

    .venv/bin/python tools/report_design.py
"""

from __future__ import annotations

import json
from pathlib import Path

from pmcalc import design

OUT = Path(__file__).resolve().parents[1] / "data" / "report_design.json"


def main():
    record = design.report_design_record()
    OUT.write_text(json.dumps({"script": "tools/report_design.py", "source": "data/synthesis.json",
                               "case": design.REPORT_CASE, "design": record}, indent=1) + "\n")
    print(f"wrote {OUT}: {record}")


if __name__ == "__main__":
    main()
