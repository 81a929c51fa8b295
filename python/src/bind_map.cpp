// regrasp.build_map and regrasp.Map: Algorithm 1-2 (map/regrasp_plans.h) with its grids as NumPy arrays.
#include <pybind11/stl.h>

#include <chrono>
#include <cstddef>
#include <cmath>
#include <optional>

#include "collision/collision_world.h"
#include "core/error.h"
#include "map/graph_search.h"
#include "map/regrasp_plans.h"
#include "viz/map_pictures.h"

#include "common.h"

namespace regrasp::python {

namespace {

/// What build_map returns: the scene it was built for and Algorithm 1's result.
struct MapResult final {
  SceneHandle scene;
  RegraspPlans plans;
  [[nodiscard]] const RegraspMap& map() const { return plans.map; }
};
using MapHandle = std::shared_ptr<MapResult>;

MapHandle build_map(const std::shared_ptr<Scene>& scene, int grasps, double voxel, double min_voxel, double alpha,
                    int samples, double epsilon, double regrasp_weight, std::uint64_t seed, int threads, bool esdf,
                    double time_limit, bool finer_while_fewer) {
  if (!(time_limit > 0.0) || !std::isfinite(time_limit))
    throw InputError("build_map: time_limit: must be a positive number of seconds");
  if (threads < 0) throw InputError("build_map: threads: must be >= 0 (0: all cores)");
  GraspOptions grasp_options;
  grasp_options.count = grasps;
  grasp_options.seed = seed;
  MapOptions options;
  options.voxel = voxel;
  options.min_voxel = min_voxel;
  options.alpha = alpha;
  options.feasibility.samples = samples;
  options.feasibility.epsilon = epsilon;
  options.feasibility.seed = seed;
  options.regrasp_weight = regrasp_weight;
  options.threads = threads;
  options.use_esdf = esdf;
  options.finer_while_fewer = finer_while_fewer;
  auto result = std::make_shared<MapResult>();
  result->scene = scene;
  run_released(
      [&](const std::atomic<bool>&) {
        const auto deadline = std::chrono::steady_clock::now() +
                              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(std::min(time_limit, 1e7)));
        grasp_options.deadline = options.deadline = deadline;
        const CollisionWorld world(*scene);
        result->plans = find_regrasp_plans(world, grasp_options, options);
      },
      /*solver_lock=*/true);
  return result;
}

static_assert(offsetof(MapNode, area) == 0 && offsetof(MapNode, grasp) == sizeof(int) &&
              offsetof(MapEdge, a) == 0 && offsetof(MapEdge, b) == sizeof(int) && sizeof(Vec2) == 2 * sizeof(double),
              "Map.nodes, Map.edges and Map.anchors view the map's vectors");

/// (n, 2) int32 view of the two leading ints of each element (MapNode: area, grasp; MapEdge: a, b).
template <class T>
py::object int_pairs(const std::vector<T>& v, py::handle owner) {
  return readonly_view<int, 2>(reinterpret_cast<const int*>(v.data()), {static_cast<py::ssize_t>(v.size()), 2},
                               {sizeof(T), sizeof(int)}, owner);
}

/// Per cell: the signature of its area (bit k: grasp k valid), 0 where blocked or without a grasp.
py::object cell_signatures(const RegraspMap& map) {
  std::vector<std::uint64_t> out(static_cast<size_t>(map.grid.cells()));
  for (int c = 0; c < map.grid.cells(); ++c) {
    const int area = map.cell_area[static_cast<size_t>(c)];
    out[static_cast<size_t>(c)] = area >= 0 ? map.areas[static_cast<size_t>(area)].signature : 0;
  }
  return owned_array<std::uint64_t, 2>(std::move(out), {map.grid.ny, map.grid.nx});
}

py::object cell_phi(const RegraspMap& map) {
  const int K = map.grasps();
  std::vector<double> out(map.counts.size());
  for (size_t i = 0; i < map.counts.size(); ++i) out[i] = map.counts[i] / static_cast<double>(map.samples);
  return owned_array<double, 3>(std::move(out), {map.grid.ny, map.grid.nx, K});
}

py::bytes map_png(const MapResult& r, const std::string& kind, int width_px) {
  return png_bytes([&](const std::filesystem::path& path) {
    if (kind == "segmentation")
      viz::write_segmentation_picture(*r.scene, r.map(), path, width_px);
    else if (kind == "graph")
      viz::write_graph_picture(*r.scene, r.map(), r.plans.path, path, width_px);
    else if (kind == "grasps")
      viz::write_grasps_picture(*r.scene, r.plans.grasps, path, width_px);
    else
      throw InputError("picture: kind '" + kind + "': expected segmentation, graph or grasps");
  });
}

}  // namespace

void bind_map(py::module_& m) {
  py::class_<MapArea>(m, "Area", "A connected set of map cells with one grasp signature.")
      .def_readonly("signature", &MapArea::signature, "bit k set iff grasp k is valid in every cell")
      .def_property_readonly(
          "cells",
          [](py::object self) {
            const auto& a = self.cast<const MapArea&>();
            return readonly_view<int, 1>(a.cells.data(), {static_cast<py::ssize_t>(a.cells.size())},
                                         {sizeof(int)}, self);
          },
          "cell ids (j * nx + i), ascending (int32, a view)")
      .def_property_readonly(
          "phi",
          [](py::object self) {
            const auto& a = self.cast<const MapArea&>();
            return readonly_view<double, 1>(a.phi.data(), {static_cast<py::ssize_t>(a.phi.size())},
                                            {sizeof(double)}, self);
          },
          "per grasp: mean phi over the cells, 0 outside the signature (float64, a view)")
      .def_property_readonly("centroid", [](const MapArea& a) { return to_py(a.centroid); }, "(x, y) (m)")
      .def_readonly("goal", &MapArea::goal, "some cell centre lies in the goal")
      .def_readonly("neighbours", &MapArea::neighbours, "adjacent area ids");

  py::class_<MapResult, std::shared_ptr<MapResult>>(
      m, "Map",
      "A regrasp map (the finest level Algorithm 1 built) and its best start-to-goal path. Cell grids are "
      "(ny, nx) arrays indexed [j, i], row j at y = origin_y + (j + 0.5) * voxel: "
      "plt.imshow(a, origin='lower', extent=m.extent).")
      .def_property_readonly("grasps", [](const MapResult& r) { return r.map().grasps(); }, "K")
      .def_property_readonly("voxel", [](const MapResult& r) { return r.map().grid.voxel; }, "cell side (m)")
      .def_property_readonly("nx", [](const MapResult& r) { return r.map().grid.nx; })
      .def_property_readonly("ny", [](const MapResult& r) { return r.map().grid.ny; })
      .def_property_readonly("origin", [](const MapResult& r) { return to_py(r.map().grid.origin); },
                             "lower-left corner of cell (0, 0) (m)")
      .def_property_readonly(
          "extent",
          [](const MapResult& r) {
            const MapGrid& g = r.map().grid;
            return py::make_tuple(g.origin.x(), g.origin.x() + g.nx * g.voxel, g.origin.y(),
                                  g.origin.y() + g.ny * g.voxel);
          },
          "(xmin, xmax, ymin, ymax) of the grid (m), for matplotlib")
      .def_property_readonly("cells", [](const MapResult& r) { return r.map().grid.cells(); })
      .def_property_readonly("free_cells", [](const MapResult& r) { return r.map().stats.free_cells; })
      .def_property_readonly("samples", [](const MapResult& r) { return r.map().samples; }, "B")
      .def_property_readonly("alpha", [](const MapResult& r) { return r.map().alpha; })
      .def_property_readonly(
          "anchors",
          [](py::object self) {
            const RegraspMap& map = self.cast<const MapResult&>().map();
            return readonly_view<double, 2>(reinterpret_cast<const double*>(map.anchors.data()), {map.grasps(), 2},
                                            {sizeof(Vec2), sizeof(double)}, self);
          },
          "(K, 2) float64: grasp anchors p_OA in the object frame (m), a view")
      .def_property_readonly(
          "area",
          [](py::object self) {
            const MapGrid& g = self.cast<const MapResult&>().map().grid;
            return readonly_view<int, 2>(self.cast<const MapResult&>().map().cell_area.data(), {g.ny, g.nx},
                                         {static_cast<py::ssize_t>(g.nx * sizeof(int)), sizeof(int)}, self);
          },
          "(ny, nx) int32: area id per cell, -1 where the object collides, -2 where it has no grasp (a view)")
      .def_property_readonly(
          "counts",
          [](py::object self) {
            const RegraspMap& map = self.cast<const MapResult&>().map();
            const py::ssize_t K = map.grasps();
            return readonly_view<std::uint8_t, 3>(map.counts.data(), {map.grid.ny, map.grid.nx, K},
                                                  {map.grid.nx * K, K, 1}, self);
          },
          "(ny, nx, K) uint8: free perturbed samples per cell and grasp, phi = counts / samples (a view)")
      .def_property_readonly("phi", [](const MapResult& r) { return cell_phi(r.map()); },
                             "(ny, nx, K) float64: phi(q, u_k) in [0, 1] per cell and grasp")
      .def_property_readonly("signature", [](const MapResult& r) { return cell_signatures(r.map()); },
                             "(ny, nx) uint64: grasp signature per cell (bit k: phi >= alpha), 0 outside areas")
      .def_property_readonly(
          "areas",
          [](py::object self) {
            py::list l;
            for (const MapArea& a : self.cast<const MapResult&>().map().areas)
              l.append(py::cast(&a, py::return_value_policy::reference_internal, self));
            return l;
          },
          "list of Area")
      .def_property_readonly(
          "nodes", [](py::object self) { return int_pairs(self.cast<const MapResult&>().map().nodes, self); },
          "(N, 2) int32: graph nodes (area, grasp) (a view)")
      .def_property_readonly(
          "edges", [](py::object self) { return int_pairs(self.cast<const MapResult&>().map().edges, self); },
          "(E, 2) int32: graph edges as node pairs (a view); regrasp edges join nodes of one area")
      .def_property_readonly("min_regrasps", [](const MapResult& r) { return r.plans.min_regrasps; },
                             "fewest regrasps over start-to-goal paths in the map, -1 if none")
      .def_property_readonly("found", [](const MapResult& r) { return r.plans.found(); })
      .def_property_readonly(
          "path",
          [](const MapResult& r) {
            std::vector<int> v;
            for (const int node : r.plans.path) {
              const MapNode& n = r.map().nodes[static_cast<size_t>(node)];
              v.push_back(n.area);
              v.push_back(n.grasp);
            }
            return owned_array<int, 2>(std::move(v), {static_cast<py::ssize_t>(r.plans.path.size()), 2});
          },
          "(n, 2) int32: the best start-to-goal path as (area, grasp) nodes (empty if none)")
      .def_property_readonly(
          "path_regrasps",
          [](const MapResult& r) { return r.plans.found() ? count_regrasps(r.map(), r.plans.path) : -1; })
      .def_property_readonly(
          "regrasp_sequence",
          [](const MapResult& r) {
            py::list l;
            for (const RegraspLeg& leg : regrasp_legs(r.map(), r.plans.path, r.scene->goal)) {
              py::dict d;
              d["grasp"] = leg.grasp;
              d["u"] = to_py(r.map().anchors[static_cast<size_t>(leg.grasp)]);
              d["areas"] = leg.areas;
              d["place"] = to_py(leg.place);
              l.append(d);
            }
            return l;
          },
          "the best path's legs: [{'grasp': k, 'u': (x, y), 'areas': [...], 'place': (x, y)}, ...]")
      .def_property_readonly(
          "levels",
          [](const MapResult& r) {
            py::list l;
            for (const MapLevel& v : r.plans.levels) {
              py::dict d;
              d["voxel"] = v.voxel;
              d["cells"] = v.cells;
              d["free_cells"] = v.free_cells;
              d["areas"] = v.areas;
              d["nodes"] = v.nodes;
              d["edges"] = v.edges;
              d["path"] = v.path;
              l.append(d);
            }
            return l;
          },
          "the resolution levels Algorithm 1 tried, coarsest first")
      .def_property_readonly("time_s", [](const MapResult& r) { return r.plans.timings.total_s; },
                             "map construction, grasp generation included (s)")
      .def("picture", &map_png, py::arg("kind") = "segmentation", py::arg("width") = 900,
           "A picture as PNG bytes: 'segmentation' (areas), 'graph' (the regrasp sequence) or 'grasps' (anchors).")
      .def("_repr_png_", [](const MapResult& r) { return map_png(r, "segmentation", 600); })
      .def("__repr__", [](const MapResult& r) {
        return "<regrasp.Map of '" + r.scene->name + "': K " + std::to_string(r.map().grasps()) + ", voxel " +
               std::to_string(r.map().grid.voxel) + " m, " + std::to_string(r.map().areas.size()) +
               " areas, min_regrasps " + std::to_string(r.plans.min_regrasps) + ">";
      });

  const MapOptions defaults;
  m.def("build_map", &build_map, py::arg("scene"), py::arg("grasps") = GraspOptions{}.count,
        py::arg("voxel") = defaults.voxel, py::arg("min_voxel") = defaults.min_voxel, py::arg("alpha") = defaults.alpha,
        py::arg("samples") = defaults.feasibility.samples, py::arg("epsilon") = defaults.feasibility.epsilon,
        py::arg("regrasp_weight") = defaults.regrasp_weight, py::arg("seed") = 1, py::arg("threads") = 0,
        py::arg("esdf") = true, py::arg("time_limit") = 120.0, py::arg("finer_while_fewer") = false,
        "Builds the regrasp map (Algorithm 1-2) as `regrasp map` does: K grasp anchors, then maps from voxel "
        "down to min_voxel until a start-to-goal path exists (finer_while_fewer: then on while a finer level "
        "needs fewer regrasps, as the planners do). Runs with the GIL released. Raises InputError on "
        "bad options, TimeLimitReached when time_limit (s) runs out.");
}

}  // namespace regrasp::python
