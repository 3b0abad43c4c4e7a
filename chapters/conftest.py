"""nbval's settings for the chapters: a glued figure's image (myst-nb's record of it) is not compared, as nbval
compares no plain figure's PNG either. The stored chapters keep text outputs only (tools/execute_notebooks.py);
the printed summary beside each figure is what nbval holds to the code."""

import nbval.plugin

IMAGE_RECORDS = ("application/papermill.record/image/png",)


def pytest_collectstart(collector):
    if isinstance(collector, nbval.plugin.IPyNbFile):
        collector.skip_compare = tuple(collector.skip_compare) + IMAGE_RECORDS
