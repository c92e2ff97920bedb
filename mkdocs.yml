# The documentation site: `scripts/docs` builds it into build/site (the C++ API reference by
# Doxygen first, into docs/api/, which MkDocs copies). CI builds it with --strict: a warning
# (a broken link between pages, a page missing from nav) fails the build.
site_name: tss-inverse
site_description: Two-timescale inverse simulation of rotorcraft maneuvers
docs_dir: docs
site_dir: build/site
strict: true
theme: readthedocs
exclude_docs: |
  api/**/*.md
# The Python API page from the package's docstrings (read statically by griffe: no import).
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [python]
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
nav:
  - Home: index.md
  - User guide: guide.md
  - Maneuver format: maneuver-format.md
  - Models and validation: models.md
  - The method: method.md
  - Results: results.md
  - Handling-qualities studies (ADS-33 MTEs): mte.md
  - "Predicted handling qualities: bandwidth, phase delay, heave": hq.md
  - "The fleet's HQ report": hq-fleet/index.md
  - "The air: atmosphere, wind, ground effect": environment.md
  - "Models you bring: Python": python-models.md
  - Python API: python-api.md
  - "JSBSim's AH-1S (optional)": jsbsim.md
  - Benchmarks and timing: benchmarks.md
  - Tests: testing.md
  - Repository layout: layout.md
  - C++ API: api.md
