//! One module per subcommand.

pub mod batch;
pub mod compare;
pub mod dynamics;
pub mod fk;
pub mod ik;
pub mod paper;
pub mod plan;
pub mod robots;
pub mod run;
