//! Disjoint sets over `0..n` (union by smaller index, path compression): the components of
//! the visibility map's pieces and of the curve arrangements' points, supports and vertices.

/// Disjoint sets of indices; each set's representative is its smallest member.
///
/// ```
/// use penumbra::topology::UnionFind;
/// let mut u = UnionFind::new(3);
/// u.union(2, 1);
/// assert_eq!(u.find(2), 1);
/// assert_eq!(u.add(), 3);
/// assert_eq!(u.find(3), 3);
/// ```
#[derive(Clone, Debug)]
pub struct UnionFind(Vec<usize>);

impl UnionFind {
    /// `n` singletons.
    pub fn new(n: usize) -> UnionFind {
        UnionFind((0..n).collect())
    }

    /// A new singleton; returns its index.
    pub fn add(&mut self) -> usize {
        self.0.push(self.0.len());
        self.0.len() - 1
    }

    /// The representative of `x`'s set (the set's smallest index).
    pub fn find(&mut self, x: usize) -> usize {
        let mut r = x;
        while self.0[r] != r {
            r = self.0[r];
        }
        let mut y = x;
        while self.0[y] != r {
            let n = self.0[y];
            self.0[y] = r;
            y = n;
        }
        r
    }

    /// Merges the sets of `a` and `b`.
    pub fn union(&mut self, a: usize, b: usize) {
        let (a, b) = (self.find(a), self.find(b));
        if a != b {
            self.0[a.max(b)] = a.min(b);
        }
    }
}
