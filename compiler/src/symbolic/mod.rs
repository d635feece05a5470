//! The symbolic dynamics of a robot: expression DAGs for every function the generated code
//! provides, in one hash-consed arena so that they share what they can.

pub(crate) mod base;
mod centroidal;
pub(crate) mod chain;
pub(crate) mod crba;
mod engine;
mod frames;
pub(crate) mod inertials;
mod kinematics;
pub(crate) mod ldlt;
mod mass;
pub(crate) mod mimic;
pub(crate) mod rne;
pub(crate) mod task;
pub(crate) mod vector;

use std::time::Instant;

pub use centroidal::Centroidal;
pub use engine::SymbolicEngine;
pub use frames::{FrameDags, TaskInertia};
pub use ldlt::{Elimination, ForwardProgram};
pub use mass::MassDistribution;
pub(crate) use mass::kinetic_energy;

use crate::expr::{Arena, ExprId, NodeLimit, OpCount, count_ops};
use crate::model::Robot;
use inertials::Inertials;
use rne::Inputs;

/// The six functions, as expression DAGs.
#[derive(Debug, Clone)]
pub struct SymbolicDynamics {
    /// Every node of every function.
    pub arena: Arena,
    /// `tau_i = (M qdd + C qd + G)_i`, armature included.
    pub torque: Vec<ExprId>,
    /// `G_i(q)`.
    pub gravity: Vec<ExprId>,
    /// `(C(q, qd) qd)_i`.
    pub coriolis: Vec<ExprId>,
    /// `(C(q, qd) qd + G(q))_i`, the torque at zero acceleration from one pass (cheaper
    /// than `coriolis` plus `gravity`): what forward dynamics subtracts.
    pub bias: Vec<ExprId>,
    /// `M(q)`, row-major n×n, armature included; `inertia[i][j]` and `[j][i]` are one node.
    pub inertia: Vec<Vec<ExprId>>,
    /// 6×n, rows vx vy vz wx wy wz.
    pub jacobian0: Vec<Vec<ExprId>>,
    /// 4×4 world → tool.
    pub fkine: Vec<Vec<ExprId>>,
    /// The centre of mass, its Jacobian and velocity, and the energies.
    pub mass: MassDistribution,
    /// The centroidal momentum map, its bias and the composite inertia at the centre of mass.
    pub centroidal: Centroidal,
    /// The named frames' functions, for the frames [`SymbolicDynamics::add_frames`] was
    /// given (none from [`SymbolicDynamics::new`]).
    pub frames: Vec<FrameDags>,
    /// The angles `Var::Sin(k)`/`Var::Cos(k)` are of ([`Robot::angles`]): `S_k = sin(q_k +
    /// offset_k)` for the independent joints, then the mimic joints' own angles.
    pub angles: Vec<crate::model::Angle>,
    /// The length of the configuration `q`: the torque's, or a floating base's one more
    /// (its seven coordinates for six velocities).
    pub nq: usize,
    /// How long building took, seconds.
    pub build_seconds: f64,
}

/// The functions the compiler produces, in the order they are reported.
pub const FUNCTIONS: [&str; 6] = ["torque", "gravity", "inertia", "coriolis", "jacobian0", "fkine"];

impl SymbolicDynamics {
    /// Builds every function's DAG with the default node limit.
    pub fn new(robot: &Robot) -> Result<SymbolicDynamics, NodeLimit> {
        SymbolicDynamics::with_arena(robot, Arena::default())
    }

    /// Builds into the given (empty) arena, whose node limit applies.
    pub fn with_arena(robot: &Robot, mut ar: Arena) -> Result<SymbolicDynamics, NodeLimit> {
        let start = Instant::now();
        let joints = chain::chain(&mut ar, robot);
        let model = Inertials::model(&mut ar, robot);
        let run = |ar: &mut Arena, inputs: Inputs| rne::torque(ar, robot, &joints, &model, inputs);
        let torque = run(&mut ar, Inputs::ALL);
        let gravity = run(&mut ar, Inputs::GRAVITY);
        let coriolis = run(&mut ar, Inputs::CORIOLIS);
        let bias = run(&mut ar, Inputs::BIAS);
        let inertia = crba::inertia(&mut ar, robot, &joints, &model);
        let world = kinematics::World::new(&mut ar, robot, &joints);
        let (fkine, jacobian0) = kinematics::kinematics(&mut ar, robot, &joints, &world);
        let mass = mass::mass_distribution(&mut ar, robot, &joints, &world, &inertia);
        let centroidal = centroidal::centroidal(&mut ar, robot, &joints, &world, mass.total);
        ar.check()?;
        Ok(SymbolicDynamics {
            arena: ar,
            torque,
            gravity,
            coriolis,
            bias,
            inertia,
            jacobian0,
            fkine,
            mass,
            centroidal,
            frames: Vec::new(),
            angles: robot.angles(),
            nq: robot.nq(),
            build_seconds: start.elapsed().as_secs_f64(),
        })
    }

    /// Builds the functions of `robot`'s frames `frames` (indices into [`Robot::frames`])
    /// into this arena, after those built before.
    pub fn add_frames(&mut self, robot: &Robot, frames: &[usize]) -> Result<(), NodeLimit> {
        let ar = &mut self.arena;
        let joints = chain::chain(ar, robot);
        let world = kinematics::World::new(ar, robot, &joints);
        for &f in frames {
            self.frames.push(frames::frame(ar, robot, &joints, &world, f));
        }
        ar.check()
    }

    /// The task-space inertia of every frame built, from `M⁻¹` (`inverse_inertia`, nodes of
    /// this arena).
    pub fn add_operational_inertia(
        &mut self,
        inverse_inertia: &[Vec<ExprId>],
    ) -> Result<(), NodeLimit> {
        let ar = &mut self.arena;
        for f in &mut self.frames {
            f.operational_inertia = f
                .jacobian
                .iter()
                .map(|j| {
                    let (inertia, inverse) = task::operational_inertia(ar, j, inverse_inertia);
                    let (linear_inertia, linear_inverse) =
                        task::operational_inertia(ar, &j[..3], inverse_inertia);
                    TaskInertia { inertia, inverse, linear_inertia, linear_inverse }
                })
                .collect();
        }
        ar.check()
    }

    /// The length of the torque: the independent joints, and a floating base's six.
    pub fn dof(&self) -> usize {
        self.torque.len()
    }

    /// The roots of one function by name (one of [`FUNCTIONS`]); for `inertia` the upper
    /// triangle only, since the lower one is the same nodes.
    pub fn roots(&self, function: &str) -> Vec<ExprId> {
        let flat = |m: &Vec<Vec<ExprId>>| m.iter().flatten().copied().collect::<Vec<_>>();
        match function {
            "torque" => self.torque.clone(),
            "gravity" => self.gravity.clone(),
            "coriolis" => self.coriolis.clone(),
            "bias" => self.bias.clone(),
            "inertia" => {
                let n = self.dof();
                (0..n)
                    .flat_map(|i| (i..n).map(move |j| (i, j)))
                    .map(|(i, j)| self.inertia[i][j])
                    .collect()
            }
            "jacobian0" => flat(&self.jacobian0),
            "fkine" => flat(&self.fkine),
            "com" => self.mass.com.clone(),
            "com_jacobian" => flat(&self.mass.com_jacobian),
            "com_velocity" => self.mass.com_velocity.clone(),
            "kinetic_energy" => vec![self.mass.kinetic_energy],
            "potential_energy" => vec![self.mass.potential_energy],
            "centroidal_map" => flat(&self.centroidal.map),
            "centroidal_bias" => self.centroidal.bias.clone(),
            "centroidal_inertia" => flat(&self.centroidal.inertia),
            _ => Vec::new(),
        }
    }

    /// The operation count of one function evaluated on its own.
    pub fn ops(&self, function: &str) -> OpCount {
        count_ops(&self.arena, &self.roots(function))
    }
}
