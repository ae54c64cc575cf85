"""``knotwork studio``: the notes' figures, live in a browser.

A local web page to drag control points, edit knots and watch every construction the
lecture notes draw, computed by knotwork: :func:`create_app` is the server (a FastAPI
app, the optional extra ``knotwork[studio]``), :func:`run` serves it on 127.0.0.1, and
``static/`` holds the page (plain HTML, JavaScript and SVG: no build step, no CDN);
:func:`widget` is the same editor in a Jupyter notebook (anywidget, ``knotwork[notebook]``).

The page computes nothing itself: it sends the curve it edits to the JSON API
(``/api/curve`` and friends, described by ``/openapi.json``) and draws what comes back.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .notebook import widget
    from .server import create_app, run

__all__ = ["create_app", "run", "widget"]


def __getattr__(name: str) -> Any:
    # Lazy: importing knotwork.studio (e.g. for its CLI parser) needs no FastAPI, and
    # no anywidget until a notebook widget is made.
    if name == "widget":
        from .notebook import widget

        return widget
    if name in __all__:
        from . import server

        return getattr(server, name)
    raise AttributeError(f"module 'knotwork.studio' has no attribute {name!r}")
