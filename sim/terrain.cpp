#include "sim/terrain.h"

#include <algorithm>
#include <cmath>

namespace biped::sim {

Terrain::Terrain(dSpaceID space, const std::vector<TerrainTile>& tiles) : tiles_(tiles) {
  geoms_.push_back(dCreatePlane(space, 0, 0, 1, 0));
  for (const TerrainTile& t : tiles_) {
    if (t.is_flat()) {
      const double h = t.corner_heights_m[0];
      if (h <= 0.0) continue;
      dGeomID g = dCreateBox(space, t.size_m, t.size_m, h);
      dGeomSetPosition(g, t.center_xy_m[0], t.center_xy_m[1], 0.5 * h);
      geoms_.push_back(g);
      continue;
    }
    // Closed mesh: bottom slightly below the floor so that it never shares the plane's face.
    auto* m = new Mesh;
    const double half = 0.5 * t.size_m;
    const double cx = t.center_xy_m[0], cy = t.center_xy_m[1];
    const double xs[4] = {cx - half, cx + half, cx + half, cx - half};
    const double ys[4] = {cy - half, cy - half, cy + half, cy + half};
    for (int i = 0; i < 4; ++i) {
      m->vertices[3 * i + 0] = xs[i];
      m->vertices[3 * i + 1] = ys[i];
      m->vertices[3 * i + 2] = -0.01;
      m->vertices[3 * (i + 4) + 0] = xs[i];
      m->vertices[3 * (i + 4) + 1] = ys[i];
      m->vertices[3 * (i + 4) + 2] = t.corner_heights_m[static_cast<std::size_t>(i)];
    }
    // Counter-clockwise seen from outside. Bottom 0-3, top 4-7.
    const dTriIndex idx[12 * 3] = {
        4, 5, 6, 4, 6, 7,              // top, split along corner 0 - corner 2
        0, 2, 1, 0, 3, 2,              // bottom
        0, 1, 5, 0, 5, 4,              // -y side
        1, 2, 6, 1, 6, 5,              // +x side
        2, 3, 7, 2, 7, 6,              // +y side
        3, 0, 4, 3, 4, 7,              // -x side
    };
    std::copy(std::begin(idx), std::end(idx), m->indices.begin());
    m->data = dGeomTriMeshDataCreate();
    dGeomTriMeshDataBuildDouble(m->data, m->vertices.data(), 3 * sizeof(dReal), 8, m->indices.data(), 36,
                                3 * sizeof(dTriIndex));
    geoms_.push_back(dCreateTriMesh(space, m->data, nullptr, nullptr, nullptr));
    meshes_.push_back(m);
  }
}

Terrain::~Terrain() {
  for (dGeomID g : geoms_) dGeomDestroy(g);
  for (Mesh* m : meshes_) {
    dGeomTriMeshDataDestroy(m->data);
    delete m;
  }
}

}  // namespace biped::sim
