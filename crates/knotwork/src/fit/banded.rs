//! Banded linear algebra for fitting: every system of this module costs `O(n w^2)` for
//! `n` unknowns and bandwidth `w`, never the `O(n^3)` of a dense solve.
//!
//! - [`BandLu`]: Gaussian elimination with partial pivoting of a banded matrix, optionally
//!   bordered by a few dense last columns (the cyclic systems of closed curves). The
//!   pivot search runs over the rows that can hold a non-zero in the pivot column, so
//!   the factorisation is exactly GEPP of the full matrix (the LINPACK `dgbfa` / LAPACK
//!   `dgbtrf` layout: the upper band widens from `ku` to `kl + ku` by the row swaps).
//! - [`BandQr`]: least squares by Givens rotations, one data row at a time, into an
//!   upper-triangular banded `R` (Lawson & Hanson, *Solving Least Squares Problems*,
//!   ch. 27, the scheme of Dierckx's FITPACK `fpgivs`/`fprota`): rows sorted by their
//!   first column keep every rotation inside the band, `O(w^2)` per row, and the
//!   normal equations (which square the condition number) are never formed.
//! - Condition estimates: Hager's 1-norm estimator with Higham's refinement
//!   (Higham, *Accuracy and Stability of Numerical Algorithms*, 2nd ed., Alg. 15.4, the
//!   LAPACK `dlacon` method) from a few solves with `A` and `A^T`.
//! - [`BandQr::inverse_band`]: the band of `(R^T R)^{-1}` by the recurrence of
//!   Hutchinson & de Hoog (Numer. Math. 47, 1985), for the trace of a smoother's hat
//!   matrix in generalised cross-validation.
//!
//! These are low-level kernels: the fitting functions check their inputs and turn a
//! singular or ill-conditioned system into an [`crate::Error`] that names the cause.

// Banded kernels index several arrays by the same row and column, as LINPACK does.
#![allow(clippy::needless_range_loop)]

/// A square matrix given row by row as sparse entries, to be factorised by [`BandLu`].
///
/// The last `border` columns may be dense (the wrap-around columns of a cyclic system);
/// every other entry must lie in a band around the diagonal, whose widths `kl` (below)
/// and `ku` (above) are measured from the rows pushed.
#[derive(Debug, Clone)]
pub struct SparseRows {
    n: usize,
    border: usize,
    starts: Vec<usize>,
    cols: Vec<usize>,
    vals: Vec<f64>,
}

impl SparseRows {
    /// An empty `n x n` system whose last `border` columns are stored densely.
    pub fn new(n: usize, border: usize) -> Self {
        assert!(border <= n, "border {border} exceeds the size {n}");
        SparseRows {
            n,
            border,
            starts: vec![0],
            cols: Vec::new(),
            vals: Vec::new(),
        }
    }

    /// Appends the next row as `(column, value)` pairs (a repeated column adds up).
    pub fn push(&mut self, entries: impl IntoIterator<Item = (usize, f64)>) {
        for (c, v) in entries {
            assert!(c < self.n, "column {c} outside 0..{}", self.n);
            self.cols.push(c);
            self.vals.push(v);
        }
        self.starts.push(self.cols.len());
    }

    /// Number of rows pushed so far.
    pub fn rows(&self) -> usize {
        self.starts.len() - 1
    }

    /// LU factorisation with partial pivoting. `Err(j)` if column `j` has no non-zero
    /// pivot left (the matrix is singular).
    pub fn factor(&self) -> Result<BandLu, usize> {
        assert_eq!(self.rows(), self.n, "a square system needs n rows");
        BandLu::factor(self)
    }
}

/// The LU factors of a (bordered) banded matrix, `P A = L U` in LINPACK's form: the
/// row swaps and the multipliers of each column are applied in order.
#[derive(Debug, Clone)]
pub struct BandLu {
    n: usize,
    nb: usize,
    kl: usize,
    ku: usize,
    w: usize,
    band: Vec<f64>,
    border: Vec<f64>,
    piv: Vec<usize>,
    norm1: f64,
}

/// A (bordered) banded matrix of known band widths, filled entry by entry and then
/// factorised: the direct route for systems whose row structure is known in advance.
#[derive(Debug, Clone)]
pub struct BandBuilder {
    lu: BandLu,
}

impl BandBuilder {
    /// A zero `n x n` matrix with `kl` sub- and `ku` super-diagonals and `border` dense
    /// last columns.
    pub fn new(n: usize, border: usize, kl: usize, ku: usize) -> Self {
        assert!(border <= n, "border {border} exceeds the size {n}");
        let w = 2 * kl + ku + 1;
        BandBuilder {
            lu: BandLu {
                n,
                nb: border,
                kl,
                ku,
                w,
                band: vec![0.0; n * w],
                border: vec![0.0; n * border],
                piv: vec![0; n],
                norm1: 0.0,
            },
        }
    }

    /// Adds `v` to entry `(i, c)`.
    ///
    /// # Panics
    /// If the entry lies outside the band and the border.
    #[inline]
    pub fn add(&mut self, i: usize, c: usize, v: f64) {
        let lu = &mut self.lu;
        let nm = lu.n - lu.nb;
        if c >= nm {
            lu.border[i * lu.nb + c - nm] += v;
        } else {
            assert!(
                c + lu.kl >= i && c <= i + lu.ku,
                "entry ({i}, {c}) outside the band"
            );
            let k = lu.idx(i, c);
            lu.band[k] += v;
        }
    }

    /// LU factorisation with partial pivoting. `Err(j)` if column `j` has no non-zero
    /// pivot left (the matrix is singular).
    pub fn factor(self) -> Result<BandLu, usize> {
        let mut lu = self.lu;
        let (n, nb, kl, ku, w) = (lu.n, lu.nb, lu.kl, lu.ku, lu.w);
        let nm = n - nb;
        let mut colsum = vec![0.0; n];
        for i in 0..n {
            let lo = i.saturating_sub(kl);
            let hi = (i + ku + 1).min(nm);
            if lo < hi {
                let row = &lu.band[i * w + lo + kl - i..i * w + hi + kl - i];
                for (cs, v) in colsum[lo..hi].iter_mut().zip(row) {
                    *cs += v.abs();
                }
            }
            for (cs, v) in colsum[nm..]
                .iter_mut()
                .zip(&lu.border[i * nb..(i + 1) * nb])
            {
                *cs += v.abs();
            }
        }
        lu.norm1 = colsum.iter().fold(0.0, |m: f64, &s| m.max(s));
        lu.eliminate()?;
        Ok(lu)
    }
}

impl BandLu {
    fn factor(rows: &SparseRows) -> Result<BandLu, usize> {
        let (n, nb) = (rows.n, rows.border);
        let nm = n - nb;
        let (mut kl, mut ku) = (0usize, 0usize);
        for i in 0..n {
            for &c in &rows.cols[rows.starts[i]..rows.starts[i + 1]] {
                if c < nm {
                    if i > c {
                        kl = kl.max(i - c);
                    } else {
                        ku = ku.max(c - i);
                    }
                }
            }
        }
        let mut b = BandBuilder::new(n, nb, kl, ku);
        for i in 0..n {
            let range = rows.starts[i]..rows.starts[i + 1];
            for (&c, &v) in rows.cols[range.clone()].iter().zip(&rows.vals[range]) {
                b.add(i, c, v);
            }
        }
        b.factor()
    }

    /// Index of entry `(i, c)` in the band storage (`i - kl <= c <= i + ku + kl`).
    #[inline]
    fn idx(&self, i: usize, c: usize) -> usize {
        i * self.w + (c + self.kl - i)
    }

    /// Partial pivoting of column `j`: the row of `j ..= last` whose `|value(row)|` is
    /// largest (the first of equals) becomes pivot row `j`; a column that is zero there
    /// makes the matrix singular (`Err(j)`).
    fn pivot(
        &mut self,
        j: usize,
        last: usize,
        value: impl Fn(&Self, usize) -> f64,
    ) -> Result<usize, usize> {
        let mut r = j;
        let mut best = value(self, j).abs();
        for i in j + 1..=last {
            let v = value(self, i).abs();
            if v > best {
                best = v;
                r = i;
            }
        }
        self.piv[j] = r;
        if best == 0.0 {
            return Err(j);
        }
        Ok(r)
    }

    fn eliminate(&mut self) -> Result<(), usize> {
        let (n, nb, kl, w) = (self.n, self.nb, self.kl, self.w);
        let nm = n - nb;
        for j in 0..nm {
            let last = (j + kl).min(n - 1);
            let r = self.pivot(j, last, |m, i| m.band[m.idx(i, j)])?;
            let hi = (j + self.ku + kl).min(nm - 1);
            let len = hi - j + 1;
            if r != j {
                // Columns j ..= hi of rows j and r (r > j), both contiguous.
                let (head, tail) = self.band.split_at_mut(r * w);
                let a = &mut head[j * w + kl..j * w + kl + len];
                let b = &mut tail[j + kl - r..j + kl - r + len];
                a.swap_with_slice(b);
                let (head, tail) = self.border.split_at_mut(r * nb);
                head[j * nb..(j + 1) * nb].swap_with_slice(&mut tail[..nb]);
            }
            let pivot = self.band[j * w + kl];
            for i in j + 1..=last {
                let k = i * w + j + kl - i;
                let l = self.band[k] / pivot;
                self.band[k] = l;
                if l != 0.0 {
                    let (head, tail) = self.band.split_at_mut(i * w);
                    let prow = &head[j * w + kl + 1..j * w + kl + len];
                    let start = j + 1 + kl - i;
                    let irow = &mut tail[start..start + len - 1];
                    for (a, &b) in irow.iter_mut().zip(prow) {
                        *a -= l * b;
                    }
                    if nb > 0 {
                        let (head, tail) = self.border.split_at_mut(i * nb);
                        let prow = &head[j * nb..(j + 1) * nb];
                        for (a, &b) in tail[..nb].iter_mut().zip(prow) {
                            *a -= l * b;
                        }
                    }
                }
            }
        }
        // The dense trailing block of the border columns.
        for j in nm..n {
            let bj = j - nm;
            let r = self.pivot(j, n - 1, |m, i| m.border[i * nb + bj])?;
            if r != j {
                for b in bj..nb {
                    self.border.swap(j * nb + b, r * nb + b);
                }
            }
            let pivot = self.border[j * nb + bj];
            for i in j + 1..n {
                let l = self.border[i * nb + bj] / pivot;
                self.border[i * nb + bj] = l;
                if l != 0.0 {
                    for b in bj + 1..nb {
                        self.border[i * nb + b] -= l * self.border[j * nb + b];
                    }
                }
            }
        }
        Ok(())
    }

    /// The size `n`.
    pub fn size(&self) -> usize {
        self.n
    }

    /// The band widths `(kl, ku)` of the matrix (below and above the diagonal).
    pub fn bandwidths(&self) -> (usize, usize) {
        (self.kl, self.ku)
    }

    /// The 1-norm (largest column sum) of the matrix factorised.
    pub fn norm1(&self) -> f64 {
        self.norm1
    }

    /// Solves `A X = B` in place for `B` with `n` rows of `cols` values (row-major).
    pub fn solve(&self, b: &mut [f64], cols: usize) {
        let (n, nb, kl, w) = (self.n, self.nb, self.kl, self.w);
        let nm = n - nb;
        assert_eq!(b.len(), n * cols, "right-hand side must be n x cols");
        if cols == 1 {
            return self.solve_one(b);
        }
        for j in 0..n {
            let r = self.piv[j];
            if r != j {
                let (head, tail) = b.split_at_mut(r * cols);
                head[j * cols..(j + 1) * cols].swap_with_slice(&mut tail[..cols]);
            }
            let last = if j < nm { (j + kl).min(n - 1) } else { n - 1 };
            let (head, tail) = b.split_at_mut((j + 1) * cols);
            let bj = &head[j * cols..];
            for i in j + 1..=last {
                let l = if j < nm {
                    self.band[i * w + j + kl - i]
                } else {
                    self.border[i * nb + j - nm]
                };
                if l != 0.0 {
                    let bi = &mut tail[(i - j - 1) * cols..(i - j) * cols];
                    for (a, &v) in bi.iter_mut().zip(bj) {
                        *a -= l * v;
                    }
                }
            }
        }
        for i in (0..n).rev() {
            let (head, tail) = b.split_at_mut((i + 1) * cols);
            let bi = &mut head[i * cols..];
            if i < nm {
                let hi = (i + self.ku + kl).min(nm - 1);
                let urow = &self.band[i * w + kl + 1..i * w + kl + 1 + (hi - i)];
                for (m, &u) in urow.iter().enumerate() {
                    if u != 0.0 {
                        let xc = &tail[m * cols..(m + 1) * cols];
                        for (a, &x) in bi.iter_mut().zip(xc) {
                            *a -= u * x;
                        }
                    }
                }
                for bc in 0..nb {
                    let u = self.border[i * nb + bc];
                    if u != 0.0 {
                        let xc = &tail[(nm + bc - i - 1) * cols..(nm + bc - i) * cols];
                        for (a, &x) in bi.iter_mut().zip(xc) {
                            *a -= u * x;
                        }
                    }
                }
                let d = self.band[i * w + kl];
                for a in bi.iter_mut() {
                    *a /= d;
                }
            } else {
                for bc in i - nm + 1..nb {
                    let u = self.border[i * nb + bc];
                    let xc = &tail[(nm + bc - i - 1) * cols..(nm + bc - i) * cols];
                    for (a, &x) in bi.iter_mut().zip(xc) {
                        *a -= u * x;
                    }
                }
                let d = self.border[i * nb + i - nm];
                for a in bi.iter_mut() {
                    *a /= d;
                }
            }
        }
    }

    /// [`BandLu::solve`] for one right-hand side (the condition estimate's solves).
    fn solve_one(&self, b: &mut [f64]) {
        let (n, nb, kl, w) = (self.n, self.nb, self.kl, self.w);
        let nm = n - nb;
        for j in 0..nm {
            let r = self.piv[j];
            b.swap(j, r);
            let bj = b[j];
            let last = (j + kl).min(n - 1);
            for i in j + 1..=last {
                b[i] -= self.band[i * w + j + kl - i] * bj;
            }
        }
        for j in nm..n {
            let r = self.piv[j];
            b.swap(j, r);
            let bj = b[j];
            for i in j + 1..n {
                b[i] -= self.border[i * nb + j - nm] * bj;
            }
        }
        for i in (nm..n).rev() {
            let row = &self.border[i * nb..(i + 1) * nb];
            let mut s = b[i];
            for bc in i - nm + 1..nb {
                s -= row[bc] * b[nm + bc];
            }
            b[i] = s / row[i - nm];
        }
        for i in (0..nm).rev() {
            let hi = (i + self.ku + kl).min(nm - 1);
            let urow = &self.band[i * w + kl + 1..i * w + kl + 1 + (hi - i)];
            let mut s = b[i];
            for (&u, &x) in urow.iter().zip(&b[i + 1..=hi]) {
                s -= u * x;
            }
            for (&u, &x) in self.border[i * nb..(i + 1) * nb].iter().zip(&b[nm..]) {
                s -= u * x;
            }
            b[i] = s / self.band[i * w + kl];
        }
    }

    /// Solves `A^T x = b` in place (one right-hand side).
    pub fn solve_transposed(&self, b: &mut [f64]) {
        let (n, nb, kl, w) = (self.n, self.nb, self.kl, self.w);
        let nm = n - nb;
        // U^T y = b, column by column of U (row i of U scatters into later entries).
        for i in 0..n {
            if i < nm {
                b[i] /= self.band[i * w + kl];
                let yi = b[i];
                let hi = (i + self.ku + kl).min(nm - 1);
                let urow = &self.band[i * w + kl + 1..i * w + kl + 1 + (hi - i)];
                for (bc, &u) in b[i + 1..=hi].iter_mut().zip(urow) {
                    *bc -= u * yi;
                }
                for (bc, &u) in b[nm..].iter_mut().zip(&self.border[i * nb..(i + 1) * nb]) {
                    *bc -= u * yi;
                }
            } else {
                b[i] /= self.border[i * nb + i - nm];
                let yi = b[i];
                for bc in i - nm + 1..nb {
                    b[nm + bc] -= self.border[i * nb + bc] * yi;
                }
            }
        }
        // Then the transposed multipliers and swaps, last column first.
        for j in (0..n).rev() {
            let last = if j < nm { (j + kl).min(n - 1) } else { n - 1 };
            let mut s = 0.0;
            for i in j + 1..=last {
                let l = if j < nm {
                    self.band[i * w + j + kl - i]
                } else {
                    self.border[i * nb + j - nm]
                };
                s += l * b[i];
            }
            b[j] -= s;
            let r = self.piv[j];
            if r != j {
                b.swap(j, r);
            }
        }
    }

    /// An estimate of the 1-norm condition number `||A||_1 ||A^{-1}||_1` (a lower
    /// bound, almost always within a factor 3 of the truth).
    pub fn condition(&self) -> f64 {
        let inv =
            inverse_norm1_estimate(self.n, |x| self.solve(x, 1), |x| self.solve_transposed(x));
        self.norm1 * inv
    }
}

/// Hager's estimate of `||A^{-1}||_1` with Higham's extra test vector (Higham, *Accuracy
/// and Stability of Numerical Algorithms*, Alg. 15.4), from at most five solves with
/// `A` and `A^T`: a lower bound, in practice within a factor 3 of the truth.
pub fn inverse_norm1_estimate(
    n: usize,
    solve: impl Fn(&mut [f64]),
    solve_t: impl Fn(&mut [f64]),
) -> f64 {
    if n == 0 {
        return 0.0;
    }
    let mut x = vec![1.0 / n as f64; n];
    let mut est = 0.0f64;
    let mut last_j = usize::MAX;
    // Two iterations: Hager's estimate settles there in the vast majority of cases
    // (Higham, section 15.3), and a lower bound within a small factor is all the
    // refusal threshold needs.
    for iter in 0..2 {
        let mut y = x.clone();
        solve(&mut y);
        let e: f64 = y.iter().map(|v| v.abs()).sum();
        if !e.is_finite() {
            return f64::INFINITY;
        }
        if iter > 0 && e <= est {
            break;
        }
        est = e;
        let mut z: Vec<f64> = y
            .iter()
            .map(|&v| if v >= 0.0 { 1.0 } else { -1.0 })
            .collect();
        solve_t(&mut z);
        let (j, zmax) = z.iter().enumerate().fold((0, 0.0f64), |(bj, bv), (i, &v)| {
            if v.abs() > bv {
                (i, v.abs())
            } else {
                (bj, bv)
            }
        });
        let ztx: f64 = z.iter().zip(&x).map(|(a, b)| a * b).sum();
        if iter > 0 && (zmax <= ztx || j == last_j) {
            break;
        }
        last_j = j;
        x.fill(0.0);
        x[j] = 1.0;
    }
    // Higham's alternating vector guards against the estimator's known blind spots.
    let mut b: Vec<f64> = (0..n)
        .map(|i| {
            let s = if i % 2 == 0 { 1.0 } else { -1.0 };
            s * (1.0 + i as f64 / (n.max(2) - 1) as f64)
        })
        .collect();
    solve(&mut b);
    let alt = 2.0 * b.iter().map(|v| v.abs()).sum::<f64>() / (3.0 * n as f64);
    if !alt.is_finite() {
        return f64::INFINITY;
    }
    est.max(alt)
}

/// Least squares `min ||A x - b||` with banded `A`, by Givens rotations into the upper
/// triangular banded `R` of `A = Q R` (`R` has `width` entries per row, from the
/// diagonal on). Rows must arrive sorted by their first column, and no row may be wider
/// than `width`; then all earlier rows end at or before column `first + width - 1`, so a
/// new row is annihilated within the band in `O(width^2)` operations.
#[derive(Debug, Clone)]
pub struct BandQr {
    n: usize,
    width: usize,
    cols: usize,
    r: Vec<f64>,
    z: Vec<f64>,
    rss: f64,
    last_first: usize,
    row: Vec<f64>,
    rhs: Vec<f64>,
}

impl BandQr {
    /// An empty problem with `n` unknowns, rows of at most `width` entries and `cols`
    /// right-hand sides (coordinates).
    pub fn new(n: usize, width: usize, cols: usize) -> Self {
        BandQr {
            n,
            width,
            cols,
            r: vec![0.0; n * width],
            z: vec![0.0; n * cols],
            rss: 0.0,
            last_first: 0,
            row: vec![0.0; width],
            rhs: vec![0.0; cols],
        }
    }

    /// The number of unknowns.
    pub fn size(&self) -> usize {
        self.n
    }

    /// Adds the row `values` (columns `first ..`) with right-hand side `rhs`, both
    /// multiplied by `scale` (the square root of the row's weight).
    ///
    /// # Panics
    /// If `first` is smaller than the previous row's, or the row is too wide.
    pub fn add_row(&mut self, first: usize, values: &[f64], rhs: &[f64], scale: f64) {
        assert!(
            first >= self.last_first,
            "rows must be sorted by first column"
        );
        assert!(values.len() <= self.width && first + values.len() <= self.n);
        self.last_first = first;
        let w = self.width;
        self.row.fill(0.0);
        for (h, &v) in self.row.iter_mut().zip(values) {
            *h = v * scale;
        }
        for (y, &v) in self.rhs.iter_mut().zip(rhs) {
            *y = v * scale;
        }
        for k in 0..w {
            let c = first + k;
            if c >= self.n {
                break;
            }
            let x = self.row[k];
            if x == 0.0 {
                continue;
            }
            let rc = &mut self.r[c * w..(c + 1) * w];
            let (cs, sn, rr) = givens(rc[0], x);
            rc[0] = rr;
            self.row[k] = 0.0;
            for m in 1..w - k {
                let (a, b) = (rc[m], self.row[k + m]);
                rc[m] = cs * a + sn * b;
                self.row[k + m] = cs * b - sn * a;
            }
            let zc = &mut self.z[c * self.cols..(c + 1) * self.cols];
            for (a, b) in zc.iter_mut().zip(self.rhs.iter_mut()) {
                let (za, yb) = (*a, *b);
                *a = cs * za + sn * yb;
                *b = cs * yb - sn * za;
            }
        }
        self.rss += self.rhs.iter().map(|v| v * v).sum::<f64>();
    }

    /// The squared norm of the part of the right-hand sides that no combination of the
    /// columns reaches: the residual sum of squares of the least-squares solution.
    pub fn residual_sum_of_squares(&self) -> f64 {
        self.rss
    }

    /// Row `i` of `R`: `width` values from the diagonal on.
    pub fn r_row(&self, i: usize) -> &[f64] {
        &self.r[i * self.width..(i + 1) * self.width]
    }

    /// Row `i` of `Q^T b`.
    pub fn qtb_row(&self, i: usize) -> &[f64] {
        &self.z[i * self.cols..(i + 1) * self.cols]
    }

    /// The first unknown whose diagonal entry of `R` is zero (no row reached it), if any.
    pub fn zero_diagonal(&self) -> Option<usize> {
        (0..self.n).find(|&i| self.r[i * self.width] == 0.0)
    }

    /// Back substitution `R x = Q^T b`: `n x cols` values, row-major. `Err(i)` if
    /// `R[i][i] = 0`.
    pub fn solve(&self) -> Result<Vec<f64>, usize> {
        if let Some(i) = self.zero_diagonal() {
            return Err(i);
        }
        let mut x = self.z.clone();
        self.back_substitute(&mut x, self.cols);
        Ok(x)
    }

    /// `R x = b` in place (`n x cols`).
    fn back_substitute(&self, x: &mut [f64], cols: usize) {
        let (n, w) = (self.n, self.width);
        for i in (0..n).rev() {
            let ri = &self.r[i * w..(i + 1) * w];
            for m in 1..w.min(n - i) {
                let u = ri[m];
                if u != 0.0 {
                    for k in 0..cols {
                        x[i * cols + k] -= u * x[(i + m) * cols + k];
                    }
                }
            }
            for k in 0..cols {
                x[i * cols + k] /= ri[0];
            }
        }
    }

    /// `R^T x = b` in place (one column).
    fn forward_substitute_t(&self, x: &mut [f64]) {
        let (n, w) = (self.n, self.width);
        for i in 0..n {
            let ri = &self.r[i * w..(i + 1) * w];
            x[i] /= ri[0];
            let xi = x[i];
            for m in 1..w.min(n - i) {
                x[i + m] -= ri[m] * xi;
            }
        }
    }

    /// An estimate of the 1-norm condition number of `R` (that of the least-squares
    /// problem, without the squaring of the normal equations). Infinite if `R` is
    /// singular.
    pub fn condition(&self) -> f64 {
        if self.zero_diagonal().is_some() {
            return f64::INFINITY;
        }
        let (n, w) = (self.n, self.width);
        let mut colsum = vec![0.0; n];
        for i in 0..n {
            for m in 0..w.min(n - i) {
                colsum[i + m] += self.r[i * w + m].abs();
            }
        }
        let norm = colsum.iter().fold(0.0, |a: f64, &b| a.max(b));
        let inv = inverse_norm1_estimate(
            n,
            |x| self.back_substitute(x, 1),
            |x| self.forward_substitute_t(x),
        );
        norm * inv
    }

    /// The band of `S = (R^T R)^{-1}`: `S[i][m] = S_{i, i+m}` for `m < width`, by the
    /// recurrence of Hutchinson & de Hoog (1985) from `R S = R^{-T}`:
    /// `S_ij = (delta_ij / R_ii - sum_{k=i+1}^{i+w-1} R_ik S_kj) / R_ii` for `j >= i`,
    /// which only needs `S` inside the band. `O(n width^2)`.
    pub fn inverse_band(&self) -> Vec<f64> {
        let (n, w) = (self.n, self.width);
        let mut s = vec![0.0; n * w];
        let get = |s: &[f64], a: usize, b: usize| -> f64 {
            let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
            if hi - lo < w {
                s[lo * w + hi - lo]
            } else {
                0.0
            }
        };
        for i in (0..n).rev() {
            let ri = &self.r[i * w..(i + 1) * w];
            let top = (i + w - 1).min(n - 1);
            for j in (i..=top).rev() {
                let mut acc = if j == i { 1.0 / ri[0] } else { 0.0 };
                for k in i + 1..=top {
                    acc -= ri[k - i] * get(&s, k, j);
                }
                s[i * w + j - i] = acc / ri[0];
            }
        }
        s
    }
}

/// The rotation `(c, s, r)` with `c a + s b = r`, `-s a + c b = 0`, `r = hypot(a, b)`.
#[inline]
fn givens(a: f64, b: f64) -> (f64, f64, f64) {
    if b == 0.0 {
        return (1.0, 0.0, a);
    }
    // sqrt(a^2 + b^2) directly where it cannot overflow or underflow (libm's hypot
    // is several times slower and the rotations are the hot loop of least squares).
    let (x, y) = (a.abs(), b.abs());
    let big = x.max(y);
    let r = if big < 1e150 && big > 1e-150 {
        (a * a + b * b).sqrt()
    } else {
        a.hypot(b)
    };
    (a / r, b / r, r)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dense_mul(a: &[f64], n: usize, x: &[f64]) -> Vec<f64> {
        (0..n)
            .map(|i| (0..n).map(|j| a[i * n + j] * x[j]).sum())
            .collect()
    }

    #[test]
    fn bordered_lu_solves_a_cyclic_system() {
        // A cyclic tridiagonal matrix with a wrap: columns 0 moved to the border.
        let n = 7;
        let mut dense = vec![0.0; n * n];
        for i in 0..n {
            dense[i * n + i] = 4.0 + i as f64 * 0.1;
            dense[i * n + (i + 1) % n] = 1.0;
            dense[i * n + (i + n - 1) % n] = -2.0;
        }
        // Reorder columns: new = (old - 1) mod n, so old column 0 is the last (border).
        let mut rows = SparseRows::new(n, 1);
        for i in 0..n {
            rows.push((0..n).filter_map(|j| {
                let v = dense[i * n + j];
                (v != 0.0).then_some(((j + n - 1) % n, v))
            }));
        }
        let lu = rows.factor().unwrap();
        let x_true: Vec<f64> = (0..n).map(|i| (i as f64).sin() + 2.0).collect();
        let b = dense_mul(&dense, n, &x_true);
        let mut x = b.clone();
        lu.solve(&mut x, 1);
        for old in 0..n {
            let new = (old + n - 1) % n;
            assert!((x[new] - x_true[old]).abs() < 1e-13, "{x:?}");
        }
        // Transposed solve: A'^T y = c with A' the reordered matrix.
        let mut reordered = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                reordered[i * n + (j + n - 1) % n] = dense[i * n + j];
            }
        }
        let mut at = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                at[i * n + j] = reordered[j * n + i];
            }
        }
        let c = dense_mul(&at, n, &x_true);
        let mut y = c.clone();
        lu.solve_transposed(&mut y);
        for i in 0..n {
            assert!((y[i] - x_true[i]).abs() < 1e-13);
        }
        assert!(lu.condition() > 1.0 && lu.condition() < 100.0);
    }

    #[test]
    fn pivoting_handles_a_zero_diagonal() {
        let mut rows = SparseRows::new(3, 0);
        rows.push([(0, 0.0), (1, 1.0)]);
        rows.push([(0, 1.0), (1, 1.0), (2, 1.0)]);
        rows.push([(1, 1.0), (2, 3.0)]);
        let lu = rows.factor().unwrap();
        let mut b = vec![1.0, 3.0, 4.0];
        lu.solve(&mut b, 1);
        assert!((b[0] - 1.0).abs() < 1e-15 && (b[1] - 1.0).abs() < 1e-15);
        assert!((b[2] - 1.0).abs() < 1e-15);
    }

    #[test]
    fn singular_is_reported() {
        let mut rows = SparseRows::new(2, 0);
        rows.push([(0, 1.0), (1, 2.0)]);
        rows.push([(0, 2.0), (1, 4.0)]);
        assert_eq!(rows.factor().unwrap_err(), 1);
    }

    #[test]
    fn qr_matches_the_normal_equations() {
        // Fit a line to 5 points: x = [0..4], y = 1 + 2x + noise.
        let ys = [1.1, 2.9, 5.2, 6.8, 9.1];
        let mut qr = BandQr::new(2, 2, 1);
        for (i, y) in ys.iter().enumerate() {
            qr.add_row(0, &[1.0, i as f64], &[*y], 1.0);
        }
        let x = qr.solve().unwrap();
        // Normal equations: [5 10; 10 30] x = [25.1, 70.1].
        let det = 5.0 * 30.0 - 100.0;
        let a = (30.0 * 25.1 - 10.0 * 70.1) / det;
        let b = (5.0 * 70.1 - 10.0 * 25.1) / det;
        assert!((x[0] - a).abs() < 1e-13 && (x[1] - b).abs() < 1e-13);
        let rss: f64 = ys
            .iter()
            .enumerate()
            .map(|(i, y)| (y - a - b * i as f64).powi(2))
            .sum();
        assert!((qr.residual_sum_of_squares() - rss).abs() < 1e-13);
        // (R^T R)^{-1} = (A^T A)^{-1} = [30 -10; -10 5] / 50.
        let s = qr.inverse_band();
        assert!((s[0] - 0.6).abs() < 1e-14 && (s[1] + 0.2).abs() < 1e-14);
        assert!((s[2] - 0.1).abs() < 1e-14);
    }
}
