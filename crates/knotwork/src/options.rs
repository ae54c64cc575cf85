//! Named options of the public API, in place of positional `bool` and `Option` flags:
//! a call reads `curve.evaluate_into(&us, &mut out, Extrapolate::No)` rather than
//! `..., false)`, and `BSpline::clamped(points, 2, 3, KnotDomain::Standard)` rather
//! than `..., None)`. Each has a `Default`: the behaviour of the call without it.

/// Whether evaluation may leave the curve's domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Extrapolate {
    /// A parameter outside the domain is an [`crate::Error::OutOfDomain`].
    #[default]
    No,
    /// The polynomial (or rational) piece at the nearer end continues outside.
    Yes,
}

impl Extrapolate {
    /// Whether extrapolation is on.
    pub fn is_yes(self) -> bool {
        self == Extrapolate::Yes
    }
}

impl From<bool> for Extrapolate {
    /// `true` is [`Extrapolate::Yes`] (the Python keyword `extrapolate=True`).
    fn from(yes: bool) -> Self {
        if yes {
            Extrapolate::Yes
        } else {
            Extrapolate::No
        }
    }
}

/// How a definite integral treats ends outside the domain `[a, b]`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExtrapolateIntegral {
    /// Both ends must lie in the domain (a closed curve wraps them: it is periodic).
    No,
    /// The end spans' polynomials continue outside the domain.
    Yes,
    /// The curve repeats with the period `b - a` (any curve, closed or not).
    Periodic,
}

/// The parameter domain of a curve built on uniform knots
/// ([`crate::BSpline::clamped`], [`crate::BSpline::unclamped`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum KnotDomain {
    /// The notes' integer knots as they are (eq. (1.3): `0 ..= n - p` for a clamped
    /// curve).
    #[default]
    Standard,
    /// The knots mapped affinely so that the domain is `[start, end]`.
    Interval(f64, f64),
}

/// Where consecutive Bezier curves meet when joined into one spline
/// (`from_beziers` of [`crate::BSpline`] and [`crate::nurbs::Nurbs`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Breaks<'a> {
    /// Curve `i` takes the parameters `[i, i + 1]`.
    #[default]
    Uniform,
    /// Curve `i` takes `[breaks[i], breaks[i + 1]]` (`len + 1` increasing values).
    At(&'a [f64]),
}

/// The weights of a B-spline made rational ([`crate::nurbs::Nurbs::from_bspline`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub enum Weights {
    /// Every weight 1: the same curve.
    #[default]
    Ones,
    /// One finite, positive weight per control point.
    Given(Vec<f64>),
}

/// The stretch of the parameter a query covers ([`crate::geometry::CurveGeometry::length`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum ParamRange {
    /// The whole domain.
    #[default]
    Domain,
    /// `[start, end]` inside the domain.
    Between(f64, f64),
}

impl ParamRange {
    /// The range as bounds, `None` for the whole domain.
    pub(crate) fn bounds(self) -> Option<(f64, f64)> {
        match self {
            ParamRange::Domain => None,
            ParamRange::Between(a, b) => Some((a, b)),
        }
    }
}
