#pragma once
/// \file A file cache of grasp anchors: generate_grasps() (300 Ipopt grasp NLPs + k-means) costs
/// 0.3-1.5 s per scene, and its result depends only on the object's shape, the agent's radius and
/// the grasp options, so it is stored in `<scene dir>/.regrasp-cache/grasps-<hash>.txt` and read back
/// bit-exactly on the next run. The cache is a pure speed-up: a missing, read-only or unwritable
/// folder, or a corrupt or foreign file, silently falls back to computing (a bad file is rewritten);
/// no cache problem is ever an error.
///
/// Where (first that applies): GraspOptions::cache false -> no cache; GraspOptions::cache_dir;
/// the environment variable REGRASP_GRASP_CACHE ("off" -> no cache, any other non-empty value ->
/// that folder; the test suite points it into the build tree); `<folder of Scene::file>/.regrasp-cache`
/// if Scene::file is an existing file (scenes built in code have none: no cache).
#include <filesystem>
#include <optional>
#include <string>

#include "map/grasps.h"

namespace regrasp {

/// Bump when anything that generate_grasps() computes changes (NLP, k-means, footprints, file format).
inline constexpr int kGraspCacheVersion = 1;

/// Text of everything generate_grasps(world, options) depends on, one `name value` per line, doubles
/// as exact bit patterns: the format version, the Ipopt and Bullet versions, the object shape (box or
/// cylinder sizes, or a hash of a mesh's loaded vertices and its scale), the agent radius and every
/// GraspOptions field but the deadline and the cache settings.
[[nodiscard]] std::string grasp_cache_key(const CollisionWorld& world, const GraspOptions& options);

/// The cache folder for a scene and options (see the file comment); nullopt: no cache.
[[nodiscard]] std::optional<std::filesystem::path> grasp_cache_dir(const Scene& scene, const GraspOptions& options);

/// The cache file of a key inside `dir`: grasps-<16 hex digits of the key's hash>.txt.
[[nodiscard]] std::filesystem::path grasp_cache_file(const std::filesystem::path& dir, const std::string& key);

/// The GraspSet stored in `file` under exactly `key`, or nullopt if the file is missing, unreadable,
/// truncated, fails its checksum, holds another key or inconsistent sizes. Never throws.
[[nodiscard]] std::optional<GraspSet> read_grasp_cache(const std::filesystem::path& file, const std::string& key,
                                                       int count);

/// Writes `set` under `key` to `file` (creating its folder), atomically (a temporary file renamed
/// over it, so concurrent runs never see half a file). False if anything failed. Never throws.
bool write_grasp_cache(const std::filesystem::path& file, const std::string& key, const GraspSet& set);

/// The stored anchors of generate_grasps(world, options), if the cache is on and holds a valid file.
[[nodiscard]] std::optional<GraspSet> read_cached_grasps(const CollisionWorld& world, const GraspOptions& options);
/// Stores the result of generate_grasps(world, options) in the cache (if on); false if it could not.
bool store_cached_grasps(const CollisionWorld& world, const GraspOptions& options, const GraspSet& set);

/// generate_grasps() through the cache: the stored anchors if a valid cache file exists, else
/// computed (and stored if the folder is writable). Identical results either way.
[[nodiscard]] GraspSet cached_grasps(const CollisionWorld& world, const GraspOptions& options);

}  // namespace regrasp
