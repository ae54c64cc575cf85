"""``knotwork.studio.widget(curve)``: the studio's curve editor in a Jupyter notebook.

An `anywidget <https://anywidget.dev>`_ (the optional extra ``knotwork[notebook]``,
imported only when a widget is made). The notebook's front end (``static/widget.js``)
draws what the kernel computes and writes dragged control points back into the
widget's ``spec``; the kernel answers with a new ``view`` (the studio's
:func:`~knotwork.studio.api.curve_view`, every number knotwork's) and ``.curve`` is
the edited curve. A spec knotwork refuses leaves ``.curve`` as it was and says why
in ``.error``.

Examples
--------
>>> import knotwork as kw
>>> from knotwork.studio import widget
>>> w = widget(kw.BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 2))
>>> w.spec = {**w.spec, "control_points": [[0, 0], [1, 3], [3, 2], [4, 0]]}
>>> w.curve.control_points.tolist()[1], w.error
([1.0, 3.0], '')
>>> w.spec = {**w.spec, "degree": 9}
>>> w.curve.degree, w.error.startswith("DegreeError")
(2, True)
"""

from __future__ import annotations

from functools import cache
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from ..errors import CurveError
from . import api
from .models import CurveSpec

__all__ = ["widget"]

_STATIC = Path(__file__).resolve().parent / "static"
_CSS = """
.knotwork-widget { border: 1px solid #d0d5dd; border-radius: 6px; touch-action: none; }
.knotwork-widget-error { color: #b42318; font: 12.5px sans-serif; white-space: pre-wrap; }
"""


@cache
def _widget_class() -> type:
    """The widget class, made on first use (anywidget and traitlets are optional)."""
    try:
        import anywidget
        import traitlets
    except ImportError as exc:  # pragma: no cover - the extra is installed in CI
        raise ImportError(
            "knotwork.studio.widget needs anywidget: pip install 'knotwork[notebook]'"
        ) from exc

    class StudioWidget(anywidget.AnyWidget):
        """The curve editor: ``spec`` (edited by the front end), ``view`` (drawn by
        it), ``error`` (knotwork's message for a refused spec) and ``.curve``."""

        _esm = (_STATIC / "widget.js").read_text(encoding="utf-8")
        _css = _CSS
        spec = traitlets.Dict().tag(sync=True)
        view = traitlets.Dict().tag(sync=True)
        error = traitlets.Unicode("").tag(sync=True)

        def __init__(self, spec: CurveSpec) -> None:
            self._valid = spec
            super().__init__(spec=spec.model_dump(), view=api.curve_view(spec))

        @traitlets.observe("spec")
        def _edited(self, change: dict[str, Any]) -> None:
            try:
                spec = CurveSpec(**change["new"])
                view = api.curve_view(spec)
            except (CurveError, ValidationError, TypeError) as exc:
                self.error = f"{type(exc).__name__}: {exc}"
                return
            self._valid, self.view, self.error = spec, view, ""

        @property
        def curve(self) -> Any:
            """The curve as edited: a ``Bezier``, ``BSpline`` or ``NURBS``."""
            return api.curve_of(self._valid)

        @curve.setter
        def curve(self, value: Any) -> None:
            self.spec = api.spec_from_curve(value, keep=self._valid).model_dump()

    return StudioWidget


def widget(curve: Any = None) -> Any:
    """A notebook widget editing ``curve`` (default: the notes' cubic on 8 points).

    Parameters
    ----------
    curve : Bezier, BSpline or NURBS, optional
        A plane curve (``dim == 2``).

    Returns
    -------
    anywidget.AnyWidget
        Display it in a notebook cell; ``.curve`` follows the edits, and setting it
        shows another curve.
    """
    spec = api.DEFAULT_SPEC if curve is None else api.spec_from_curve(curve)
    return _widget_class()(spec)
