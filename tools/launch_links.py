"""Sphinx extension of the report: launch buttons (Binder, Colab) only where the repository is configured.

The buttons open a chapter from the book's public repository, so without a real repository address they lead a
reader to an error. The address is ``repository.url`` in ``_config.yml`` or, as a build option, the environment
variable ``PMCALC_REPOSITORY_URL`` (``PMCALC_REPOSITORY_URL=https://... make book``), which takes precedence.
Without either the book has no launch buttons and no link to any repository; with one, it must be the address of
a repository on a host the launch services read (``https://<github.com|gitlab.com|bitbucket.org>/<owner>/<name>``).
"""

from __future__ import annotations

import os
import re

from sphinx.errors import ConfigError

HOSTS = ("github.com", "gitlab.com", "bitbucket.org")
ADDRESS = re.compile(r"https://(?P<host>[^/]+)/(?P<owner>[\w.-]+)/(?P<name>[\w.-]+)/?")


def repository_url(config) -> str:
    """The configured repository address ("" if none), checked."""
    url = os.environ.get("PMCALC_REPOSITORY_URL", "").strip() or config.html_theme_options.get("repository_url", "")
    url = (url or "").strip()
    if not url:
        return ""
    m = ADDRESS.fullmatch(url)
    if not m or m["host"] not in HOSTS:
        raise ConfigError(f"repository address {url!r} is not https://<{'|'.join(HOSTS)}>/<owner>/<name>")
    return url.rstrip("/")


def configure(app, config):
    options = dict(config.html_theme_options)
    url = repository_url(config)
    if url:
        options["repository_url"] = url
    else:
        options.pop("repository_url", None)
        options["launch_buttons"] = {}  # nothing to launch from
    config.html_theme_options = options
    config.html_context = {**config.html_context, "pmcalc_repository_url": url}


def setup(app):
    # Before the theme reads its options (builder-inited), after _config.yml has become the Sphinx config.
    app.connect("config-inited", configure, priority=900)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
