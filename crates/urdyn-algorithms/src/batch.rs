//! Many states at once, in parallel (rayon): each worker thread gets its own [`Data`], so the
//! per-state work allocates nothing beyond what `f` returns.

use crate::Data;
use rayon::prelude::*;
use urdyn_model::Model;
use urdyn_spatial::Real;

/// Evaluates `f(&mut data, i)` for every state index `i` in `0..count` on rayon's current
/// thread pool and returns the results in index order. The indices are cut into one
/// contiguous block per thread of the pool and each block gets one `Data`: exactly as many
/// `Data` as threads, never one per state. Run inside `rayon::ThreadPool::install` to choose
/// the number of threads.
///
/// ```
/// # let urdf = r#"<robot name="r"><link name="a"/><link name="b"><inertial><mass value="2"/>
/// # <origin xyz="1 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
/// # <joint name="j" type="continuous"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/></joint></robot>"#;
/// let model = urdyn_urdf::model_from_str(urdf, &Default::default()).unwrap().model;
/// let qs: Vec<[f64; 1]> = (0..1000).map(|k| [k as f64 * 1e-3]).collect();
/// let g: Vec<f64> = urdyn_algorithms::batch::map_states(&model, qs.len(), |data, i| {
///     urdyn_algorithms::gravity_torques(&model, data, &qs[i]).unwrap()[0]
/// });
/// assert_eq!(g.len(), 1000);
/// ```
pub fn map_states<T, F, S: Real>(model: &Model<S>, count: usize, f: F) -> Vec<T>
where
    T: Send,
    F: Fn(&mut Data<S>, usize) -> T + Sync,
{
    map_states_with(model, count, Data::new, f)
}

/// [`map_states`] with each thread's `Data` made by `make` (e.g. `Data::dynamics` when no
/// derivative is asked for, a quarter of the memory of `Data::new`).
pub fn map_states_with<T, F, D, S: Real>(model: &Model<S>, count: usize, make: D, f: F) -> Vec<T>
where
    T: Send,
    F: Fn(&mut Data<S>, usize) -> T + Sync,
    D: Fn(&Model<S>) -> Data<S> + Sync,
{
    map_states_init(count, || make(model), f)
}

/// [`map_states_with`] for any per-thread workspace `W` (a `Data` with more beside it): `init`
/// makes one per thread.
pub fn map_states_init<T, W, F, I>(count: usize, init: I, f: F) -> Vec<T>
where
    T: Send,
    F: Fn(&mut W, usize) -> T + Sync,
    I: Fn() -> W + Sync,
{
    let blocks = rayon::current_num_threads().clamp(1, count.max(1));
    let per = count.div_ceil(blocks);
    let parts: Vec<Vec<T>> = (0..blocks)
        .into_par_iter()
        .map(|b| {
            let range = (b * per).min(count)..((b + 1) * per).min(count);
            if range.is_empty() {
                return Vec::new();
            }
            let mut work = init();
            range.map(|i| f(&mut work, i)).collect()
        })
        .collect();
    let mut out = Vec::with_capacity(count);
    for p in parts {
        out.extend(p);
    }
    out
}
