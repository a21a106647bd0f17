#pragma once
// Pcurves read straight from an edge's own list of representations. BRep_Tool::CurveOnSurface
// composes the face's and the edge's locations on every call (TopLoc_Location lists, built
// anew with atomic reference counts): on OCCT's .brep samples, whose parts sit under
// locations, that was a third of the import's conversion. A face's edges sit under a few
// locations at most; the location a pcurve is stored under is composed once for each.

#include <optional>
#include <utility>
#include <vector>

#include <Geom2d_Curve.hxx>
#include <Geom_Surface.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>

namespace brep::io {

struct EdgePcurve {
  Handle(Geom2d_Curve) curve;  // null where the edge has none stored for the face
  double first = 0.0, last = 0.0;
};

// One face's stored pcurves, as BRep_Tool::CurveOnSurface(edge, face, ...) gives them (the
// seam's second pcurve for a reversed use of a seam, the face's orientation counted in),
// without the projection OCCT makes up for a plane's missing ones. Not for several threads
// at once: it caches.
class FacePcurves {
 public:
  explicit FacePcurves(const TopoDS_Face& face);
  EdgePcurve find(const TopoDS_Edge& edge);

 private:
  // The location a pcurve of an edge under `edge_location` is stored under.
  const TopLoc_Location& stored_location(const TopLoc_Location& edge_location);

  TopoDS_Face face_;
  Handle(Geom_Surface) surface_;
  TopLoc_Location surface_location_;            // face location x the surface's own
  std::optional<TopLoc_Location> own_location_;  // the surface's own, in the face's TShape
  std::vector<std::pair<TopLoc_Location, TopLoc_Location>> stored_locations_;
};

}  // namespace brep::io
