//! Object hierarchies: each object's transform is relative to its parent's
//! frame, so its world matrix is the lecture's child → parent change of basis
//! applied up the chain: `world(child) = world(parent) · local(child)`.

use glam::Mat4;

/// The evaluation order of a forest given as parent links: every parent comes
/// before its children, and objects otherwise keep their listed order.
///
/// Returns the cycle, as a list of indices starting and ending at the same
/// object, when the links are not a forest.
///
/// ```
/// use gimbal::scene::hierarchy::evaluation_order;
/// // 0's parent is 2, 2's parent is 1.
/// assert_eq!(evaluation_order(&[Some(2), None, Some(1)]), Ok(vec![1, 2, 0]));
/// assert_eq!(evaluation_order(&[Some(1), Some(0)]), Err(vec![0, 1, 0]));
/// ```
pub fn evaluation_order(parents: &[Option<usize>]) -> Result<Vec<usize>, Vec<usize>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        OnPath,
        Done,
    }
    let mut marks = vec![Mark::New; parents.len()];
    let mut order = Vec::with_capacity(parents.len());
    for start in 0..parents.len() {
        // Walk up from `start` to the first object already placed (or a root),
        // then place the walked path top-down. Iterative, so deep chains cannot
        // overflow the stack.
        let mut path = Vec::new();
        let mut at = Some(start);
        while let Some(i) = at {
            match marks[i] {
                Mark::Done => break,
                Mark::OnPath => {
                    let first = path.iter().position(|&p| p == i).unwrap_or(0);
                    let mut cycle: Vec<usize> = path[first..].to_vec();
                    cycle.push(i);
                    return Err(cycle);
                }
                Mark::New => {
                    marks[i] = Mark::OnPath;
                    path.push(i);
                    // A link out of range (hand-made input only) counts as no parent.
                    at = parents.get(i).copied().flatten().filter(|&p| p < parents.len());
                }
            }
        }
        for &i in path.iter().rev() {
            marks[i] = Mark::Done;
            order.push(i);
        }
    }
    Ok(order)
}

/// World matrices from local ones: `world[i] = world[parent[i]] · local[i]`,
/// evaluated in `order` (from [`evaluation_order`]), so a point in the child's
/// frame is carried into its parent's frame, then its grandparent's, up to the world.
///
/// ```
/// use glam::{Mat4, Vec3};
/// use gimbal::scene::hierarchy::world_matrices;
/// let base = Mat4::from_translation(Vec3::X);
/// let arm = Mat4::from_scale(Vec3::splat(2.0));
/// let world = world_matrices(&[Some(1), None], &[1, 0], &[arm, base]);
/// assert_eq!(world[0], base * arm);
/// ```
pub fn world_matrices(parents: &[Option<usize>], order: &[usize], locals: &[Mat4]) -> Vec<Mat4> {
    let mut world = locals.to_vec();
    for &i in order {
        // Links out of range (possible only in hand-made input, never from a
        // validated scene) leave the object at its local matrix.
        let Some(&Some(parent)) = parents.get(i) else { continue };
        if let (Some(&parent_world), Some(&local)) = (world.get(parent), locals.get(i)) {
            // The parent was placed earlier in `order`, so its world is final.
            world[i] = parent_world * local;
        }
    }
    world
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parents_precede_children_and_listed_order_is_kept() {
        let parents = [None, Some(3), None, Some(0), Some(1)];
        let order = evaluation_order(&parents).unwrap();
        assert_eq!(order, vec![0, 3, 1, 2, 4]);
    }

    #[test]
    fn links_out_of_range_are_roots_not_panics() {
        assert_eq!(evaluation_order(&[Some(7), None]), Ok(vec![0, 1]));
        let world = world_matrices(&[Some(7)], &[0, 3], &[Mat4::IDENTITY]);
        assert_eq!(world, vec![Mat4::IDENTITY]);
    }

    #[test]
    fn self_parent_is_a_cycle() {
        assert_eq!(evaluation_order(&[None, Some(1)]), Err(vec![1, 1]));
    }

    #[test]
    fn cycle_reached_from_outside_is_reported_without_the_tail() {
        // 0 → 1 → 2 → 1
        assert_eq!(evaluation_order(&[Some(1), Some(2), Some(1)]), Err(vec![1, 2, 1]));
    }
}
