"""Execute notebooks in place so their stored outputs (which nbval compares) are fresh.

Usage: python tools/execute_notebooks.py chapters/*.ipynb

The stored notebooks keep their text outputs only: images (PNG, SVG, JPEG, glued figures) and the widgets' state
are dropped, with their output's text kept, because nbval does not compare them and the book regenerates every
figure when it executes the chapters, so the history does not grow by megabytes a refresh.
"""

import sys
from pathlib import Path

import nbformat
from nbclient import NotebookClient

IMAGES = ("image/png", "image/svg+xml", "image/jpeg", "application/pdf", "application/papermill.record/image/png",
          # a figure's data for the downloads (pmcalc.report.downloads): the book build writes it again
          "text/csv", "application/papermill.record/text/csv",
          "application/vnd.pmcalc.fonts+json", "application/papermill.record/application/vnd.pmcalc.fonts+json")


def strip_images(nb) -> int:
    """Drop the image data of every output (the text beside it stays); the number of images dropped."""
    dropped = 0
    for cell in nb.cells:
        for output in cell.get("outputs", []):
            data = output.get("data", {})
            for mime in IMAGES:
                if mime in data:
                    del data[mime]
                    dropped += 1
            if "metadata" in output:
                for mime in IMAGES:
                    output["metadata"].pop(mime, None)
    # the explorers' widget state: the book saves its own when it executes the chapters
    nb.metadata.pop("widgets", None)
    return dropped


def main(paths: list[str]) -> None:
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        NotebookClient(nb, timeout=600, kernel_name="python3",
                       resources={"metadata": {"path": str(Path(path).parent)}}).execute()
        dropped = strip_images(nb)
        nbformat.write(nb, path)
        print(f"executed {path} ({dropped} images left to the book build)")


if __name__ == "__main__":
    main(sys.argv[1:])
