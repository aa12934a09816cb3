//! Studies built on the algorithms: the paper's Example 1 pipeline, the measurement of the
//! paper's Problem B (`problem_b`) and the reproduction of the paper (`reproduce`).

pub mod example1;
pub mod problem_b;
pub mod reproduce;
