"""The report's launch-button switch (tools/launch_links.py): no repository address, no launch button; an address
from _config.yml or PMCALC_REPOSITORY_URL, the buttons on it; a malformed address refused."""

import importlib.util
from pathlib import Path
from types import SimpleNamespace

import pytest
from sphinx.errors import ConfigError

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("launch_links", ROOT / "tools" / "launch_links.py")
launch_links = importlib.util.module_from_spec(spec)
spec.loader.exec_module(launch_links)

BUTTONS = {"notebook_interface": "jupyterlab", "binderhub_url": "https://mybinder.org",
           "colab_url": "https://colab.research.google.com"}


def _config(url=""):
    return SimpleNamespace(html_theme_options={"repository_url": url, "launch_buttons": dict(BUTTONS)},
                           html_context={"default_mode": "light"})


def test_no_address_no_launch_buttons(monkeypatch):
    monkeypatch.delenv("PMCALC_REPOSITORY_URL", raising=False)
    config = _config("")
    launch_links.configure(None, config)
    assert config.html_theme_options["launch_buttons"] == {}
    assert "repository_url" not in config.html_theme_options
    assert config.html_context == {"default_mode": "light", "pmcalc_repository_url": ""}


def test_an_address_in_the_config_keeps_the_buttons(monkeypatch):
    monkeypatch.delenv("PMCALC_REPOSITORY_URL", raising=False)
    config = _config("https://gitlab.com/someone/report/")
    launch_links.configure(None, config)
    assert config.html_theme_options["launch_buttons"] == BUTTONS
    assert config.html_theme_options["repository_url"] == "https://gitlab.com/someone/report"


def test_the_build_option_takes_precedence(monkeypatch):
    monkeypatch.setenv("PMCALC_REPOSITORY_URL", "https://github.com/someone/report")
    config = _config("")
    launch_links.configure(None, config)
    assert config.html_theme_options["repository_url"] == "https://github.com/someone/report"
    assert config.html_theme_options["launch_buttons"] == BUTTONS


@pytest.mark.parametrize("bad", ["github.com/someone/report", "https://example.org/someone/report",
                                 "https://github.com/someone", "http://github.com/someone/report"])
def test_a_malformed_address_is_refused(monkeypatch, bad):
    monkeypatch.setenv("PMCALC_REPOSITORY_URL", bad)
    with pytest.raises(ConfigError, match="is not https://"):
        launch_links.configure(None, _config(""))


def test_the_config_names_no_repository_yet():
    import yaml

    config = yaml.safe_load((ROOT / "_config.yml").read_text(encoding="utf-8"))
    assert config["repository"]["url"] == ""
    assert "launch_links" in config["sphinx"]["config"]["extensions"]
