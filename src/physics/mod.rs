//! The physics of the lumped-parameter gear-train model: no FMI in here.

pub mod assembly;
pub mod dynamics;
pub mod excitation;
pub mod flank_contact;
pub mod friction;
pub mod geometry;
pub mod kinematics;
pub mod mesh;
pub mod modal;
pub mod plausibility;
pub mod running_contact;
pub mod stiffness;
pub mod tooth_errors;
