//! Sparse LU factorisation with a fixed pattern, for the body matrix of an assembled drivetrain.
//!
//! The pattern (which bodies an element couples) is known when the network is built and never
//! changes; only values do. So the ordering (greedy minimum degree, which eliminates the leaves
//! of a drivetrain tree first and produces no fill there) and the symbolic fill are computed once,
//! and every numeric factorisation and solve runs on preallocated arrays without allocating.
//!
//! No pivoting: the body matrix is M + h·D + h²·K with M positive diagonal and D, K positive
//! semi-definite (dissipative and elastic couplings), so it is positive definite up to small
//! non-symmetric terms (gear efficiency, tire slip, engine torque slope). A pivot that is not
//! clearly positive is reported as an error rather than divided by.

use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct SparseLu {
    n: usize,
    /// `perm[old] = new` position in elimination order.
    perm: Vec<usize>,
    row_ptr: Vec<usize>,
    /// Column indices (permuted numbering), sorted within each row.
    cols: Vec<usize>,
    /// Index of the diagonal entry of each row in `cols`.
    diag: Vec<usize>,
    /// Matrix values; after `factor` they hold L (unit lower, below the diagonal) and U.
    vals: Vec<f64>,
    work: Vec<f64>,
    /// The elimination as a list, computed once from the pattern: for each row i
    /// (`lower_ptr[i]..lower_ptr[i + 1]`), each entry (i, k) left of the diagonal in column
    /// order as (its slot, the slot of pivot k); for each of those
    /// (`update_ptr[m]..update_ptr[m + 1]`) the updates (slot of U(k, j), slot of (i, j)).
    lower_ptr: Vec<u32>,
    /// (slot of (i, k), k)
    lower: Vec<(u32, u32)>,
    /// 1/pivot of every row after `factor`.
    inv_pivot: Vec<f64>,
    update_ptr: Vec<u32>,
    update: Vec<(u32, u32)>,
}

impl SparseLu {
    /// Symbolic analysis for an n×n matrix whose off-diagonal non-zeros are `edges` (in both
    /// directions; the pattern is made symmetric). The diagonal is always present.
    #[allow(clippy::needless_range_loop, reason = "the slot number q is stored, not only used to index cols")]
    pub fn new(n: usize, edges: &[(usize, usize)]) -> SparseLu {
        let mut adj: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); n];
        for &(i, j) in edges {
            if i != j {
                adj[i].insert(j);
                adj[j].insert(i);
            }
        }
        let order = minimum_degree_order(&adj);
        let mut perm = vec![0; n];
        for (new, &old) in order.iter().enumerate() {
            perm[old] = new;
        }
        // Symbolic fill in permuted numbering: row i gets, for each k < i in its pattern
        // (including fill already added), the upper part of row k.
        let mut rows: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); n];
        for old in 0..n {
            let i = perm[old];
            rows[i].insert(i);
            for &o in &adj[old] {
                rows[i].insert(perm[o]);
            }
        }
        // Symmetric pattern: fill in row i from row k (k<i) also appears in column i of row k,
        // which is row k's upper part; processing rows in order and mirroring keeps it symmetric.
        for i in 0..n {
            loop {
                let lower: Vec<usize> = rows[i].iter().copied().filter(|&k| k < i).collect();
                let mut added = false;
                for k in lower {
                    let upper: Vec<usize> = rows[k].iter().copied().filter(|&j| j > k).collect();
                    for j in upper {
                        if rows[i].insert(j) {
                            added = true;
                            rows[j].insert(i);
                        }
                    }
                }
                if !added {
                    break;
                }
            }
        }
        let mut row_ptr = Vec::with_capacity(n + 1);
        let mut cols = Vec::new();
        let mut diag = Vec::with_capacity(n);
        row_ptr.push(0);
        for (i, r) in rows.iter().enumerate() {
            for &j in r {
                if j == i {
                    diag.push(cols.len());
                }
                cols.push(j);
            }
            row_ptr.push(cols.len());
        }
        let nnz = cols.len();
        assert!(nnz < u32::MAX as usize, "matrix too large");
        let (mut lower_ptr, mut lower, mut update_ptr, mut update) = (vec![0u32], Vec::new(), vec![0u32], Vec::new());
        for i in 0..n {
            let slot_in_row =
                |j: usize| row_ptr[i] + cols[row_ptr[i]..row_ptr[i + 1]].binary_search(&j).expect("symbolic fill");
            for p in row_ptr[i]..diag[i] {
                let k = cols[p];
                lower.push((p as u32, k as u32));
                for q in diag[k] + 1..row_ptr[k + 1] {
                    update.push((q as u32, slot_in_row(cols[q]) as u32));
                }
                update_ptr.push(update.len() as u32);
            }
            lower_ptr.push(lower.len() as u32);
        }
        SparseLu {
            n,
            perm,
            row_ptr,
            cols,
            diag,
            vals: vec![0.0; nnz],
            work: vec![0.0; n],
            lower_ptr,
            lower,
            inv_pivot: vec![0.0; n],
            update_ptr,
            update,
        }
    }

    pub fn dim(&self) -> usize {
        self.n
    }
    pub fn nnz(&self) -> usize {
        self.cols.len()
    }

    /// Storage position of entry (i, j) in original numbering; `None` if outside the pattern.
    pub fn slot(&self, i: usize, j: usize) -> Option<usize> {
        let (pi, pj) = (self.perm[i], self.perm[j]);
        let row = &self.cols[self.row_ptr[pi]..self.row_ptr[pi + 1]];
        row.binary_search(&pj).ok().map(|k| self.row_ptr[pi] + k)
    }

    pub fn clear(&mut self) {
        self.vals.iter_mut().for_each(|v| *v = 0.0);
    }
    #[inline]
    pub fn add_at(&mut self, slot: usize, v: f64) {
        self.vals[slot] += v;
    }
    pub fn values(&self) -> &[f64] {
        &self.vals
    }
    pub fn values_mut(&mut self) -> &mut [f64] {
        &mut self.vals
    }

    /// In-place LU (row-wise, IKJ order) of the values currently stored, following the
    /// elimination list made from the pattern (no search, no scatter into a work row).
    pub fn factor(&mut self) -> Result<(), String> {
        let vals = &mut self.vals[..];
        let inv = &mut self.inv_pivot[..];
        let mut m = 0;
        for i in 0..self.n {
            let (l0, l1) = (self.lower_ptr[i] as usize, self.lower_ptr[i + 1] as usize);
            for &(p, k) in &self.lower[l0..l1] {
                let l = vals[p as usize] * inv[k as usize];
                vals[p as usize] = l;
                let (u0, u1) = (self.update_ptr[m] as usize, self.update_ptr[m + 1] as usize);
                for &(q, t) in &self.update[u0..u1] {
                    vals[t as usize] -= l * vals[q as usize];
                }
                m += 1;
            }
            let pivot = vals[self.diag[i]];
            if !(pivot > 0.0 && pivot.is_finite()) {
                return Err(format!(
                    "the linear system of the implicit step is singular or indefinite (pivot {pivot:e} at unknown {i}): \
                     a body without inertia, or couplings that remove every degree of freedom"
                ));
            }
            inv[i] = 1.0 / pivot;
        }
        Ok(())
    }

    /// `factor` of two matrices with the same pattern (built by cloning one `SparseLu`), in
    /// one pass over the elimination list: the same operations on each, so the same results,
    /// with the index loads shared and the two independent chains of arithmetic interleaved.
    pub fn factor_pair(a: &mut SparseLu, b: &mut SparseLu) -> Result<(), String> {
        if a.vals.len() != b.vals.len() || a.n != b.n || a.update.len() != b.update.len() {
            a.factor()?;
            return b.factor();
        }
        let (va, vb) = (&mut a.vals[..], &mut b.vals[..]);
        let (ia, ib) = (&mut a.inv_pivot[..], &mut b.inv_pivot[..]);
        let mut m = 0;
        for i in 0..a.n {
            let (l0, l1) = (a.lower_ptr[i] as usize, a.lower_ptr[i + 1] as usize);
            for &(p, k) in &a.lower[l0..l1] {
                let (p, k) = (p as usize, k as usize);
                let la = va[p] * ia[k];
                let lb = vb[p] * ib[k];
                va[p] = la;
                vb[p] = lb;
                let (u0, u1) = (a.update_ptr[m] as usize, a.update_ptr[m + 1] as usize);
                for &(q, t) in &a.update[u0..u1] {
                    let (q, t) = (q as usize, t as usize);
                    va[t] -= la * va[q];
                    vb[t] -= lb * vb[q];
                }
                m += 1;
            }
            let d = a.diag[i];
            for (pivot, inv) in [(va[d], &mut ia[i]), (vb[d], &mut ib[i])] {
                if !(pivot > 0.0 && pivot.is_finite()) {
                    return Err(format!(
                        "the linear system of the implicit step is singular or indefinite (pivot {pivot:e} at unknown {i}): \
                         a body without inertia, or couplings that remove every degree of freedom"
                    ));
                }
                *inv = 1.0 / pivot;
            }
        }
        Ok(())
    }

    /// Solves A·x = b after `factor`; `b` (original numbering) is overwritten with x.
    pub fn solve(&mut self, b: &mut [f64]) {
        let n = self.n;
        let (vals, cols, work) = (&self.vals[..], &self.cols[..], &mut self.work[..n]);
        for (&new, &x) in self.perm.iter().zip(b.iter()) {
            work[new] = x;
        }
        for i in 0..n {
            let (r0, d) = (self.row_ptr[i], self.diag[i]);
            let mut s = work[i];
            for (&c, &v) in cols[r0..d].iter().zip(&vals[r0..d]) {
                s -= v * work[c];
            }
            work[i] = s;
        }
        for i in (0..n).rev() {
            let (d, r1) = (self.diag[i], self.row_ptr[i + 1]);
            let mut s = work[i];
            for (&c, &v) in cols[d + 1..r1].iter().zip(&vals[d + 1..r1]) {
                s -= v * work[c];
            }
            work[i] = s * self.inv_pivot[i];
        }
        for (&new, x) in self.perm.iter().zip(b.iter_mut()) {
            *x = work[new];
        }
    }
}

/// Greedy minimum-degree elimination order on a symmetric graph.
fn minimum_degree_order(adj: &[BTreeSet<usize>]) -> Vec<usize> {
    let n = adj.len();
    let mut graph: Vec<BTreeSet<usize>> = adj.to_vec();
    let mut eliminated = vec![false; n];
    let mut order = Vec::with_capacity(n);
    for _ in 0..n {
        let v = (0..n).filter(|&v| !eliminated[v]).min_by_key(|&v| (graph[v].len(), v)).expect("a vertex is left");
        eliminated[v] = true;
        order.push(v);
        let nb: Vec<usize> = graph[v].iter().copied().collect();
        for &a in &nb {
            graph[a].remove(&v);
            for &b in &nb {
                if a != b {
                    graph[a].insert(b);
                }
            }
        }
        graph[v].clear();
    }
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    #[allow(clippy::needless_range_loop, reason = "rows i and k of the same matrix are indexed together")]
    fn dense_solve(a: &[Vec<f64>], b: &[f64]) -> Vec<f64> {
        let n = b.len();
        let mut m: Vec<Vec<f64>> = a.to_vec();
        let mut x = b.to_vec();
        for k in 0..n {
            for i in k + 1..n {
                let l = m[i][k] / m[k][k];
                for j in k..n {
                    m[i][j] -= l * m[k][j];
                }
                x[i] -= l * x[k];
            }
        }
        for i in (0..n).rev() {
            let mut s = x[i];
            for j in i + 1..n {
                s -= m[i][j] * x[j];
            }
            x[i] = s / m[i][i];
        }
        x
    }

    #[test]
    #[allow(clippy::needless_range_loop, reason = "rows and columns of the same matrix are indexed together")]
    fn matches_dense_solution_on_a_graph_with_a_loop() {
        // A star (vehicle body 0 joined to wheels 1..4) plus a chain 4-5-6 and a loop 1-2.
        let edges = [(0, 1), (0, 2), (0, 3), (0, 4), (4, 5), (5, 6), (1, 2)];
        let n = 7;
        let mut a = vec![vec![0.0; n]; n];
        for i in 0..n {
            a[i][i] = 10.0 + i as f64;
        }
        for (k, &(i, j)) in edges.iter().enumerate() {
            a[i][j] = -1.0 - 0.1 * k as f64;
            a[j][i] = -1.2 - 0.05 * k as f64; // slightly non-symmetric
        }
        let mut lu = SparseLu::new(n, &edges);
        for i in 0..n {
            for j in 0..n {
                if a[i][j] != 0.0 {
                    let s = lu.slot(i, j).unwrap();
                    lu.add_at(s, a[i][j]);
                }
            }
        }
        lu.factor().unwrap();
        let b: Vec<f64> = (0..n).map(|i| crate::math::sin(i as f64) + 1.0).collect();
        let mut x = b.clone();
        lu.solve(&mut x);
        let xd = dense_solve(&a, &b);
        for i in 0..n {
            assert!((x[i] - xd[i]).abs() < 1e-13, "{i}: {} vs {}", x[i], xd[i]);
        }
    }

    #[test]
    fn chain_has_no_fill() {
        let n = 1000;
        let edges: Vec<(usize, usize)> = (0..n - 1).map(|i| (i, i + 1)).collect();
        let lu = SparseLu::new(n, &edges);
        assert_eq!(lu.nnz(), n + 2 * (n - 1));
    }

    #[test]
    fn refuses_a_singular_matrix() {
        let mut lu = SparseLu::new(2, &[(0, 1)]);
        for (i, j, v) in [(0, 0, 1.0), (0, 1, 1.0), (1, 0, 1.0), (1, 1, 1.0)] {
            let s = lu.slot(i, j).unwrap();
            lu.add_at(s, v);
        }
        assert!(lu.factor().is_err());
    }
}
