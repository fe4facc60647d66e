"""Descriptions of arms before they are models: D-H tables, URDF writing and reading, the catalog.

- :mod:`~manip.description.dh`: D-H tables in Craig's modified and the standard convention.
- :mod:`~manip.description.urdf`: a D-H table as a URDF (yourdfpy objects, primitive
  geometry, inertias), and the checks of an untrusted URDF before any parser opens it.
- :mod:`~manip.description.catalog`: the built-in arms' tables.
"""
