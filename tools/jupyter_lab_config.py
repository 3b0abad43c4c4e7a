# JupyterLab as the report runs it (`make lab`, and the JupyterLab test): the chapters, the report's own
# kernel (.venv's python3), and nothing fetched from the internet at run time.
c = get_config()  # noqa: F821 (Jupyter's config loader defines it)
c.ServerApp.ip = "127.0.0.1"
c.ServerApp.root_dir = "chapters"
c.ServerApp.open_browser = False
c.LabApp.default_url = "/lab/tree/01_requirements.ipynb"
# No update checks, news feed or extension-manager lookups against PyPI.
c.LabApp.check_for_updates_class = "jupyterlab.NeverCheckForUpdate"
c.LabApp.news_url = None
c.LabApp.extension_manager = "readonly"
c.LabApp.collaborative = False
