//! Rational (NURBS) curves in homogeneous coordinates (issue 3).
