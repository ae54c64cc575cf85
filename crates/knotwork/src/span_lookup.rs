//! Constant-time span search for parameters in any order.
//!
//! [`crate::knots::find_span`] defines the span of every `u` (The NURBS Book, A2.1: the
//! largest `k` with `t_k <= u` among the domain's spans, the last non-empty span at the
//! domain's end and beyond it, the first non-empty one before the domain). A binary
//! search costs `log n` dependent loads per parameter; [`SpanLookup`] instead cuts the
//! domain into equal buckets that each remember the span at their start, so that a
//! parameter's span is its bucket's or one of the few after it.
//!
//! The bucket index `floor((u - start) * scale)` is rounded, and so are the buckets'
//! own starts `start + b / scale`: near a knot the guess can land one bucket late (the
//! product rounded up) or early. The guess is only a starting point: the search then
//! moves backward while the span starts after `u` and forward while it ends at or
//! before `u`, so it returns exactly the span `find_span` defines, whatever the guess.

/// Spans of a curve indexed from the first candidate span (`span - degree`), with the
/// buckets that guess them.
#[derive(Debug, Clone)]
pub(crate) struct SpanLookup {
    starts: Vec<f64>,
    ends: Vec<f64>,
    start: f64,
    end: f64,
    scale: f64,
    bucket: Vec<u32>,
    first: usize,
    last: usize,
}

impl SpanLookup {
    /// The lookup over candidate spans `[starts[i], ends[i])` (contiguous,
    /// `ends[i] == starts[i + 1]`, some of them empty) of the domain `[start, end]`.
    ///
    /// Requires at least one non-empty span.
    pub(crate) fn new(starts: &[f64], ends: &[f64], start: f64, end: f64) -> SpanLookup {
        let nonempty: Vec<usize> = (0..starts.len()).filter(|&i| ends[i] > starts[i]).collect();
        let (first, last) = (nonempty[0], nonempty[nonempty.len() - 1]);
        // Fine buckets: a parameter's span is then almost always its bucket's or the next.
        let count = 4 * nonempty.len();
        let scale = count as f64 / (end - start);
        let mut bucket = Vec::with_capacity(count);
        let mut idx = first;
        for b in 0..count {
            let x = start + b as f64 / scale;
            while idx < last && ends[idx] <= x {
                idx += 1;
            }
            bucket.push(idx as u32);
        }
        SpanLookup {
            starts: starts.to_vec(),
            ends: ends.to_vec(),
            start,
            end,
            scale,
            bucket,
            first,
            last,
        }
    }

    /// The first non-empty span (before the domain, parameters extrapolate from it).
    #[inline(always)]
    pub(crate) fn first(&self) -> usize {
        self.first
    }

    /// The index of the span of `u`: `find_span(knots, degree, n - 1, u) - degree`.
    #[inline(always)]
    pub(crate) fn find(&self, u: f64) -> usize {
        if u < self.start {
            return self.first;
        }
        if u >= self.end {
            return self.last;
        }
        // `start <= u < end` here, so the product is finite and non-negative (NaN is
        // never passed: parameters are checked before any kernel runs).
        let b = (((u - self.start) * self.scale) as usize).min(self.bucket.len() - 1);
        let mut idx = self.bucket[b] as usize;
        // A late guess: step back while the span starts after `u`. Empty spans start
        // where the next one does, so this ends on the non-empty span holding `u`
        // (`starts[first] = start <= u` stops it at the latest there).
        while self.starts[idx] > u {
            idx -= 1;
        }
        // An early guess: one branch-free step covers nearly every case (`ends[last] >
        // u` here, so it never passes the last span); the loop runs only where a bucket
        // holds several spans.
        idx += usize::from(self.ends[idx] <= u);
        while idx < self.last && self.ends[idx] <= u {
            idx += 1;
        }
        idx
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::knots::find_span;

    /// `find` against `find_span` at every knot, one ulp either side, and outside.
    fn agrees(t: &[f64], p: usize) {
        let n = t.len() - p - 1;
        let starts: Vec<f64> = (p..n).map(|k| t[k]).collect();
        let ends: Vec<f64> = (p..n).map(|k| t[k + 1]).collect();
        let lookup = SpanLookup::new(&starts, &ends, t[p], t[n]);
        let mut us = vec![t[p] - 1.0, t[n] + 1.0, f64::MIN, f64::MAX];
        for &x in t {
            us.extend([x, x.next_down(), x.next_up()]);
        }
        for u in us {
            assert_eq!(
                lookup.find(u) + p,
                find_span(t, p, n - 1, u),
                "u = {u:e} on {t:?}"
            );
        }
    }

    #[test]
    fn every_knot_of_uniform_non_dyadic_knots_and_its_neighbours() {
        // The bucket guess lands a span late one ulp below 5/6 on knots k/6 (bucket
        // starts and bucket indices both round); every spacing of the defect.
        for spans in [3usize, 6, 7, 10, 12, 30, 100] {
            for p in 0..=4 {
                for mult in 1..=p + 1 {
                    for corner in 1..spans {
                        let mut t = vec![0.0; p + 1];
                        for k in 1..spans {
                            let reps = if k == corner { mult } else { 1 };
                            t.extend(std::iter::repeat_n(k as f64 / spans as f64, reps));
                        }
                        t.extend(std::iter::repeat_n(1.0, p + 1));
                        agrees(&t, p);
                    }
                }
            }
        }
    }

    #[test]
    fn unclamped_and_clustered_knots() {
        let t: Vec<f64> = (0..20).map(|k| (k as f64 / 19.0).powi(3)).collect();
        for p in 0..=5 {
            agrees(&t, p);
        }
        let t: Vec<f64> = (0..15).map(|k| k as f64 * 1e-200).collect();
        agrees(&t, 3);
    }
}
