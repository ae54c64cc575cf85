//! Tensor-product surfaces `S(u, v) = sum_i sum_j N_{i,p}(u) N_{j,q}(v) P_{i,j}` (The
//! NURBS Book, eq. (3.11)), rational where weights are given (eq. (4.15)):
//! `S = sum N_i N_j w_ij P_ij / sum N_i N_j w_ij`.
//!
//! One type, [`Surface`], holds every kind: a B-spline surface, a NURBS surface (with
//! weights) and a Bezier patch (clamped knots, one span in each direction). The control
//! net is a flat `(n_u, n_v, dim)` buffer, row `i` being the points `P_{i,0..n_v}`; the
//! u direction runs down the rows, the v direction along them.
//!
//! - `eval`: points and partial derivatives on grids and at scattered pairs (A3.5,
//!   A3.6; A4.3, A4.4 for rational surfaces).
//!
//! Every rule of the curves applies in each direction; an error there names the
//! surface's argument (`knots_u`, `degree_v`, `v`...) through [`Error::InDirection`].

mod eval;

use crate::bspline::BSpline;
use crate::error::{Error, ErrorKind, Result};
use crate::knots::KnotVector;
use crate::validate;

pub use eval::{check_order, MAX_ORDER};

/// One of the two parameter directions of a surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Direction {
    /// The first parameter, down the rows of the control net.
    U,
    /// The second parameter, along the rows.
    V,
}

impl Direction {
    /// `"u"` or `"v"`.
    pub fn name(self) -> &'static str {
        match self {
            Direction::U => "u",
            Direction::V => "v",
        }
    }

    fn index(self) -> usize {
        match self {
            Direction::U => 0,
            Direction::V => 1,
        }
    }

    /// The surface's name of a curve argument in this direction.
    fn argument(self, curve_argument: &'static str) -> &'static str {
        match (self, curve_argument) {
            (Direction::U, "knots") => "knots_u",
            (Direction::V, "knots") => "knots_v",
            (Direction::U, "degree") => "degree_u",
            (Direction::V, "degree") => "degree_v",
            (Direction::U, "u") => "u",
            (Direction::V, "u") => "v",
            (_, "control_points") => "control_net",
            (_, other) => other,
        }
    }

    /// A curve's error `e` as this direction's error of a surface.
    pub fn error(self, e: Error) -> Error {
        Error::InDirection {
            argument: self.argument(e.argument()),
            direction: self.name(),
            source: Box::new(e),
        }
    }
}

/// A control net: `n_u * n_v` points of dimension `dim`, flat, row-major
/// `(n_u, n_v, dim)`.
#[derive(Debug, Clone, PartialEq)]
pub struct Net {
    values: Vec<f64>,
    n_u: usize,
    n_v: usize,
    dim: usize,
}

impl Net {
    /// Validates the net: non-empty in each axis, `n_u * n_v * dim` finite values.
    pub fn new(values: Vec<f64>, n_u: usize, n_v: usize, dim: usize) -> Result<Net> {
        for (axis, n) in [("n_u", n_u), ("n_v", n_v), ("dim", dim)] {
            if n == 0 {
                return Err(Error::TooSmall {
                    argument: "control_net",
                    min: 1,
                    got: 0,
                    purpose: match axis {
                        "n_u" => "point along u (control_net.shape[0])",
                        "n_v" => "point along v (control_net.shape[1])",
                        _ => "coordinate (control_net.shape[2])",
                    },
                    kind: ErrorKind::ControlPoint,
                });
            }
        }
        let expected = validate::values_for(
            "control_net",
            n_u,
            "the number of control-net values",
            &[n_u, n_v, dim],
        )?;
        if values.len() != expected {
            return Err(Error::LengthMismatch {
                argument: "control_net",
                expected,
                got: values.len(),
            });
        }
        validate::finite("control_net", ErrorKind::ControlPoint, &values)?;
        Ok(Net {
            values,
            n_u,
            n_v,
            dim,
        })
    }

    /// The values, flat `(n_u, n_v, dim)`.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// `(n_u, n_v, dim)`.
    pub fn shape(&self) -> (usize, usize, usize) {
        (self.n_u, self.n_v, self.dim)
    }

    /// The net with u and v exchanged: `(n_v, n_u, dim)`.
    pub fn transposed(&self) -> Net {
        Net {
            values: transpose(&self.values, self.n_u, self.n_v, self.dim),
            n_u: self.n_v,
            n_v: self.n_u,
            dim: self.dim,
        }
    }
}

/// `(rows, cols, width)` values as `(cols, rows, width)`.
fn transpose(values: &[f64], rows: usize, cols: usize, width: usize) -> Vec<f64> {
    let mut out = Vec::with_capacity(values.len());
    for j in 0..cols {
        for i in 0..rows {
            out.extend_from_slice(&values[(i * cols + j) * width..][..width]);
        }
    }
    out
}

/// A tensor-product B-spline or NURBS surface of degrees `(p, q)` on knots
/// `(knots_u, knots_v)` over a validated control net, optionally rational and
/// optionally closed (periodic) in either direction.
#[derive(Debug, Clone, PartialEq)]
pub struct Surface {
    knots: [KnotVector; 2],
    degree: [usize; 2],
    net: Net,
    weights: Option<Vec<f64>>,
    /// What evaluation sums: the net itself, or for a rational surface the weighted
    /// points `(w P, w)`, `(n_u, n_v, dim + 1)` (eq. (4.16)).
    homogeneous: Vec<f64>,
    periodic: [bool; 2],
}

impl Surface {
    /// A B-spline surface: `knots_u` must number `n_u + degree_u + 1` with the curves'
    /// rules, and so in v.
    ///
    /// ```
    /// use knotwork::KnotVector;
    /// use knotwork::surface::{Net, Surface};
    /// // The bilinear patch through (0,0,0), (0,1,0), (1,0,0), (1,1,1).
    /// let k = KnotVector::new(vec![0., 0., 1., 1.])?;
    /// let net = Net::new(vec![0., 0., 0., 0., 1., 0., 1., 0., 0., 1., 1., 1.], 2, 2, 3)?;
    /// let s = Surface::new(k.clone(), k, net, 1, 1)?;
    /// assert_eq!(s.point(0.5, 0.5)?, vec![0.5, 0.5, 0.25]);
    /// # Ok::<(), knotwork::Error>(())
    /// ```
    pub fn new(
        knots_u: KnotVector,
        knots_v: KnotVector,
        net: Net,
        degree_u: usize,
        degree_v: usize,
    ) -> Result<Surface> {
        knots_u
            .check_for(degree_u, net.n_u)
            .map_err(|e| Direction::U.error(e))?;
        knots_v
            .check_for(degree_v, net.n_v)
            .map_err(|e| Direction::V.error(e))?;
        let homogeneous = net.values.clone();
        Ok(Surface {
            knots: [knots_u, knots_v],
            degree: [degree_u, degree_v],
            net,
            weights: None,
            homogeneous,
            periodic: [false, false],
        })
    }

    /// A NURBS surface: [`Surface::new`] with one finite, positive weight per control
    /// point, flat `(n_u, n_v)`.
    pub fn rational(
        knots_u: KnotVector,
        knots_v: KnotVector,
        net: Net,
        weights: Vec<f64>,
        degree_u: usize,
        degree_v: usize,
    ) -> Result<Surface> {
        let mut s = Surface::new(knots_u, knots_v, net, degree_u, degree_v)?;
        validate::weights(&weights, s.net.n_u * s.net.n_v)?;
        s.homogeneous = weighted(&s.net, &weights)?;
        s.weights = Some(weights);
        Ok(s)
    }

    /// This surface closed in `direction`: evaluation wraps that parameter into its
    /// domain. As for a closed curve ([`BSpline::new_periodic`]), the first `degree`
    /// rows of the net (and of the weights) along `direction` must equal the last
    /// `degree`, and the knot spacing must repeat with the period.
    pub fn closed_in(mut self, direction: Direction) -> Result<Surface> {
        let d = direction;
        let (rows, width, points, weights) = self.rows_along(d);
        let knots = self.knots[d.index()].clone();
        let p = self.degree[d.index()];
        BSpline::new_periodic(knots.clone(), points, width, p).map_err(|e| d.error(e))?;
        if let Some(w) = weights {
            BSpline::new_periodic(knots, w, rows, p).map_err(|e| d.error(weights_error(e)))?;
        }
        self.periodic[d.index()] = true;
        Ok(self)
    }

    /// The net's rows along `d` (rows of the net for u, of its transpose for v): the
    /// number of points in a row, the values in a row, the points and the weights.
    fn rows_along(&self, d: Direction) -> (usize, usize, Vec<f64>, Option<Vec<f64>>) {
        let (n_u, n_v, dim) = self.net.shape();
        match d {
            Direction::U => (
                n_v,
                n_v * dim,
                self.net.values.clone(),
                self.weights.clone(),
            ),
            Direction::V => (
                n_u,
                n_u * dim,
                transpose(&self.net.values, n_u, n_v, dim),
                self.weights.as_ref().map(|w| transpose(w, n_u, n_v, 1)),
            ),
        }
    }

    /// The surface with u and v exchanged: `T(v, u) = S(u, v)`.
    pub fn transposed(&self) -> Surface {
        let (n_u, n_v, _) = self.net.shape();
        let width = self.homogeneous.len() / (n_u * n_v);
        Surface {
            knots: [self.knots[1].clone(), self.knots[0].clone()],
            degree: [self.degree[1], self.degree[0]],
            net: self.net.transposed(),
            weights: self.weights.as_ref().map(|w| transpose(w, n_u, n_v, 1)),
            homogeneous: transpose(&self.homogeneous, n_u, n_v, width),
            periodic: [self.periodic[1], self.periodic[0]],
        }
    }

    /// The knots in `direction`.
    pub fn knots(&self, direction: Direction) -> &KnotVector {
        &self.knots[direction.index()]
    }

    /// The degree in `direction`.
    pub fn degree(&self, direction: Direction) -> usize {
        self.degree[direction.index()]
    }

    /// The number of control points along `direction`.
    pub fn n_control(&self, direction: Direction) -> usize {
        match direction {
            Direction::U => self.net.n_u,
            Direction::V => self.net.n_v,
        }
    }

    /// The dimension of the points.
    pub fn dim(&self) -> usize {
        self.net.dim
    }

    /// The control net.
    pub fn net(&self) -> &Net {
        &self.net
    }

    /// The weights, flat `(n_u, n_v)`, of a rational surface.
    pub fn weights(&self) -> Option<&[f64]> {
        self.weights.as_deref()
    }

    /// Whether the surface is closed in `direction`.
    pub fn is_periodic(&self, direction: Direction) -> bool {
        self.periodic[direction.index()]
    }

    /// The domain `[knots[degree], knots[n_control]]` in `direction`.
    pub fn domain(&self, direction: Direction) -> (f64, f64) {
        let t = self.knots[direction.index()].values();
        let p = self.degree[direction.index()];
        (t[p], t[self.n_control(direction)])
    }
}

/// The weighted points `(w P, w)` of `net`; an error if a product overflows.
fn weighted(net: &Net, weights: &[f64]) -> Result<Vec<f64>> {
    let d = net.dim;
    let mut out = Vec::with_capacity(weights.len() * (d + 1));
    for (p, &w) in net.values.chunks_exact(d).zip(weights) {
        out.extend(p.iter().map(|x| w * x));
        out.push(w);
    }
    match out.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(Error::Overflow {
            argument: "weights",
            index: i / (d + 1) * d + i % (d + 1),
            value: out[i],
        }),
        None => Ok(out),
    }
}

/// The weight rows' wrap error (found as points of a curve of weights) as the weights'.
fn weights_error(e: Error) -> Error {
    match e {
        Error::PointsDoNotWrap {
            index,
            period,
            degree,
            first,
            second,
        } => {
            let k = first
                .iter()
                .zip(&second)
                .position(|(a, b)| a != b)
                .unwrap_or(0);
            Error::WeightsDoNotWrap {
                index,
                period,
                degree,
                first: first.get(k).copied().unwrap_or(f64::NAN),
                second: second.get(k).copied().unwrap_or(f64::NAN),
            }
        }
        other => other,
    }
}

#[cfg(test)]
mod tests;
