"""What every curve class shares, written once: :class:`Curve`.

A curve is an immutable value over a compiled core object (``knotwork._core``): its
call, its derivatives, its equality, hash, repr, pickling and SVG picture all follow
from the core and from :meth:`Curve._state`, the constructor's keyword arguments that
rebuild it. :class:`~knotwork.Bezier`, :class:`~knotwork.BSpline` and
:class:`~knotwork.NURBS` add only what differs.
"""

from __future__ import annotations

import gc
from typing import Any, ClassVar, TypeVar, cast

import numpy as np
from numpy.typing import ArrayLike

from .._arrays import Floats, as_count, frozen, renamed_keyword
from .._evaluation import Extrapolation, check_out, derivatives, points, resolve
from ._geometry import GeometryMixin
from ._peers import PeerMixin
from ._svg import curve_svg

__all__ = ["Curve"]

C = TypeVar("C", bound="Curve")


# Parameter types that take the one-point route of ``Curve.__call__`` (exact types: a
# subclass might convert differently).
_ONE_POINT = (float, np.float64)


class Curve(GeometryMixin, PeerMixin):
    """The base of the curve classes: evaluation and value semantics.

    Subclasses keep their compiled curve in ``_core``, whether it is scalar-valued in
    ``_scalar`` and the read-only ``(n, dim)`` control points in ``_control``, and say
    in :meth:`_state` which constructor arguments rebuild them.
    """

    __slots__ = ("_control", "_core", "_derived", "_scalar")
    _core: Any
    _control: Floats
    _scalar: bool
    # Derivative curves made for ``curve(u, nu)``, by order (the curve is immutable).
    _derived: dict[int, Any]

    # Every concrete class by name, so that a class can make a curve of another kind
    # (``Bezier.to_bspline``) without importing the module that imports it.
    _kinds: ClassVar[dict[str, type[Curve]]] = {}

    def __init_subclass__(cls, **kwargs: Any) -> None:
        super().__init_subclass__(**kwargs)
        if cls.__module__.startswith(__package__ or "knotwork.curves"):
            Curve._kinds[cls.__name__] = cls  # not a user's subclass of the same name

    def _init(self, core: Any, scalar: bool) -> None:
        self._core = core
        self._scalar = scalar
        self._control = frozen(core.control_points)
        self._derived = {}

    @classmethod
    def _wrap(cls: type[C], core: Any, scalar: bool = False) -> C:
        """A curve of this class around ``core`` (already validated by the core)."""
        curve = cls.__new__(cls)
        curve._init(core, scalar)
        return curve

    @classmethod
    def _wrap_all(cls: type[C], cores: list[Any], control: Floats, scalar: bool) -> list[C]:
        """Curves of this class around ``cores``, whose control points are the rows of
        ``control`` (made by the core with them): one read-only copy for all, each curve
        holding a read-only view of its row, instead of a copy per curve."""
        rows = frozen(control)
        curves = []
        # The collector would scan the growing list again and again (two thirds of the
        # time for a million pieces); none of these objects can form a cycle.
        collecting = gc.isenabled()
        gc.disable()
        try:
            for core, row in zip(cores, rows):  # as many rows as cores (the core's answer)
                curve = cls.__new__(cls)
                curve._core = core
                curve._scalar = scalar
                curve._control = row
                curve._derived = {}
                curves.append(curve)
        finally:
            if collecting:
                gc.enable()
        return curves

    @staticmethod
    def _wrap_as(kind: str, core: Any, scalar: bool) -> Any:
        """A curve of the class named ``kind`` around ``core``."""
        return Curve._kinds[kind]._wrap(core, scalar)

    def _same(self: C, core: Any) -> C:
        return type(self)._wrap(core, self._scalar)

    def _state(self) -> dict[str, Any]:
        """The constructor's keyword arguments that rebuild this curve (lists and numbers)."""
        raise NotImplementedError

    def _describe(self) -> str:
        """The repr's fields after the class name."""
        return f"degree={self.degree} dim={self.dim}"

    # --- properties -------------------------------------------------------------------

    @property
    def degree(self) -> int:
        """The degree ``p`` (the notes' order is ``k = p + 1``)."""
        return int(self._core.degree)

    @property
    def dim(self) -> int:
        """The dimension of the points (1 for a scalar-valued curve)."""
        return int(self._core.dim)

    @property
    def control_points(self) -> Floats:
        """The control points, read-only, ``(n_control, dim)`` (``(n_control,)`` if scalar)."""
        return self._control[:, 0] if self._scalar else self._control

    # --- evaluation -------------------------------------------------------------------

    def __call__(
        self,
        u: ArrayLike,
        nu: int = 0,
        *,
        extrapolate: Extrapolation = False,
        out: Floats | None = None,
    ) -> Floats:
        """The points at ``u``, or with ``nu > 0`` the ``nu``-th derivatives there.

        ``u`` of shape ``s`` gives ``s + (dim,)`` (``s`` for a scalar curve). Outside the
        domain raises :class:`~knotwork.DomainError` unless ``extrapolate=True``, which
        continues the end pieces' polynomials, or ``extrapolate="periodic"``, which
        repeats the curve with the period ``b - a`` of its domain ``[a, b]``: ``u`` is
        taken as ``a + (u - a) mod (b - a)``, scipy's ``extrapolate='periodic'`` (a
        closed curve wraps any ``u`` whatever the flag). ``nu``
        evaluates the derivative, as scipy's ``BSpline(x, nu)`` does; :meth:`derivatives`
        gives every order up to ``nu`` at once. ``out``, a C-contiguous writeable float64
        array of the result's shape, receives the values instead of a new array (and is
        returned).

        Examples
        --------
        >>> import numpy as np
        >>> from knotwork import Bezier, BSpline
        >>> b = Bezier([[0, 0], [1, 2], [3, 0]])
        >>> b(0.5).tolist(), b(0.5, 1).tolist(), b(0.5, 2).tolist()
        ([1.25, 1.0], [3.0, 0.0], [2.0, -8.0])
        >>> c = BSpline.clamped([[0, 0], [1, 2], [3, 0]], 2)
        >>> buffer = np.empty((3, 2))
        >>> c([0, 0.5, 1], out=buffer) is buffer
        True
        >>> c(0.0, 1).tolist(), c(0.0, 2).tolist()
        ([2.0, 4.0], [2.0, -8.0])
        >>> c(2.5, extrapolate="periodic").tolist() == c(0.5).tolist()
        True
        """
        if type(u) in _ONE_POINT and type(nu) is int and out is None and extrapolate is False:
            # The one-point route: no array to make or check, the same kernel and bits.
            curve = self if nu == 0 else self._derived.get(nu)
            if curve is not None:
                value: Floats = curve._core.point(float(cast(float, u)), False)
                return value.reshape(()) if self._scalar else value
        k = as_count(nu, "nu")
        u, extrapolate = resolve(self._core, u, extrapolate)
        if k == 0:
            return points(self._core, u, self._scalar, extrapolate, out)
        return self._nu_values(u, k, extrapolate, out)

    def _nu_values(self, u: ArrayLike, k: int, extrapolate: bool, out: Floats | None) -> Floats:
        """``curve(u, k)`` for ``k > 0``: the ``k``-th derivative curve (made on first use
        and kept) at ``u``. A rational curve, whose derivative is no NURBS curve, overrides
        this with the last order of :meth:`derivatives`."""
        derived = self._derived.get(k)
        if derived is None:
            derived = self._derived[k] = cast(Any, self).derivative(k)
        return cast(Floats, derived(u, extrapolate=extrapolate, out=out))

    def _last_derivative(
        self, u: ArrayLike, k: int, extrapolate: bool, out: Floats | None
    ) -> Floats:
        """The ``k``-th derivative at ``u`` as the last order of :meth:`derivatives`."""
        values = self.derivatives(u, k, extrapolate=extrapolate)[k]
        if out is None:
            return np.ascontiguousarray(values)
        check_out(out, values.shape)
        out[...] = values
        return out

    @renamed_keyword("order", "nu")
    def derivatives(
        self,
        u: ArrayLike,
        nu: int,
        *,
        extrapolate: Extrapolation = False,
        out: Floats | None = None,
    ) -> Floats:
        """The point and its derivatives up to the ``nu``-th in one pass (The NURBS Book,
        A3.2; A4.2 for a rational curve; a Bezier curve's ``k``-th is ``curve(u, k)``).
        ``extrapolate`` as for :meth:`__call__` (``"periodic"`` wraps ``u``).

        Returns ``(nu + 1,) + u.shape + (dim,)`` (``dim`` dropped for a scalar curve);
        ``out``, a C-contiguous writeable float64 array of that shape, receives them
        instead of a new array (and is returned). The keyword ``order=``, this
        argument's old name, still works and warns (DeprecationWarning): the notes'
        order is ``degree + 1``.

        Examples
        --------
        >>> from knotwork import Bezier, BSpline
        >>> c = BSpline.clamped([[0, 0], [1, 2], [3, 0]], 2)
        >>> c.derivatives(0.0, 2).tolist()
        [[0.0, 0.0], [2.0, 4.0], [2.0, -8.0]]
        >>> Bezier([[0, 0], [1, 2], [3, 0]]).derivatives(1.0, 1).tolist()
        [[3.0, 0.0], [4.0, -4.0]]
        """
        k = as_count(nu, "nu")
        u, flag = resolve(self._core, u, extrapolate)
        return self._all_orders(u, k, flag, out)

    def _all_orders(self, u: ArrayLike, k: int, extrapolate: bool, out: Floats | None) -> Floats:
        """:meth:`derivatives` by the core's one-pass kernel (A3.2, A4.2)."""
        return derivatives(self._core, u, k, self._scalar, extrapolate, out)

    # --- value semantics --------------------------------------------------------------

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        assert isinstance(other, Curve)
        mine, theirs = self._state(), other._state()
        return self._scalar == other._scalar and all(
            bool(np.array_equal(mine[key], theirs[key])) for key in mine
        )

    def __hash__(self) -> int:
        fields = (np.asarray(value, dtype=float).tobytes() for value in self._state().values())
        return hash((type(self).__name__, self._scalar, *fields))

    def __repr__(self) -> str:
        return f"<{type(self).__name__} {self._describe()}>"

    def __reduce__(self) -> tuple[Any, ...]:
        return (_rebuild, (type(self), self._state()))

    def _repr_svg_(self) -> str:
        return curve_svg(self)


def _rebuild(cls: type[Curve], state: dict[str, Any]) -> Curve:
    """Unpickles a curve: its class called with the keyword arguments of ``_state``."""
    return cls(**state)
