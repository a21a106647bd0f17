# Tessellation of trimmed patches into watertight meshes, and mesh files.
brep_add_library(brep_tess tess
  SOURCES predicates.cpp domain_triangulation.cpp edge_polylines.cpp patch_mesher.cpp tessellate.cpp mesh.cpp deviation.cpp
  mesh_files.cpp stl_writer.cpp obj_writer.cpp ply_writer.cpp glb_writer.cpp
  DEPS brep::core
  PRIVATE_DEPS TBB::tbb fmt::fmt)
