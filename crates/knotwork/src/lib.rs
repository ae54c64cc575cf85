//! # knotwork
//!
//! Bezier, B-spline and NURBS curves: exact where it must be, fast, and able to
//! explain every step. The mathematics follows the lecture notes "Bezier vs B-Spline"
//! and Piegl & Tiller, *The NURBS Book* (2nd ed.); each kernel cites its algorithm.
//!
//! ```
//! use knotwork::prelude::*;
//!
//! // A clamped cubic on five points (knots 0,0,0,0,1,2,2,2,2: the notes' eq. (1.3)).
//! let curve = BSpline::clamped(
//!     vec![0., 0., 1., 2., 2., 2., 3., 0., 4., 1.], 2, 3, KnotDomain::Standard,
//! )?;
//! assert_eq!(curve.knots().values(), &[0., 0., 0., 0., 1., 2., 2., 2., 2.]);
//! // Clamped curves interpolate their end points, also at the last knot.
//! assert_eq!(curve.point(2.0)?, vec![4.0, 1.0]);
//!
//! // Bezier curves, and every level of de Casteljau's construction.
//! let bez = Bezier::new(vec![0., 0., 1., 2., 3., 0.], 2)?;
//! let levels = bez.de_casteljau(0.25, Extrapolate::No)?;
//! assert_eq!(levels.len(), 3);
//! # Ok::<(), knotwork::Error>(())
//! ```

pub mod basis;
pub mod bezier;
pub mod bspline;
pub mod error;
pub mod fit;
#[doc(hidden)]
pub mod force;
pub mod geometry;
pub mod knots;
pub mod nurbs;
pub mod options;
mod points;
mod span_lookup;
pub mod surface;
pub mod threads;
pub mod validate;
mod wide;
pub mod wrap;

/// The crate's README, whose examples run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

pub use bezier::{Bezier, BezierPiece};
pub use bspline::{BSpline, DeBoorNet};
pub use error::{Error, ErrorKind, Result, Value};
pub use knots::KnotVector;
pub use options::{Breaks, Extrapolate, ExtrapolateIntegral, KnotDomain, ParamRange, Weights};

/// One import for the common types: `use knotwork::prelude::*;`.
pub mod prelude {
    pub use crate::geometry::{CurveGeometry, ParamCurve};
    pub use crate::nurbs::Nurbs;
    pub use crate::{
        BSpline, Bezier, Breaks, Error, Extrapolate, KnotDomain, KnotVector, ParamRange, Result,
        Weights,
    };
}
