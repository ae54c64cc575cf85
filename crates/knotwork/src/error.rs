//! The one error type of knotwork.
//!
//! Every variant carries the values that broke the rule, so that its message can
//! name the argument, the rule and the values (see `DESIGN.md`). The Python binding
//! maps [`Error::kind`] onto the exception class of the same name in
//! `knotwork.errors`.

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

/// Everything that can be wrong with the input of a knotwork operation.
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
    },
    /// `knots[index] < knots[index - 1]`.
    KnotsDecreasing {
        /// Index of the smaller knot.
        index: usize,
        /// `knots[index]`.
        value: f64,
        /// `knots[index - 1]`.
        previous: f64,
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
    /// The degree needs more control points than given.
    DegreeTooHigh {
        /// Degree asked for.
        degree: usize,
        /// Number of control points given.
        n_control: usize,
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
    /// A closed (periodic) curve whose knots or control points do not wrap.
    NotPeriodic {
        /// What does not wrap.
        detail: String,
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
            Error::NonFinite { argument, .. } => kind_of_argument(argument),
            Error::KnotsDecreasing { .. }
            | Error::TooFewDistinctKnots { .. }
            | Error::KnotCount { .. }
            | Error::Multiplicity { .. }
            | Error::EmptyDomain { .. }
            | Error::NotPeriodic { .. } => ErrorKind::Knot,
            Error::DegreeTooHigh { .. } => ErrorKind::Degree,
            Error::EmptyControlPoints | Error::ZeroDimension => ErrorKind::ControlPoint,
            Error::Ragged { .. } | Error::LengthMismatch { .. } => ErrorKind::Shape,
            Error::OutOfDomain { .. } => ErrorKind::Domain,
            Error::IndexOutOfRange { .. } => ErrorKind::Parameter,
            Error::Invalid { kind, .. } => *kind,
        }
    }

    /// Shorthand for [`Error::Invalid`].
    pub fn invalid(argument: &'static str, kind: ErrorKind, rule: impl Into<String>) -> Self {
        Error::Invalid {
            argument,
            rule: rule.into(),
            kind,
        }
    }
}

fn kind_of_argument(argument: &str) -> ErrorKind {
    match argument {
        "knots" => ErrorKind::Knot,
        "control_points" => ErrorKind::ControlPoint,
        "weights" => ErrorKind::Weight,
        "u" => ErrorKind::Parameter,
        _ => ErrorKind::Parameter,
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite {
                argument,
                index,
                value,
            } => write!(
                f,
                "{argument} must be finite: {argument}[{index}] = {value}"
            ),
            Error::KnotsDecreasing {
                index,
                value,
                previous,
            } => write!(
                f,
                "knots must be non-decreasing: knots[{index}] = {value} < knots[{}] = {previous}",
                index - 1
            ),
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
            Error::DegreeTooHigh { degree, n_control } => write!(
                f,
                "degree {degree} needs at least {} control points, got {n_control}",
                degree + 1
            ),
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
            Error::NotPeriodic { detail } => write!(f, "a closed curve must wrap: {detail}"),
            Error::Invalid { argument, rule, .. } => write!(f, "{argument} {rule}"),
        }
    }
}

impl std::error::Error for Error {}

/// Checks that every value of `values` is finite.
pub(crate) fn check_finite(argument: &'static str, values: &[f64]) -> Result<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(Error::NonFinite {
            argument,
            index,
            value: values[index],
        }),
        None => Ok(()),
    }
}
