"""Where the installed package keeps the command and the shipped data."""

from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parent
# The command and the data as an installed C++ tree lays them out: bin/ and share/tss_inverse.
COMMAND = PACKAGE_DIR / "bin" / "tss_inverse"
DATA_DIR = PACKAGE_DIR / "share" / "tss_inverse"
