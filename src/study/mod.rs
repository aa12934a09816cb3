//! Studies built on the algorithms: the paper's Example 1 pipeline and the reproduction of
//! the paper (`reproduce`).

pub mod cancellation;
pub mod example1;
pub mod ladder;
pub mod plots;
pub mod problem_a;
pub mod reproduce;
pub mod root_locus;
pub mod studies;
