"""Show how the printed outputs of the chapters changed against a git revision (default HEAD).

Usage: python tools/diff_outputs.py [REV] — compares the text outputs (streams, text/plain,
text/markdown, text/latex) of every chapter notebook, which are what nbval guards; images are
left out. Use it to review `make outputs` before committing.
"""

import difflib
import json
import subprocess
import sys
from pathlib import Path

KEYS = ("text/plain", "text/markdown", "text/latex", "application/papermill.record/text/latex")


def texts(nb: dict) -> list[str]:
    out = []
    for cell in nb["cells"]:
        for o in cell.get("outputs", []):
            if o.get("output_type") == "stream":
                out += "".join(o["text"]).splitlines()
            for k in KEYS:
                if k in o.get("data", {}) and "widget" not in "".join(o["data"].get("text/plain", "")):
                    out += "".join(o["data"][k]).splitlines()
    return out


def main(rev: str = "HEAD") -> int:
    for path in sorted(Path("chapters").glob("*.ipynb")):
        try:
            old = json.loads(subprocess.run(["git", "show", f"{rev}:{path}"], capture_output=True, check=True,
                                            text=True).stdout)
        except subprocess.CalledProcessError:
            print(f"{path}: new")
            continue
        diff = list(difflib.unified_diff(texts(old), texts(json.loads(path.read_text())), str(path), str(path),
                                         lineterm="", n=0))
        print("\n".join(diff) if diff else f"{path}: printed outputs unchanged")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
