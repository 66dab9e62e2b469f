//! The constant linear part of a second-order system, y = [x, v, quadratures] with x' = v and
//! v' = -M^-1 (K x + C v) + the rest, and the solution of an implicit stage with it,
//! (I - a L) z = b, through S(a) = M + a C + a^2 K: with x = b_x + a v,
//! S(a) v = M b_v - a K b_x. S is symmetric positive definite (M > 0, K and C symmetric and
//! positive semidefinite), factored as P S P^T = L L^T in a minimum-degree elimination order
//! ([George & Liu 1981], ch. 5),
//! so that the solves cost the nonzeros of L, not n^2.

use nalgebra::DMatrix;

/// A spring and damper k v v^T, c v v^T along the direction v (a mesh's line of action).
#[derive(Debug, Clone, PartialEq)]
pub struct RankOne {
    pub v: Vec<(usize, f64)>,
    pub stiffness: f64,
    pub damping: f64,
}

impl RankOne {
    fn project(&self, x: &[f64]) -> f64 {
        self.v.iter().map(|&(i, vi)| vi * x[i]).sum()
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct LinearPart {
    mass: Vec<f64>,
    inverse_mass: Vec<f64>,
    /// K and C: these nonzeros (row, column, K_rc, C_rc) and the rank-one terms.
    entries: Vec<(usize, usize, f64, f64)>,
    rank_ones: Vec<RankOne>,
    /// The elimination order: order[k] is the coordinate eliminated k-th, at position[order[k]] = k.
    order: Vec<usize>,
    position: Vec<usize>,
}

impl LinearPart {
    /// The part of diagonal mass `mass` with K and C the sums of `entries` (row, column, K_rc,
    /// C_rc) and of the rank-one terms; None unless M > 0 and the entries are symmetric (to
    /// 1e-12 of their largest).
    pub fn new(mass: Vec<f64>, entries: Vec<(usize, usize, f64, f64)>, rank_ones: Vec<RankOne>) -> Option<LinearPart> {
        let n = mass.len();
        let mut dense = DMatrix::<f64>::zeros(n, 2 * n);
        for &(i, j, k, c) in &entries {
            if i >= n || j >= n {
                return None;
            }
            dense[(i, j)] += k;
            dense[(i, n + j)] += c;
        }
        let largest = dense.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let symmetric = (0..n).all(|i| {
            (0..i).all(|j| (dense[(i, j)] - dense[(j, i)]).abs() <= 1e-12 * largest && (dense[(i, n + j)] - dense[(j, n + i)]).abs() <= 1e-12 * largest)
        });
        if !symmetric || mass.iter().any(|&m| m.is_nan() || m <= 0.0) || rank_ones.iter().any(|r| r.v.iter().any(|&(i, _)| i >= n)) {
            return None;
        }
        let order = minimum_degree_order(n, &entries, &rank_ones);
        let mut position = vec![0; n];
        for (k, &i) in order.iter().enumerate() {
            position[i] = k;
        }
        Some(LinearPart { inverse_mass: mass.iter().map(|m| 1.0 / m).collect(), mass, entries, rank_ones, order, position })
    }

    /// The coordinates n (y holds 2n states, then the quadratures).
    pub fn coordinates(&self) -> usize {
        self.mass.len()
    }

    /// out[..2n] = (L y)[..2n] = [v, -M^-1 (K x + C v)].
    pub fn apply(&self, y: &[f64], out: &mut [f64]) {
        let n = self.coordinates();
        let (x, v) = (&y[..n], &y[n..2 * n]);
        out[..n].copy_from_slice(v);
        let acc = &mut out[n..2 * n];
        acc.iter_mut().for_each(|a| *a = 0.0);
        for &(i, j, k, c) in &self.entries {
            acc[i] -= k * x[j] + c * v[j];
        }
        for r in &self.rank_ones {
            let force = r.stiffness * r.project(x) + r.damping * r.project(v);
            for &(i, vi) in &r.v {
                acc[i] -= force * vi;
            }
        }
        for (a, inverse) in acc.iter_mut().zip(&self.inverse_mass) {
            *a *= inverse;
        }
    }
}

/// Greedy minimum degree on the graph of the off-diagonal nonzeros: eliminate the coordinate
/// with the fewest neighbours, join its neighbours, repeat.
fn minimum_degree_order(n: usize, entries: &[(usize, usize, f64, f64)], rank_ones: &[RankOne]) -> Vec<usize> {
    let mut adjacent = vec![vec![false; n]; n];
    let pairs = entries.iter().map(|&(i, j, ..)| (i, j));
    let cliques = rank_ones.iter().flat_map(|r| r.v.iter().flat_map(move |&(i, _)| r.v.iter().map(move |&(j, _)| (i, j))));
    for (i, j) in pairs.chain(cliques) {
        if i != j {
            adjacent[i][j] = true;
            adjacent[j][i] = true;
        }
    }
    let mut eliminated = vec![false; n];
    let mut order = Vec::with_capacity(n);
    for _ in 0..n {
        let degree = |i: usize| (0..n).filter(|&j| !eliminated[j] && adjacent[i][j]).count();
        let next = (0..n).filter(|&i| !eliminated[i]).min_by_key(|&i| degree(i)).expect("one left");
        eliminated[next] = true;
        let neighbours: Vec<usize> = (0..n).filter(|&j| !eliminated[j] && adjacent[next][j]).collect();
        for &p in &neighbours {
            for &q in &neighbours {
                if p != q {
                    adjacent[p][q] = true;
                }
            }
        }
        order.push(next);
    }
    order
}

/// The Cholesky factor of S(a) = M + a C + a^2 K in the part's elimination order, its rows
/// kept as their nonzeros. Refactoring for another a reuses every buffer.
#[derive(Debug, Clone, Default)]
pub struct StageFactor {
    pub(super) a: f64,
    dense: Vec<f64>,
    /// Row k of L below the diagonal: columns[starts[k]..starts[k + 1]] and values.
    starts: Vec<usize>,
    columns: Vec<usize>,
    values: Vec<f64>,
    /// 1 / l_kk.
    inverse_diagonal: Vec<f64>,
}

impl StageFactor {
    /// Factors S(a); false when it is not positive definite (which M > 0 rules out for a >= 0).
    pub fn factor(&mut self, part: &LinearPart, a: f64) -> bool {
        let n = part.coordinates();
        self.a = a;
        self.dense.clear();
        self.dense.resize(n * n, 0.0);
        let position = &part.position;
        for &(i, j, k, c) in &part.entries {
            self.dense[position[i] * n + position[j]] += a * c + a * a * k;
        }
        for r in &part.rank_ones {
            let weight = a * r.damping + a * a * r.stiffness;
            for &(i, vi) in &r.v {
                for &(j, vj) in &r.v {
                    self.dense[position[i] * n + position[j]] += weight * vi * vj;
                }
            }
        }
        for (i, &m) in part.mass.iter().enumerate() {
            self.dense[position[i] * (n + 1)] += m;
        }
        // Row-oriented Cholesky of the lower triangle: l_ij = (s_ij - sum_k<j l_ik l_jk) / l_jj.
        let s = &mut self.dense;
        for i in 0..n {
            for j in 0..=i {
                let mut sum = s[i * n + j];
                for k in 0..j {
                    sum -= s[i * n + k] * s[j * n + k];
                }
                if i == j {
                    if sum.is_nan() || sum <= 0.0 {
                        return false;
                    }
                    s[i * n + i] = sum.sqrt();
                } else {
                    s[i * n + j] = sum / s[j * n + j];
                }
            }
        }
        self.starts.clear();
        self.columns.clear();
        self.values.clear();
        self.inverse_diagonal.clear();
        for i in 0..n {
            self.starts.push(self.columns.len());
            for j in 0..i {
                let l = s[i * n + j];
                if l != 0.0 {
                    self.columns.push(j);
                    self.values.push(l);
                }
            }
            self.inverse_diagonal.push(1.0 / s[i * n + i]);
        }
        self.starts.push(self.columns.len());
        true
    }

    /// Solves (I - a L) z = b on the first 2n components (`work`: n numbers).
    pub fn solve(&self, part: &LinearPart, b: &[f64], z: &mut [f64], work: &mut [f64]) {
        let n = part.coordinates();
        let a = self.a;
        let (bx, bv) = (&b[..n], &b[n..2 * n]);
        // r = M b_v - a K b_x, in elimination order.
        let r = &mut work[..n];
        r.iter_mut().for_each(|v| *v = 0.0);
        let (zx, zv) = z[..2 * n].split_at_mut(n);
        zv.iter_mut().for_each(|v| *v = 0.0);
        for &(i, j, k, _) in &part.entries {
            zv[i] -= a * k * bx[j];
        }
        for r in &part.rank_ones {
            let force = a * r.stiffness * r.project(bx);
            for &(i, vi) in &r.v {
                zv[i] -= force * vi;
            }
        }
        for (k, &i) in part.order.iter().enumerate() {
            r[k] = part.mass[i] * bv[i] + zv[i];
        }
        // L y = r, then L^T w = y, in place.
        for k in 0..n {
            let row = self.starts[k]..self.starts[k + 1];
            let sum: f64 = self.columns[row.clone()].iter().zip(&self.values[row]).map(|(&j, l)| l * r[j]).sum();
            r[k] = (r[k] - sum) * self.inverse_diagonal[k];
        }
        for k in (0..n).rev() {
            r[k] *= self.inverse_diagonal[k];
            let rk = r[k];
            for idx in self.starts[k]..self.starts[k + 1] {
                r[self.columns[idx]] -= self.values[idx] * rk;
            }
        }
        for (k, &i) in part.order.iter().enumerate() {
            zv[i] = r[k];
            zx[i] = bx[i] + a * r[k];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stage_solve_inverts_i_minus_a_l() {
        // A chain of five masses with springs and dampers, one to ground.
        let n = 5;
        let mass = vec![1.0, 2.0, 0.5, 3.0, 1.5];
        let (mut k, mut c) = (DMatrix::zeros(n, n), DMatrix::zeros(n, n));
        for i in 0..n {
            let (ki, ci) = (100.0 * (i + 1) as f64, 0.3 * (i + 1) as f64);
            k[(i, i)] += ki;
            c[(i, i)] += ci;
            if i > 0 {
                k[(i - 1, i - 1)] += ki;
                k[(i - 1, i)] -= ki;
                k[(i, i - 1)] -= ki;
                c[(i - 1, i - 1)] += ci;
                c[(i - 1, i)] -= ci;
                c[(i, i - 1)] -= ci;
            }
        }
        let entries = (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .map(|(i, j)| (i, j, k[(i, j)], c[(i, j)]))
            .filter(|e| e.2 != 0.0 || e.3 != 0.0)
            .collect::<Vec<_>>();
        // A mesh-like spring between the first and the last mass.
        let mesh = RankOne { v: vec![(0, 0.8), (4, -1.1)], stiffness: 700.0, damping: 0.4 };
        let part = LinearPart::new(mass, entries.clone(), vec![mesh]).expect("symmetric, positive masses");
        let mut factor = StageFactor::default();
        assert!(factor.factor(&part, 0.07));
        let b: Vec<f64> = (0..2 * n).map(|i| (i as f64 * 0.7).sin()).collect();
        let (mut z, mut work, mut lz) = (vec![0.0; 2 * n], vec![0.0; n], vec![0.0; 2 * n]);
        factor.solve(&part, &b, &mut z, &mut work);
        part.apply(&z, &mut lz);
        for i in 0..2 * n {
            assert!((z[i] - 0.07 * lz[i] - b[i]).abs() < 1e-12, "component {i}: {} against {}", z[i] - 0.07 * lz[i], b[i]);
        }
        let mut asymmetric = entries;
        asymmetric.push((0, 1, 1.0, 0.0));
        assert!(LinearPart::new(vec![1.0; n], asymmetric, Vec::new()).is_none());
    }
}
