# pre-commit hook offered by this repository: lint robot descriptions with `robokin check`.
# Use it from another repository's .pre-commit-config.yaml:
#   - repo: <this repository's URL>
#     rev: <tag>
#     hooks:
#       - id: robokin-check
#         args: [--strict]        # optional: warnings fail too
- id: robokin-check
  name: robokin check
  description: Check URDF, xacro files and DH tables (syntax, topology, limits, physics) with robokin.
  entry: robokin check --force-exclude
  language: python
  files: '(\.urdf|\.xacro|\.dh\.(ya?ml|toml|csv))$'
  types: [file]
  require_serial: false
