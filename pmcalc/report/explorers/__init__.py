"""The report's ipywidgets explorers, on the shared :class:`.base.Explorer`."""
