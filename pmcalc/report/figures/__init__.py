"""The report's figures, one module per topic (matplotlib only here)."""
