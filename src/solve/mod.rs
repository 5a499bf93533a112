//! The native solution: matrices, normal modes and random response.

pub mod matrices;
pub mod modal;
pub mod named;
pub mod random;

pub use matrices::{isolator_damping_matrix, mass_matrix, rigid_transfer, skew, stiffness_matrix};
pub use modal::{Mode, Modes, solve_modes};
pub use named::NamedResult;
pub use random::{
    MilesEstimate, Output, Quantity, RandomSolution, Response, outputs, solve_random,
    solve_random_for, solve_random_on,
};
