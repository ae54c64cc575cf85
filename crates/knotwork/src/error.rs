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
    /// Any other violated rule: `argument` must satisfy `rule`.
    Invalid {
        /// The argument's name.
        argument: &'static str,
        /// The rule with the values, as a sentence fragment.
        rule: String,
        /// Which class the error belongs to.
        kind: ErrorKind,
    },
}

impl Error {
    /// This error as raised by a call that takes `extrapolate` (`offered`) or not: an
    /// out-of-domain parameter's message names the way out only where there is one.
    /// Other errors are unchanged.
    pub fn offering_extrapolation(self, offered: bool) -> Error {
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
            | Error::Dimension { kind, .. }
            | Error::Invalid { kind, .. } => *kind,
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
            Error::InvalidDomain { .. } => ErrorKind::Parameter,
            Error::DegreeTooHigh { .. } | Error::TooFewKnots { .. } => ErrorKind::Degree,
            Error::EmptyControlPoints | Error::ZeroDimension => ErrorKind::ControlPoint,
            Error::Ragged { .. } | Error::LengthMismatch { .. } => ErrorKind::Shape,
            Error::OutOfDomain { .. } => ErrorKind::Domain,
            Error::IndexOutOfRange { .. } => ErrorKind::Parameter,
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
            | Error::IndexOutOfRange { argument, .. }
            | Error::Invalid { argument, .. } => argument,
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
            Error::NonFinite { .. } => "finite",
            Error::Unsorted { strict: false, .. } => "non_decreasing",
            Error::Unsorted { strict: true, .. } => "increasing",
            Error::TooFewDistinctKnots { .. } => "distinct_values",
            Error::KnotCount { .. } => "knot_count",
            Error::Multiplicity { .. } => "multiplicity",
            Error::EmptyDomain { .. } => "non_empty_domain",
            Error::TooFewKnots { .. } => "enough_knots",
            Error::DegreeTooHigh { .. } => "enough_control_points",
            Error::TooLarge { .. } => "size_limit",
            Error::EmptyControlPoints => "non_empty",
            Error::ZeroDimension | Error::Dimension { .. } => "dimension",
            Error::Ragged { .. } => "whole_points",
            Error::LengthMismatch { .. } => "length",
            Error::OutOfDomain { .. } => "in_domain",
            Error::IndexOutOfRange { .. } => "index_range",
            Error::PointsDoNotWrap { .. }
            | Error::KnotsDoNotWrap { .. }
            | Error::WeightsDoNotWrap { .. } => "periodic",
            Error::WeightCount { .. } => "one_per_control_point",
            Error::WeightNotPositive { .. } => "positive",
            Error::WeightsUnequal { .. } => "all_equal",
            Error::InvalidDomain { .. } => "finite_increasing_pair",
            Error::TooManyInsertions { .. } => "multiplicity",
            Error::Invalid { .. } => "invalid",
        }
    }

    /// The offending value (`.value` in Python).
    pub fn value(&self) -> Value {
        match self {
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
            Error::Invalid { .. } => Value::None,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite {
                argument,
                index,
                value,
                ..
            } => write!(
                f,
                "{argument} must be finite: {argument}[{index}] = {value}"
            ),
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
            Error::TooFewDistinctKnots { len: 0 } => {
                write!(f, "knots must hold at least two distinct values, got no knots")
            }
            Error::TooFewDistinctKnots { len } => write!(
                f,
                "knots must hold at least two distinct values, got {len} knot(s) all equal"
            ),
            Error::KnotCount {
                n_control,
                degree,
                got,
            } => {
                let expected = n_control + degree + 1;
                write!(
                    f,
                    "knots must number n_control + degree + 1 = {n_control} + {degree} + 1 = {expected} \
                     (in the notes' notation n + k + 1 with n + 1 = {n_control} control points and order \
                     k = degree + 1 = {}), got {got}",
                    degree + 1
                )
            }
            Error::Multiplicity {
                value,
                index,
                multiplicity,
                degree,
            } => write!(
                f,
                "knots may repeat at most degree + 1 = {} times: knot {value} (knots[{index}]) appears {multiplicity} times",
                degree + 1
            ),
            Error::EmptyDomain {
                start,
                end,
                degree,
                n_control,
            } => write!(
                f,
                "knots must give a non-empty domain [knots[{degree}], knots[{n_control}]], got [{start}, {end}]"
            ),
            Error::TooFewKnots { degree, len } => write!(
                f,
                "degree {degree} needs at least degree + 2 = {} knots, got {len}",
                degree.saturating_add(2)
            ),
            Error::DegreeTooHigh { degree, n_control } => write!(
                f,
                "degree {degree} needs at least {} control points, got {n_control}",
                degree.saturating_add(1)
            ),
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
            Error::EmptyControlPoints => {
                write!(f, "control_points must hold at least one point, got none")
            }
            Error::ZeroDimension => write!(
                f,
                "control_points must have at least one coordinate per point, got dimension 0"
            ),
            Error::Ragged { argument, len, dim } => write!(
                f,
                "{argument} must hold whole points of dimension {dim}, got {len} values"
            ),
            Error::LengthMismatch {
                argument,
                expected,
                got,
            } => write!(f, "{argument} must have length {expected}, got {got}"),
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
            Error::IndexOutOfRange {
                argument,
                index,
                len,
            } => write!(
                f,
                "{argument} must lie in 0 .. {}, got {index}",
                len.saturating_sub(1)
            ),
            Error::PointsDoNotWrap {
                index,
                period,
                degree,
                first,
                second,
            } => write!(
                f,
                "control_points of a closed curve must wrap: control point {index} must equal control point {} \
                 (period {period} points for degree {degree}), got {first:?} and {second:?}",
                index + period
            ),
            Error::KnotsDoNotWrap {
                index,
                period_points,
                degree,
                n_control,
                period,
                shift,
            } => write!(
                f,
                "knots of a closed curve must wrap: knots[{}] - knots[{index}] must equal the period \
                 knots[{n_control}] - knots[{degree}] = {period}, got {shift}",
                index + period_points
            ),
            Error::WeightsDoNotWrap {
                index,
                period,
                degree,
                first,
                second,
            } => write!(
                f,
                "weights of a closed curve must wrap: weights[{index}] must equal weights[{}] (period \
                 {period} points for degree {degree}), got {first} and {second}",
                index + period
            ),
            Error::WeightCount { n_control, got } => write!(
                f,
                "weights must hold one weight per control point: n_control = {n_control}, got \
                 {got} weights"
            ),
            Error::WeightNotPositive { index, value } => write!(
                f,
                "weights must be positive: weights[{index}] = {value} (a zero weight drops the \
                 point, a negative one can put a pole on the curve)"
            ),
            Error::WeightsUnequal {
                index,
                value,
                first,
            } => write!(
                f,
                "weights must all be equal for the curve to be a B-spline: weights[{index}] = \
                 {value} != weights[0] = {first}"
            ),
            Error::InvalidDomain { start, end } => write!(
                f,
                "domain must be (start, end) with finite start < end, got ({start}, {end})"
            ),
            Error::Dimension {
                argument,
                min,
                got,
                purpose,
                ..
            } => write!(
                f,
                "{argument} must have dimension at least {min} {purpose}, got dimension {got}"
            ),
            Error::TooManyInsertions {
                u,
                degree,
                multiplicity,
                times,
            } => write!(
                f,
                "times must keep the multiplicity of u = {u} at most degree = {degree}: it is \
                 {multiplicity}, so at most {} more insertion(s), got times = {times}",
                degree.saturating_sub(*multiplicity)
            ),
            Error::Invalid { argument, rule, .. } => write!(f, "{argument} {rule}"),
        }
    }
}

impl std::error::Error for Error {}

impl Error {
    /// Shorthand for [`Error::Invalid`].
    pub fn invalid(argument: &'static str, kind: ErrorKind, rule: impl Into<String>) -> Self {
        Error::Invalid {
            argument,
            rule: rule.into(),
            kind,
        }
    }
}
