// Loading mesh shapes with assimp: one part per mesh instance of the file, scaled to metres and shifted
// so that the lowest vertex rests on the floor (z = 0).
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/format.h"
#include "core/limits.h"
#include "core/scene.h"

namespace regrasp {
namespace {

using detail::fmt;

/// Appends the triangles' vertices of every mesh below `node` (with the node transforms applied).
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, double scale,
             std::vector<std::vector<Vec3>>& parts) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i) {
    const aiMesh* mesh = scene.mMeshes[node.mMeshes[i]];
    if (!mesh) continue;
    unsigned triangles = 0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) triangles += mesh->mFaces[f].mNumIndices >= 3 ? 1 : 0;
    if (triangles == 0 || mesh->mNumVertices == 0) continue;  // points or lines only
    std::vector<Vec3> part;
    part.reserve(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = transform * mesh->mVertices[v];
      part.emplace_back(scale * p.x, scale * p.y, scale * p.z);
    }
    // Vertices that differ only in normals (STL stores one normal per facet) are one point here.
    std::sort(part.begin(), part.end(), [](const Vec3& a, const Vec3& b) {
      return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    part.erase(std::unique(part.begin(), part.end()), part.end());
    parts.push_back(std::move(part));
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c)
    if (node.mChildren[c]) collect(scene, *node.mChildren[c], transform, scale, parts);
}

}  // namespace

MeshShape load_mesh(const std::filesystem::path& file, double scale) {
  const std::string f = file.string();
  auto fail = [&](const std::string& what, const std::string& fix) { throw InputError(f + ": " + what + "; " + fix); };
  if (!std::isfinite(scale) || !(scale > 0))
    fail("mesh scale " + fmt(scale) + " is not a positive number", "give scale > 0 (metres per file unit)");
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    fail("mesh file not found", "check the path (relative paths are relative to the scene file)");
  if (!std::filesystem::is_regular_file(file, ec)) fail("is not a regular file", "name a mesh file (.stl, .obj)");
  const auto bytes = std::filesystem::file_size(file, ec);
  if (!ec && bytes > limits::kMaxMeshFileBytes)
    fail("the mesh file has " + std::to_string(bytes) + " bytes, more than the limit " +
             std::to_string(limits::kMaxMeshFileBytes),
         "decimate the mesh (the planner only uses its outline in the plane)");

  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(f, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode || scene->mNumMeshes == 0) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "the file holds no meshes";
    fail("cannot read the mesh (assimp: " + why + ")", "give an STL or OBJ file with at least one triangle");
  }

  MeshShape shape;
  shape.file = file;
  shape.scale = scale;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), scale, shape.parts);
  if (shape.parts.empty()) fail("the mesh has no faces", "give a mesh with at least one triangle");
  if (shape.parts.size() > limits::kMaxMeshParts)
    fail("the mesh has " + std::to_string(shape.parts.size()) + " parts, more than the limit " +
             std::to_string(limits::kMaxMeshParts),
         "merge parts (each part is one convex piece of the outline)");

  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const auto& part : shape.parts)
    for (const auto& v : part) {
      if (!v.allFinite()) fail("the mesh has a vertex that is not finite", "repair the mesh file");
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  const Vec3 extent = hi - lo;
  if (extent.minCoeff() <= 1e-9)
    fail("the mesh is flat (extent " + fmt(extent.x()) + " x " + fmt(extent.y()) + " x " + fmt(extent.z()) +
             " m after scale " + fmt(scale) + ")",
         "give a solid mesh, and check the scale (STL files are often in millimetres: scale 0.001)");
  std::size_t vertices = 0;
  for (std::size_t p = 0; p < shape.parts.size(); ++p) {
    vertices += shape.parts[p].size();
    // The physics replay gives each part a Bullet convex hull, which needs a solid.
    if (shape.parts[p].size() < 4)
      fail("mesh part " + std::to_string(p) + " has only " + std::to_string(shape.parts[p].size()) +
               " distinct vertices",
           "make every part a solid (at least 4 vertices), or remove the stray faces");
  }
  if (vertices > limits::kMaxMeshVertices)
    fail("the mesh has " + std::to_string(vertices) + " distinct vertices, more than the limit " +
             std::to_string(limits::kMaxMeshVertices),
         "decimate the mesh (the planner only uses its outline in the plane)");
  for (auto& part : shape.parts)
    for (auto& v : part) v.z() -= lo.z();
  std::size_t corners = 0;
  for (const auto& poly : footprint(shape, Pose2{}).polygons) corners += poly.size();
  if (corners > limits::kMaxMeshCorners)
    fail("the mesh's outline in the plane has " + std::to_string(corners) + " corners, more than the limit " +
             std::to_string(limits::kMaxMeshCorners),
         "simplify the mesh (fewer vertices on each part's outline)");
  return shape;
}

}  // namespace regrasp
