# `make docs`: the documentation site (issue 18, item 6), built with warnings as errors
# (mkdocs build --strict) into build/site.  The API reference comes from the docstrings
# (mkdocstrings), the tutorial notebook (docs/tutorial.py, jupytext percent format) is executed
# during the build, the formula sheet is written from generated/*.tex (reports/docs_site.py).
site_name: sonine_gen
site_description: Sonine-approximation tracer diffusion coefficients of a granular suspension
docs_dir: docs
site_dir: build/site
repo_name: sonine_gen
theme:
  name: material
  features: [navigation.sections, content.code.copy]
hooks:
  - reports/docs_site.py
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.superfences
plugins:
  - search
  - mkdocs-jupyter:
      execute: true
      cache: false  # executed at every build, never replayed
      allow_errors: false
      include: ["tutorial.py"]
      include_source: true
  - mkdocstrings:
      handlers:
        python:
          paths: [src, .]
          options:
            docstring_style: null
            show_source: false
            show_root_heading: true
            heading_level: 2
            members_order: source
nav:
  - Home: index.md
  - Tutorial: tutorial.py
  - API reference: api.md
  - Formula sheet: formula_sheet.md
  - Physics and numerics:
      - Errata of the paper: errata.md
      - Steady state: steady_state.md
      - Non-Gaussian reference state: non_gaussian_state.md
      - Resonance: resonance.md
      - Stability: stability.md
      - Dry reference: dry_reference.md
      - Figures of the paper: figures.md
  - Accuracy and speed:
      - Accuracy: accuracy.md
      - Performance: performance.md
      - N-th Sonine scenes: nth_order_scenes.md
      - Convergence: convergence.md
      - Transport orders: transport_orders.md
      - Order maps: order_maps.md
      - Sonine reliability: sonine_reliability.md
  - Simulation:
      - DSMC: dsmc.md
      - DSMC campaign: dsmc/campaign.md
      - DSMC relaxation: dsmc/relaxation.md
      - DSMC of the normal solution: dsmc/normal_solution.md
      - Non-Gaussian DSMC table: nongaussian.md
      - Third cumulants against the DSMC: nongaussian_a3.md
      - D^T*, D*, Λ on the non-Gaussian state: nongaussian_transport.md
      - The grains' Sonine series to order K: host_cumulants.md
  - Using it:
      - Physical units: physical_units.md
      - Architecture: architecture.md
