# The only module that includes OCCT headers. Its public headers (import.hpp, ...) do not
# mention OCCT types; occt_geometry.hpp and occt_shape.hpp are the internal exceptions, for
# io_step's own code, tests/oracle and bench/, which get OCCT's include path themselves.
brep_add_library(brep_io io
  SOURCES edge_index.cpp elementary_surface.cpp face_pcurves.cpp iges_records.cpp isolated_read.cpp length_unit.cpp loop_separation.cpp pinched_loops.cpp wire_starts.cpp same_parameter_edges.cpp shell_nesting.cpp model_to_shape.cpp occt_geometry.cpp oracle.cpp read_shape.cpp shape_to_model.cpp step_syntax.cpp write_shape.cpp
  DEPS brep::core
  PRIVATE_DEPS TBB::tbb fmt::fmt)
set(BREP_OCCT_LIBS TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKShHealing TKXSBase
    TKSTEP TKIGES TKBO TKPrim TKBool TKMesh CACHE INTERNAL "OCCT libraries the engine uses")
brep_use_occt(brep_io ${BREP_OCCT_LIBS})
