//! What the task check shares over many nuts (`Context`: the solver, the tip split, the
//! shapes' radii) and the check of one nut: every seated posture evaluated (`evaluate`),
//! then ranked.

use crate::collision::Deepest;
use crate::error::{check_finite, Error, Result};
use crate::geometry::adapter::Collider;
use crate::geometry::{RobotGeometry, Shape};
use crate::lie::{norm, Se3, Vec3};
use crate::model::Model;
use crate::scene::{Nut, Scene};

use super::evaluate::{Mode, Trace};
use super::posture::Seat;
use super::solver::Solver;
use super::{approach, ranking, TaskOptions, TaskResult};

/// What one model, geometry, scene and options share over many nuts.
pub(crate) struct Context<'a> {
    pub(super) model: &'a Model,
    pub(super) geometry: &'a RobotGeometry,
    pub(super) scene: &'a Scene,
    pub(super) options: &'a TaskOptions,
    pub(super) tool_axis: Vec3,
    pub(super) solver: Solver,
    /// The geometry without its tip shapes, for the clearance.
    pub(super) clear_geometry: RobotGeometry,
    /// The tip shapes alone (those that hold the tool point and seat on the nut).
    pub(super) tip_geometry: RobotGeometry,
    /// Each shape's bounding radius about its frame's origin.
    pub(super) radii: Vec<f64>,
    /// An empty scene, for self-collision alone.
    pub(super) nothing: Scene,
}

/// Shapes within this distance of the tool point (at q = 0) are the tip.
const TIP: f64 = 1e-9;

impl<'a> Context<'a> {
    pub(crate) fn new(
        model: &'a Model,
        geometry: &'a RobotGeometry,
        scene: &'a Scene,
        options: &'a TaskOptions,
    ) -> Result<Context<'a>> {
        geometry.check_model(model)?;
        check_finite("tool_axis", &options.tool_axis)?;
        check_finite("gravity", &options.gravity)?;
        let n = norm(options.tool_axis);
        if n < 1e-12 {
            return Err(Error::ZeroDirection {
                name: "tool_axis".into(),
                value: options.tool_axis,
                direction: "the socket's direction in the tool frame",
            });
        }
        if !(options.resolution.is_finite() && options.resolution > 0.0) {
            return Err(Error::InvalidValue {
                name: "resolution".into(),
                value: options.resolution,
                expected: "a positive length in metres".into(),
            });
        }
        if let Some(check) = &options.stiffness {
            check.validate()?;
        }
        let tool_axis = options.tool_axis.map(|c| c / n);
        let solver = if options.closed_form {
            Solver::for_model(model, tool_axis, options.seeds, options.seed)
        } else {
            Solver::Numeric {
                seeds: options.seeds,
                seed: options.seed,
            }
        };
        let (clear_geometry, tip_geometry) = split_tip(model, geometry)?;
        Ok(Context {
            clear_geometry,
            tip_geometry,
            radii: geometry
                .shapes()
                .iter()
                .map(|s| approach::bounding_radius(&s.shape))
                .collect(),
            nothing: Scene::default(),
            model,
            geometry,
            scene,
            options,
            tool_axis,
            solver,
        })
    }

    /// The same context for `model`, the same chain mounted elsewhere (`with_base`):
    /// what does not depend on the base (the tip split, the radii) is kept.
    pub(crate) fn remount<'b>(&'b self, model: &'b Model) -> Context<'b> {
        let solver = match &self.solver {
            Solver::ClosedForm(g, _) => Solver::ClosedForm(g.clone(), *model.base()),
            Solver::Wrist(g, _) => Solver::Wrist(g.clone(), *model.base()),
            other => other.clone(),
        };
        Context {
            model,
            geometry: self.geometry,
            scene: self.scene,
            options: self.options,
            tool_axis: self.tool_axis,
            solver,
            clear_geometry: self.clear_geometry.clone(),
            tip_geometry: self.tip_geometry.clone(),
            radii: self.radii.clone(),
            nothing: Scene::default(),
        }
    }

    pub(super) fn check(&self, nut: &Nut) -> Result<TaskResult> {
        Ok(self.check_recording(nut, false)?.0)
    }

    /// The nut checked, and its seated postures (none when it is out of reach).
    pub(super) fn seat(&self, nut: &Nut) -> Result<(Nut, Seat)> {
        let nut = nut.clone().checked()?;
        let dir = nut.axis.map(|c| -c);
        let seat = self
            .solver
            .seat(self.model, nut.position, dir, self.tool_axis)?;
        Ok((nut, seat))
    }

    /// `check`, and with `record` each ranked candidate's approach as it was followed
    /// (the seat first; `None` where the approach was not walked), so a plan follows
    /// exactly the postures the check judged.
    pub(super) fn check_recording(
        &self,
        nut: &Nut,
        record: bool,
    ) -> Result<(TaskResult, Vec<Trace>)> {
        let mode = if record {
            Mode::Recording
        } else {
            Mode::Reasons
        };
        let (nut, seat) = self.seat(nut)?;
        let postures = match seat {
            Seat::Unreachable(f) => {
                let result = TaskResult {
                    nut: nut.name,
                    candidates: Vec::new(),
                    unreachable: Some(f),
                };
                return Ok((result, Vec::new()));
            }
            Seat::Postures(p) => p,
        };
        let mut scratch = Deepest::default();
        let mut evaluated = Vec::with_capacity(postures.len());
        for p in &postures {
            // Only a verdict stops early: every posture has its evaluation here.
            if let Some(e) = self.evaluate(&nut, p, mode, &mut scratch)? {
                evaluated.push(e.candidate(self, p, &mut scratch));
            }
        }
        // A stable sort by the ranking, the traces riding along.
        evaluated.sort_by(|a, b| ranking::compare(&a.0, &b.0));
        let (candidates, traces) = evaluated.into_iter().unzip();
        let result = TaskResult {
            nut: nut.name,
            candidates,
            unreachable: None,
        };
        Ok((result, traces))
    }
}

/// The geometry split into the shapes on the last link that touch the tool point at
/// q = 0 (the tip) and the others, each with the colliders `geometry` compiled.
fn split_tip(model: &Model, geometry: &RobotGeometry) -> Result<(RobotGeometry, RobotGeometry)> {
    let q = vec![0.0; model.dof()];
    let mut frames = Vec::new();
    crate::algo::fk::link_frames(model, &q, &mut frames);
    let tip = crate::algo::fk::fk_unchecked(model, &q).trans;
    let probe = Collider::new(&Shape::Sphere { radius: TIP }).map_err(|p| p.clone().of(p.key))?;
    let probe = probe.at(&Se3::from_translation(tip));
    let at_tip: Vec<bool> = (geometry.shapes().iter().enumerate())
        .map(|(i, s)| s.link == model.dof() && geometry.place(i, &frames).distance(&probe) <= TIP)
        .collect();
    Ok((
        geometry.subset(|i| !at_tip[i]),
        geometry.subset(|i| at_tip[i]),
    ))
}
