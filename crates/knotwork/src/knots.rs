//! Knot vectors: validation, the knot types of the notes, and span search.
//!
//! The notes count order `k = degree + 1` and control points `p_0 .. p_n`; here the
//! API speaks in `degree` and `n_control = n + 1`, so a curve has
//! `n_control + degree + 1` knots and its domain is `[knots[degree], knots[n_control]]`.
//!
//! Spans are half-open, `[u_i, u_{i+1})`; the last non-empty span is closed on the
//! right so that the end of the domain evaluates (the notes' closed interval in (1.2)
//! is an erratum: it counts a knot in two spans).

use crate::error::{Error, ErrorKind, Result};
use crate::validate;

/// A validated, non-decreasing sequence of finite knots with at least two distinct values.
#[derive(Debug, Clone, PartialEq)]
pub struct KnotVector {
    values: Vec<f64>,
}

impl KnotVector {
    /// Validates `values`: finite, non-decreasing, at least two distinct values.
    ///
    /// ```
    /// use knotwork::KnotVector;
    /// let kv = KnotVector::new(vec![0.0, 0.0, 1.0, 2.0, 3.0, 3.0]).unwrap();
    /// assert_eq!(kv.multiplicity(0.0), 2);
    /// assert!(KnotVector::new(vec![0.0, 2.0, 1.0]).is_err());
    /// ```
    pub fn new(values: Vec<f64>) -> Result<Self> {
        validate::finite("knots", ErrorKind::Knot, &values)?;
        validate::sorted(
            "knots",
            ErrorKind::Knot,
            &values,
            validate::Order::NonDecreasing,
        )?;
        if values.is_empty() || values[0] == values[values.len() - 1] {
            return Err(Error::TooFewDistinctKnots { len: values.len() });
        }
        Ok(KnotVector { values })
    }

    /// The notes' non-periodic ("open") uniform knots, equation (1.3): the integers
    /// `0 ..= n_control - degree` with both ends repeated `degree + 1` times.
    ///
    /// `clamped(5, 3)` is `0,0,0,0,1,2,2,2,2`; `clamped(4, 1)` is `0,0,1,2,3,3`.
    pub fn clamped(n_control: usize, degree: usize) -> Result<Self> {
        let len = knot_count(n_control, degree, 0)?;
        let last = (n_control - degree) as f64;
        let values = (0..len)
            .map(|i| {
                // (1.3) with k = degree + 1 and n = n_control - 1.
                if i <= degree {
                    0.0
                } else if i < n_control {
                    (i - degree) as f64
                } else {
                    last
                }
            })
            .collect();
        KnotVector::new(values)
    }

    /// The notes' periodic ("non-open") uniform knots `0, 1, ..., n_control + degree`.
    /// The notes write `u_i = i - k`; any shift gives the same curve.
    pub fn unclamped(n_control: usize, degree: usize) -> Result<Self> {
        let len = knot_count(n_control, degree, 0)?;
        KnotVector::new((0..len).map(|i| i as f64).collect())
    }

    /// Knots of the notes' closed periodic curve on `n_points` distinct points:
    /// the integers `-degree ..= n_points + degree`, so that the domain is
    /// `[0, n_points]` (see [`crate::BSpline::closed`]).
    pub fn closed(n_points: usize, degree: usize) -> Result<Self> {
        let len = knot_count(n_points, degree, degree)?;
        let p = degree as f64;
        KnotVector::new((0..len).map(|i| i as f64 - p).collect())
    }

    /// Maps the knots affinely so that the domain of a degree-`degree` curve,
    /// `[knots[degree], knots[len - degree - 1]]`, becomes `[start, end]` (the notes'
    /// normalisation to `[0, 1]` is `start = 0, end = 1`).
    pub fn mapped_to(&self, degree: usize, start: f64, end: f64) -> Result<Self> {
        validate::domain(start, end)?;
        let (a, b) = self.domain(degree)?;
        let scale = (end - start) / (b - a);
        let mut values: Vec<f64> = self
            .values
            .iter()
            .map(|&t| start + (t - a) * scale)
            .collect();
        // Pin the domain ends exactly, so that rounding cannot move them.
        for (v, &t) in values.iter_mut().zip(&self.values) {
            if t == a {
                *v = start;
            } else if t == b {
                *v = end;
            }
        }
        KnotVector::new(values)
    }

    /// The knot values.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// The number of knots.
    #[allow(clippy::len_without_is_empty)] // never empty: validated
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// How many knots equal `u` exactly: two binary searches, `O(log len)` (the knots
    /// are sorted), so that operations counting multiplicities knot by knot stay linear.
    pub fn multiplicity(&self, u: f64) -> usize {
        let below = self.values.partition_point(|&t| t < u);
        self.values[below..].partition_point(|&t| t <= u)
    }

    /// The distinct knot values with their multiplicities, in increasing order.
    pub fn distinct(&self) -> Vec<(f64, usize)> {
        let mut out: Vec<(f64, usize)> = Vec::new();
        for &t in &self.values {
            match out.last_mut() {
                Some((v, m)) if *v == t => *m += 1,
                _ => out.push((t, 1)),
            }
        }
        out
    }

    /// The number of basis functions (control points) of degree `degree` on these knots.
    pub fn n_basis(&self, degree: usize) -> Result<usize> {
        if self.values.len() < degree.saturating_add(2) {
            return Err(Error::TooFewKnots {
                degree,
                len: self.values.len(),
            });
        }
        Ok(self.values.len() - degree - 1)
    }

    /// The domain `[knots[degree], knots[n_basis]]` of a degree-`degree` curve.
    pub fn domain(&self, degree: usize) -> Result<(f64, f64)> {
        let n = self.n_basis(degree)?;
        let (a, b) = (self.values[degree], self.values[n]);
        if a >= b {
            return Err(Error::EmptyDomain {
                start: a,
                end: b,
                degree,
                n_control: n,
            });
        }
        Ok((a, b))
    }

    /// Checks the knots against a curve of `n_control` points of degree `degree`:
    /// count `n_control + degree + 1`, multiplicity at most `degree + 1`, non-empty domain.
    pub fn check_for(&self, degree: usize, n_control: usize) -> Result<()> {
        check_degree(degree, n_control)?;
        if self.values.len() != n_control + degree + 1 {
            return Err(Error::KnotCount {
                n_control,
                degree,
                got: self.values.len(),
                completed: self.completed_clamped(degree, n_control),
            });
        }
        self.check_multiplicity(degree)?;
        self.domain(degree).map(|_| ())
    }

    /// The knots with one end completed, where they are one knot short of `n_control +
    /// degree + 1` and one end is repeated `degree + 1` times (clamped) while the other
    /// is repeated `degree` times: the vector the caller most likely meant, if it fits
    /// (`None` otherwise). A clamped end is a run of `degree + 1` equal knots (The NURBS
    /// Book, eq. 2.13).
    fn completed_clamped(&self, degree: usize, n_control: usize) -> Option<Vec<f64>> {
        let runs = self.distinct();
        let (&(first, m_first), &(last, m_last)) = (runs.first()?, runs.last()?);
        if self.values.len() + 1 != n_control + degree + 1 || runs.len() < 2 {
            return None;
        }
        let mut values = self.values.clone();
        match (m_first == degree + 1, m_last == degree + 1) {
            (true, false) if m_last == degree => values.push(last),
            (false, true) if m_first == degree => values.insert(0, first),
            _ => return None,
        }
        let completed = KnotVector { values };
        completed.check_for(degree, n_control).ok()?;
        Some(completed.values)
    }

    /// Checks that no knot repeats more than `degree + 1` times.
    pub fn check_multiplicity(&self, degree: usize) -> Result<()> {
        let mut index = 0;
        for (value, multiplicity) in self.distinct() {
            if multiplicity > degree + 1 {
                return Err(Error::Multiplicity {
                    value,
                    index,
                    multiplicity,
                    degree,
                });
            }
            index += multiplicity;
        }
        Ok(())
    }

    /// The span index `i` with `knots[i] <= u < knots[i + 1]` of a degree-`degree` curve,
    /// `degree <= i < n_basis`; the domain's end belongs to the last non-empty span.
    /// `u` must lie in the domain.
    pub fn span(&self, u: f64, degree: usize) -> Result<usize> {
        let (a, b) = self.domain(degree)?;
        check_in("u", u, a, b)?;
        Ok(find_span(
            &self.values,
            degree,
            self.values.len() - degree - 2,
            u,
        ))
    }

    /// The span over the whole knot range: `i` in `0 .. len - 1` with
    /// `knots[i] <= u < knots[i + 1]`, the last non-empty span closed on the right.
    pub fn full_span(&self, u: f64) -> Result<usize> {
        let m = self.values.len() - 1;
        check_in("u", u, self.values[0], self.values[m])?;
        Ok(find_span(&self.values, 0, m - 1, u))
    }

    /// The span that the basis functions of degree `degree` use at `u` anywhere in the
    /// knot range: inside the domain `[t_p, t_n]` the curve's span (so the domain's end
    /// belongs to the last span of the domain, as for evaluation), outside it the
    /// half-open span of the whole range, closed at `t_m`.
    pub fn basis_span(&self, u: f64, degree: usize) -> Result<usize> {
        let m = self.values.len() - 1;
        check_in("u", u, self.values[0], self.values[m])?;
        if let Ok((a, b)) = self.domain(degree) {
            if a <= u && u <= b {
                return Ok(find_span(&self.values, degree, m - degree - 1, u));
            }
        }
        Ok(find_span(&self.values, 0, m - 1, u))
    }
}

pub(crate) use validate::degree as check_degree;
pub(crate) use validate::in_domain as check_in;

/// The knot count `n_control + degree + 1 + extra` of a curve that is to be built,
/// checked: the degree fits the points and the knots fit in memory.
fn knot_count(n_control: usize, degree: usize, extra: usize) -> Result<usize> {
    validate::degree(degree, n_control)?;
    let terms = [n_control, degree, 1, extra];
    validate::sum("n_control", n_control, "the number of knots", &terms)
}

/// Binary search for the span of `u` among candidate spans `lo ..= hi`
/// (The NURBS Book, A2.1, generalised): the largest `i` in `lo ..= hi` with
/// `knots[i] <= u`. At or past `knots[hi + 1]` it returns the last non-empty span,
/// before `knots[lo]` the first non-empty one (both used for extrapolation).
///
/// Requires `knots[lo] < knots[hi + 1]`.
pub(crate) fn find_span(knots: &[f64], lo: usize, hi: usize, u: f64) -> usize {
    let end = knots[hi + 1];
    if u >= end {
        let mut i = hi;
        while i > lo && knots[i] == end {
            i -= 1;
        }
        return i;
    }
    if u < knots[lo] {
        // Before the domain (extrapolation): the first non-empty span.
        let mut i = lo;
        while i < hi && knots[i + 1] == knots[lo] {
            i += 1;
        }
        return i;
    }
    // knots[lo] <= u < knots[hi + 1]: count of knots <= u in lo..=hi+1 is in 1..=hi-lo+1.
    lo + knots[lo..=hi + 1].partition_point(|&t| t <= u) - 1
}

/// Span search that remembers the last span: sorted parameters walk forward one
/// span at a time, anything else falls back to the binary search.
#[derive(Debug, Clone)]
pub(crate) struct SpanCursor {
    lo: usize,
    hi: usize,
    last: usize,
}

impl SpanCursor {
    /// A cursor over candidate spans `lo ..= hi` (see [`find_span`]).
    pub(crate) fn new(lo: usize, hi: usize) -> Self {
        SpanCursor { lo, hi, last: lo }
    }

    /// The span of `u`, as [`find_span`] would return it.
    #[inline]
    pub(crate) fn find(&mut self, knots: &[f64], u: f64) -> usize {
        let s = self.last;
        if knots[s] <= u && u < knots[s + 1] {
            return s;
        }
        if s < self.hi && knots[s + 1] <= u && u < knots[s + 2] {
            self.last = s + 1;
            return s + 1;
        }
        self.last = find_span(knots, self.lo, self.hi, u);
        self.last
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clamped_matches_equation_1_3() {
        // SEED-NOTES: clamped(5, 3) has the 9 knots 0,0,0,0,1,2,2,2,2 (the notes print 8: erratum).
        assert_eq!(
            KnotVector::clamped(5, 3).unwrap().values(),
            &[0., 0., 0., 0., 1., 2., 2., 2., 2.]
        );
        assert_eq!(
            KnotVector::clamped(4, 1).unwrap().values(),
            &[0., 0., 1., 2., 3., 3.]
        );
        assert_eq!(
            KnotVector::clamped(3, 2).unwrap().values(),
            &[0., 0., 0., 1., 1., 1.]
        );
    }

    #[test]
    fn unclamped_and_closed() {
        // Periodic cubic on 4 points: 8 knots 0..7 (the notes print 0..6, 8: erratum).
        assert_eq!(
            KnotVector::unclamped(4, 3).unwrap().values(),
            &[0., 1., 2., 3., 4., 5., 6., 7.]
        );
        assert_eq!(
            KnotVector::closed(4, 2).unwrap().values(),
            &[-2., -1., 0., 1., 2., 3., 4., 5., 6.]
        );
    }

    #[test]
    fn spans_are_half_open_and_last_is_closed() {
        // The NURBS Book Ex. 2.3: U = {0,0,0,1,2,3,4,4,5,5,5}, degree 2: u = 5/2 is in span 4.
        let kv = KnotVector::new(vec![0., 0., 0., 1., 2., 3., 4., 4., 5., 5., 5.]).unwrap();
        assert_eq!(kv.span(2.5, 2).unwrap(), 4);
        assert_eq!(kv.span(0.0, 2).unwrap(), 2);
        assert_eq!(kv.span(1.0, 2).unwrap(), 3);
        assert_eq!(kv.span(4.0, 2).unwrap(), 7);
        assert_eq!(kv.span(5.0, 2).unwrap(), 7);
        assert!(matches!(kv.span(5.5, 2), Err(Error::OutOfDomain { .. })));
        assert_eq!(kv.full_span(5.0).unwrap(), 7);
    }

    #[test]
    fn cursor_agrees_with_binary_search() {
        let kv = KnotVector::new(vec![0., 0., 0., 1., 2., 2., 3., 4., 5., 5., 5.]).unwrap();
        let mut c = SpanCursor::new(2, 7);
        for u in [0.0, 0.5, 1.0, 1.5, 2.0, 4.9, 5.0, 0.1, 3.0, 2.0, 5.0, 0.0] {
            assert_eq!(
                c.find(kv.values(), u),
                find_span(kv.values(), 2, 7, u),
                "u = {u}"
            );
        }
    }

    #[test]
    fn mapping_pins_the_domain() {
        let kv = KnotVector::clamped(7, 3)
            .unwrap()
            .mapped_to(3, 0.0, 1.0)
            .unwrap();
        assert_eq!(kv.domain(3).unwrap(), (0.0, 1.0));
        assert_eq!(kv.values()[4], 0.25);
    }

    /// One end a knot short of clamped is completed; anything else gets no suggestion.
    #[test]
    fn knot_count_suggests_the_completed_clamped_end() {
        let completed = |values: &[f64], degree, n| match KnotVector::new(values.to_vec())
            .unwrap()
            .check_for(degree, n)
        {
            Err(Error::KnotCount { completed, .. }) => completed,
            other => panic!("expected a KnotCount error, got {other:?}"),
        };
        let short_end = [0., 0., 0., 0., 1., 2., 2., 2.];
        let full = vec![0., 0., 0., 0., 1., 2., 2., 2., 2.];
        assert_eq!(completed(&short_end, 3, 5), Some(full.clone()));
        assert_eq!(completed(&full[1..], 3, 5), Some(full));
        // Both ends short, two knots short, or no clamped end at all: no guess.
        assert_eq!(completed(&[0., 0., 0., 1., 2., 2., 2.], 3, 4), None);
        assert_eq!(completed(&[0., 0., 0., 0., 1., 2., 2.], 3, 5), None);
        assert_eq!(completed(&[0., 1., 2., 3., 4., 5., 6., 8.], 3, 5), None);
    }

    #[test]
    fn distinct_and_multiplicity() {
        let kv = KnotVector::new(vec![0., 0., 1., 1., 1., 2.]).unwrap();
        assert_eq!(kv.distinct(), vec![(0., 2), (1., 3), (2., 1)]);
        assert!(matches!(
            kv.check_multiplicity(1),
            Err(Error::Multiplicity {
                multiplicity: 3,
                index: 2,
                ..
            })
        ));
    }
}
