#include "mesh_bounds.hpp"

#include <fstream>
#include <limits>
#include <regex>
#include <stdexcept>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

namespace aabb_body_filter
{
namespace
{
constexpr std::size_t kHeadBytes = 1 << 16;  // where a COLLADA file keeps its <asset>

// COLLADA's <asset><unit meter="..."/>: rviz reads it itself, as assimp does not report it.
double colladaUnit(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::string text(kHeadBytes, '\0');
  file.read(&text[0], std::streamsize(text.size()));
  text.resize(std::size_t(file.gcount()));
  const auto asset = text.find("<asset");
  const auto asset_end = text.find("</asset>");
  if (text.find("<COLLADA") == std::string::npos || asset == std::string::npos || asset_end == std::string::npos)
    return 1.0;
  static const std::regex unit(R"(<unit[^>]*\smeter\s*=\s*["']([^"']+)["'])");
  std::smatch m;
  const std::string asset_text = text.substr(asset, asset_end - asset);
  if (!std::regex_search(asset_text, m, unit))
    return 1.0;
  try
  {
    return std::stod(m[1].str());
  }
  catch (const std::exception&)
  {
    return 1.0;  // as rviz: an unreadable unit is metres
  }
}

// The node's transform in the scene as rviz composes it: its own and its ancestors' but the root's.
aiMatrix4x4 sceneTransform(const aiNode* node)
{
  aiMatrix4x4 transform = node->mTransformation;
  for (const aiNode* parent = node->mParent; parent && parent->mParent; parent = parent->mParent)
    transform = parent->mTransformation * transform;
  return transform;
}

void addVertices(const aiScene* scene, const aiNode* node, const Eigen::Affine3d& frame_from_file,
                 std::vector<Eigen::Vector3d>& out)
{
  const aiMatrix4x4 t = sceneTransform(node);
  Eigen::Matrix4d m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      m(i, j) = t[i][j];
  const Eigen::Affine3d frame_from_node = frame_from_file * Eigen::Affine3d(m);
  for (unsigned k = 0; k < node->mNumMeshes; ++k)
  {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[k]];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v)
    {
      const aiVector3D& p = mesh->mVertices[v];
      const Eigen::Vector3d q = frame_from_node * Eigen::Vector3d(p.x, p.y, p.z);
      if (q.allFinite())
        out.push_back(q);
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    addVertices(scene, node->mChildren[c], frame_from_file, out);
}
}  // namespace

std::vector<Eigen::Vector3d> meshVertices(const std::string& path, const Eigen::Isometry3d& frame_from_mesh,
                                          const Eigen::Vector3d& scale)
{
  if (!std::ifstream(path).good())
    throw std::invalid_argument("mesh file " + path + " does not exist or cannot be read");
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, 0);
  if (!scene || !scene->mRootNode)
    throw std::invalid_argument("cannot read mesh " + path + ": " + importer.GetErrorString());
  const Eigen::Affine3d frame_from_file =
      frame_from_mesh * Eigen::Scaling(Eigen::Vector3d(scale * colladaUnit(path)));
  std::vector<Eigen::Vector3d> vertices;
  addVertices(scene, scene->mRootNode, frame_from_file, vertices);
  if (vertices.empty())
    throw std::invalid_argument("mesh " + path + " has no vertices");
  return vertices;
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> meshVertexBounds(const std::string& path,
                                                             const Eigen::Isometry3d& frame_from_mesh,
                                                             const Eigen::Vector3d& scale)
{
  const std::vector<Eigen::Vector3d> vertices = meshVertices(path, frame_from_mesh, scale);
  Eigen::Vector3d lo = vertices[0], hi = vertices[0];
  for (const Eigen::Vector3d& v : vertices)
  {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return {lo, hi};
}

}  // namespace aabb_body_filter
