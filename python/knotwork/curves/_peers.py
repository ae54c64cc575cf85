"""The curve classes' doors to other libraries: thin calls into :mod:`knotwork.interop`.

:class:`PeerMixin` gives every curve its ``to_*`` methods, :class:`SplinePeerMixin` the
B-spline and NURBS classes their ``from_*`` class methods (each class makes its own
object of the parts in ``_from_parts``). Each method imports its interop module, and
that module its peer, only when called.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, Literal, TypeVar

from .._arrays import Floats

if TYPE_CHECKING:
    from ..interop import SplineParts

__all__ = ["PeerMixin", "SplinePeerMixin"]

P = TypeVar("P", bound="SplinePeerMixin")


class PeerMixin:
    """``to_rhino``, ``to_occt``: the curve as another library's object."""

    __slots__ = ()

    def to_scipy(self, *, extrapolate: bool | Literal["periodic"] | None = None) -> Any:
        """The curve as a ``scipy.interpolate.BSpline``
        (:func:`knotwork.interop.scipy.to_scipy`): ``extrapolate='periodic'`` for a closed
        curve, True otherwise, unless given; a rational curve is refused
        (:class:`~knotwork.WeightError`).

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import BSpline
        >>> c = BSpline.closed([[0, 0], [1, 0], [1, 1], [0, 1]], 3)
        >>> spl = c.to_scipy()
        >>> spl.extrapolate, bool(np.allclose(spl(0.5 + 4), c(0.5), rtol=0, atol=1e-15))
        ('periodic', True)
        """
        from ..interop import scipy

        return scipy.to_scipy(self, extrapolate=extrapolate)  # type: ignore[arg-type]

    def to_tck(self) -> tuple[Floats, Any, int]:
        """The curve as a tck tuple, ``splrep``'s layout for a scalar curve and
        ``splprep``'s for the others (:func:`knotwork.interop.scipy.to_tck`).

        Examples
        --------
        >>> from scipy.interpolate import splev
        >>> from knotwork import BSpline
        >>> c = BSpline.clamped([0.0, 2.0, -1.0, 3.0], 2)
        >>> tck = c.to_tck()
        >>> len(tck[1]) == len(tck[0]), float(splev(0.75, tck)) == float(c(0.75))
        (True, True)
        """
        from ..interop import scipy

        return scipy.to_tck(self)  # type: ignore[arg-type]

    def to_bpoly(self) -> Any:
        """The curve as a ``scipy.interpolate.BPoly``: each piece's Bezier control points
        on its knot span (:func:`knotwork.interop.scipy.to_bpoly`).

        Examples
        --------
        >>> from knotwork import BSpline
        >>> bp = BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 2).to_bpoly()
        >>> bp.x.tolist(), bp.c.shape
        ([0.0, 1.0, 2.0], (3, 2, 2))
        """
        from ..interop import scipy

        return scipy.to_bpoly(self)  # type: ignore[arg-type]

    def to_ppoly(self) -> Any:
        """The curve as a ``scipy.interpolate.PPoly`` in the local power basis
        (:func:`knotwork.interop.scipy.to_ppoly`).

        Examples
        --------
        >>> from knotwork import Bezier
        >>> pp = Bezier([0.0, 1.0, 0.0]).to_ppoly()
        >>> pp.c[:, 0].tolist()
        [-2.0, 2.0, 0.0]
        """
        from ..interop import scipy

        return scipy.to_ppoly(self)  # type: ignore[arg-type]

    def to_geomdl(self) -> Any:
        """The curve as a geomdl ``BSpline.Curve`` or, for a NURBS curve, ``NURBS.Curve``
        (:func:`knotwork.interop.geomdl.to_geomdl`; knots kept, not normalised).

        Examples
        --------
        >>> from knotwork import BSpline
        >>> g = BSpline.clamped([[0, 0], [1, 2], [3, 2], [4, 0]], 3, domain=(0, 2)).to_geomdl()
        >>> g.knotvector, g.evaluate_single(1.0)
        ([0.0, 0.0, 0.0, 0.0, 2.0, 2.0, 2.0, 2.0], [2.0, 1.5])
        """
        from ..interop import geomdl

        return geomdl.to_geomdl(self)  # type: ignore[arg-type]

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
    def from_scipy(cls: type[P], spl: Any) -> P:
        """A ``scipy.interpolate.BSpline`` as a curve of this class
        (:func:`knotwork.interop.scipy.from_scipy`): vector-valued coefficients make a
        curve of that dimension, ``extrapolate='periodic'`` a closed curve.

        Examples
        --------
        >>> from knotwork import BSpline
        >>> import numpy as np
        >>> from scipy.interpolate import make_interp_spline
        >>> x = np.linspace(0, 2, 9)
        >>> spl = make_interp_spline(x, np.c_[x, x**3])
        >>> c = BSpline.from_scipy(spl)
        >>> c.dim, bool(np.abs(c(x) - spl(x)).max() < 1e-14)
        (2, True)
        """
        from ..interop import scipy

        return cls._from_parts(scipy.from_scipy(spl), "the scipy BSpline")

    @classmethod
    def from_tck(cls: type[P], tck: Any, *, periodic: bool = False) -> P:
        """A tck tuple of ``splrep`` or ``splprep`` as a curve of this class
        (:func:`knotwork.interop.scipy.from_tck`); ``periodic=True`` for
        ``splrep(..., per=True)``'s.

        Examples
        --------
        >>> import numpy as np
        >>> from scipy.interpolate import splev, splprep
        >>> from knotwork import BSpline
        >>> s = np.linspace(0, 1, 8)
        >>> tck, u = splprep([np.cos(s), np.sin(s)], s=0)
        >>> c = BSpline.from_tck(tck)
        >>> bool(np.abs(c(u) - np.array(splev(u, tck)).T).max() < 1e-15)
        True
        """
        from ..interop import scipy

        return cls._from_parts(scipy.from_tck(tck, periodic=periodic), "the tck")

    @classmethod
    def from_bpoly(cls: type[P], bp: Any) -> P:
        """A ``scipy.interpolate.BPoly`` as the B-spline on its breakpoints, each
        ``degree + 1`` times (:func:`knotwork.interop.scipy.from_bpoly`; exact).

        Examples
        --------
        >>> from scipy.interpolate import BPoly
        >>> from knotwork import BSpline
        >>> c = BSpline.from_bpoly(BPoly([[0.0, 1.0], [2.0, 1.0], [1.0, 0.0]], [0, 1, 3]))
        >>> c.knots.tolist(), c.control_points.tolist()
        ([0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 3.0, 3.0, 3.0], [0.0, 2.0, 1.0, 1.0, 1.0, 0.0])
        """
        from ..interop import scipy

        return cls._from_parts(scipy.from_bpoly(bp), "the BPoly")

    @classmethod
    def from_ppoly(cls: type[P], pp: Any) -> P:
        """A ``scipy.interpolate.PPoly`` as the B-spline on its breakpoints
        (:func:`knotwork.interop.scipy.from_ppoly`, scipy's change of basis).

        Examples
        --------
        >>> from scipy.interpolate import PPoly
        >>> from knotwork import BSpline
        >>> c = BSpline.from_ppoly(PPoly([[1.0, -1.0], [0.0, 1.0], [0.0, 1.0]], [0, 1, 2]))
        >>> c(0.5).item(), c(1.5).item()
        (0.25, 1.25)
        """
        from ..interop import scipy

        return cls._from_parts(scipy.from_ppoly(pp), "the PPoly")

    @classmethod
    def from_geomdl(cls: type[P], curve: Any, *, periodic: bool = False) -> P:
        """A geomdl ``BSpline.Curve`` or ``NURBS.Curve`` as a curve of this class
        (:func:`knotwork.interop.geomdl.from_geomdl`); geomdl has no closed curves:
        ``periodic=True`` marks one.

        Examples
        --------
        >>> from geomdl import NURBS as GNURBS
        >>> from knotwork import NURBS
        >>> g = GNURBS.Curve()
        >>> g.degree = 2
        >>> g.ctrlptsw = [[1, 0, 1], [0.5, 0.5, 0.5], [0, 1, 1]]
        >>> g.knotvector = [0, 0, 0, 1, 1, 1]
        >>> c = NURBS.from_geomdl(g)
        >>> c.weights.tolist(), c.control_points.tolist()
        ([1.0, 0.5, 1.0], [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
        """
        from ..interop import geomdl

        return cls._from_parts(geomdl.from_geomdl(curve, periodic=periodic), "the geomdl curve")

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
