// orchard-grid-score: a mapped 2D grid scored against the vineyard world it was mapped in, per
// class and per object. The world is rebuilt from its config and seed (the generator is
// deterministic), so every post and trunk is known, also those no return ever reached.
//
//   orchard-grid-score --grid grid.yaml --seed 23 --small [--config vineyard.yaml]
//                      [--truth WORLD/grid/truth_grid.yaml] [--json out.json]
//
// Scores on the truth lattice as compare_obstacles() does. Per class (posts, trunks, wires,
// foliage, other): the share of that class's true cells (the true grid of a world holding
// only that class) that the grid marks. Per object (posts, trunks): the share of objects with
// at least one of their true cells marked (tolerance 0) or an estimate obstacle within one cell
// (tolerance 1): a post with no obstacle cell on it is a collision. A figure, not a test.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "common/map_server_io.hpp"
#include "mapping/grid/navigation_grid.hpp"
#include "tools/vineyard/generator_config.hpp"
#include "tools/vineyard/truth_grid.hpp"
#include "tools/vineyard/world.hpp"

namespace {

using orchard::common::OccupancyGrid;
namespace vy = orchard::vineyard;

/// Estimate obstacle cells on the truth lattice (the cell under each estimate cell's centre).
std::vector<char> on_truth_lattice(const OccupancyGrid& est, const OccupancyGrid& truth) {
  std::vector<char> m(truth.size(), 0);
  for (int cy = 0; cy < est.height; ++cy) {
    for (int cx = 0; cx < est.width; ++cx) {
      if (est.at(cx, cy) < 65) continue;
      const Eigen::Vector2d p = est.cell_center(cx, cy);
      if (const auto t = truth.world_to_cell(p.x(), p.y())) m[truth.index(t->x(), t->y())] = 1;
    }
  }
  return m;
}

bool near_marked(const std::vector<char>& m, const OccupancyGrid& g, int x, int y, int k) {
  for (int dy = -k; dy <= k; ++dy) {
    for (int dx = -k; dx <= k; ++dx) {
      if (g.in_bounds(x + dx, y + dy) && m[g.index(x + dx, y + dy)]) return true;
    }
  }
  return false;
}

/// The world with only the primitives `keep` accepts.
template <class Keep>
vy::World only(const vy::World& w, Keep keep) {
  vy::World o = w;
  const auto filter = [&](auto& v) {
    v.erase(std::remove_if(v.begin(), v.end(), [&](const auto& p) { return !keep(p.material); }),
            v.end());
  };
  filter(o.cylinders);
  filter(o.segments);
  filter(o.ellipsoids);
  filter(o.boxes);
  return o;
}

struct ObjectRecall {
  int objects = 0, hit0 = 0, hit1 = 0;
};

/// Posts or trunks: an object is recalled when one of its true cells (cell square within its
/// radius of its axis, as the true grid rasterises it) is marked, or lies within one cell of a
/// marked cell.
ObjectRecall object_recall(const vy::World& w, vy::Material m, const std::vector<char>& est,
                           const OccupancyGrid& truth) {
  ObjectRecall r;
  const double h = 0.5 * truth.resolution_m;
  for (const vy::Cylinder& c : w.cylinders) {
    if (c.material != m) continue;
    const Eigen::Vector2i a = truth.world_to_cell_unchecked(c.cx - c.radius, c.cy - c.radius);
    const Eigen::Vector2i b = truth.world_to_cell_unchecked(c.cx + c.radius, c.cy + c.radius);
    bool in_grid = false, hit0 = false, hit1 = false;
    for (int y = a.y(); y <= b.y(); ++y) {
      for (int x = a.x(); x <= b.x(); ++x) {
        if (!truth.in_bounds(x, y)) continue;
        const Eigen::Vector2d cc = truth.cell_center(x, y);
        const double d = std::hypot(std::max(0.0, std::abs(c.cx - cc.x()) - h),
                                    std::max(0.0, std::abs(c.cy - cc.y()) - h));
        if (d > c.radius) continue;
        in_grid = true;
        hit0 = hit0 || est[truth.index(x, y)];
        hit1 = hit1 || near_marked(est, truth, x, y, 1);
      }
    }
    if (!in_grid) continue;
    ++r.objects;
    r.hit0 += hit0;
    r.hit1 += hit1;
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::string grid_yaml, config, truth_yaml, json_out;
  std::uint64_t seed = 0;
  bool small = false;
  CLI::App app{"orchard-grid-score: a mapped grid against the vineyard world, per class and object"};
  app.add_option("--grid", grid_yaml, "the mapped grid (map_server YAML)")->required();
  app.add_option("--seed", seed, "the world's --seed (as given to orchard-vineyard)");
  app.add_flag("--small", small, "the world was made with --small");
  app.add_option("--config", config, "the vineyard.yaml the world was made from (default: none)");
  app.add_option("--truth", truth_yaml, "the world's truth_grid.yaml: checked to equal ours");
  app.add_option("--json", json_out, "write the figures here too");
  CLI11_PARSE(app, argc, argv);
  try {
    vy::GeneratorConfig c = config.empty() ? vy::default_generator_config("nominal")
                                           : vy::load_generator_config(config, "nominal");
    if (small) vy::apply_small_world(c);
    if (seed > 0) c.world.seed = seed;  // as orchard-vineyard --seed
    const vy::World world = vy::build_world(c.world);
    const OccupancyGrid truth = vy::make_truth_grid(world, c.grid);
    if (!truth_yaml.empty()) {
      const OccupancyGrid file = orchard::common::read_map_server(truth_yaml);
      if (file.width != truth.width || file.height != truth.height) {
        std::fprintf(stderr, "%s: %dx%d cells, the rebuilt world's %dx%d: another world?\n",
                     truth_yaml.c_str(), file.width, file.height, truth.width, truth.height);
        return 1;
      }
      std::int64_t differ = 0;
      for (std::size_t i = 0; i < truth.size(); ++i) {
        differ += (file.cells[i] >= 65) != (truth.cells[i] >= 65);
      }
      if (differ > 0) {
        std::fprintf(stderr, "%s: %ld cells differ from the rebuilt world's true grid: another "
                     "seed or config?\n", truth_yaml.c_str(), static_cast<long>(differ));
        return 1;
      }
    }
    const OccupancyGrid est = orchard::common::read_map_server(grid_yaml);
    const auto c0 = orchard::mapping::grid::compare_obstacles(est, truth, 0);
    const auto c1 = orchard::mapping::grid::compare_obstacles(est, truth, 1);
    const std::vector<char> marked = on_truth_lattice(est, truth);
    nlohmann::json j = {{"iou", c0.iou},         {"iou_tol1", c1.iou},
                        {"precision", c0.precision}, {"recall", c0.recall},
                        {"truth_cells", c0.truth_occupied}, {"estimate_cells", c0.estimate_occupied}};
    using M = vy::Material;
    const std::vector<std::pair<std::string, std::vector<M>>> classes = {
        {"post", {M::kPost}}, {"trunk", {M::kTrunk}}, {"wire", {M::kWire}},
        {"foliage", {M::kFoliage}},
        {"other", {M::kBin, M::kTractor, M::kBuilding, M::kTreeTrunk, M::kTreeCrown}}};
    std::printf("IoU %.3f  tol1 %.3f  precision %.3f  recall %.3f |", c0.iou, c1.iou,
                c0.precision, c0.recall);
    for (const auto& [name, mats] : classes) {
      const OccupancyGrid t = vy::make_truth_grid(
          only(world, [&](M m) { return std::find(mats.begin(), mats.end(), m) != mats.end(); }),
          c.grid);
      std::int64_t cells = 0, hit = 0;
      for (std::size_t i = 0; i < t.size(); ++i) {
        if (t.cells[i] < 65) continue;
        ++cells;
        hit += marked[i];
      }
      const double rec = cells > 0 ? static_cast<double>(hit) / static_cast<double>(cells) : 0.0;
      j["cell_recall"][name] = {{"recall", rec}, {"cells", cells}};
      std::printf(" %s %.3f", name.c_str(), rec);
    }
    std::printf(" |");
    for (const auto& [name, m] : {std::pair{"post", M::kPost}, std::pair{"trunk", M::kTrunk}}) {
      const ObjectRecall r = object_recall(world, m, marked, truth);
      const double d = std::max(1, r.objects);
      j["object_recall"][name] = {{"objects", r.objects}, {"tol0", r.hit0 / d}, {"tol1", r.hit1 / d}};
      std::printf(" %ss %d: %.3f (tol1 %.3f)", name, r.objects, r.hit0 / d, r.hit1 / d);
    }
    std::printf("\n");
    if (!json_out.empty()) std::ofstream(json_out) << j.dump(1) << "\n";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orchard-grid-score: %s\n", e.what());
    return 2;
  }
  return 0;
}
