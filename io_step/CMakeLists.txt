# The only module that includes OCCT headers. Its public headers (io_step/*.hpp) will not
# mention OCCT types; occt_geometry.hpp is the one internal exception, for io_step's own
# translators, tests/oracle and bench/, which get OCCT's include path themselves.
brep_add_library(brep_io io SOURCES occt_geometry.cpp DEPS brep::geom PRIVATE_DEPS fmt::fmt)
brep_use_occt(brep_io TKernel TKMath TKG2d TKG3d TKGeomBase)
