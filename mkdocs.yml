# The nutarm manual: `./dev docs` builds it into site/ with --strict; tests/test_docs.py
# builds it too and runs every example of its pages. No `nav`: every page under docs/ is
# listed, by folder (docs/hooks/nav.py orders them), so a new page needs no edit here.
site_name: nutarm
site_description: Kinematics, statics, dynamics, collision, nut tasks and motion for small serial arms
docs_dir: docs
site_dir: site
use_directory_urls: false
strict: true
exclude_docs: |
  hooks/
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
  not_found: warn

theme:
  name: material
  font: false          # no web fonts: the site reads offline
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy
  palette:
    primary: blue grey

hooks:
  - docs/hooks/figures.py
  - docs/hooks/formats.py
  - docs/hooks/nav.py

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [python]
          options:
            allow_inspection: false    # read the sources and _core.pyi, never import
            docstring_style: google
            show_source: false
            show_if_no_docstring: true
            show_root_heading: true
            members_order: source
            filters: ["!^_"]
            show_signature_annotations: true
            separate_signature: true

markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.superfences
  - pymdownx.highlight
