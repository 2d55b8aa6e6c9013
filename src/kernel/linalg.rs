//! Small exact linear algebra: null spaces and the diagonalisation of symmetric forms.

use crate::num::{RationalBackend, Sign};

/// A basis of the null space `{x : A x = 0}` of an `r × n` matrix (rows), exactly.
///
/// # Example
/// ```
/// use penumbra::kernel::linalg::null_space;
/// use penumbra::num::{Q, RationalBackend};
/// let q = |v: i64| Q::from_i64_exact(v);
/// let a = vec![vec![q(1), q(2), q(3)], vec![q(2), q(4), q(6)]];
/// assert_eq!(null_space(&a, 3).len(), 2);
/// ```
pub fn null_space<R: RationalBackend>(rows: &[Vec<R>], n: usize) -> Vec<Vec<R>> {
    let mut m: Vec<Vec<R>> = rows.to_vec();
    let mut pivots: Vec<usize> = Vec::new();
    let mut r = 0;
    for c in 0..n {
        let Some(p) = (r..m.len()).find(|&i| !m[i][c].is_zero()) else {
            continue;
        };
        m.swap(r, p);
        let inv = m[r][c].inv().expect("nonzero pivot");
        for j in 0..n {
            m[r][j] = m[r][j].clone() * inv.clone();
        }
        for i in 0..m.len() {
            if i != r && !m[i][c].is_zero() {
                let f = m[i][c].clone();
                for j in 0..n {
                    let v = m[r][j].clone() * f.clone();
                    m[i][j] = m[i][j].clone() - v;
                }
            }
        }
        pivots.push(c);
        r += 1;
        if r == m.len() {
            break;
        }
    }
    let mut basis = Vec::new();
    for free in (0..n).filter(|c| !pivots.contains(c)) {
        let mut v = vec![R::zero(); n];
        v[free] = R::one();
        for (i, &pc) in pivots.iter().enumerate() {
            v[pc] = -m[i][free].clone();
        }
        basis.push(v);
    }
    basis
}

/// The rank of a matrix given by rows.
pub fn rank<R: RationalBackend>(rows: &[Vec<R>], n: usize) -> usize {
    n - null_space(rows, n).len()
}

/// A diagonalisation of a symmetric bilinear form: `basis[i]` are vectors (in the original
/// coordinates) with `B(basis[i], basis[j]) = 0` for `i != j` and `B(basis[i], basis[i]) =
/// diag[i]`. Zero entries of `diag` come last and span the radical (kernel) of the form.
#[derive(Clone, Debug)]
pub struct Diagonal<R> {
    /// Orthogonal basis vectors.
    pub basis: Vec<Vec<R>>,
    /// The form's value on each basis vector.
    pub diag: Vec<R>,
}

impl<R: RationalBackend> Diagonal<R> {
    /// `(positive, negative, zero)` counts — the signature (Sylvester's law of inertia).
    pub fn signature(&self) -> (usize, usize, usize) {
        let mut s = (0, 0, 0);
        for d in &self.diag {
            match d.exact_sign() {
                Sign::Positive => s.0 += 1,
                Sign::Negative => s.1 += 1,
                Sign::Zero => s.2 += 1,
            }
        }
        s
    }
}

/// Diagonalises the symmetric form with Gram matrix `g` (`k × k`) exactly (symmetric Gaussian
/// elimination with the usual fix for a zero diagonal).
pub fn diagonalize<R: RationalBackend>(g: &[Vec<R>]) -> Diagonal<R> {
    let k = g.len();
    let mut g: Vec<Vec<R>> = g.to_vec();
    // basis vectors as rows of the change-of-basis matrix
    let mut p: Vec<Vec<R>> = (0..k)
        .map(|i| {
            (0..k)
                .map(|j| if i == j { R::one() } else { R::zero() })
                .collect()
        })
        .collect();
    let mut out_b = Vec::new();
    let mut out_d = Vec::new();
    let mut active: Vec<usize> = (0..k).collect();
    while !active.is_empty() {
        // find a nonzero diagonal entry; else make one from a nonzero off-diagonal entry
        let piv = active.iter().copied().find(|&i| !g[i][i].is_zero());
        let piv = match piv {
            Some(i) => i,
            None => {
                let mut found = None;
                'o: for &i in &active {
                    for &j in &active {
                        if i != j && !g[i][j].is_zero() {
                            found = Some((i, j));
                            break 'o;
                        }
                    }
                }
                let Some((i, j)) = found else { break };
                // e_i <- e_i + e_j: new g_ii = g_ii + 2 g_ij + g_jj = 2 g_ij != 0
                for c in 0..k {
                    let v = p[j][c].clone();
                    p[i][c] = p[i][c].clone() + v;
                }
                for c in 0..k {
                    let v = g[j][c].clone();
                    g[i][c] = g[i][c].clone() + v;
                }
                for r in 0..k {
                    let v = g[r][j].clone();
                    g[r][i] = g[r][i].clone() + v;
                }
                i
            }
        };
        let d = g[piv][piv].clone();
        let dinv = d.inv().expect("nonzero pivot");
        for &j in &active {
            if j == piv || g[piv][j].is_zero() {
                continue;
            }
            let f = g[piv][j].clone() * dinv.clone();
            // e_j <- e_j - f e_piv
            for c in 0..k {
                let v = p[piv][c].clone() * f.clone();
                p[j][c] = p[j][c].clone() - v;
            }
            for c in 0..k {
                let v = g[piv][c].clone() * f.clone();
                g[j][c] = g[j][c].clone() - v;
            }
            for r in 0..k {
                let v = g[r][piv].clone() * f.clone();
                g[r][j] = g[r][j].clone() - v;
            }
        }
        out_b.push(p[piv].clone());
        out_d.push(d);
        active.retain(|&x| x != piv);
    }
    for &i in &active {
        out_b.push(p[i].clone());
        out_d.push(R::zero());
    }
    Diagonal {
        basis: out_b,
        diag: out_d,
    }
}
