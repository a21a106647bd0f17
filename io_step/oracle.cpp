#include "io_step/oracle.hpp"

#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>

#include "io_step/occt_shape.hpp"

namespace brep::io {

std::vector<OracleSolid> oracle_solids(const std::string& path) {
  const TopoDS_Shape shape = read_shape(path);
  std::vector<OracleSolid> out;
  constexpr double kRelativeAccuracy = 1e-9;
  for (TopExp_Explorer s(shape, TopAbs_SOLID); s.More(); s.Next()) {
    OracleSolid o;
    for (TopExp_Explorer f(s.Current(), TopAbs_FACE); f.More(); f.Next()) ++o.faces;
    if (o.faces == 0) continue;
    GProp_GProps volume, area;
    BRepGProp::VolumeProperties(s.Current(), volume, kRelativeAccuracy);
    BRepGProp::SurfaceProperties(s.Current(), area, kRelativeAccuracy);
    o.volume = volume.Mass();
    o.area = area.Mass();
    out.push_back(o);
  }
  return out;
}

}  // namespace brep::io
