//! The one error type of knotwork.
//!
//! Every variant names the argument it is about ([`Error::argument`]), the rule it
//! breaks ([`Error::rule`], a stable identifier such as `"non_decreasing"`) and the
//! offending value ([`Error::value`]), and its message says all three in words (see
//! `DESIGN.md`). Each variant belongs to one [`ErrorKind`] ([`Error::kind`]); the
//! Python binding raises the exception class of that kind and copies the argument,
//! the rule and the value onto it. The checks that build these errors live in
//! [`crate::validate`], each rule once.

use std::fmt;

/// Result alias used throughout the crate.
pub type Result<T> = std::result::Result<T, Error>;

/// The class of an error, mirrored by the Python exception classes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum ErrorKind {
    /// A knot vector breaks a rule.
    Knot,
    /// A degree is negative or too high.
    Degree,
    /// Control points are empty, ragged or non-finite.
    ControlPoint,
    /// NURBS weights are invalid.
    Weight,
    /// A parameter or numeric argument is invalid.
    Parameter,
    /// A parameter is outside the domain.
    Domain,
    /// An array has the wrong shape.
    Shape,
}

impl ErrorKind {
    /// The name of the Python exception class for this kind.
    pub fn class_name(self) -> &'static str {
        match self {
            ErrorKind::Knot => "KnotError",
            ErrorKind::Degree => "DegreeError",
            ErrorKind::ControlPoint => "ControlPointError",
            ErrorKind::Weight => "WeightError",
            ErrorKind::Parameter => "ParameterError",
            ErrorKind::Domain => "DomainError",
            ErrorKind::Shape => "ShapeError",
        }
    }
}

/// The offending value of an error, as the binding hands it on (`.value` in Python).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Value {
    /// No single value is at fault (e.g. an empty array).
    None,
    /// A real number.
    Float(f64),
    /// A count, size, index or degree.
    Count(usize),
    /// A pair, e.g. a domain `(start, end)`.
    Pair(f64, f64),
    /// Several numbers, e.g. a point.
    Floats(Vec<f64>),
}

/// Everything that can be wrong with the input of a knotwork operation.
///
/// Rules that apply to arguments of several classes (finite values, sorted values)
/// carry the class of the argument they checked, stated where the check is made.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Error {
    /// A value of `argument` at `index` is NaN or infinite.
    NonFinite {
        /// The argument's name, e.g. `"knots"`.
        argument: &'static str,
        /// The flat index of the value.
        index: usize,
        /// The offending value.
        value: f64,
        /// The class of the argument.
        kind: ErrorKind,
    },
    /// `argument[index] < argument[index - 1]` (or `<=` where `strict`).
    Unsorted {
        /// The argument's name, e.g. `"knots"`.
        argument: &'static str,
        /// Index of the smaller value.
        index: usize,
        /// `argument[index]`.
        value: f64,
        /// `argument[index - 1]`.
        previous: f64,
        /// Whether the values must be strictly increasing.
        strict: bool,
        /// The class of the argument.
        kind: ErrorKind,
    },
    /// A knot vector needs at least two distinct values.
    TooFewDistinctKnots {
        /// Number of knots given.
        len: usize,
    },
    /// The knot count is not `n_control + degree + 1`.
    KnotCount {
        /// Number of control points.
        n_control: usize,
        /// Degree of the curve.
        degree: usize,
        /// Number of knots given.
        got: usize,
        /// The knots with the end that is one knot short of clamped completed, where
        /// that makes them fit (a suggestion for the message).
        completed: Option<Vec<f64>>,
    },
    /// A knot appears more than `degree + 1` times.
    Multiplicity {
        /// The repeated knot.
        value: f64,
        /// Its index of first appearance.
        index: usize,
        /// How often it appears.
        multiplicity: usize,
        /// The degree (the limit is `degree + 1`).
        degree: usize,
    },
    /// The domain `[knots[degree], knots[n_control]]` is empty.
    EmptyDomain {
        /// `knots[degree]`.
        start: f64,
        /// `knots[n_control]`.
        end: f64,
        /// Degree of the curve.
        degree: usize,
        /// Number of control points.
        n_control: usize,
    },
    /// A degree needs more knots than given (`degree + 2` at least).
    TooFewKnots {
        /// Degree asked for.
        degree: usize,
        /// Number of knots given.
        len: usize,
    },
    /// The degree needs more control points than given.
    DegreeTooHigh {
        /// Degree asked for.
        degree: usize,
        /// Number of control points given.
        n_control: usize,
    },
    /// A count, size or degree above the limit the library states
    /// ([`crate::validate::MAX_DEGREE`], [`crate::validate::MAX_VALUES`]): a request
    /// that would need more memory or time than any machine has fails at once.
    TooLarge {
        /// The argument's name, e.g. `"n_control"`.
        argument: &'static str,
        /// The value given (saturated at `usize::MAX`).
        value: usize,
        /// What the value sets, e.g. `"the number of knots"`, `"the degree"`.
        what: &'static str,
        /// What `what` would be (`usize::MAX`: more than can be counted).
        needed: usize,
        /// The limit.
        limit: usize,
        /// The class of the argument.
        kind: ErrorKind,
    },
    /// No control points at all.
    EmptyControlPoints,
    /// Control points of dimension zero.
    ZeroDimension,
    /// A flat buffer whose length is not a multiple of the dimension.
    Ragged {
        /// The argument's name.
        argument: &'static str,
        /// The buffer's length.
        len: usize,
        /// The dimension it should be a multiple of.
        dim: usize,
    },
    /// Two arrays that must agree in length do not.
    LengthMismatch {
        /// The argument's name.
        argument: &'static str,
        /// The length expected.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// `u` lies outside `[start, end]`.
    OutOfDomain {
        /// The argument's name (`"u"` usually).
        argument: &'static str,
        /// The parameter.
        u: f64,
        /// Domain start.
        start: f64,
        /// Domain end.
        end: f64,
        /// Whether the call that failed takes `extrapolate` (the message then names it).
        extrapolable: bool,
    },
    /// A basis index outside `0 .. n_basis`.
    IndexOutOfRange {
        /// The argument's name.
        argument: &'static str,
        /// The index given.
        index: usize,
        /// The number of valid indices.
        len: usize,
    },
    /// A closed curve whose control points do not wrap: `p_j != p_{j + period}`.
    PointsDoNotWrap {
        /// The first of the two points.
        index: usize,
        /// The period in points.
        period: usize,
        /// The degree.
        degree: usize,
        /// `p_j`.
        first: Vec<f64>,
        /// `p_{j + period}`.
        second: Vec<f64>,
    },
    /// A closed curve whose knot spacing does not repeat with the period.
    KnotsDoNotWrap {
        /// The first index of the pair `knots[index + period_points] - knots[index]`.
        index: usize,
        /// The period in points.
        period_points: usize,
        /// The degree.
        degree: usize,
        /// The number of control points.
        n_control: usize,
        /// The period in parameter, `knots[n_control] - knots[degree]`.
        period: f64,
        /// The shift found.
        shift: f64,
    },
    /// A closed rational curve whose weights do not wrap: `w_j != w_{j + period}`.
    WeightsDoNotWrap {
        /// The first of the two weights' index.
        index: usize,
        /// The period in points.
        period: usize,
        /// The degree.
        degree: usize,
        /// `w_j`.
        first: f64,
        /// `w_{j + period}`.
        second: f64,
    },
    /// Not one weight per control point.
    WeightCount {
        /// Number of control points.
        n_control: usize,
        /// Number of weights given.
        got: usize,
    },
    /// A weight that is zero or negative.
    WeightNotPositive {
        /// Its index.
        index: usize,
        /// The weight.
        value: f64,
    },
    /// Weights that must all be equal (a NURBS curve that is to be a B-spline) differ.
    WeightsUnequal {
        /// The index of the first weight that differs from `weights[0]`.
        index: usize,
        /// `weights[index]`.
        value: f64,
        /// `weights[0]`.
        first: f64,
    },
    /// A domain `(start, end)` that is not a finite, non-empty interval.
    InvalidDomain {
        /// The start given.
        start: f64,
        /// The end given.
        end: f64,
    },
    /// Points of too low a dimension for an operation.
    Dimension {
        /// The argument's name.
        argument: &'static str,
        /// The lowest dimension the operation takes.
        min: usize,
        /// The dimension given.
        got: usize,
        /// What needs it, e.g. `"for a conic"`.
        purpose: &'static str,
        /// The class of the argument.
        kind: ErrorKind,
    },
    /// A knot insertion that would raise a knot's multiplicity above the degree.
    TooManyInsertions {
        /// The knot.
        u: f64,
        /// The degree (the highest multiplicity an inserted knot may reach).
        degree: usize,
        /// The multiplicity of `u` now.
        multiplicity: usize,
        /// The insertions asked for.
        times: usize,
    },
    /// A degree too low for an operation.
    DegreeTooLow {
        /// The argument's name.
        argument: &'static str,
        /// The degree given.
        degree: usize,
        /// The lowest degree the operation takes.
        min: usize,
        /// What needs it, e.g. `"to be reduced"`.
        purpose: &'static str,
    },
    /// A degree reduction that would move the curve by more than `tol`.
    ReductionExceedsTol {
        /// The degree reduced (`None`: a rational curve).
        degree: Option<usize>,
        /// The distance the reduction moves the curve by, at most.
        bound: f64,
        /// The tolerance.
        tol: f64,
    },
    /// An argument that must hold at least one item holds none.
    Empty {
        /// The argument's name.
        argument: &'static str,
        /// What it should hold, e.g. `"curve"`.
        item: &'static str,
        /// The class of the argument.
        kind: ErrorKind,
    },
    /// Curves that must share degree and dimension do not.
    Incompatible {
        /// The argument's name.
        argument: &'static str,
        /// Which of several curves differs.
        index: Option<usize>,
        /// The degree expected.
        degree: usize,
        /// The dimension expected.
        dim: usize,
        /// The degree given.
        got_degree: usize,
        /// The dimension given.
        got_dim: usize,
    },
    /// Curves to be joined that do not meet within `tol`.
    Gap {
        /// The argument's name.
        argument: &'static str,
        /// Which of several curves starts away from the previous one's end.
        index: Option<usize>,
        /// Where the first curve ends.
        end: Vec<f64>,
        /// Where the next one starts.
        start: Vec<f64>,
        /// Their distance.
        gap: f64,
        /// The tolerance.
        tol: f64,
    },
    /// An open curve to be closed whose ends do not meet: its values (`order = 0`) or
    /// its `order`-th derivatives differ across the seam by more than `tol` allows.
    SeamGap {
        /// The derivative order that differs (0: the end points).
        order: usize,
        /// The continuity asked for.
        continuity: usize,
        /// `|C^(order)(end) - C^(order)(start)|`.
        gap: f64,
        /// The tolerance.
        tol: f64,
    },
    /// An operation that closed curves do not support.
    ClosedUnsupported {
        /// The operation, e.g. `"degree reduction"`.
        operation: &'static str,
    },
    /// A parameter that must lie strictly inside the domain.
    NotInside {
        /// The argument's name.
        argument: &'static str,
        /// The value given.
        value: f64,
        /// Domain start.
        start: f64,
        /// Domain end.
        end: f64,
        /// What needs it, e.g. `"to split"`.
        purpose: &'static str,
        /// The class of the argument.
        kind: ErrorKind,
    },
    /// An interval `(u0, u1)` that is not `start <= u0 < u1 <= end`.
    BadInterval {
        /// Domain start.
        start: f64,
        /// Domain end.
        end: f64,
        /// The interval's start given.
        u0: f64,
        /// The interval's end given.
        u1: f64,
    },
    /// A knot to be removed that is not among the knots.
    NotAKnot {
        /// The value given.
        u: f64,
    },
    /// A number that must be finite and positive (or non-negative).
    NotPositive {
        /// The argument's name.
        argument: &'static str,
        /// The value given.
        value: f64,
        /// Whether zero is allowed (non-negative).
        zero_allowed: bool,
    },
    /// A result that float64 cannot hold, from finite input (a length, a spread).
    Unrepresentable {
        /// The argument whose value overflows the result.
        argument: &'static str,
        /// What overflows, as a phrase after the argument ("must map ... into float64").
        what: &'static str,
        /// The first value that overflowed (inf), or the largest input.
        value: f64,
        /// The class of the argument.
        kind: ErrorKind,
    },
    /// A tolerance below what the arithmetic can certify for this curve.
    BelowRounding {
        /// The argument's name.
        argument: &'static str,
        /// The tolerance given.
        value: f64,
        /// The smallest tolerance that can be met.
        floor: f64,
        /// Why that is the floor.
        reason: &'static str,
    },
    /// Two distinct knots that an operation's arithmetic would merge into one.
    KnotsMerge {
        /// The operation.
        operation: &'static str,
        /// The smaller knot.
        first: f64,
        /// The larger knot.
        second: f64,
        /// The value both map to.
        image: f64,
    },
    /// Points of a dimension an operation does not take.
    DimensionNot {
        /// The argument's name.
        argument: &'static str,
        /// The dimensions the operation takes.
        allowed: &'static [usize],
        /// The dimension given.
        got: usize,
        /// What needs it.
        purpose: &'static str,
    },
    /// A vector whose dimension differs from the one it must share.
    DimensionMismatch {
        /// The argument's name.
        argument: &'static str,
        /// The dimension expected.
        expected: usize,
        /// The dimension given.
        got: usize,
        /// Why, e.g. `"like the points"`.
        purpose: &'static str,
    },
    /// Conic axes that are zero, dependent or (where asked for) not perpendicular.
    AxesDependent {
        /// The first axis.
        x: Vec<f64>,
        /// The second axis.
        y: Vec<f64>,
        /// What is wrong with them.
        rule: ConicAxes,
    },
    /// An arc whose sweep is zero or more than a full turn.
    BadSweep {
        /// The start angle.
        start: f64,
        /// The end angle.
        end: f64,
        /// `end - start`.
        sweep: f64,
    },
    /// A differential quantity (tangent, curvature, frame) at a parameter where a
    /// derivative of the curve overflows float64 (it evaluates to `±inf`).
    DerivativeOverflow {
        /// The parameter.
        u: f64,
        /// The order of the first derivative that overflows.
        order: usize,
        /// What was asked for, e.g. `"curvature"`.
        what: &'static str,
    },
    /// An extrapolated rational curve whose denominator reaches zero.
    PoleAt {
        /// The parameter.
        u: f64,
        /// The denominator there.
        w: f64,
    },
    /// A curve that lies along the line or plane it is intersected with.
    LiesAlong {
        /// The line or plane.
        what: &'static str,
        /// Where the stretch starts.
        start: f64,
        /// Where it ends.
        end: f64,
        /// The tolerance.
        tol: f64,
    },
    /// Two curves that coincide along a stretch.
    Coincide {
        /// A parameter of the first curve on the stretch.
        u: f64,
        /// The matching parameter of the other.
        v: f64,
        /// The tolerance.
        tol: f64,
    },
    /// A direction or normal that is the zero vector.
    ZeroVector {
        /// The argument's name.
        argument: &'static str,
        /// The vector given.
        value: Vec<f64>,
    },
    /// A frame quantity asked for where it is undefined: zero speed or zero curvature.
    Degenerate {
        /// The parameter.
        u: f64,
        /// `|C'(u)|` or `|C' x C''|` there.
        size: f64,
        /// The quantity, e.g. `"normal"`.
        what: &'static str,
        /// Whether the curvature (not the speed) vanishes.
        curvature: bool,
    },
    /// An arc length outside `[0, length]`.
    LengthOutOfRange {
        /// The index in `s`.
        index: usize,
        /// `s[index]`.
        value: f64,
        /// The curve's length.
        total: f64,
    },
    /// A curve that must be one rational Bezier segment has several.
    NotOneSegment {
        /// Which curve.
        index: usize,
        /// How many segments it has.
        segments: usize,
    },
    /// A count below the least an operation takes.
    TooSmall {
        /// The argument's name.
        argument: &'static str,
        /// The least it may be.
        min: usize,
        /// The value given.
        got: usize,
        /// Why, e.g. `"(both ends are samples)"`.
        purpose: &'static str,
        /// The class of the argument.
        kind: ErrorKind,
    },
    /// Too few points (or other items) for an operation.
    TooFew {
        /// The argument's name.
        argument: &'static str,
        /// The least number of items.
        min: usize,
        /// The number given.
        got: usize,
        /// What needs them, e.g. `"for smoothing"`.
        purpose: &'static str,
        /// The class of the argument.
        kind: ErrorKind,
    },
    /// Too few data points for a fit of a degree.
    TooFewForDegree {
        /// The degree.
        degree: usize,
        /// The least number of points.
        min: usize,
        /// The number given.
        got: usize,
        /// What is built, e.g. `"a Bezier curve"`.
        what: &'static str,
        /// What is counted, e.g. `"distinct points"`.
        noun: &'static str,
    },
    /// Too few interpolation conditions for a degree.
    TooFewConditions {
        /// The degree.
        degree: usize,
        /// The points given.
        points: usize,
        /// The end derivatives given.
        derivatives: usize,
    },
    /// More end derivatives than automatic knots allow.
    TooManyEndDerivatives {
        /// The degree.
        degree: usize,
        /// End derivatives at the start.
        start: usize,
        /// End derivatives at the end.
        end: usize,
    },
    /// Options that cannot be combined: a rule without numbers.
    OptionConflict {
        /// The argument's name.
        argument: &'static str,
        /// The rule, e.g. `"do not apply to a closed curve (it has no ends)"`.
        reason: &'static str,
        /// The class of the argument.
        kind: ErrorKind,
    },
    /// An end derivative of an order out of range or given twice.
    EndDerivativeOrder {
        /// `"start"` or `"end"`.
        which: &'static str,
        /// The order given.
        order: usize,
        /// The degree.
        degree: usize,
        /// Whether the order is given twice (else it is out of range).
        repeated: bool,
    },
    /// An end derivative whose dimension is not the points'.
    EndDerivativeDimension {
        /// `"start"` or `"end"`.
        which: &'static str,
        /// The order.
        order: usize,
        /// The points' dimension.
        expected: usize,
        /// The values given.
        got: usize,
    },
    /// A data point repeated where that makes the fit singular.
    RepeatedPoint {
        /// The repeat.
        index: usize,
        /// The point it repeats.
        previous: usize,
        /// The point.
        point: Vec<f64>,
        /// Whether the curve is closed (the last point repeats the first).
        closed: bool,
    },
    /// Knots that break the Schoenberg-Whitney condition for interpolation.
    NotInSupport {
        /// The data point.
        point: usize,
        /// Its parameter.
        u: f64,
        /// The basis function.
        basis: usize,
        /// The degree.
        degree: usize,
        /// Its support's start.
        start: f64,
        /// Its support's end.
        end: f64,
    },
    /// Knots that leave a basis function without parameters in a fit.
    EmptySupport {
        /// The basis function.
        basis: usize,
        /// The degree.
        degree: usize,
        /// Its support's start.
        start: f64,
        /// Its support's end.
        end: f64,
        /// Why no parameter is left.
        what: String,
    },
    /// Knots that are not clamped where fixed end points need them to be.
    NotClampedForEnds {
        /// The degree.
        degree: usize,
        /// `n_control`.
        n: usize,
        /// `knots[0]`.
        first: f64,
        /// `knots[degree]`.
        at_degree: f64,
        /// `knots[n_control]`.
        at_n: f64,
        /// The last knot.
        last: f64,
    },
    /// Fit parameters that do not cover, or leave, the knots' domain.
    ParametersOffDomain {
        /// Domain start.
        start: f64,
        /// Domain end.
        end: f64,
        /// The first parameter.
        first: f64,
        /// The last parameter.
        last: f64,
        /// Whether they must start and end at the domain's ends (else lie inside it).
        ends: bool,
        /// The degree.
        degree: usize,
        /// The number of control points.
        n_control: usize,
    },
    /// A non-finite coordinate of a data point.
    NonFiniteAt {
        /// The argument's name.
        argument: &'static str,
        /// The point.
        row: usize,
        /// The coordinate.
        col: usize,
        /// The value.
        value: f64,
    },
    /// Values that must not all be equal.
    AllEqual {
        /// The argument's name.
        argument: &'static str,
        /// How many values.
        len: usize,
        /// The one value.
        value: f64,
    },
    /// A negative fitting weight.
    NegativeWeight {
        /// Its index.
        index: usize,
        /// The weight.
        value: f64,
    },
    /// Fitting weights that are all zero.
    AllZeroWeights,
    /// A fitting system too ill-conditioned to trust.
    IllConditioned {
        /// The system, e.g. `"interpolation"`.
        system: &'static str,
        /// Its condition estimate.
        condition: f64,
        /// The largest condition accepted.
        limit: f64,
        /// What makes it so.
        cause: String,
    },
    /// A parametrization that is not one of the known names.
    UnknownParametrization {
        /// The name given.
        got: String,
    },
    /// Data points that all coincide.
    CoincidentPoints {
        /// How many points.
        len: usize,
        /// The one point.
        point: Vec<f64>,
    },
    /// A least-squares fit asked for more control points than data points.
    MoreControlsThanPoints {
        /// The control points asked for.
        n_control: usize,
        /// The data points.
        points: usize,
    },
    /// An operation whose result would not be finite (an affine map that overflows).
    Overflow {
        /// The argument whose values overflow, e.g. `"matrix"`.
        argument: &'static str,
        /// The flat index of the first result that is not finite.
        index: usize,
        /// That result.
        value: f64,
    },
    /// A fit to a tolerance that no curve of the kind reaches.
    ToleranceNotReached {
        /// The tolerance.
        tol: f64,
        /// The point left farthest.
        index: usize,
        /// Its distance.
        distance: f64,
    },
    /// Three points on one line (or two of them equal): no circle passes through them.
    Collinear {
        /// The middle point.
        point: Vec<f64>,
    },
    /// Smoothing with automatic knots that cannot reach the residual `s`: the knots
    /// allowed are too few, or the smoothing parameter's iteration failed.
    ResidualNotReached {
        /// The residual asked for.
        s: f64,
        /// The residual reached (NaN where no fit was made).
        rss: f64,
        /// The knots used.
        knots: usize,
    },
    /// A rule of the curves broken in one direction of a surface (its knots, degree,
    /// parameters or the net's rows along it): `argument` is the surface's own name of
    /// the argument (`"knots_u"`, `"degree_v"`, `"v"`), `source` the curve rule.
    InDirection {
        /// The surface's argument, e.g. `"knots_v"`.
        argument: &'static str,
        /// `"u"` or `"v"`.
        direction: &'static str,
        /// The rule broken, as a curve states it.
        source: Box<Error>,
    },
}

impl Error {
    /// This error as raised by a call that takes `extrapolate`: an out-of-domain
    /// parameter's message names that way out. Other errors are unchanged.
    pub fn offering_extrapolation(self) -> Error {
        self.with_extrapolation_offered(true)
    }

    /// This error as raised by a call that takes no `extrapolate` (the geometric
    /// queries): an out-of-domain parameter's message offers no way out. Other errors
    /// are unchanged.
    pub fn without_extrapolation(self) -> Error {
        self.with_extrapolation_offered(false)
    }

    fn with_extrapolation_offered(self, offered: bool) -> Error {
        match self {
            Error::OutOfDomain {
                argument,
                u,
                start,
                end,
                ..
            } => Error::OutOfDomain {
                argument,
                u,
                start,
                end,
                extrapolable: offered,
            },
            other => other,
        }
    }

    /// The class of this error (the Python exception it becomes).
    pub fn kind(&self) -> ErrorKind {
        match self {
            Error::NonFinite { kind, .. }
            | Error::Unsorted { kind, .. }
            | Error::TooLarge { kind, .. }
            | Error::Dimension { kind, .. } => *kind,
            Error::InDirection { source, .. } => source.kind(),
            Error::DegreeTooLow { .. }
            | Error::ReductionExceedsTol { .. }
            | Error::Incompatible { .. }
            | Error::ClosedUnsupported { .. }
            | Error::TooFewForDegree { .. }
            | Error::TooFewConditions { .. } => ErrorKind::Degree,
            Error::Empty { kind, .. }
            | Error::NotInside { kind, .. }
            | Error::TooSmall { kind, .. }
            | Error::TooFew { kind, .. }
            | Error::OptionConflict { kind, .. }
            | Error::Unrepresentable { kind, .. } => *kind,
            Error::Gap { .. } | Error::Overflow { .. } | Error::SeamGap { .. } => {
                ErrorKind::ControlPoint
            }
            Error::BadInterval { .. }
            | Error::PoleAt { .. }
            | Error::LengthOutOfRange { .. }
            | Error::OutOfDomain { .. } => ErrorKind::Domain,
            Error::NotAKnot { .. }
            | Error::NotOneSegment { .. }
            | Error::NotInSupport { .. }
            | Error::EmptySupport { .. }
            | Error::NotClampedForEnds { .. }
            | Error::KnotsMerge { .. } => ErrorKind::Knot,
            Error::NotPositive { .. }
            | Error::AxesDependent { .. }
            | Error::BadSweep { .. }
            | Error::LiesAlong { .. }
            | Error::Coincide { .. }
            | Error::ZeroVector { .. }
            | Error::Degenerate { .. }
            | Error::DerivativeOverflow { .. }
            | Error::TooManyEndDerivatives { .. }
            | Error::EndDerivativeOrder { .. }
            | Error::RepeatedPoint { .. }
            | Error::NonFiniteAt { .. }
            | Error::AllEqual { .. }
            | Error::IllConditioned { .. }
            | Error::UnknownParametrization { .. }
            | Error::CoincidentPoints { .. }
            | Error::MoreControlsThanPoints { .. }
            | Error::ToleranceNotReached { .. }
            | Error::ResidualNotReached { .. }
            | Error::Collinear { .. }
            | Error::InvalidDomain { .. }
            | Error::IndexOutOfRange { .. }
            | Error::BelowRounding { .. } => ErrorKind::Parameter,
            Error::DimensionNot { .. }
            | Error::DimensionMismatch { .. }
            | Error::EndDerivativeDimension { .. } => ErrorKind::Shape,
            Error::ParametersOffDomain { ends, .. } => {
                if *ends {
                    ErrorKind::Parameter
                } else {
                    ErrorKind::Knot
                }
            }
            Error::NegativeWeight { .. } => ErrorKind::Weight,
            Error::AllZeroWeights => ErrorKind::Weight,
            Error::TooFewDistinctKnots { .. }
            | Error::KnotCount { .. }
            | Error::Multiplicity { .. }
            | Error::EmptyDomain { .. }
            | Error::PointsDoNotWrap { .. }
            | Error::KnotsDoNotWrap { .. }
            | Error::WeightsDoNotWrap { .. }
            | Error::TooManyInsertions { .. } => ErrorKind::Knot,
            Error::WeightCount { .. }
            | Error::WeightNotPositive { .. }
            | Error::WeightsUnequal { .. } => ErrorKind::Weight,
            Error::DegreeTooHigh { .. } | Error::TooFewKnots { .. } => ErrorKind::Degree,
            Error::EmptyControlPoints | Error::ZeroDimension => ErrorKind::ControlPoint,
            Error::Ragged { .. } | Error::LengthMismatch { .. } => ErrorKind::Shape,
        }
    }

    /// The name of the argument the error is about, as the caller spelled it.
    pub fn argument(&self) -> &'static str {
        match self {
            Error::NonFinite { argument, .. }
            | Error::Unsorted { argument, .. }
            | Error::TooLarge { argument, .. }
            | Error::Dimension { argument, .. }
            | Error::Ragged { argument, .. }
            | Error::LengthMismatch { argument, .. }
            | Error::OutOfDomain { argument, .. }
            | Error::IndexOutOfRange { argument, .. } => argument,
            Error::DegreeTooLow { argument, .. } => argument,
            Error::ReductionExceedsTol { .. } | Error::ToleranceNotReached { .. } => "tol",
            Error::ResidualNotReached { .. } => "s",
            Error::InDirection { argument, .. } => argument,
            Error::Collinear { .. } => "p1",
            Error::Empty { argument, .. } => argument,
            Error::Incompatible { argument, .. } => argument,
            Error::Gap { argument, .. } => argument,
            Error::SeamGap { .. } => "curve",
            Error::ClosedUnsupported { .. } | Error::LiesAlong { .. } => "curve",
            Error::NotInside { argument, .. } => argument,
            Error::BadInterval { .. } => "(u0, u1)",
            Error::NotAKnot { .. }
            | Error::PoleAt { .. }
            | Error::Degenerate { .. }
            | Error::DerivativeOverflow { .. } => "u",
            Error::NotPositive { argument, .. } => argument,
            Error::Unrepresentable { argument, .. } | Error::BelowRounding { argument, .. } => {
                argument
            }
            Error::KnotsMerge { .. } => "curve",
            Error::DimensionNot { argument, .. } => argument,
            Error::DimensionMismatch { argument, .. } => argument,
            Error::AxesDependent { .. } => "(x_axis, y_axis)",
            Error::BadSweep { .. } => "end",
            Error::Coincide { .. } => "other",
            Error::ZeroVector { argument, .. } => argument,
            Error::LengthOutOfRange { .. } => "s",
            Error::NotOneSegment { .. } => "curves",
            Error::TooSmall { argument, .. } => argument,
            Error::TooFew { argument, .. } => argument,
            Error::TooFewForDegree { .. }
            | Error::TooFewConditions { .. }
            | Error::RepeatedPoint { .. }
            | Error::IllConditioned { .. }
            | Error::CoincidentPoints { .. } => "points",
            Error::TooManyEndDerivatives { .. }
            | Error::EndDerivativeOrder { .. }
            | Error::EndDerivativeDimension { .. } => "end_derivatives",
            Error::OptionConflict { argument, .. } => argument,
            Error::NotInSupport { .. }
            | Error::EmptySupport { .. }
            | Error::NotClampedForEnds { .. } => "knots",
            Error::ParametersOffDomain { ends, .. } => {
                if *ends {
                    "parameters"
                } else {
                    "knots"
                }
            }
            Error::NonFiniteAt { argument, .. } => argument,
            Error::AllEqual { argument, .. } => argument,
            Error::NegativeWeight { .. } => "weights",
            Error::AllZeroWeights => "weights",
            Error::UnknownParametrization { .. } => "parametrization",
            Error::MoreControlsThanPoints { .. } => "n_control",
            Error::Overflow { argument, .. } => argument,
            Error::TooFewDistinctKnots { .. }
            | Error::KnotCount { .. }
            | Error::Multiplicity { .. }
            | Error::EmptyDomain { .. }
            | Error::KnotsDoNotWrap { .. } => "knots",
            Error::DegreeTooHigh { .. } | Error::TooFewKnots { .. } => "degree",
            Error::WeightsDoNotWrap { .. }
            | Error::WeightCount { .. }
            | Error::WeightNotPositive { .. }
            | Error::WeightsUnequal { .. } => "weights",
            Error::InvalidDomain { .. } => "domain",
            Error::TooManyInsertions { .. } => "times",
            Error::EmptyControlPoints | Error::ZeroDimension | Error::PointsDoNotWrap { .. } => {
                "control_points"
            }
        }
    }

    /// A stable identifier of the rule the input breaks, e.g. `"finite"`,
    /// `"non_decreasing"`, `"knot_count"` (`.rule` in Python).
    pub fn rule(&self) -> &'static str {
        match self {
            Error::DegreeTooLow { .. } => "degree_at_least",
            Error::ReductionExceedsTol { .. } => "tolerance",
            Error::Empty { .. } => "non_empty",
            Error::Incompatible { .. } => "same_degree_and_dimension",
            Error::Gap { .. } => "continuous",
            Error::SeamGap { order: 0, .. } => "ends_meet",
            Error::SeamGap { .. } => "derivatives_meet",
            Error::ClosedUnsupported { .. } => "open_curve",
            Error::NotInside { .. } => "inside_domain",
            Error::BadInterval { .. } => "interval",
            Error::NotAKnot { .. } => "is_knot",
            Error::NotPositive { zero_allowed, .. } => {
                if *zero_allowed {
                    "non_negative"
                } else {
                    "positive"
                }
            }
            Error::Unrepresentable { .. } => "representable",
            Error::BelowRounding { .. } => "achievable",
            Error::KnotsMerge { .. } => "knots_stay_distinct",
            Error::DimensionNot { .. } => "dimension",
            Error::DimensionMismatch { .. } | Error::EndDerivativeDimension { .. } => {
                "same_dimension"
            }
            Error::AxesDependent { rule, .. } => match rule {
                ConicAxes::Zero => "non_zero",
                ConicAxes::Dependent => "independent",
                ConicAxes::NotPerpendicular(_) => "perpendicular",
            },
            Error::BadSweep { .. } => "sweep",
            Error::PoleAt { .. } => "positive_weight",
            Error::DerivativeOverflow { .. } => "finite_derivatives",
            Error::LiesAlong { .. } | Error::Coincide { .. } => "finitely_many",
            Error::ZeroVector { .. } => "non_zero",
            Error::Degenerate { curvature, .. } => {
                if *curvature {
                    "non_zero_curvature"
                } else {
                    "non_zero_speed"
                }
            }
            Error::LengthOutOfRange { .. } | Error::OutOfDomain { .. } => "in_domain",
            Error::NotOneSegment { .. } => "one_segment",
            Error::TooSmall { .. }
            | Error::TooFew { .. }
            | Error::TooFewForDegree { .. }
            | Error::TooFewConditions { .. } => "at_least",
            Error::TooManyEndDerivatives { .. } | Error::MoreControlsThanPoints { .. } => "at_most",
            Error::OptionConflict { .. } => "compatible_options",
            Error::EndDerivativeOrder { repeated, .. } => {
                if *repeated {
                    "once_each"
                } else {
                    "order_range"
                }
            }
            Error::RepeatedPoint { .. } => "distinct",
            Error::NotInSupport { .. } | Error::EmptySupport { .. } => "schoenberg_whitney",
            Error::NotClampedForEnds { .. } => "clamped",
            Error::ParametersOffDomain { .. } => "domain",
            Error::NonFiniteAt { .. } | Error::NonFinite { .. } => "finite",
            Error::AllEqual { .. } | Error::CoincidentPoints { .. } => "not_all_equal",
            Error::NegativeWeight { .. } => "non_negative",
            Error::AllZeroWeights => "not_all_zero",
            Error::IllConditioned { .. } => "well_conditioned",
            Error::UnknownParametrization { .. } => "known_name",
            Error::ToleranceNotReached { .. } | Error::ResidualNotReached { .. } => "reachable",
            Error::InDirection { source, .. } => source.rule(),
            Error::Collinear { .. } => "not_collinear",
            Error::Overflow { .. } => "finite_result",
            Error::Unsorted { strict: false, .. } => "non_decreasing",
            Error::Unsorted { strict: true, .. } => "increasing",
            Error::TooFewDistinctKnots { .. } => "distinct_values",
            Error::KnotCount { .. } => "knot_count",
            Error::Multiplicity { .. } | Error::TooManyInsertions { .. } => "multiplicity",
            Error::EmptyDomain { .. } => "non_empty_domain",
            Error::TooFewKnots { .. } => "enough_knots",
            Error::DegreeTooHigh { .. } => "enough_control_points",
            Error::TooLarge { .. } => "size_limit",
            Error::EmptyControlPoints => "non_empty",
            Error::ZeroDimension | Error::Dimension { .. } => "dimension",
            Error::Ragged { .. } => "whole_points",
            Error::LengthMismatch { .. } => "length",
            Error::IndexOutOfRange { .. } => "index_range",
            Error::PointsDoNotWrap { .. }
            | Error::KnotsDoNotWrap { .. }
            | Error::WeightsDoNotWrap { .. } => "periodic",
            Error::WeightCount { .. } => "one_per_control_point",
            Error::WeightNotPositive { .. } => "positive",
            Error::WeightsUnequal { .. } => "all_equal",
            Error::InvalidDomain { .. } => "finite_increasing_pair",
        }
    }

    /// The offending value (`.value` in Python).
    pub fn value(&self) -> Value {
        match self {
            Error::DegreeTooLow { degree, .. } => Value::Count(*degree),
            Error::ReductionExceedsTol { bound, .. } => Value::Float(*bound),
            Error::Empty { .. } => Value::Count(0),
            Error::Incompatible { got_degree, .. } => Value::Count(*got_degree),
            Error::Gap { gap, .. } | Error::SeamGap { gap, .. } => Value::Float(*gap),
            Error::ClosedUnsupported { .. } => Value::None,
            Error::NotInside { value, .. } => Value::Float(*value),
            Error::BadInterval { u0, u1, .. } => Value::Pair(*u0, *u1),
            Error::NotAKnot { u } => Value::Float(*u),
            Error::NotPositive { value, .. } => Value::Float(*value),
            Error::Unrepresentable { value, .. } | Error::BelowRounding { value, .. } => {
                Value::Float(*value)
            }
            Error::KnotsMerge { first, second, .. } => Value::Pair(*first, *second),
            Error::DimensionNot { got, .. } => Value::Count(*got),
            Error::DimensionMismatch { got, .. } => Value::Count(*got),
            Error::AxesDependent { y, .. } => Value::Floats(y.clone()),
            Error::BadSweep { sweep, .. } => Value::Float(*sweep),
            Error::PoleAt { u, .. } | Error::DerivativeOverflow { u, .. } => Value::Float(*u),
            Error::LiesAlong { start, end, .. } => Value::Pair(*start, *end),
            Error::Coincide { u, v, .. } => Value::Pair(*u, *v),
            Error::ZeroVector { value, .. } => Value::Floats(value.clone()),
            Error::Degenerate { u, .. } => Value::Float(*u),
            Error::LengthOutOfRange { value, .. } => Value::Float(*value),
            Error::NotOneSegment { segments, .. } => Value::Count(*segments),
            Error::TooSmall { got, .. } => Value::Count(*got),
            Error::TooFew { got, .. } => Value::Count(*got),
            Error::TooFewForDegree { got, .. } => Value::Count(*got),
            Error::TooFewConditions { points, .. } => Value::Count(*points),
            Error::TooManyEndDerivatives { start, end, .. } => Value::Count((*start).max(*end)),
            Error::OptionConflict { .. } => Value::None,
            Error::EndDerivativeOrder { order, .. } => Value::Count(*order),
            Error::EndDerivativeDimension { got, .. } => Value::Count(*got),
            Error::RepeatedPoint { point, .. } => Value::Floats(point.clone()),
            Error::NotInSupport { u, .. } => Value::Float(*u),
            Error::EmptySupport { start, end, .. } => Value::Pair(*start, *end),
            Error::NotClampedForEnds { first, last, .. } => Value::Pair(*first, *last),
            Error::ParametersOffDomain { first, last, .. } => Value::Pair(*first, *last),
            Error::NonFiniteAt { value, .. } => Value::Float(*value),
            Error::AllEqual { value, .. } => Value::Float(*value),
            Error::NegativeWeight { value, .. } => Value::Float(*value),
            Error::AllZeroWeights => Value::Float(0.0),
            Error::IllConditioned { condition, .. } => Value::Float(*condition),
            Error::UnknownParametrization { .. } => Value::None,
            Error::CoincidentPoints { point, .. } => Value::Floats(point.clone()),
            Error::MoreControlsThanPoints { n_control, .. } => Value::Count(*n_control),
            Error::ToleranceNotReached { distance, .. } => Value::Float(*distance),
            Error::ResidualNotReached { s, .. } => Value::Float(*s),
            Error::InDirection { source, .. } => source.value(),
            Error::Collinear { point } => Value::Floats(point.clone()),
            Error::Overflow { value, .. } => Value::Float(*value),
            Error::NonFinite { value, .. }
            | Error::Unsorted { value, .. }
            | Error::Multiplicity { value, .. } => Value::Float(*value),
            Error::OutOfDomain { u, .. } => Value::Float(*u),
            Error::KnotsDoNotWrap { shift, .. } => Value::Float(*shift),
            Error::TooFewDistinctKnots { len } => Value::Count(*len),
            Error::KnotCount { got, .. } | Error::LengthMismatch { got, .. } => Value::Count(*got),
            Error::EmptyDomain { start, end, .. } => Value::Pair(*start, *end),
            Error::TooFewKnots { degree, .. } | Error::DegreeTooHigh { degree, .. } => {
                Value::Count(*degree)
            }
            Error::TooLarge { value, .. } => Value::Count(*value),
            Error::EmptyControlPoints | Error::ZeroDimension => Value::Count(0),
            Error::Ragged { len, .. } => Value::Count(*len),
            Error::Dimension { got, .. } => Value::Count(*got),
            Error::IndexOutOfRange { index, .. } => Value::Count(*index),
            Error::PointsDoNotWrap { second, .. } => Value::Floats(second.clone()),
            Error::WeightsDoNotWrap { second, .. } => Value::Float(*second),
            Error::WeightCount { got, .. } => Value::Count(*got),
            Error::WeightNotPositive { value, .. } | Error::WeightsUnequal { value, .. } => {
                Value::Float(*value)
            }
            Error::InvalidDomain { start, end } => Value::Pair(*start, *end),
            Error::TooManyInsertions { times, .. } => Value::Count(*times),
        }
    }
}

impl fmt::Display for Error {
    // The crate's messages as a table, one line per variant where a single `write!`
    // says it: rustfmt would wrap each long arm into a block of the same shape for
    // every variant.
    #[rustfmt::skip]
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite { argument, index, value, .. } => write!(f, "{argument} must be finite: {argument}[{index}] = {value}"),
            Error::Unsorted {
                argument,
                index,
                value,
                previous,
                strict,
                ..
            } => {
                let (rule, op) = if *strict {
                    ("strictly increasing", if value == previous { "=" } else { "<" })
                } else {
                    ("non-decreasing", "<")
                };
                write!(
                    f,
                    "{argument} must be {rule}: {argument}[{index}] = {value} {op} {argument}[{}] = {previous}",
                    index - 1
                )
            }
            Error::TooFewDistinctKnots { len: 0 } => write!(f, "knots must hold at least two distinct values, got no knots"),
            Error::TooFewDistinctKnots { len } => write!(f, "knots must hold at least two distinct values, got {len} knot(s) all equal"),
            Error::KnotCount {
                n_control,
                degree,
                got,
                completed,
            } => {
                let expected = n_control + degree + 1;
                write!(
                    f,
                    "knots must number n_control + degree + 1 = {n_control} + {degree} + 1 = {expected} \
                     (in the notes' notation n + k + 1 with n + 1 = {n_control} control points and order \
                     k = degree + 1 = {}), got {got}",
                    degree + 1
                )?;
                match completed {
                    Some(values) => write!(
                        f,
                        "; with both ends repeated degree + 1 = {} times (clamped) they would fit: {}",
                        degree + 1,
                        numbers(values)
                    ),
                    None => Ok(()),
                }
            }
            Error::Multiplicity { value, index, multiplicity, degree } => write!(f, "knots may repeat at most degree + 1 = {} times: knot {value} (knots[{index}]) appears {multiplicity} times", degree + 1),
            Error::EmptyDomain { start, end, degree, n_control } => write!(f, "knots must give a non-empty domain [knots[{degree}], knots[{n_control}]], got [{start}, {end}]"),
            Error::TooFewKnots { degree, len } => write!(f, "degree {degree} needs at least degree + 2 = {} knots, got {len}", degree.saturating_add(2)),
            Error::DegreeTooHigh { degree, n_control } => write!(f, "degree {degree} needs at least {} control points, got {n_control}", degree.saturating_add(1)),
            Error::TooLarge {
                argument,
                value,
                what,
                needed,
                limit,
                ..
            } => {
                write!(f, "{argument} = {value} is too large: {what} would be ")?;
                if *needed == usize::MAX {
                    write!(f, "more than {}", usize::MAX)?;
                } else {
                    write!(f, "{needed}")?;
                }
                write!(f, ", above the limit of {limit}")
            }
            Error::EmptyControlPoints => write!(f, "control_points must hold at least one point, got none"),
            Error::ZeroDimension => write!(f, "control_points must have at least one coordinate per point, got dimension 0"),
            Error::Ragged { argument, len, dim } => write!(f, "{argument} must hold whole points of dimension {dim}, got {len} values"),
            Error::LengthMismatch { argument, expected, got } => write!(f, "{argument} must have length {expected}, got {got}"),
            Error::OutOfDomain {
                argument,
                u,
                start,
                end,
                extrapolable,
            } => {
                write!(
                    f,
                    "{argument} must lie in the domain [{start}, {end}], got {argument} = {u}"
                )?;
                if *extrapolable {
                    write!(f, " (pass extrapolate=True to evaluate outside)")?;
                }
                Ok(())
            }
            Error::IndexOutOfRange { argument, index, len } => write!(f, "{argument} must lie in 0 .. {}, got {index}", len.saturating_sub(1)),
            Error::PointsDoNotWrap { index, period, degree, first, second } => write!(f, "control_points of a closed curve must wrap: control point {index} must equal control point {} (period {period} points for degree {degree}), got {first:?} and {second:?}", index + period),
            Error::KnotsDoNotWrap { index, period_points, degree, n_control, period, shift } => write!(f, "knots of a closed curve must wrap: knots[{}] - knots[{index}] must equal the period knots[{n_control}] - knots[{degree}] = {period}, got {shift}", index + period_points),
            Error::WeightsDoNotWrap { index, period, degree, first, second } => write!(f, "weights of a closed curve must wrap: weights[{index}] must equal weights[{}] (period {period} points for degree {degree}), got {first} and {second}", index + period),
            Error::WeightCount { n_control, got } => write!(f, "weights must hold one weight per control point: n_control = {n_control}, got {got} weights"),
            Error::WeightNotPositive { index, value } => write!(f, "weights must be positive: weights[{index}] = {value} (a zero weight drops the point, a negative one can put a pole on the curve)"),
            Error::WeightsUnequal { index, value, first } => write!(f, "weights must all be equal for the curve to be a B-spline: weights[{index}] = {value} != weights[0] = {first}"),
            Error::InvalidDomain { start, end } => write!(f, "domain must be (start, end) with finite start < end, got ({start}, {end})"),
            Error::Dimension { argument, min, got, purpose, .. } => write!(f, "{argument} must have dimension at least {min} {purpose}, got dimension {got}"),
            Error::TooManyInsertions { u, degree, multiplicity, times } => write!(f, "times must keep the multiplicity of u = {u} at most degree = {degree}: it is {multiplicity}, so at most {} more insertion(s), got times = {times}", degree.saturating_sub(*multiplicity)),
            Error::DegreeTooLow { argument, degree, min, purpose } => {
                if *argument == "degree" {
                    write!(f, "degree must be at least {min} {purpose}, got {degree}")
                } else {
                    write!(f, "{argument} must have degree at least {min} {purpose}, got degree {degree}")
                }
            }
            Error::ReductionExceedsTol { degree, bound, tol } => {
                match degree {
                    Some(p) => write!(f, "tol is exceeded: reducing degree {p} to {} moves the curve by up to {bound:e}, tol = {tol:e}", p.saturating_sub(1)),
                    None => write!(f, "tol is exceeded: reducing the rational curve moves it by up to {bound:e}, tol = {tol:e}"),
                }
            }
            Error::Empty { argument, item, .. } => write!(f, "{argument} must hold at least one {item}, got none"),
            Error::Incompatible { argument, index, degree, dim, got_degree, got_dim } => {
                match index {
                    Some(i) => write!(f, "{argument} must share degree {degree} and dimension {dim}: {argument}[{i}] has degree {got_degree} and dimension {got_dim}"),
                    None => write!(f, "{argument} must have this curve's degree {degree} and dimension {dim}, got degree {got_degree} and dimension {got_dim} (elevate the lower degree first)"),
                }
            }
            Error::Gap { argument, index, end, start, gap, tol } => {
                match index {
                    Some(i) => write!(f, "{argument} must meet end to start within tol = {tol}: {argument}[{}] ends at {end:?}, {argument}[{i}] starts at {start:?} (gap {gap})", i - 1),
                    None => write!(f, "{argument} must start where this curve ends, within tol = {tol}: {end:?} vs {start:?} (gap {gap})"),
                }
            }
            Error::SeamGap { order: 0, gap, tol, .. } => write!(f, "curve must end where it starts to be closed, within tol = {tol}: |C(end) - C(start)| = {gap}"),
            Error::SeamGap { order, continuity, gap, tol } => write!(f, "curve's derivatives of order {order} must agree at its ends to close it with continuity {continuity}: |C^({order})(end) - C^({order})(start)| = {gap}, and removing the seam knot would move the curve by more than tol = {tol} (ask for continuity {} or a larger tol)", order - 1),
            Error::ClosedUnsupported { operation } => write!(f, "curve must not be closed: {operation} of closed curves is not supported"),
            Error::NotInside { argument, value, start, end, purpose, .. } => write!(f, "{argument} must lie strictly inside the domain ({start}, {end}) {purpose}, got {value}"),
            Error::BadInterval { start, end, u0, u1 } => write!(f, "(u0, u1) must satisfy {start} <= u0 < u1 <= {end}, got ({u0}, {u1})"),
            Error::NotAKnot { u } => write!(f, "u must be a knot to be removed: {u} is not among the knots"),
            Error::NotPositive { argument, value, zero_allowed } => {
                let rule = if *zero_allowed { "non-negative" } else { "positive" };
                write!(f, "{argument} must be {rule} and finite, got {argument} = {value}")
            }
            Error::Unrepresentable { argument, what, value, .. } => write!(f, "{argument} {what}: got {value:e}, beyond the largest float64 {:e}", f64::MAX),
            Error::BelowRounding { argument, value, floor, reason } => write!(f, "{argument} must be at least {floor:e} for this curve ({reason}), got {argument} = {value:e}"),
            Error::KnotsMerge { operation, first, second, image } => write!(f, "curve cannot be {operation} in float64: its distinct knots {first:e} and {second:e} both become {image:e}"),
            Error::DimensionNot { argument, allowed, got, purpose } => {
                let want: Vec<String> = allowed.iter().map(|d| format!("{d}-D")).collect();
                write!(f, "{argument} must be {} {purpose}, got dimension {got}", want.join(" or "))
            }
            Error::DimensionMismatch { argument, expected, got, purpose } => write!(f, "{argument} must have dimension {expected} {purpose}, got dimension {got}"),
            Error::AxesDependent { x, y, rule } => {
                match rule {
                    ConicAxes::Zero => write!(f, "(x_axis, y_axis) must be non-zero vectors, got {x:?} and {y:?}"),
                    ConicAxes::Dependent => write!(f, "(x_axis, y_axis) must be linearly independent vectors to span the conic's plane, got {x:?} and {y:?}"),
                    ConicAxes::NotPerpendicular(cos) => write!(f, "(x_axis, y_axis) must be perpendicular, got {x:?} and {y:?} with cos(angle) = {cos:e} (the general elliptic arc takes any two independent vectors)"),
                }
            }
            Error::BadSweep { start, end, sweep } => write!(f, "end must differ from start by a sweep 0 < |end - start| <= 2 pi, got start = {start}, end = {end} (sweep {sweep})"),
            Error::DerivativeOverflow { u, order, what } => write!(f, "u must be a parameter where the curve's derivatives fit in float64 to give its {what}: at u = {u:?} its derivative of order {order} overflows (beyond {:e}: knots this close together or coordinates this large)", f64::MAX),
            Error::PoleAt { u, w } => write!(f, "u must give a positive weight w(u) to project the rational curve, got w({u}) = {w} (the extrapolated denominator reaches zero)"),
            Error::LiesAlong { what, start, end, tol } => write!(f, "curve must not lie along the {what} (infinitely many intersections): it does on [{start}, {end}] within tol = {tol}"),
            Error::Coincide { u, v, tol } => write!(f, "other must not coincide with the curve along a stretch (infinitely many intersections): the curves stay within tol = {tol} of each other near u = {u}, v = {v}"),
            Error::ZeroVector { argument, value } => write!(f, "{argument} must be a non-zero vector, got {value:?}"),
            Error::Degenerate { u, size, what, curvature } => {
                if *curvature {
                    write!(f, "u must be a point of non-zero curvature for the {what}: |C' x C''| = {size:e} at u = {u} (the curve is straight there: the {what} is undefined)")
                } else {
                    write!(f, "u must be a point of non-zero speed for the {what}: |C'(u)| = {size:e} at u = {u} (a cusp or a stationary point: the {what} is undefined there)")
                }
            }
            Error::LengthOutOfRange { index, value, total } => write!(f, "s must lie in [0, length] = [0, {total}], got s[{index}] = {value}"),
            Error::NotOneSegment { index, segments } => write!(f, "curves must each be a single rational Bezier segment: curves[{index}] has {segments} segments"),
            Error::TooSmall { argument, min, got, purpose, .. } => write!(f, "{argument} must be at least {min} {purpose}, got {got}"),
            Error::TooFew { argument, min, got, purpose, .. } => write!(f, "{argument} must number at least {min} {purpose}, got {got}"),
            Error::TooFewForDegree { degree, min, got, what, noun } => write!(f, "points are too few for {what} of degree {degree}: it needs at least {min} {noun}, got {got}"),
            Error::TooFewConditions { degree, points, derivatives } => write!(f, "points are too few for degree {degree}: it needs at least {} conditions, got {points} point(s) and {derivatives} end derivative(s)", degree + 1),
            Error::TooManyEndDerivatives { degree, start, end } => write!(f, "end_derivatives may number at most degree - 1 = {} per end with automatic knots, got {start} at the start and {end} at the end (pass knots to prescribe up to degree)", degree.saturating_sub(1)),
            Error::OptionConflict { argument, reason, .. } => write!(f, "{argument} {reason}"),
            Error::EndDerivativeOrder { which, order, degree, repeated } => {
                if *repeated {
                    write!(f, "end_derivatives at the {which} must give each order once, got order {order} twice")
                } else {
                    write!(f, "end_derivatives at the {which} must have orders 1 ..= degree = {degree}, got order {order}")
                }
            }
            Error::EndDerivativeDimension { which, order, expected, got } => write!(f, "end_derivatives at the {which} must have dimension {expected} like the points, got {got} value(s) for order {order}"),
            Error::RepeatedPoint { index, previous, point, closed } => {
                if *closed {
                    write!(f, "points of a closed curve must be given once each: points[{index}] repeats points[{previous}] = {point:?} (the curve returns to points[0] by itself; a repeat is a duplicate parameter). Drop the last point")
                } else {
                    write!(f, "points must not repeat consecutively: points[{index}] = points[{previous}] = {point:?} get the same parameter (duplicate parameters make the interpolation system singular). Drop the repeat or use parametrization=\"uniform\"")
                }
            }
            Error::NotInSupport { point, u, basis, degree, start, end } => write!(f, "knots must satisfy the Schoenberg-Whitney condition: point {point}'s parameter u = {u} must lie inside the support (knots[{basis}], knots[{}]) = ({start}, {end}) of basis function {basis}, or the interpolation system is singular", basis + degree + 1),
            Error::EmptySupport { basis, degree, start, end, what } => write!(f, "knots must satisfy the Schoenberg-Whitney condition for these parameters: no parameter is left for basis function {basis}, whose support is (knots[{basis}], knots[{}]) = ({start}, {end}) ({what}); the system would be singular. Put fewer knots where the data are sparse, or use the default knots", basis + degree + 1),
            Error::NotClampedForEnds { degree, n, first, at_degree, at_n, last } => write!(f, "knots must be clamped (both ends repeated degree + 1 = {} times) to fix the end points, got knots[0] = {first} and knots[{degree}] = {at_degree}, knots[{n}] = {at_n} and knots[{}] = {last}", degree + 1, n + degree),
            Error::ParametersOffDomain { start, end, first, last, ends, degree, n_control } => {
                if *ends {
                    write!(f, "parameters must start and end at the domain [{start}, {end}] to fix the end points, got [{first}, {last}]")
                } else {
                    write!(f, "knots must have a domain [knots[{degree}], knots[{n_control}]] = [{start}, {end}] that holds every parameter, got parameters in [{first}, {last}]")
                }
            }
            Error::NonFiniteAt { argument, row, col, value } => write!(f, "{argument} must be finite: {argument}[{row}][{col}] = {value}"),
            Error::AllEqual { argument, len, value } => write!(f, "{argument} must not all be equal, got all {len} = {value}"),
            Error::NegativeWeight { index, value } => write!(f, "weights must be non-negative: weights[{index}] = {value}"),
            Error::AllZeroWeights => write!(f, "weights must not all be zero"),
            Error::IllConditioned { system, condition, limit, cause } => write!(f, "points give an ill-conditioned {system} system (condition estimate {condition:.3e} > {limit:e}): {cause}; the curve would not be trustworthy"),
            Error::UnknownParametrization { got } => write!(f, "parametrization must be \"chord\", \"centripetal\", \"uniform\" or an array of parameters, got {got:?}"),
            Error::CoincidentPoints { len, point } => write!(f, "points must not all coincide: all {len} points equal {point:?}, so the polygon has length 0"),
            Error::MoreControlsThanPoints { n_control, points } => write!(f, "n_control must not exceed the number of points for a least-squares fit: n_control = {n_control} > {points} points"),
            Error::Overflow { argument, index, value } => write!(f, "{argument} maps the control points beyond the largest float: control_points[{index}] would be {value}"),
            Error::ToleranceNotReached { tol, index, distance } => write!(f, "tol = {tol} is not reached: the closest fit leaves point {index} at distance {distance:.6e} (repeated parameters with different points cannot be interpolated)"),
            Error::Collinear { point } => write!(f, "p0, p1 = {point:?} and p2 must not lie on one line (no circle passes through them)"),
            Error::InDirection { argument, direction, source } => write!(f, "{argument} (the surface's {direction} direction): {source}"),
            Error::ResidualNotReached { s, rss, knots } => write!(f, "s = {s:e} is not reached: with {knots} knots the residual is {rss:e} (allow more knots with max_knots, or ask for a larger s)"),
        }
    }
}

impl std::error::Error for Error {}

/// What is wrong with a conic's axes ([`Error::AxesDependent`]).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub enum ConicAxes {
    /// One of them is the zero vector.
    Zero,
    /// They do not span a plane.
    Dependent,
    /// They are not perpendicular (the cosine of their angle).
    NotPerpendicular(f64),
}

/// Numbers as a reader writes them, `[0, 0, 1, 2.5]` (`f64`'s `Display`, no `.0`).
fn numbers(values: &[f64]) -> String {
    let items: Vec<String> = values.iter().map(|v| v.to_string()).collect();
    format!("[{}]", items.join(", "))
}
