#include "io_step/face_pcurves.hpp"

#include <BRep_CurveRepresentation.hxx>
#include <BRep_GCurve.hxx>
#include <BRep_TEdge.hxx>
#include <BRep_TFace.hxx>
#include <BRep_Tool.hxx>

namespace brep::io {

FacePcurves::FacePcurves(const TopoDS_Face& face) : face_(face) {
  surface_ = BRep_Tool::Surface(face_, surface_location_);
  if (const auto* tface = dynamic_cast<const BRep_TFace*>(face_.TShape().get())) own_location_ = tface->Location();
}

const TopLoc_Location& FacePcurves::stored_location(const TopLoc_Location& edge_location) {
  // (face x surface) / edge is the surface's own location where the edge sits under the
  // face's: most edges, and no list to compose.
  if (own_location_ && edge_location.IsEqual(face_.Location())) return *own_location_;
  for (const auto& [edge, stored] : stored_locations_) {
    if (edge.IsEqual(edge_location)) return stored;
  }
  // What BRep_Tool::CurveOnSurface composes on every call.
  stored_locations_.emplace_back(edge_location, surface_location_.Predivided(edge_location));
  return stored_locations_.back().second;
}

EdgePcurve FacePcurves::find(const TopoDS_Edge& edge) {
  EdgePcurve out;
  const auto* tedge = dynamic_cast<const BRep_TEdge*>(edge.TShape().get());
  if (tedge && !surface_.IsNull()) {
    const TopLoc_Location& location = stored_location(edge.Location());
    const bool reversed = (edge.Orientation() == TopAbs_REVERSED) != (face_.Orientation() == TopAbs_REVERSED);
    for (BRep_ListIteratorOfListOfCurveRepresentation it(tedge->Curves()); it.More(); it.Next()) {
      const Handle(BRep_CurveRepresentation)& rep = it.Value();
      if (!rep->IsCurveOnSurface(surface_, location)) continue;
      const auto* curve = dynamic_cast<const BRep_GCurve*>(rep.get());
      if (!curve) break;
      curve->Range(out.first, out.last);
      out.curve = reversed && rep->IsCurveOnClosedSurface() ? rep->PCurve2() : rep->PCurve();
      return out;
    }
  }
  return out;
}

}  // namespace brep::io
