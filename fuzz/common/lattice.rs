//! Lattice solids read from the fuzz input (shared by the pipeline targets): 1–3 axis-aligned
//! boxes on integer coordinates (stacked, touching), horizontal or vertical laminae.

use super::bytes::Bytes;
use penumbra::kernel::Point3;
use penumbra::num::Q;
use penumbra::scene::SceneBuilder;

fn p(x: i64, y: i64, z: i64) -> Point3<Q> {
    Point3::from_i64(x, y, z)
}

/// Adds 1–3 lattice solids read from `b` to `builder`.
pub fn add_solids(b: &mut Bytes, builder: &mut SceneBuilder) {
    let n_solids = b.int(1, 3);
    for _ in 0..n_solids {
        let kind = b.next() % 3;
        let (x, y, z) = (b.int(-2, 1), b.int(-2, 1), b.int(0, 2));
        let (dx, dy, dz) = (b.int(1, 2), b.int(1, 2), b.int(1, 2));
        match kind {
            0 => {
                builder.add_box(p(x, y, z), p(x + dx, y + dy, z + dz));
            }
            1 => {
                // horizontal lamina at height z + dz (on a box top when stacked)
                let h = z + dz;
                builder.add_lamina(vec![
                    p(x, y, h),
                    p(x + dx, y, h),
                    p(x + dx, y + dy, h),
                    p(x, y + dy, h),
                ]);
            }
            _ => {
                // vertical lamina, in a plane x = const or y = const
                if b.next().is_multiple_of(2) {
                    builder.add_lamina(vec![
                        p(x, y, z),
                        p(x + dx, y, z),
                        p(x + dx, y, z + dz),
                        p(x, y, z + dz),
                    ]);
                } else {
                    builder.add_lamina(vec![
                        p(x, y, z),
                        p(x, y + dy, z),
                        p(x, y + dy, z + dz),
                        p(x, y, z + dz),
                    ]);
                }
            }
        }
    }
}
