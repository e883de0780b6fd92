//! Python bindings of nutarm-core: a thin layer that reads arrays, checks shapes,
//! releases the GIL for batches and turns core errors into typed exceptions.

mod build;
mod capability;
mod chain;
mod collision;
mod compliance;
mod convert;
mod dynamics;
mod errors;
mod files;
mod formats;
mod ik;
mod job;
mod kinematics;
mod lie;
mod loads;
mod model_file;
mod motion;
mod motion_task;
mod options;
mod placement;
mod python_face;
mod robot;
mod robot_compare;
mod robot_description;
mod robot_state;
mod scene;
mod scene_files;
mod scene_state;
mod seat;
mod shapes;
mod task;
mod task_verdict;
mod tool_axis;
mod urdf;
mod visuals;
// The core's option and plan structs as Python classes (issue 21).
mod job_pattern;
mod option_types;
mod plan_types;
// Results as frozen classes, not tuples (issue 21).
mod description_types;
mod disabled_pairs;

use pyo3::prelude::*;

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<robot::Robot>()?;
    ik::register(m)?;
    m.add_class::<scene::Scene>()?;
    m.add_class::<scene::Nut>()?;
    lie::register(m)?;
    m.add_class::<task::TaskResult>()?;
    m.add_class::<task::TaskCandidate>()?;
    m.add_class::<seat::SeatProbe>()?;
    m.add_class::<capability::CapabilityMap>()?;
    m.add_function(wrap_pyfunction!(build::nut_arm, m)?)?;
    job::register(m)?;
    m.add_class::<placement::Placement>()?;
    formats::register(m)?;
    m.add_function(wrap_pyfunction!(scene_files::read_file, m)?)?;
    m.add_function(wrap_pyfunction!(shapes::surface, m)?)?;
    option_types::register(m)?;
    plan_types::register(m)?;
    description_types::register(m)?;
    disabled_pairs::register(m)?;
    Ok(())
}
