"""Rewrite pmcalc/control_volume/kernels.py from the sympy equations (see pmcalc.control_volume.codegen)."""

from pathlib import Path

from pmcalc.control_volume.codegen import kernel_source

if __name__ == "__main__":
    path = Path(__file__).resolve().parents[1] / "pmcalc" / "control_volume" / "kernels.py"
    path.write_text(kernel_source())
    print(f"wrote {path}")
