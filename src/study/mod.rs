//! Studies built on the algorithms: the reproduction of the paper (`reproduce`).

pub mod reproduce;
