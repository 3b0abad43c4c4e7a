"""A pytest plugin of nbval's settings for the chapters (``make unit`` loads it: ``-p tools.nbval_outputs``): a glued
figure's image (myst-nb's record of it) is not compared, as nbval compares no plain figure's PNG either, nor a
figure's data for the downloads (pmcalc.report.downloads). The stored chapters keep text outputs only
(tools/execute_notebooks.py); the printed summary beside each figure is what nbval holds to the code."""

import nbval.plugin

IMAGE_RECORDS = ("application/papermill.record/image/png",
                 # a figure's data (pmcalc.report.downloads), which the stored chapters do not keep
                 "text/csv", "application/papermill.record/text/csv",
                 "application/vnd.pmcalc.fonts+json", "application/papermill.record/application/vnd.pmcalc.fonts+json")


def pytest_collectstart(collector):
    if isinstance(collector, nbval.plugin.IPyNbFile):
        collector.skip_compare = tuple(collector.skip_compare) + IMAGE_RECORDS
