site_name: forcebench
site_description: A benchmark harness for robot contact force-tracking controllers
docs_dir: docs
site_dir: build/site
use_directory_urls: false
strict: true
theme:
  name: mkdocs
  navigation_depth: 3
markdown_extensions:
  - toc:
      permalink: true
  - tables
  - fenced_code
  - admonition
nav:
  - Home: index.md
  - Getting started:
      - Install: getting-started/install.md
      - The main job: getting-started/main-job.md
      - Reading the results: getting-started/results.md
  - Tutorials:
      - Your own scenario: tutorials/scenario.md
      - Your own controller: tutorials/controller.md
      - A sweep, locally and on Slurm: tutorials/sweep.md
      - Gating a controller in CI: tutorials/ci.md
      - Tuning DAHI for your task: tutorials/tuning.md
  - Concepts:
      - The control loop: concepts/loop.md
      - Plants and workpieces: concepts/plants.md
      - Controllers and presets: concepts/controllers.md
      - Metrics and the stability verdict: concepts/metrics.md
      - Determinism: concepts/determinism.md
      - AHI's stability bound: concepts/sigma-stability.md
  - Reference:
      - Overview: reference/index.md
      - Command line: reference/cli.md
      - Scenario files: reference/scenario.md
      - Sweep files: reference/sweep.md
      - Tune files: reference/tune.md
      - Preset files: reference/preset.md
      - Claims files: reference/claims.md
      - Baseline files: reference/baseline.md
      - metrics.json: reference/metrics-json.md
      - timeseries.csv: reference/timeseries.md
      - Result folders: reference/results.md
      - Environment variables: reference/environment.md
      - Exit codes: reference/exit-codes.md
  - The paper, reproduced:
      - Overview: paper/index.md
      - Simulation on the slider: paper/simulation.md
      - Simulation on the arm: paper/arm.md
      - Experiment on the steel tape: paper/experiment.md
      - Beyond the paper: paper/studies.md
  - Performance: performance/index.md
  - Design:
      - Architecture: design/index.md
      - Extending forcebench: design/extending.md
      - Conventions: design/conventions.md
