//! Knot insertion (The NURBS Book, A5.1 / Boehm's formula) and knot refinement (A5.4).

use super::BSpline;
use crate::error::{Error, ErrorKind, Result};
use crate::knots::{find_span, KnotVector};

impl BSpline {
    /// The same curve with `u` inserted `times` times (Boehm's insertion repeated, The
    /// NURBS Book eq. (5.15) / A5.1). `u` must lie in the domain (a closed curve wraps it)
    /// and the multiplicity of `u` may reach at most `degree`.
    pub fn insert_knot(&self, u: f64, times: usize) -> Result<BSpline> {
        if self.periodic {
            let u = self.wrap_checked(u)?;
            return self.periodic_apply(0, |ext| {
                let period = self.period();
                let mut c = ext.clone();
                for shift in [-period, 0.0, period] {
                    c = c.insert_knot_open(u + shift, times)?;
                }
                Ok(c)
            });
        }
        self.insert_knot_open(u, times)
    }

    fn insert_knot_open(&self, u: f64, times: usize) -> Result<BSpline> {
        self.check_insertable(u, times)?;
        let mut c = self.clone();
        for _ in 0..times {
            c = c.insert_once(u);
        }
        Ok(c)
    }

    /// Checks `u` is in the domain and may be inserted `times` more times.
    pub(super) fn check_insertable(&self, u: f64, times: usize) -> Result<()> {
        let (a, b) = self.domain();
        crate::knots::check_in("u", u, a, b)?;
        let s = self.knots.multiplicity(u);
        if s.saturating_add(times) > self.degree {
            return Err(Error::TooManyInsertions {
                u,
                degree: self.degree,
                multiplicity: s,
                times,
            });
        }
        Ok(())
    }

    /// One insertion of `u` (in the domain, multiplicity below `degree`).
    pub(super) fn insert_once(&self, u: f64) -> BSpline {
        let (p, d) = (self.degree, self.dim);
        let t = self.knots.values();
        let n = self.n_control();
        let k = find_span(t, p, n - 1, u);
        let mut control = Vec::with_capacity(self.control.len() + d);
        control.extend_from_slice(&self.control[..(k + 1 - p) * d]);
        for i in (k + 1 - p)..=k {
            // Q_i = a_i P_i + (1 - a_i) P_{i-1}; t_{i+p} > t_i on the non-empty span k.
            let a = (u - t[i]) / (t[i + p] - t[i]);
            for c in 0..d {
                control
                    .push(a * self.control[i * d + c] + (1.0 - a) * self.control[(i - 1) * d + c]);
            }
        }
        control.extend_from_slice(&self.control[k * d..]);
        let mut knots = Vec::with_capacity(t.len() + 1);
        knots.extend_from_slice(&t[..=k]);
        knots.push(u);
        knots.extend_from_slice(&t[k + 1..]);
        BSpline {
            knots: KnotVector::new(knots).expect("insertion keeps the knots sorted"),
            control,
            dim: d,
            degree: p,
            periodic: false,
            forms: Default::default(),
        }
    }

    /// The same curve with all of `new_knots` (non-decreasing, in the domain) inserted in
    /// one pass (The NURBS Book, A5.4, p. 164): `O(n + r)` per coordinate.
    pub fn refine(&self, new_knots: &[f64]) -> Result<BSpline> {
        if new_knots.is_empty() {
            return Ok(self.clone());
        }
        if self.periodic {
            let x: Vec<f64> = new_knots
                .iter()
                .map(|&u| self.wrap_checked(u))
                .collect::<Result<_>>()?;
            let period = self.period();
            return self.periodic_apply(0, |ext| {
                let mut all: Vec<f64> = [-period, 0.0, period]
                    .iter()
                    .flat_map(|s| x.iter().map(move |u| u + s))
                    .collect();
                all.sort_by(f64::total_cmp);
                ext.refine_open(&all)
            });
        }
        self.refine_open(new_knots)
    }

    fn check_refinement(&self, x: &[f64]) -> Result<()> {
        crate::validate::finite("new_knots", crate::ErrorKind::Knot, x)?;
        crate::validate::sorted(
            "new_knots",
            ErrorKind::Knot,
            x,
            crate::validate::Order::NonDecreasing,
        )?;
        let (a, b) = self.domain();
        for &u in x {
            crate::knots::check_in("new_knots", u, a, b)?;
        }
        let mut i = 0;
        while i < x.len() {
            let count = x[i..].iter().take_while(|&&v| v == x[i]).count();
            self.check_insertable(x[i], count)?;
            i += count;
        }
        Ok(())
    }

    fn refine_open(&self, x: &[f64]) -> Result<BSpline> {
        self.check_refinement(x)?;
        let (p, d) = (self.degree, self.dim);
        let u = self.knots.values();
        let n = self.n_control() - 1; // the book's n: last control index
        let m = n + p + 1;
        let r = x.len() - 1;
        let a = find_span(u, p, n, x[0]);
        let b = find_span(u, p, n, x[r]) + 1;
        let mut q = vec![0.0; (n + r + 2) * d];
        let mut ubar = vec![0.0; m + r + 2];
        q[..(a + 1 - p) * d].copy_from_slice(&self.control[..(a + 1 - p) * d]);
        for j in (b - 1)..=n {
            q[(j + r + 1) * d..][..d].copy_from_slice(&self.control[j * d..][..d]);
        }
        ubar[..=a].copy_from_slice(&u[..=a]);
        for j in (b + p)..=m {
            ubar[j + r + 1] = u[j];
        }
        let mut i = b + p - 1;
        let mut k = b + p + r;
        for j in (0..=r).rev() {
            while x[j] <= u[i] && i > a {
                let (dst, src) = ((k - p - 1) * d, (i - p - 1) * d);
                q[dst..dst + d].copy_from_slice(&self.control[src..src + d]);
                ubar[k] = u[i];
                k -= 1;
                i -= 1;
            }
            q.copy_within((k - p) * d..(k - p + 1) * d, (k - p - 1) * d);
            for l in 1..=p {
                let ind = k - p + l;
                let alfa = ubar[k + l] - x[j];
                if alfa == 0.0 {
                    q.copy_within(ind * d..(ind + 1) * d, (ind - 1) * d);
                } else {
                    let alfa = alfa / (ubar[k + l] - u[i + l - p]);
                    for c in 0..d {
                        q[(ind - 1) * d + c] =
                            alfa * q[(ind - 1) * d + c] + (1.0 - alfa) * q[ind * d + c];
                    }
                }
            }
            ubar[k] = x[j];
            k -= 1;
        }
        BSpline::new(KnotVector::new(ubar)?, q, d, p)
    }
}
