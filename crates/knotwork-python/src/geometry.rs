//! Binding of the geometric queries (`knotwork::geometry`).
