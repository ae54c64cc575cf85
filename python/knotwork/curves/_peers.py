"""The curve classes' doors to other libraries: thin calls into :mod:`knotwork.interop`.

:class:`PeerMixin` gives every curve its ``to_*`` methods, :class:`SplinePeerMixin` the
B-spline and NURBS classes their ``from_*`` class methods (each class makes its own
object of the parts in ``_from_parts``). Each method imports its interop module, and
that module its peer, only when called.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, TypeVar

if TYPE_CHECKING:
    from ..interop import SplineParts

__all__ = ["PeerMixin", "SplinePeerMixin"]

P = TypeVar("P", bound="SplinePeerMixin")


class PeerMixin:
    """``to_rhino``, ``to_occt``: the curve as another library's object."""

    __slots__ = ()

    def to_rhino(self, *, dimension: int | None = None) -> Any:
        """The curve as a ``rhino3dm`` curve (:func:`knotwork.interop.rhino.to_rhino`; a
        Bezier curve gives a ``BezierCurve``, the others a ``NurbsCurve``).

        Examples
        --------
        >>> from knotwork import BSpline
        >>> c = BSpline.closed([[0, 0], [1, 0], [1, 1], [0, 1]], 3)
        >>> r = c.to_rhino()
        >>> r.IsPeriodic, r.Dimension, len(r.Knots)
        (True, 2, 9)
        >>> BSpline.from_rhino(r) == c
        True
        """
        from ..interop import rhino

        return rhino.to_rhino(self, dimension=dimension)  # type: ignore[arg-type]

    def to_occt(self, *, dimension: int | None = None) -> Any:
        """The curve as an OCCT curve (:func:`knotwork.interop.occt.to_occt`): a
        ``Geom_BezierCurve`` or ``Geom_BSplineCurve``, ``Geom2d_`` in the plane.

        Examples
        --------
        >>> from knotwork import NURBS
        >>> g = NURBS.circle([0, 0, 0], 1).to_occt()
        >>> g.IsRational(), g.NbPoles(), g.Value(0.25).Y()
        (True, 9, 1.0)
        """
        from ..interop import occt

        return occt.to_occt(self, dimension=dimension)  # type: ignore[arg-type]


class SplinePeerMixin(PeerMixin):
    """``from_rhino``, ``from_occt``: another library's curve as this class's."""

    __slots__ = ()

    @classmethod
    def _from_parts(cls: type[P], parts: SplineParts, source: str) -> P:
        """The curve of ``parts`` (from ``source``, named in errors)."""
        raise NotImplementedError

    @classmethod
    def from_rhino(cls: type[P], curve: Any) -> P:
        """A ``rhino3dm.NurbsCurve`` or ``BezierCurve`` as a curve of this class
        (:func:`knotwork.interop.rhino.from_rhino`); a :class:`~knotwork.BSpline` refuses
        a rational one with :class:`~knotwork.WeightError`.

        Examples
        --------
        >>> import rhino3dm
        >>> from knotwork import NURBS
        >>> r = rhino3dm.NurbsCurve.CreateFromCircle(
        ...     rhino3dm.Circle(rhino3dm.Point3d(0, 0, 0), 2))
        >>> c = NURBS.from_rhino(r)
        >>> c.degree, c.n_control, c.domain == (r.Domain.T0, r.Domain.T1)
        (2, 9, True)
        """
        from ..interop import rhino

        return cls._from_parts(rhino.from_rhino(curve), "the rhino3dm curve")

    @classmethod
    def from_occt(cls: type[P], curve: Any) -> P:
        """An OCCT ``Geom_BSplineCurve`` or ``Geom_BezierCurve`` (or a ``Geom2d_`` one) as
        a curve of this class (:func:`knotwork.interop.occt.from_occt`).

        Examples
        --------
        >>> import numpy as np
        >>> from OCP.GC import GC_MakeArcOfCircle
        >>> from OCP.GeomConvert import GeomConvert
        >>> from OCP.gp import gp_Pnt
        >>> from knotwork import NURBS
        >>> arc = GC_MakeArcOfCircle(gp_Pnt(1, 0, 0), gp_Pnt(0, 1, 0), gp_Pnt(-1, 0, 0)).Value()
        >>> c = NURBS.from_occt(GeomConvert.CurveToBSplineCurve_s(arc))
        >>> c.is_rational, bool(abs(np.hypot(*c(c.domain[0] + 0.3)[:2]) - 1) < 1e-15)
        (True, True)
        """
        from ..interop import occt

        return cls._from_parts(occt.from_occt(curve), "the OCCT curve")
