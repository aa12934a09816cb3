//! Univariate polynomial roots with certified inclusion discs.
