//! The algorithms, as free functions over (model, data, inputs) (Pinocchio's convention).

mod accelerations;
mod constraints;
mod crba;
mod energy;
mod forces;
mod forward_dynamics;
mod jacobian;
mod kinematics;
mod rnea;

pub use accelerations::{body_accelerations, point_acceleration};
pub use constraints::{add_constraint_reactions, eval_constraints, velocity_constraints};
pub use crba::crba;
pub use energy::{gravity_potential_energy, kinetic_energy, mechanical_energy};
pub use forces::{
    ModeSwitch, apply_force_elements, force_element_outputs, force_element_roots,
    handle_force_switches, init_force_modes,
};
pub use forward_dynamics::{ForwardDynamicsError, consistent_accelerations, forward_dynamics};
pub use jacobian::{body_jacobian, constraint_jacobian, generalized_forces};
pub use kinematics::{forward_kinematics, forward_kinematics_of};
pub use rnea::rnea;
