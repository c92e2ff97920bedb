"""The one way the docs' tools fly a maneuver: `tss_inverse MANEUVER --report r.json -o out.csv
--quiet ARGS...` in a temporary directory, returning the exit code, the JSON report and, when
asked, the CSV read by the caller's reader. Standard library only."""
import json
import pathlib
import subprocess
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent


def command(build_dir="build/release"):
    """The command of a build directory (relative to the repository or absolute)."""
    return ROOT / build_dir / "apps/tss_inverse/tss_inverse"


def fly(maneuver=None, *args, exe=None, text=None, stem="maneuver", read_csv=None):
    """Flies the file `maneuver`, or the YAML `text` written as STEM.yaml; returns
    (exit code, report, rows) with rows = read_csv(path of the CSV), or None without a reader."""
    exe = exe or command()
    with tempfile.TemporaryDirectory() as d:
        if text is not None:
            maneuver = pathlib.Path(d) / f"{stem}.yaml"
            maneuver.write_text(text)
        done = subprocess.run([str(exe), str(maneuver), "--report", "r.json", "-o", "out.csv",
                               "--quiet", *args], cwd=d, capture_output=True, text=True)
        report = json.loads((pathlib.Path(d) / "r.json").read_text())
        rows = read_csv(pathlib.Path(d) / "out.csv") if read_csv else None
        return done.returncode, report, rows
