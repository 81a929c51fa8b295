/// \file The grasp anchor cache (see grasp_cache.h).
#include "map/grasp_cache.h"

#include <coin/IpoptConfig.h>
#include <LinearMath/btScalar.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <variant>

#include "map/hash.h"

namespace regrasp {
namespace {

namespace fs = std::filesystem;

constexpr const char* kMagic = "regrasp-grasp-cache";
constexpr const char* kEndKey = "end-key";
constexpr std::uintmax_t kMaxFileBytes = 64u << 20;  ///< larger files are not ours

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, v);
  return buf;
}

/// A double as its exact bit pattern, with the value for people reading the file.
std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, " (%.17g)", v);
  return hex64(std::bit_cast<std::uint64_t>(v)) + buf;
}

std::string shape_key(const Shape& shape) {
  if (const auto* box = std::get_if<BoxShape>(&shape))
    return "object box " + exact(box->size.x()) + " " + exact(box->size.y()) + " " + exact(box->size.z()) + "\n";
  if (const auto* cyl = std::get_if<CylinderShape>(&shape))
    return "object cylinder " + exact(cyl->radius) + " " + exact(cyl->height) + "\n";
  if (const auto* compound = std::get_if<CompoundShape>(&shape)) {  // each part's key at its pose
    std::string key = "object compound " + std::to_string(compound->parts.size()) + "\n";
    for (const auto& part : compound->parts)
      key += " part at " + exact(part.pose.x) + " " + exact(part.pose.y) + " " + exact(part.pose.yaw) + " " +
             shape_key(part_shape(part));
    return key;
  }
  // A mesh: what the grasps see is its loaded vertices (already scaled): their count and bit patterns.
  const auto& mesh = std::get<MeshShape>(shape);
  Fnv1a h;
  std::size_t vertices = 0;
  for (const auto& part : mesh.parts) {
    h.value(part.size());
    for (const Vec3& v : part) { h.value(v.x()); h.value(v.y()); h.value(v.z()); }
    vertices += part.size();
  }
  return "object mesh scale " + exact(mesh.scale) + " parts " + std::to_string(mesh.parts.size()) + " vertices " +
         std::to_string(vertices) + " content " + hex64(h.digest()) + "\n";
}

bool parse_hex(std::istream& in, std::uint64_t& v) {
  std::string word;
  if (!(in >> word) || word.size() != 16) return false;
  char* end = nullptr;
  v = std::strtoull(word.c_str(), &end, 16);
  return end == word.c_str() + word.size();
}

bool parse_point(std::istream& in, Vec2& p) {
  std::uint64_t x = 0, y = 0;
  if (!parse_hex(in, x) || !parse_hex(in, y)) return false;
  p = Vec2(std::bit_cast<double>(x), std::bit_cast<double>(y));
  return p.allFinite();
}

bool expect(std::istream& in, const char* word, long long& n) {
  std::string w;
  return in >> w && w == word && in >> n && n >= 0;
}

/// The body of a cache file after the key: the GraspSet's fields, doubles as bit patterns.
std::string format_set(const GraspSet& set) {
  std::string s = "anchors " + std::to_string(set.anchors.size()) + "\n";
  auto point = [](const Vec2& p) {
    return hex64(std::bit_cast<std::uint64_t>(p.x())) + " " + hex64(std::bit_cast<std::uint64_t>(p.y()));
  };
  for (const Vec2& a : set.anchors) s += point(a) + "\n";
  s += "solutions " + std::to_string(set.solutions.size()) + "\n";
  for (std::size_t i = 0; i < set.solutions.size(); ++i)
    s += point(set.solutions[i]) + " " + std::to_string(set.cluster[i]) + "\n";
  s += "failed_solves " + std::to_string(set.failed_solves) + "\n";
  s += "iterations " + std::to_string(set.iterations) + "\n";
  return s;
}

std::optional<GraspSet> parse_set(std::istream& in, int count) {
  GraspSet set;
  long long n = 0;
  if (!expect(in, "anchors", n) || n != count) return std::nullopt;
  set.anchors.resize(static_cast<std::size_t>(n));
  for (Vec2& a : set.anchors)
    if (!parse_point(in, a)) return std::nullopt;
  if (!expect(in, "solutions", n) || n < count || n > (1 << 24)) return std::nullopt;
  set.solutions.resize(static_cast<std::size_t>(n));
  set.cluster.resize(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < set.solutions.size(); ++i)
    if (!parse_point(in, set.solutions[i]) || !(in >> set.cluster[i]) || set.cluster[i] < 0 || set.cluster[i] >= count)
      return std::nullopt;
  long long failed = 0, iterations = 0;
  if (!expect(in, "failed_solves", failed) || !expect(in, "iterations", iterations)) return std::nullopt;
  set.failed_solves = static_cast<int>(failed);
  set.iterations = iterations;
  std::string rest;
  if (in >> rest) return std::nullopt;  // trailing words
  return set;
}

std::string checksum_line(const std::string& body) {
  Fnv1a h;
  h.text(body);
  return "checksum " + hex64(h.digest()) + "\n";
}

/// A name for the temporary file that no other thread or process uses at the same time.
fs::path temporary_name(const fs::path& file) {
  static std::atomic<unsigned> counter{0};
  return file.string() + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

}  // namespace

std::string grasp_cache_key(const CollisionWorld& world, const GraspOptions& o) {
  std::string k = "version " + std::to_string(kGraspCacheVersion) + "\n";
  k += "ipopt " IPOPT_VERSION "\nbullet " + std::to_string(BT_BULLET_VERSION) + "\n";
  k += shape_key(world.scene().object.shape);
  k += "agent_radius " + exact(world.agent_radius()) + "\n";
  k += "count " + std::to_string(o.count) + "\nsamples " + std::to_string(o.samples) + "\nseed " +
       std::to_string(o.seed) + "\n";
  k += "start_margin " + exact(o.start_margin) + "\ntolerance " + exact(o.tolerance) + "\ntouch_tolerance " +
       exact(o.touch_tolerance) + "\n";
  k += "kmeans_iterations " + std::to_string(o.kmeans_iterations) + "\nmesh_max_iterations " +
       std::to_string(o.mesh_max_iterations) + "\n";
  return k;
}

std::optional<fs::path> grasp_cache_dir(const Scene& scene, const GraspOptions& options) {
  if (!options.cache) return std::nullopt;
  if (!options.cache_dir.empty()) return options.cache_dir;
  if (const char* env = std::getenv("REGRASP_GRASP_CACHE"); env != nullptr && *env != '\0') {
    if (std::string(env) == "off") return std::nullopt;
    return fs::path(env);
  }
  std::error_code ec;
  if (scene.file.empty() || !fs::is_regular_file(scene.file, ec)) return std::nullopt;
  return scene.file.parent_path() / ".regrasp-cache";
}

fs::path grasp_cache_file(const fs::path& dir, const std::string& key) {
  Fnv1a h;
  h.text(key);
  return dir / ("grasps-" + hex64(h.digest()) + ".txt");
}

std::optional<GraspSet> read_grasp_cache(const fs::path& file, const std::string& key, int count) {
  try {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(file, ec);
    if (ec || size > kMaxFileBytes) return std::nullopt;
    std::ifstream in(file, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t tail = text.rfind("checksum ");
    if (tail == std::string::npos) return std::nullopt;
    const std::string body = text.substr(0, tail);
    if (text.compare(tail, std::string::npos, checksum_line(body)) != 0) return std::nullopt;
    const std::string head = std::string(kMagic) + "\n" + key + kEndKey + "\n";
    if (body.compare(0, head.size(), head) != 0) return std::nullopt;
    std::istringstream rest(body.substr(head.size()));
    return parse_set(rest, count);
  } catch (const std::exception&) {  // e.g. bad_alloc: the cache never fails a run
    return std::nullopt;
  }
}

bool write_grasp_cache(const fs::path& file, const std::string& key, const GraspSet& set) {
  try {
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    if (ec) return false;
    const std::string body = std::string(kMagic) + "\n" + key + kEndKey + "\n" + format_set(set);
    const fs::path tmp = temporary_name(file);
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out << body << checksum_line(body);
      out.close();
      if (!out) {
        fs::remove(tmp, ec);
        return false;
      }
    }
    fs::rename(tmp, file, ec);
    if (!ec) return true;
    fs::remove(tmp, ec);
    return false;
  } catch (const std::exception&) {
    return false;
  }
}

std::optional<GraspSet> read_cached_grasps(const CollisionWorld& world, const GraspOptions& options) {
  const std::optional<fs::path> dir = grasp_cache_dir(world.scene(), options);
  if (!dir) return std::nullopt;
  const std::string key = grasp_cache_key(world, options);
  return read_grasp_cache(grasp_cache_file(*dir, key), key, options.count);
}

bool store_cached_grasps(const CollisionWorld& world, const GraspOptions& options, const GraspSet& set) {
  const std::optional<fs::path> dir = grasp_cache_dir(world.scene(), options);
  if (!dir) return false;
  const std::string key = grasp_cache_key(world, options);
  return write_grasp_cache(grasp_cache_file(*dir, key), key, set);
}

GraspSet cached_grasps(const CollisionWorld& world, const GraspOptions& options) {
  if (std::optional<GraspSet> stored = read_cached_grasps(world, options)) return std::move(*stored);
  GraspSet set = generate_grasps(world, options);
  (void)store_cached_grasps(world, options, set);
  return set;
}

}  // namespace regrasp
