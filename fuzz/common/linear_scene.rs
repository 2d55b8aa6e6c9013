//! The linear-light targets' scenes read from the fuzz input: the floor `[-4, 4]²` at height
//! 0, 1–3 lattice solids (`lattice`) and a linear light between two half-lattice points (along
//! edges, in face planes, ending on polygons).

use super::bytes::Bytes;
use super::lattice;
use penumbra::kernel::Point3;
use penumbra::num::{RationalBackend, Q};
use penumbra::scene::{Light, Scene, SceneBuilder};

/// A half-lattice coordinate in `[lo, hi]` read from `b`.
pub fn half(b: &mut Bytes, lo: i64, hi: i64) -> Q {
    Q::from_ratio(b.int(2 * lo, 2 * hi), 2)
}

/// The scene's builder and the light's ends; `None` when the two ends coincide.
pub fn floor_solids_linear_light(b: &mut Bytes) -> Option<(SceneBuilder, Point3<Q>, Point3<Q>)> {
    let p = |x, y, z| Point3::<Q>::from_i64(x, y, z);
    let mut builder = Scene::builder();
    builder.add_lamina(vec![p(-4, -4, 0), p(4, -4, 0), p(4, 4, 0), p(-4, 4, 0)]);
    lattice::add_solids(b, &mut builder);
    let mut end = || Point3::new([half(b, -3, 3), half(b, -3, 3), half(b, 0, 5)]);
    let (la, lb) = (end(), end());
    if la == lb {
        return None;
    }
    builder.add_light(Light::Linear([la.clone(), lb.clone()]));
    Some((builder, la, lb))
}
