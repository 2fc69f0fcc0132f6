//! `parent`: names resolved to indices, the hierarchy ordered, cycles reported.

use std::collections::HashMap;

use toml::Spanned;

use super::context::{Ctx, suggestion};
use crate::scene::error::SceneError;
use crate::scene::hierarchy::evaluation_order;
use crate::scene::model::ObjectSpec;
use crate::scene::object::SceneObject;

/// Resolves `parent` names to indices and orders the hierarchy.
pub(super) fn link_parents(
    ctx: &Ctx,
    specs: &[Spanned<ObjectSpec>],
    mut objects: Vec<SceneObject>,
) -> Result<(Vec<SceneObject>, Vec<usize>), SceneError> {
    let mut by_name: HashMap<&str, usize> = HashMap::new();
    for (i, spec) in specs.iter().enumerate() {
        let name = spec.get_ref().name.get_ref().as_str();
        if let Some(&first) = by_name.get(name) {
            let line = ctx.at(specs[first].get_ref().name.span()).line;
            return Err(ctx.error(
                spec.get_ref().name.span(),
                format!("duplicate object name `{name}` (first used on line {line})"),
            ));
        }
        by_name.insert(name, i);
    }
    for (i, spec) in specs.iter().enumerate() {
        let Some(parent) = &spec.get_ref().parent else { continue };
        let wanted = parent.get_ref().as_str();
        let index = *by_name.get(wanted).ok_or_else(|| {
            let hint = suggestion(wanted, by_name.keys().copied());
            ctx.error(
                parent.span(),
                format!("object `{}`: no object named `{wanted}` to be its parent{hint}", objects[i].name),
            )
        })?;
        objects[i].parent = Some(index);
    }
    let parents: Vec<Option<usize>> = objects.iter().map(|o| o.parent).collect();
    let order = evaluation_order(&parents).map_err(|cycle| {
        let names: Vec<&str> = cycle.iter().map(|&i| objects[i].name.as_str()).collect();
        let span = specs[cycle[0]].get_ref().parent.as_ref().map_or(0..0, |p| p.span());
        ctx.error(span, format!("parent cycle: {} (each object's parent is the next)", cycle_summary(&names)))
    })?;
    Ok((objects, order))
}

/// The most names a cycle is spelled out with; a longer one shows its ends.
const CYCLE_NAMES_SHOWN: usize = 8;

/// `a → b → c → a`, or for a long cycle `a → b → c → d → … (9994 more) … → y → z → a (10000 objects)`.
/// `cycle` starts and ends with the same object.
fn cycle_summary(cycle: &[&str]) -> String {
    let objects = cycle.len().saturating_sub(1);
    if objects <= CYCLE_NAMES_SHOWN {
        return cycle.join(" → ");
    }
    let (head, tail) = (&cycle[..4], &cycle[cycle.len() - 3..]);
    let hidden = cycle.len() - head.len() - tail.len();
    format!("{} → … ({hidden} more) … → {} ({objects} objects)", head.join(" → "), tail.join(" → "))
}
