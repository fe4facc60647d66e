"""Rendering of results: figures (matplotlib), MeshCat scenes and HTML reports.

Nothing here computes an analysis of its own: every function takes results of the analysis
packages and draws them.

- :mod:`~manip.render.figures`: matplotlib figures and PNG bytes.
- :mod:`~manip.render.scene`: self-contained MeshCat scenes.
- :mod:`~manip.render.report`: the HTML workspace and singularity report.
"""
