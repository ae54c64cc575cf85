//! Binding of the toolbox operations: knots, degree, split, join, transforms.
