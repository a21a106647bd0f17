// The import's own pcurve lookup against OCCT's BRep_Tool::CurveOnSurface, on every .brep
// sample (parts under locations, seams, faces of both orientations): the same stored curve
// and range, and nothing where OCCT would project one.
#include <gtest/gtest.h>

#include <BRep_Tool.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include "io_step/face_pcurves.hpp"
#include "io_step/occt_shape.hpp"
#include "tests/oracle/samples.hpp"

namespace brep {
namespace {

TEST(FacePcurves, TheSameAsOcctsLookupOnEveryBrepSample) {
  int compared = 0, projected = 0, files = 0;
  for (const std::string& sample : test::sample_files()) {
    if (sample.rfind("occ/", 0) != 0) continue;
    TopoDS_Shape shape;
    try {
      shape = io::read_shape(test::kSampleData + sample);
    } catch (const std::exception&) {
      continue;  // the import test judges files OCCT cannot read
    }
    ++files;
    for (TopExp_Explorer f(shape, TopAbs_FACE); f.More(); f.Next()) {
      for (TopAbs_Orientation orientation : {TopAbs_FORWARD, TopAbs_REVERSED}) {
        const TopoDS_Face face = TopoDS::Face(f.Current().Oriented(orientation));
        io::FacePcurves pcurves(face);
        for (TopExp_Explorer e(face, TopAbs_EDGE); e.More(); e.Next()) {
          const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
          Standard_Real first = 0.0, last = 0.0;
          Standard_Boolean stored = Standard_True;
          const Handle(Geom2d_Curve) expected = BRep_Tool::CurveOnSurface(edge, face, first, last, &stored);
          const io::EdgePcurve found = pcurves.find(edge);
          if (!stored) {
            EXPECT_TRUE(found.curve.IsNull()) << sample;
            ++projected;
            continue;
          }
          ASSERT_EQ(found.curve.get(), expected.get()) << sample;
          EXPECT_EQ(found.first, first) << sample;
          EXPECT_EQ(found.last, last) << sample;
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(files, 20);
  EXPECT_GT(compared, 10000);
  EXPECT_GT(projected, 1000) << "OCCT's .brep files leave planes' pcurves out";
}

}  // namespace
}  // namespace brep
