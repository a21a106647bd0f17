brep_add_library(brep_geom geom
  SOURCES
    adaptive_quadrature.cpp
    arc_length.cpp
    bezier_patch.cpp
    bezier_polygon.cpp
    bounds.cpp
    circle.cpp
    clamping.cpp
    closest_point.cpp
    degree_elevation.cpp
    detail/collocation.cpp
    direction_cone.cpp
    extrusion.cpp
    fitting.cpp
    hermite_fit.cpp
    gauss_legendre.cpp
    interpolation.cpp
    joining.cpp
    coordinate_crossings.cpp
    coordinate_map.cpp
    curve_intersection.cpp
    curve_on_surface.cpp
    knot_insertion.cpp
    line_segment.cpp
    knot_vector.cpp
    nurbs_curve.cpp
    nurbs_surface.cpp
    piece_samples.cpp
    reparametrization.cpp
    revolution.cpp
    splitting.cpp
  DEPS brep::base Eigen3::Eigen
  PRIVATE_DEPS fmt::fmt)
