// lod_selector.cpp — quadtree selection by screen-space error (see lod_selector.h).
#include "svs/terrain/lod_selector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

namespace svs::terrain {
namespace {

constexpr double kEarthRadiusM = 6371008.8;

// Neighbour offsets per direction (index = bit position of ChunkEdge): W, E, N, S.
constexpr int kDx[4] = {-1, 1, 0, 0};
constexpr int kDy[4] = {0, 0, -1, 1};
// Children of the neighbour that touch us: the neighbour lies to our west, so its east children.
constexpr int kFacing[4][2] = {{1, 3}, {0, 2}, {2, 3}, {0, 1}};

bool box_in_frustum(const glm::dmat4& m, const glm::dvec3& lo, const glm::dvec3& hi) {
  for (int p = 0; p < 6; ++p) {
    const int axis = p / 2;
    const double sign = (p % 2 == 0) ? 1.0 : -1.0;
    const glm::dvec4 plane(m[0][3] + sign * m[0][axis], m[1][3] + sign * m[1][axis], m[2][3] + sign * m[2][axis],
                           m[3][3] + sign * m[3][axis]);
    const glm::dvec3 v(plane.x >= 0 ? hi.x : lo.x, plane.y >= 0 ? hi.y : lo.y, plane.z >= 0 ? hi.z : lo.z);
    if (plane.x * v.x + plane.y * v.y + plane.z * v.z + plane.w < 0.0) return false;
  }
  return true;
}

}  // namespace

double distance_to_box(const glm::dvec3& p, const glm::dvec3& lo, const glm::dvec3& hi) {
  const glm::dvec3 d(std::max({lo.x - p.x, 0.0, p.x - hi.x}), std::max({lo.y - p.y, 0.0, p.y - hi.y}),
                     std::max({lo.z - p.z, 0.0, p.z - hi.z}));
  return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
}

LodTree LodTree::build(const Pyramid& pyramid, const LocalFrame& frame, const GeoidModel* geoid) {
  return build(pyramid.regions(), pyramid.index(), frame, geoid);
}

LodTree LodTree::build(const std::vector<PyramidInfo>& regions, const std::vector<TileIndexEntry>& index,
                       const LocalFrame& frame, const GeoidModel* geoid) {
  LodTree tree;
  for (const PyramidInfo& info : regions) {
    tree.max_level_ = std::max(tree.max_level_, info.max_level);
    RegionTable& t = tree.regions_.emplace_back();
    t.by_level.resize(static_cast<std::size_t>(info.max_level) + 1);
    t.tiles_x.resize(static_cast<std::size_t>(info.max_level) + 1);
    for (int l = 0; l <= info.max_level; ++l) {
      t.tiles_x[static_cast<std::size_t>(l)] = info.tiles_x(l);
      t.by_level[static_cast<std::size_t>(l)].assign(
          static_cast<std::size_t>(info.tiles_x(l)) * static_cast<std::size_t>(info.tiles_y(l)), -1);
    }
  }
  tree.nodes_.reserve(index.size());
  for (const TileIndexEntry& e : index) {
    if (e.key.region < 0 || static_cast<std::size_t>(e.key.region) >= regions.size()) continue;
    const PyramidInfo& info = regions[static_cast<std::size_t>(e.key.region)];
    LodNode n;
    n.key = e.key;
    n.geometric_error_m = e.geometric_error_m;
    glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    constexpr int kProbe = 5;
    double undulation_lo = 0.0, undulation_hi = 0.0;
    std::vector<std::pair<double, double>> probes;
    for (int pj = 0; pj < kProbe; ++pj) {
      for (int pi = 0; pi < kProbe; ++pi) {
        const double lat = info.row_lat_deg(info.sample_row(e.key, pj * kTileCells / (kProbe - 1)));
        const double lon = info.col_lon_deg(info.sample_col(e.key, pi * kTileCells / (kProbe - 1)));
        probes.emplace_back(lat, lon);
        if (geoid) {
          const double u = geoid->undulation_m(lat, lon);
          if (std::isfinite(u)) {
            undulation_lo = std::min(undulation_lo, u);
            undulation_hi = std::max(undulation_hi, u);
          }
        }
      }
    }
    for (const auto& [lat, lon] : probes) {
      for (const double h : {e.min_height_m + undulation_lo, e.max_height_m + undulation_hi}) {
        const glm::dvec3 p = frame.to_enu(Geodetic{lat, lon, h});
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    }
    // Between probes the ellipsoid bulges above the chords: pad by that sagitta.
    const double chord = std::max(hi.x - lo.x, hi.y - lo.y) / (kProbe - 1);
    const double pad = chord * chord / (8.0 * kEarthRadiusM) + 1.0;
    n.box_min = lo - glm::dvec3(pad);
    n.box_max = hi + glm::dvec3(pad);
    const std::size_t slot = static_cast<std::size_t>(e.key.y) * static_cast<std::size_t>(info.tiles_x(e.key.level)) +
                             static_cast<std::size_t>(e.key.x);
    tree.regions_[static_cast<std::size_t>(e.key.region)].by_level[static_cast<std::size_t>(e.key.level)][slot] =
        static_cast<int>(tree.nodes_.size());
    tree.nodes_.push_back(n);
  }
  for (std::size_t i = 0; i < tree.nodes_.size(); ++i) {
    LodNode& n = tree.nodes_[i];
    const int r = n.key.region;
    if (n.key.level == 0) tree.roots_.push_back(static_cast<int>(i));
    if (n.key.level > 0) n.parent = tree.find({n.key.level - 1, n.key.x / 2, n.key.y / 2, r});
    if (n.key.level < regions[static_cast<std::size_t>(r)].max_level) {
      for (int c = 0; c < 4; ++c) {
        n.children[static_cast<std::size_t>(c)] =
            tree.find({n.key.level + 1, 2 * n.key.x + (c & 1), 2 * n.key.y + (c >> 1), r});
      }
    }
  }
  return tree;
}

int LodTree::find(const TileKey& key) const {
  if (key.region < 0 || static_cast<std::size_t>(key.region) >= regions_.size()) return -1;
  const RegionTable& region = regions_[static_cast<std::size_t>(key.region)];
  if (key.level < 0 || static_cast<std::size_t>(key.level) >= region.by_level.size() || key.x < 0 || key.y < 0) {
    return -1;
  }
  const auto& table = region.by_level[static_cast<std::size_t>(key.level)];
  const int tx = region.tiles_x[static_cast<std::size_t>(key.level)];
  if (key.x >= tx) return -1;
  const std::size_t slot = static_cast<std::size_t>(key.y) * static_cast<std::size_t>(tx) + static_cast<std::size_t>(key.x);
  return slot < table.size() ? table[slot] : -1;
}

LodSelection select_lod(const LodTree& tree, const LodView& view, const LodOptions& options,
                        const Residency& resident) {
  LodSelection out;
  const auto& nodes = tree.nodes();
  if (tree.roots().empty()) return out;
  enum : std::uint8_t { kNone = 0, kLeaf = 1, kRefined = 2 };
  std::vector<std::uint8_t> state(nodes.size(), kNone), culled(nodes.size(), 0), limited(nodes.size(), 0),
      locked(nodes.size(), 0);
  std::vector<double> dist(nodes.size(), 0.0);
  std::vector<int> missing_nodes;

  const auto evaluate = [&](int n) {
    const LodNode& node = nodes[static_cast<std::size_t>(n)];
    dist[static_cast<std::size_t>(n)] = distance_to_box(view.eye_enu, node.box_min, node.box_max);
    culled[static_cast<std::size_t>(n)] =
        view.cull && !box_in_frustum(view.view_projection, node.box_min - view.eye_enu, node.box_max - view.eye_enu);
    state[static_cast<std::size_t>(n)] = kLeaf;
    ++out.nodes_visited;
  };
  const auto rho = [&](int n) {
    const double d = dist[static_cast<std::size_t>(n)];
    const double e = nodes[static_cast<std::size_t>(n)].geometric_error_m;
    if (e <= 0.0) return 0.0;
    return d > 0.0 ? e * view.pixels_per_radian / d : std::numeric_limits<double>::infinity();
  };
  // True when every existing child is resident; records the missing ones.
  const auto children_ready = [&](int n, bool record) {
    bool any = false, ready = true;
    for (const int c : nodes[static_cast<std::size_t>(n)].children) {
      if (c < 0) continue;
      any = true;
      if (!resident(nodes[static_cast<std::size_t>(c)].key)) {
        ready = false;
        if (record) missing_nodes.push_back(c);
      }
    }
    return any && ready;
  };

  // Every region's quadtree from its root; a root not yet resident is all that region asks for.
  std::vector<int> stack;
  for (const int root : tree.roots()) {
    if (!resident(nodes[static_cast<std::size_t>(root)].key)) {
      out.missing.push_back(nodes[static_cast<std::size_t>(root)].key);
      continue;
    }
    evaluate(root);
    stack.push_back(root);
  }
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (culled[static_cast<std::size_t>(n)] || !(rho(n) > options.tau_px)) continue;
    if (!children_ready(n, true)) {
      const auto& ch = nodes[static_cast<std::size_t>(n)].children;
      if (std::any_of(ch.begin(), ch.end(), [](int c) { return c >= 0; })) limited[static_cast<std::size_t>(n)] = 1;
      continue;
    }
    state[static_cast<std::size_t>(n)] = kRefined;
    for (const int c : nodes[static_cast<std::size_t>(n)].children) {
      if (c < 0) continue;
      evaluate(c);
      stack.push_back(c);
    }
  }

  const auto neighbour = [&](int n, int dir) {
    const TileKey& k = nodes[static_cast<std::size_t>(n)].key;
    return tree.find({k.level, k.x + kDx[dir], k.y + kDy[dir], k.region});
  };
  const auto clear_below = [&](int n) {
    std::vector<int> todo{n};
    while (!todo.empty()) {
      const int m = todo.back();
      todo.pop_back();
      for (const int c : nodes[static_cast<std::size_t>(m)].children) {
        if (c >= 0 && state[static_cast<std::size_t>(c)] != kNone) {
          state[static_cast<std::size_t>(c)] = kNone;
          todo.push_back(c);
        }
      }
    }
  };

  if (options.balance) {
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t ni = 0; ni < nodes.size(); ++ni) {
        const int n = static_cast<int>(ni);
        if (state[ni] != kLeaf || culled[ni]) continue;
        for (int dir = 0; dir < 4 && state[ni] == kLeaf; ++dir) {
          const int m = neighbour(n, dir);
          if (m < 0 || state[static_cast<std::size_t>(m)] != kRefined) continue;
          for (const int f : kFacing[dir]) {
            const int c = nodes[static_cast<std::size_t>(m)].children[static_cast<std::size_t>(f)];
            if (c < 0 || state[static_cast<std::size_t>(c)] != kRefined) continue;
            // A chunk two or more levels finer touches n.
            if (!locked[ni] && children_ready(n, true)) {
              state[ni] = kRefined;
              for (const int ch : nodes[ni].children) {
                if (ch >= 0) evaluate(ch);
              }
            } else {
              clear_below(c);
              state[static_cast<std::size_t>(c)] = kLeaf;
              locked[static_cast<std::size_t>(c)] = 1;
              limited[static_cast<std::size_t>(c)] = 1;
            }
            changed = true;
            break;
          }
        }
      }
    }
  }

  for (std::size_t ni = 0; ni < nodes.size(); ++ni) {
    if (state[ni] != kLeaf) continue;
    if (culled[ni]) {
      ++out.culled;
      continue;
    }
    SelectedChunk s;
    s.key = nodes[ni].key;
    s.node = static_cast<int>(ni);
    s.distance_m = dist[ni];
    s.projected_error_px = rho(static_cast<int>(ni));
    s.limited = limited[ni] != 0;
    for (int dir = 0; dir < 4; ++dir) {
      const int m = neighbour(static_cast<int>(ni), dir);
      if (m < 0) continue;
      const std::uint8_t st = state[static_cast<std::size_t>(m)];
      if (st == kRefined) s.finer_edges |= 1 << dir;
      if (st == kNone) s.coarser_edges |= 1 << dir;
    }
    out.chunks.push_back(s);
  }
  // Missing tiles: coarse first, then near first; each once.
  std::sort(missing_nodes.begin(), missing_nodes.end(), [&](int a, int b) {
    const int la = nodes[static_cast<std::size_t>(a)].key.level, lb = nodes[static_cast<std::size_t>(b)].key.level;
    if (la != lb) return la < lb;
    return dist[static_cast<std::size_t>(a)] < dist[static_cast<std::size_t>(b)];
  });
  missing_nodes.erase(std::unique(missing_nodes.begin(), missing_nodes.end()), missing_nodes.end());
  for (const int n : missing_nodes) out.missing.push_back(nodes[static_cast<std::size_t>(n)].key);
  return out;
}

std::vector<TileKey> wanted_tiles(const LodTree& tree, const LodView& view, const LodOptions& options) {
  const LodSelection s = select_lod(tree, view, options, [](const TileKey&) { return true; });
  std::vector<int> chain;
  std::unordered_set<int> seen;
  for (const SelectedChunk& c : s.chunks) {
    for (int n = c.node; n >= 0 && seen.insert(n).second; n = tree.nodes()[static_cast<std::size_t>(n)].parent) {
      chain.push_back(n);
    }
  }
  std::sort(chain.begin(), chain.end(), [&](int a, int b) {
    return tree.nodes()[static_cast<std::size_t>(a)].key.level < tree.nodes()[static_cast<std::size_t>(b)].key.level;
  });
  std::vector<TileKey> keys;
  keys.reserve(chain.size());
  for (const int n : chain) keys.push_back(tree.nodes()[static_cast<std::size_t>(n)].key);
  return keys;
}

}  // namespace svs::terrain
