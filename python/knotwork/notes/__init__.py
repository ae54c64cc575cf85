"""The courseware: the lecture notes "Bezier vs B-Spline", made executable.

It depends on the library (only on its public names) and the library never on it.

- :mod:`knotwork.notes.symbolic`: exact piecewise polynomials (fractions), rendered as
  text, Markdown, LaTeX or HTML;
- :mod:`knotwork.notes.explain`: step-by-step derivations as the notes write them;
- :mod:`knotwork.notes.check`: the notes' properties measured on a curve
  (``knotwork.check`` is its :func:`~knotwork.notes.check.check`);
- :mod:`knotwork.notes.tour`: the notes in order as one HTML page (``knotwork tour``),
  styled by ``tour.css`` beside it.

The submodules are imported when asked for, so ``import knotwork`` stays light.
"""
