//! Geometric queries on curves (issue 3): differential geometry, arc length, closest point, bounds, flattening, intersections.
