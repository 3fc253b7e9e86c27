#include "link_shapes.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <urdf_parser/urdf_parser.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <algorithm>
#include <utility>
#include <sstream>

#include "tactus/core/error.h"
#include "tactus/kinematics/urdf_pose.h"

namespace tactus::sim::internal {
namespace {

using kinematics::PoseFromUrdf;

// A hull is convex when no vertex lies outside any face's plane by more than
// this (the STL's single-precision coordinates round at ~1e-7 m).
constexpr double kConvexTolerance_m = 1e-5;

// The mesh's vertices (joined, about their centroid: ODE's convex geom wants
// its origin inside the hull) and triangles, scaled, wound outward, and
// checked convex. Returns the centroid, in the mesh's frame.
Vector3 ReadConvexMesh(const std::string& file, const Vector3& scale, const std::string& where,
                    LinkShape* shape) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(
      file, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mNumMeshes == 0)
    throw ConfigError(where + ": cannot read collision mesh " + file + " (" +
                      importer.GetErrorString() + ")");
  for (unsigned mi = 0; mi < scene->mNumMeshes; ++mi) {
    const aiMesh* mesh = scene->mMeshes[mi];
    // One vertex per position (an STL repeats each corner per triangle, with
    // the triangle's normal, so assimp's joining keeps them apart).
    std::vector<int> index(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const Vector3 x(scale.x() * static_cast<double>(p.x), scale.y() * static_cast<double>(p.y),
                      scale.z() * static_cast<double>(p.z));
      const auto it = std::find_if(shape->vertices.begin(), shape->vertices.end(),
                                   [&](const Vector3& y) { return (x - y).norm() < 1e-9; });
      index[v] = static_cast<int>(it - shape->vertices.begin());
      if (it == shape->vertices.end()) shape->vertices.push_back(x);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines (none in a hull)
      shape->faces.push_back({index[face.mIndices[0]], index[face.mIndices[1]],
                              index[face.mIndices[2]]});
    }
  }
  if (shape->faces.size() < 4)
    throw ConfigError(where + ": collision mesh " + file + " has fewer than 4 triangles");
  Vector3 centroid = Vector3::Zero();
  for (const Vector3& v : shape->vertices) centroid += v;
  centroid /= static_cast<double>(shape->vertices.size());
  for (Vector3& v : shape->vertices) v -= centroid;
  for (std::size_t f = 0; f < shape->faces.size(); ++f) {
    auto& t = shape->faces[f];
    const Vector3& a = shape->vertices[static_cast<std::size_t>(t[0])];
    Vector3 n = (shape->vertices[static_cast<std::size_t>(t[1])] - a)
                    .cross(shape->vertices[static_cast<std::size_t>(t[2])] - a);
    if (n.norm() < 1e-14) continue;  // degenerate sliver; its neighbours bound the hull
    if (n.dot(a) < 0.0) {  // the centroid, inside, is the origin
      std::swap(t[1], t[2]);
      n = -n;
    }
    n.normalize();
    for (std::size_t v = 0; v < shape->vertices.size(); ++v)
      if (n.dot(shape->vertices[v] - a) > kConvexTolerance_m) {
        std::ostringstream s;
        s << where << ": collision mesh " << file << " is not convex (vertex " << v << " lies "
          << n.dot(shape->vertices[v] - a) << " m outside triangle " << f
          << "); the simulator collides convex hulls (scripts/puma_collision_hulls.py)";
        throw ConfigError(s.str());
      }
  }
  return centroid;
}

LinkShape ReadShape(const urdf::Collision& c, const std::filesystem::path& folder,
                    const std::string& where) {
  LinkShape s;
  Vector3 centroid = Vector3::Zero();  // a mesh's, where its vertices are centred
  if (!c.geometry) throw ConfigError(where + ": <collision> without <geometry>");
  switch (c.geometry->type) {
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
      s.kind = LinkShape::Kind::kConvex;
      centroid = ReadConvexMesh((folder / m.filename).string(),
                                Vector3(m.scale.x, m.scale.y, m.scale.z), where, &s);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cy = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.kind = LinkShape::Kind::kCylinder;
      s.radius_m = cy.radius;
      s.length_m = cy.length;
      break;
    }
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      s.kind = LinkShape::Kind::kBox;
      s.half_extents_m = 0.5 * Vector3(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::SPHERE:
      s.kind = LinkShape::Kind::kSphere;
      s.radius_m = static_cast<const urdf::Sphere&>(*c.geometry).radius;
      break;
  }
  if ((s.kind == LinkShape::Kind::kCylinder && !(s.radius_m > 0.0 && s.length_m > 0.0)) ||
      (s.kind == LinkShape::Kind::kSphere && !(s.radius_m > 0.0)) ||
      (s.kind == LinkShape::Kind::kBox && !(s.half_extents_m.minCoeff() > 0.0)))
    throw ConfigError(where + ": a collision primitive with a zero or negative size");
  s.X_SoG_S = PoseFromUrdf(c.origin) * Eigen::Translation3d(centroid);
  return s;
}

}  // namespace

std::vector<LinkCollisionModel> LoadLinkCollisions(const std::string& urdf_file,
                                                   const std::string& base_link) {
  urdf::ModelInterfaceSharedPtr m = urdf::parseURDFFile(urdf_file);
  if (!m) throw ConfigError(urdf_file + ": not a valid URDF (urdfdom could not parse it)");
  const std::filesystem::path folder = std::filesystem::path(urdf_file).parent_path();
  std::vector<LinkCollisionModel> out;
  std::vector<urdf::LinkSharedPtr> links;
  m->getLinks(links);
  for (const auto& link : links) {
    if (link->collision_array.empty()) continue;
    // Walk up to the base: the pose at θ = 0 and the revolute joints passed.
    Pose X_SL = Pose::Identity();
    int revolute = 0;
    urdf::LinkConstSharedPtr at = link;
    while (at->name != base_link) {
      if (!at->parent_joint)
        throw ConfigError(urdf_file + ": link '" + link->name + "' has a <collision> but is not "
                          "below the base link '" + base_link + "'");
      X_SL = PoseFromUrdf(at->parent_joint->parent_to_joint_origin_transform) * X_SL;
      if (at->parent_joint->type == urdf::Joint::REVOLUTE ||
          at->parent_joint->type == urdf::Joint::CONTINUOUS)
        ++revolute;
      at = m->getLink(at->parent_joint->parent_link_name);
    }
    LinkCollisionModel lc;
    lc.name = link->name;
    for (const auto& c : link->collision_array) {
      LinkShape s = ReadShape(*c, folder, urdf_file + ": link '" + link->name + "'");
      s.X_SoG_S = X_SL * s.X_SoG_S;
      lc.shapes.push_back(std::move(s));
    }
    lc.joint = revolute;
    out.push_back(std::move(lc));
  }
  // Base to tip, then by name (urdfdom keeps links in a map).
  std::sort(out.begin(), out.end(), [](const LinkCollisionModel& x, const LinkCollisionModel& y) {
    return std::pair(x.joint, x.name) < std::pair(y.joint, y.name);
  });
  return out;
}

}  // namespace tactus::sim::internal
