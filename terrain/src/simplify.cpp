// simplify.cpp — greedy-insertion TIN plus an edge-collapse decimation pass.
//
// Insertion follows mapbox/delatin (ISC): a half-edge Delaunay triangulation
// on the integer sample lattice, a max-heap of triangles keyed by their
// largest vertical error, and per-triangle rasterisation (edge functions with
// forward differencing) to find each triangle's worst sample. Everything is
// integer-exact except the interpolated heights.
//
// Greedy insertion is near-optimal for the first vertices but leaves some
// that later insertions made redundant. The decimation pass collapses a vertex
// onto a neighbour when the collapsed fan stays valid (no flipped or
// degenerate triangle, the link condition holds, grid-boundary vertices move
// only along their boundary line, corners never) and every sample under the
// new fan is still within the bound.
#include "svs/terrain/simplify.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace svs::terrain {
namespace {

inline std::int64_t orient(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by,
                           std::int64_t cx, std::int64_t cy) {
  return (bx - cx) * (ay - cy) - (by - cy) * (ax - cx);
}

bool in_circle(double ax, double ay, double bx, double by, double cx, double cy, double px, double py) {
  const double dx = ax - px, dy = ay - py, ex = bx - px, ey = by - py, fx = cx - px, fy = cy - py;
  const double ap = dx * dx + dy * dy, bp = ex * ex + ey * ey, cp = fx * fx + fy * fy;
  return dx * (ey * cp - bp * fy) - dy * (ex * cp - bp * fx) + ap * (ex * fy - ey * fx) < 0.0;
}

// Calls visit(x, y, z_mesh) for every lattice point inside (or on) triangle
// p0 p1 p2 (any winding with orient(p0,p1,p2) != 0); stops early (returning
// false) when visit returns false.
template <typename Visit>
bool rasterize(int p0x, int p0y, int p1x, int p1y, int p2x, int p2y, double h0, double h1, double h2,
               Visit&& visit) {
  std::int64_t a = orient(p0x, p0y, p1x, p1y, p2x, p2y);
  if (a == 0) return true;
  if (a < 0) {  // make it positive so "inside" means all edge functions >= 0
    std::swap(p1x, p2x);
    std::swap(p1y, p2y);
    std::swap(h1, h2);
    a = -a;
  }
  const int min_x = std::min({p0x, p1x, p2x}), min_y = std::min({p0y, p1y, p2y});
  const int max_x = std::max({p0x, p1x, p2x}), max_y = std::max({p0y, p1y, p2y});
  std::int64_t w00 = orient(p1x, p1y, p2x, p2y, min_x, min_y);
  const std::int64_t a01 = p1y - p0y, b01 = p0x - p1x;
  std::int64_t w01 = orient(p2x, p2y, p0x, p0y, min_x, min_y);
  const std::int64_t a12 = p2y - p1y, b12 = p1x - p2x;
  std::int64_t w02 = orient(p0x, p0y, p1x, p1y, min_x, min_y);
  const std::int64_t a20 = p0y - p2y, b20 = p2x - p0x;
  const double inv_a = 1.0 / static_cast<double>(a);
  const double z0 = h0 * inv_a, z1 = h1 * inv_a, z2 = h2 * inv_a;
  for (int y = min_y; y <= max_y; ++y) {
    std::int64_t dx = 0;
    if (w00 < 0 && a12 > 0) dx = std::max<std::int64_t>(dx, (-w00 + a12 - 1) / a12);
    if (w01 < 0 && a20 > 0) dx = std::max<std::int64_t>(dx, (-w01 + a20 - 1) / a20);
    if (w02 < 0 && a01 > 0) dx = std::max<std::int64_t>(dx, (-w02 + a01 - 1) / a01);
    std::int64_t w0 = w00 + a12 * dx, w1 = w01 + a20 * dx, w2 = w02 + a01 * dx;
    bool was_inside = false;
    for (std::int64_t x = min_x + dx; x <= max_x; ++x) {
      if (w0 >= 0 && w1 >= 0 && w2 >= 0) {
        was_inside = true;
        if (!visit(static_cast<int>(x), y,
                   z0 * static_cast<double>(w0) + z1 * static_cast<double>(w1) + z2 * static_cast<double>(w2))) {
          return false;
        }
      } else if (was_inside) {
        break;
      }
      w0 += a12;
      w1 += a20;
      w2 += a01;
    }
    w00 += b12;
    w01 += b20;
    w02 += b01;
  }
  return true;
}

class GreedyTin {
 public:
  GreedyTin(const std::vector<float>& heights, int width, int height)
      : heights_(heights), width_(width), height_(height) {
    const int x1 = width - 1, y1 = height - 1;
    const int p0 = add_point(0, 0), p1 = add_point(x1, 0), p2 = add_point(0, y1), p3 = add_point(x1, y1);
    const int t0 = add_triangle(p3, p0, p2, -1, -1, -1, -1);
    add_triangle(p0, p3, p1, t0, -1, -1, -1);
    flush();
  }

  void run(double max_error) {
    while (!queue_.empty() && errors_[0] > max_error) {
      step();
      flush();
    }
  }

  std::vector<int> coords_;       // x, y per point
  std::vector<int> triangles_;    // 3 point indices per triangle slot

 private:
  double height_at(int x, int y) const {
    return heights_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)];
  }

  int add_point(int x, int y) {
    const int i = static_cast<int>(coords_.size() / 2);
    coords_.push_back(x);
    coords_.push_back(y);
    return i;
  }

  int add_triangle(int a, int b, int c, int ab, int bc, int ca, int e) {
    if (e < 0) e = static_cast<int>(triangles_.size());
    const int t = e / 3;
    if (static_cast<std::size_t>(e) >= triangles_.size()) {
      triangles_.resize(static_cast<std::size_t>(e) + 3);
      halfedges_.resize(static_cast<std::size_t>(e) + 3);
      candidates_.resize(2 * static_cast<std::size_t>(t) + 2);
      queue_indices_.resize(static_cast<std::size_t>(t) + 1);
    }
    const auto ue = static_cast<std::size_t>(e);
    triangles_[ue] = a;
    triangles_[ue + 1] = b;
    triangles_[ue + 2] = c;
    halfedges_[ue] = ab;
    halfedges_[ue + 1] = bc;
    halfedges_[ue + 2] = ca;
    if (ab >= 0) halfedges_[static_cast<std::size_t>(ab)] = e;
    if (bc >= 0) halfedges_[static_cast<std::size_t>(bc)] = e + 1;
    if (ca >= 0) halfedges_[static_cast<std::size_t>(ca)] = e + 2;
    candidates_[2 * static_cast<std::size_t>(t)] = 0;
    candidates_[2 * static_cast<std::size_t>(t) + 1] = 0;
    queue_indices_[static_cast<std::size_t>(t)] = -1;
    pending_.push_back(t);
    return e;
  }

  void flush() {
    for (const int t : pending_) find_candidate(t);
    pending_.clear();
  }

  void find_candidate(int t) {
    const auto e = static_cast<std::size_t>(3 * t);
    const int a = triangles_[e], b = triangles_[e + 1], c = triangles_[e + 2];
    const int p0x = cx(a), p0y = cy(a), p1x = cx(b), p1y = cy(b), p2x = cx(c), p2y = cy(c);
    double max_error = 0.0;
    int mx = p0x, my = p0y;
    rasterize(p0x, p0y, p1x, p1y, p2x, p2y, height_at(p0x, p0y), height_at(p1x, p1y), height_at(p2x, p2y),
              [&](int x, int y, double z) {
                const double dz = std::abs(z - height_at(x, y));
                if (dz > max_error) {
                  max_error = dz;
                  mx = x;
                  my = y;
                }
                return true;
              });
    if ((mx == p0x && my == p0y) || (mx == p1x && my == p1y) || (mx == p2x && my == p2y)) max_error = 0.0;
    candidates_[2 * static_cast<std::size_t>(t)] = mx;
    candidates_[2 * static_cast<std::size_t>(t) + 1] = my;
    queue_push(t, max_error);
  }

  int cx(int p) const { return coords_[2 * static_cast<std::size_t>(p)]; }
  int cy(int p) const { return coords_[2 * static_cast<std::size_t>(p) + 1]; }

  void step() {
    const int t = queue_pop();
    const int e0 = 3 * t, e1 = e0 + 1, e2 = e0 + 2;
    const int p0 = tri(e0), p1 = tri(e1), p2 = tri(e2);
    const int ax = cx(p0), ay = cy(p0), bx = cx(p1), by = cy(p1), qx = cx(p2), qy = cy(p2);
    const int px = candidates_[2 * static_cast<std::size_t>(t)], py = candidates_[2 * static_cast<std::size_t>(t) + 1];
    const int pn = add_point(px, py);
    if (orient(ax, ay, bx, by, px, py) == 0) {
      handle_collinear(pn, e0);
    } else if (orient(bx, by, qx, qy, px, py) == 0) {
      handle_collinear(pn, e1);
    } else if (orient(qx, qy, ax, ay, px, py) == 0) {
      handle_collinear(pn, e2);
    } else {
      const int h0 = half(e0), h1 = half(e1), h2 = half(e2);
      const int t0 = add_triangle(p0, p1, pn, h0, -1, -1, e0);
      const int t1 = add_triangle(p1, p2, pn, h1, -1, t0 + 1, -1);
      const int t2 = add_triangle(p2, p0, pn, h2, t0 + 2, t1 + 1, -1);
      legalize(t0);
      legalize(t1);
      legalize(t2);
    }
  }

  int tri(int e) const { return triangles_[static_cast<std::size_t>(e)]; }
  int half(int e) const { return halfedges_[static_cast<std::size_t>(e)]; }

  void legalize(int a) {
    const int b = half(a);
    if (b < 0) return;
    const int a0 = a - a % 3, b0 = b - b % 3;
    const int al = a0 + (a + 1) % 3, ar = a0 + (a + 2) % 3;
    const int bl = b0 + (b + 2) % 3, br = b0 + (b + 1) % 3;
    const int p0 = tri(ar), pr = tri(a), pl = tri(al), p1 = tri(bl);
    if (!in_circle(cx(p0), cy(p0), cx(pr), cy(pr), cx(pl), cy(pl), cx(p1), cy(p1))) return;
    const int hal = half(al), har = half(ar), hbl = half(bl), hbr = half(br);
    queue_remove(a0 / 3);
    queue_remove(b0 / 3);
    const int t0 = add_triangle(p0, p1, pl, -1, hbl, hal, a0);
    const int t1 = add_triangle(p1, p0, pr, t0, har, hbr, b0);
    legalize(t0 + 1);
    legalize(t1 + 2);
  }

  void handle_collinear(int pn, int a) {
    const int a0 = a - a % 3, al = a0 + (a + 1) % 3, ar = a0 + (a + 2) % 3;
    const int p0 = tri(ar), pr = tri(a), pl = tri(al);
    const int hal = half(al), har = half(ar);
    const int b = half(a);
    if (b < 0) {
      const int t0 = add_triangle(pn, p0, pr, -1, har, -1, a0);
      const int t1 = add_triangle(p0, pn, pl, t0, -1, hal, -1);
      legalize(t0 + 1);
      legalize(t1 + 2);
      return;
    }
    const int b0 = b - b % 3, bl = b0 + (b + 2) % 3, br = b0 + (b + 1) % 3;
    const int p1 = tri(bl);
    const int hbl = half(bl), hbr = half(br);
    queue_remove(b0 / 3);
    const int t0 = add_triangle(p0, pr, pn, har, -1, -1, a0);
    const int t1 = add_triangle(pr, p1, pn, hbr, -1, t0 + 1, b0);
    const int t2 = add_triangle(p1, pl, pn, hbl, -1, t1 + 1, -1);
    const int t3 = add_triangle(pl, p0, pn, hal, t0 + 2, t2 + 1, -1);
    legalize(t0);
    legalize(t1);
    legalize(t2);
    legalize(t3);
  }

  // ---- max-heap of triangles by error, with removal ----
  void queue_push(int t, double error) {
    const int i = static_cast<int>(queue_.size());
    queue_indices_[static_cast<std::size_t>(t)] = i;
    queue_.push_back(t);
    errors_.push_back(error);
    queue_up(i);
  }
  int queue_pop() {
    const int n = static_cast<int>(queue_.size()) - 1;
    queue_swap(0, n);
    queue_down(0, n);
    return queue_pop_back();
  }
  int queue_pop_back() {
    const int t = queue_.back();
    queue_.pop_back();
    errors_.pop_back();
    queue_indices_[static_cast<std::size_t>(t)] = -1;
    return t;
  }
  void queue_remove(int t) {
    const int i = queue_indices_[static_cast<std::size_t>(t)];
    if (i < 0) {
      const auto it = std::find(pending_.begin(), pending_.end(), t);
      assert(it != pending_.end() && "broken triangulation");
      if (it != pending_.end()) {
        *it = pending_.back();
        pending_.pop_back();
      }
      return;
    }
    const int n = static_cast<int>(queue_.size()) - 1;
    if (n != i) {
      queue_swap(i, n);
      if (!queue_down(i, n)) queue_up(i);
    }
    queue_pop_back();
  }
  bool queue_less(int i, int j) const {
    return errors_[static_cast<std::size_t>(i)] > errors_[static_cast<std::size_t>(j)];
  }
  void queue_swap(int i, int j) {
    const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
    const int pi = queue_[ui], pj = queue_[uj];
    queue_[ui] = pj;
    queue_[uj] = pi;
    queue_indices_[static_cast<std::size_t>(pi)] = j;
    queue_indices_[static_cast<std::size_t>(pj)] = i;
    std::swap(errors_[ui], errors_[uj]);
  }
  void queue_up(int j0) {
    int j = j0;
    while (true) {
      const int i = (j - 1) >> 1;
      if (i == j || j <= 0 || !queue_less(j, i)) break;
      queue_swap(i, j);
      j = i;
    }
  }
  bool queue_down(int i0, int n) {
    int i = i0;
    while (true) {
      const int j1 = 2 * i + 1;
      if (j1 >= n || j1 < 0) break;
      const int j2 = j1 + 1;
      int j = j1;
      if (j2 < n && queue_less(j2, j1)) j = j2;
      if (!queue_less(j, i)) break;
      queue_swap(i, j);
      i = j;
    }
    return i > i0;
  }

  const std::vector<float>& heights_;
  int width_, height_;
  std::vector<int> halfedges_;
  std::vector<int> candidates_;
  std::vector<int> queue_indices_;
  std::vector<int> queue_;
  std::vector<double> errors_;
  std::vector<int> pending_;
};

// ---- decimation by half-edge collapse ----
class Decimator {
 public:
  Decimator(const std::vector<float>& heights, int width, int height, std::vector<int> coords,
            std::vector<int> tris, double bound)
      : heights_(heights), width_(width), height_(height), coords_(std::move(coords)),
        tris_(std::move(tris)), bound_(bound) {
    const std::size_t nv = coords_.size() / 2;
    incident_.assign(nv, {});
    alive_tri_.assign(tris_.size() / 3, 1);
    alive_vertex_.assign(nv, 1);
    for (std::size_t t = 0; t < tris_.size() / 3; ++t) {
      for (int k = 0; k < 3; ++k) incident_[static_cast<std::size_t>(tris_[3 * t + static_cast<std::size_t>(k)])].push_back(static_cast<int>(t));
    }
  }

  void run() {
    bool changed = true;
    for (int pass = 0; pass < 2 && changed; ++pass) {
      changed = false;
      const std::size_t nv = coords_.size() / 2;
      for (std::size_t v = 4; v < nv; ++v) {  // 0..3 are the corners
        if (alive_vertex_[v] && try_remove(static_cast<int>(v))) changed = true;
      }
    }
  }

  void output(HeightfieldTin& tin) const {
    std::vector<std::uint32_t> remap(coords_.size() / 2, 0);
    for (std::size_t v = 0; v < remap.size(); ++v) {
      if (!alive_vertex_[v]) continue;
      remap[v] = static_cast<std::uint32_t>(tin.vertices.size());
      tin.vertices.push_back(static_cast<std::uint32_t>(cy(static_cast<int>(v))) * static_cast<std::uint32_t>(width_) +
                             static_cast<std::uint32_t>(cx(static_cast<int>(v))));
    }
    for (std::size_t t = 0; t < alive_tri_.size(); ++t) {
      if (!alive_tri_[t]) continue;
      for (int k = 0; k < 3; ++k) tin.triangles.push_back(remap[static_cast<std::size_t>(tris_[3 * t + static_cast<std::size_t>(k)])]);
    }
  }

 private:
  int cx(int p) const { return coords_[2 * static_cast<std::size_t>(p)]; }
  int cy(int p) const { return coords_[2 * static_cast<std::size_t>(p) + 1]; }
  double h(int x, int y) const {
    return heights_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)];
  }
  int boundary_mask(int v) const {
    const int x = cx(v), y = cy(v);
    return (x == 0 ? 1 : 0) | (x == width_ - 1 ? 2 : 0) | (y == 0 ? 4 : 0) | (y == height_ - 1 ? 8 : 0);
  }

  bool try_remove(int v) {
    std::vector<int>& fan = incident_[static_cast<std::size_t>(v)];
    // Neighbours of v.
    neighbours_.clear();
    for (const int t : fan) {
      for (int k = 0; k < 3; ++k) {
        const int u = tris_[3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(k)];
        if (u != v && std::find(neighbours_.begin(), neighbours_.end(), u) == neighbours_.end()) neighbours_.push_back(u);
      }
    }
    const int vb = boundary_mask(v);
    for (const int u : neighbours_) {
      const int ub = boundary_mask(u);
      if (vb != 0 && (vb & ub) != vb) continue;  // boundary vertex slides along its own boundary only
      if (collapse_ok(v, u)) {
        apply(v, u);
        return true;
      }
    }
    return false;
  }

  bool collapse_ok(int v, int u) {
    // Link condition: vertices adjacent to both u and v are exactly the apexes
    // of the triangles on edge uv.
    int shared_tris = 0;
    for (const int t : incident_[static_cast<std::size_t>(v)]) {
      if (has(t, u)) ++shared_tris;
    }
    if (shared_tris == 0) return false;
    int common = 0;
    for (const int w : neighbours_) {
      if (w == u) continue;
      for (const int t : incident_[static_cast<std::size_t>(u)]) {
        if (has(t, w)) {
          ++common;
          break;
        }
      }
    }
    if (common != shared_tris) return false;
    // New triangles (v replaced by u) must keep a positive orientation, and
    // every sample under them must stay within the bound.
    for (const int t : incident_[static_cast<std::size_t>(v)]) {
      if (has(t, u)) continue;
      std::array<int, 3> p{};
      for (int k = 0; k < 3; ++k) {
        const int q = tris_[3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(k)];
        p[static_cast<std::size_t>(k)] = q == v ? u : q;
      }
      if (orient(cx(p[0]), cy(p[0]), cx(p[1]), cy(p[1]), cx(p[2]), cy(p[2])) <= 0) return false;
    }
    for (const int t : incident_[static_cast<std::size_t>(v)]) {
      if (has(t, u)) continue;
      std::array<int, 3> p{};
      for (int k = 0; k < 3; ++k) {
        const int q = tris_[3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(k)];
        p[static_cast<std::size_t>(k)] = q == v ? u : q;
      }
      const bool ok = rasterize(cx(p[0]), cy(p[0]), cx(p[1]), cy(p[1]), cx(p[2]), cy(p[2]), h(cx(p[0]), cy(p[0])),
                                h(cx(p[1]), cy(p[1])), h(cx(p[2]), cy(p[2])),
                                [&](int x, int y, double z) { return std::abs(z - h(x, y)) <= bound_; });
      if (!ok) return false;
    }
    return true;
  }

  bool has(int t, int q) const {
    const std::size_t e = 3 * static_cast<std::size_t>(t);
    return tris_[e] == q || tris_[e + 1] == q || tris_[e + 2] == q;
  }

  void apply(int v, int u) {
    std::vector<int> fan = incident_[static_cast<std::size_t>(v)];
    for (const int t : fan) {
      const std::size_t e = 3 * static_cast<std::size_t>(t);
      if (has(t, u)) {
        alive_tri_[static_cast<std::size_t>(t)] = 0;
        for (int k = 0; k < 3; ++k) {
          const int q = tris_[e + static_cast<std::size_t>(k)];
          if (q == v) continue;
          auto& list = incident_[static_cast<std::size_t>(q)];
          list.erase(std::remove(list.begin(), list.end(), t), list.end());
        }
      } else {
        for (int k = 0; k < 3; ++k) {
          if (tris_[e + static_cast<std::size_t>(k)] == v) tris_[e + static_cast<std::size_t>(k)] = u;
        }
        incident_[static_cast<std::size_t>(u)].push_back(t);
      }
    }
    incident_[static_cast<std::size_t>(v)].clear();
    alive_vertex_[static_cast<std::size_t>(v)] = 0;
  }

  const std::vector<float>& heights_;
  int width_, height_;
  std::vector<int> coords_;
  std::vector<int> tris_;
  double bound_;
  std::vector<std::vector<int>> incident_;
  std::vector<std::uint8_t> alive_tri_;
  std::vector<std::uint8_t> alive_vertex_;
  std::vector<int> neighbours_;
};

}  // namespace

Result<HeightfieldTin> simplify_heightfield(const std::vector<float>& heights, int width, int height,
                                            const SimplifyOptions& options) {
  if (width < 2 || height < 2 ||
      heights.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
    return make_error(ErrorCode::kRange, "simplify: grid " + std::to_string(width) + "x" +
                                             std::to_string(height) + " is empty or inconsistent");
  }
  if (!(options.max_error_m >= 0.0)) return make_error(ErrorCode::kRange, "simplify: negative error bound");
  GreedyTin greedy(heights, width, height);
  greedy.run(options.max_error_m);
  HeightfieldTin tin;
  Decimator decimator(heights, width, height, std::move(greedy.coords_), std::move(greedy.triangles_),
                      options.max_error_m);
  if (options.decimate) decimator.run();
  decimator.output(tin);
  tin.max_error_m = tin_max_error(heights, width, height, tin);
  return tin;
}

double tin_max_error(const std::vector<float>& heights, int width, int height, const HeightfieldTin& tin) {
  (void)height;
  double worst = 0.0;
  const auto w = static_cast<std::uint32_t>(width);
  for (std::size_t t = 0; t + 2 < tin.triangles.size(); t += 3) {
    const std::uint32_t a = tin.vertices[tin.triangles[t]], b = tin.vertices[tin.triangles[t + 1]],
                        c = tin.vertices[tin.triangles[t + 2]];
    rasterize(static_cast<int>(a % w), static_cast<int>(a / w), static_cast<int>(b % w), static_cast<int>(b / w),
              static_cast<int>(c % w), static_cast<int>(c / w), heights[a], heights[b], heights[c],
              [&](int x, int y, double z) {
                worst = std::max(worst, std::abs(z - heights[static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x)]));
                return true;
              });
  }
  return worst;
}

}  // namespace svs::terrain
