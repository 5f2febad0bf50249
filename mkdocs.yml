site_name: sb3_gradfree
site_description: Gradient-free reinforcement learning as a Stable-Baselines3 plugin
docs_dir: docs
exclude_docs: |
  hooks/
site_dir: site
strict: true

theme:
  name: material
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight

nav:
  - Home: index.md
  - Getting started: getting-started.md
  - Algorithms:
      - Overview: algorithms/index.md
      # one page per algorithm of sb3_gradfree.algorithms.REGISTRY, added here by docs/hooks/algorithms.py
      - Base classes: algorithms/base_classes.md
  - Guides:
      - Architecture: architecture.md
      - Engine and backends: engine.md
      - Callbacks: callbacks.md
      - TensorBoard: tensorboard.md
      - Presets: presets.md
      - RL Zoo and tuning: zoo.md
      - Reproducibility: reproducibility.md
      - Troubleshooting: troubleshooting.md
  - Results:
      - Benchmarks: benchmarks.md
      - Speed: speed.md
      - The seminar report: seminar-report.md
  - Development: development.md
  - Changelog: changelog.md

validation:
  nav:
    omitted_files: warn
    not_found: warn
  links:
    not_found: warn
    anchors: warn
    absolute_links: warn
    unrecognized_links: warn

markdown_extensions:
  - admonition
  - attr_list
  - md_in_html
  - tables
  - toc:
      permalink: true
  - pymdownx.details
  - pymdownx.superfences
  - pymdownx.highlight
  - pymdownx.inlinehilite
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true

hooks:
  - docs/hooks/algorithms.py

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: sphinx
            docstring_section_style: table
            merge_init_into_class: true
            show_source: false
            show_root_heading: true
            show_root_full_path: false
            show_bases: true
            show_signature_annotations: false
            separate_signature: true
            members: false
            heading_level: 2
