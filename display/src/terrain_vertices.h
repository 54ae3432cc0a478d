// The terrain's GPU vertex format and its construction from a mesh: positions,
// normals, heights and void flags from the mesh; geodetic offsets (for the
// arc-minute grid) and horizon angles (for AO and sun shadows) computed here.
#pragma once

#include <vector>

#include "svs/terrain/dem.h"
#include "svs/terrain/geodesy.h"
#include "svs/terrain/grid_mesh.h"

namespace svs::display {

struct TerrainVertex {
  float position[3];    // ENU metres relative to the mesh origin
  float normal[3];
  float height_m;       // orthometric
  float void_flag;
  float geo_deg[2];     // (lat, lon) − scene origin, degrees
  float horizon[8];     // sin(horizon elevation), N, NE, ... NW
};

// horizon_dem null: horizons are zero (no AO, no shadows).
std::vector<TerrainVertex> build_terrain_vertices(const terrain::GridMesh& mesh, const terrain::LocalFrame& frame,
                                                  const terrain::DemGrid* horizon_dem);

}  // namespace svs::display
