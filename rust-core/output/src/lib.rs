//! Fibre output (placeholder, being written).
